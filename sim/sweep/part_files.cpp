#include "tillsim/sweep/part_files.hpp"
#include "tillsim/core/hash.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <iterator>
#include <optional>
#include <set>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "tillsim/core/diagnostic.hpp"
#include "tillsim/core/io.hpp"

namespace tillsim::sweep {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr const char* kFormat = "tillsim sweep";
constexpr std::uint64_t kFormatVersion = 1;
constexpr const char* kChecksum = "fnv1a64(line) xor sweep_id, line 1 with the meta before it";
constexpr const char* kKeys[] = {"format", "format_version", "sweep_id", "name",    "points",
                                 "shard_index", "shard_count", "rows", "columns", "checksum"};
constexpr std::size_t kMaxShownBytes = 60;

[[noreturn]] void fail(const std::string& file, std::uint64_t line, std::string message) {
  throw core::InputError({{file, static_cast<int>(std::min<std::uint64_t>(line, INT32_MAX)), line > 0 ? 1 : 0, std::move(message)}});
}

std::string why_not(int err) { return std::strerror(err); }

/// Line and column (1-based, in bytes) of byte `at` of `text`.
std::pair<int, int> position(std::string_view text, std::size_t at) {
  at = std::min(at, text.size());
  int line = 1;
  std::size_t start = 0;
  for (std::size_t i = 0; i < at; ++i)
    if (text[i] == '\n') ++line, start = i + 1;
  return {line, static_cast<int>(at - start) + 1};
}

/// A diagnostic at the value of `key` in a meta text (tillsim writes one key a line), at its
/// `nth` appearance; at 1:1 when the key is not there.
core::Diagnostic at_key(const MetaFile& f, std::string_view key, std::string message, int nth = 1) {
  const std::string quoted = fmt::format("\"{}\":", key);
  auto at = f.text.find(quoted);
  while (--nth > 0 && at != std::string::npos) at = f.text.find(quoted, at + 1);
  if (at == std::string::npos) return {f.path, 1, 1, std::move(message)};
  std::size_t v = at + quoted.size();
  while (v < f.text.size() && f.text[v] == ' ') ++v;
  const auto [line, col] = position(f.text, v);
  return {f.path, line, col, std::move(message)};
}

/// A JSON value as shown in a message: short.
std::string shown(const Json& v) {
  std::string t = v.dump(-1, ' ', false, Json::error_handler_t::replace);
  return t.size() > kMaxShownBytes ? t.substr(0, kMaxShownBytes) + "…" : t;
}

bool is_id(std::string_view t) {
  return t.size() == 16 && std::all_of(t.begin(), t.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

std::uint64_t id_value(std::string_view id) {
  std::uint64_t v = 0;
  for (char c : id) v = v * 16 + static_cast<std::uint64_t>(c <= '9' ? c - '0' : c - 'a' + 10);
  return v;
}

/// The checksums of one file set (line 1 covers the meta too).
class Summer {
 public:
  explicit Summer(const Meta& m) : id_(id_value(m.id)), meta_(meta_json(m)) {}
  [[nodiscard]] std::uint64_t operator()(std::uint64_t number, std::string_view line) const {
    return (number == 1 ? core::fnv1a64(meta_ + std::string(line)) : core::fnv1a64(line)) ^ id_;
  }
  /// The checksum as its line in PATH.sums.
  static void put(std::string& to, std::uint64_t sum) { fmt::format_to(std::back_inserter(to), "{:016x}\n", sum); }

 private:
  std::uint64_t id_;
  std::string meta_;
};

// ---------------------------------------------------------------------------------------------
// Bytes and lines.

/// Where bytes come from: a file, read by offset and opened for each read (a merge of many parts
/// needs no more file descriptors than one), or text in memory.
class Source {
 public:
  virtual ~Source() = default;
  /// Up to `n` bytes at `offset`; 0 at the end. Throws core::InputError when unreadable.
  virtual std::size_t read(std::uint64_t offset, char* to, std::size_t n) = 0;
  [[nodiscard]] virtual std::uint64_t size() const = 0;
  [[nodiscard]] const std::string& name() const { return name_; }

 protected:
  explicit Source(std::string name) : name_(std::move(name)) {}

 private:
  std::string name_;
};

class FileSource final : public Source {
 public:
  explicit FileSource(const fs::path& p) : Source(p.string()), size_(core::InputFile(p).size_bytes()) {}
  std::size_t read(std::uint64_t offset, char* to, std::size_t n) override {
    const core::InputFile f(name());
    ssize_t got = 0;
    do got = ::pread(f.fd(), to, n, static_cast<off_t>(offset));
    while (got < 0 && errno == EINTR);
    if (got < 0) fail(name(), 0, "cannot read: " + why_not(errno));
    return static_cast<std::size_t>(got);
  }
  [[nodiscard]] std::uint64_t size() const override { return size_; }

 private:
  std::uint64_t size_ = 0;
};

class TextSource final : public Source {
 public:
  TextSource(std::string name, std::string_view text) : Source(std::move(name)), text_(text) {}
  std::size_t read(std::uint64_t offset, char* to, std::size_t n) override {
    if (offset >= text_.size()) return 0;
    const std::size_t k = std::min<std::size_t>(n, text_.size() - offset);
    std::memcpy(to, text_.data() + offset, k);
    return k;
  }
  [[nodiscard]] std::uint64_t size() const override { return text_.size(); }

 private:
  std::string_view text_;
};

/// Complete lines of a source, through a buffer that grows only for a line longer than it.
class LineReader {
 public:
  enum class Got { line, end, too_long };
  LineReader(std::unique_ptr<Source> src, std::size_t buffer, std::size_t max_line)
      : src_(std::move(src)), buf_(std::max<std::size_t>(buffer, 64)), max_line_(max_line) {}

  /// The next line with its newline in `line`; `end` when no complete line is left.
  Got next(std::string_view& line) {
    while (true) {
      if (const void* nl = std::memchr(buf_.data() + begin_, '\n', end_ - begin_)) {
        const std::size_t len = static_cast<const char*>(nl) - (buf_.data() + begin_) + 1;
        if (len > max_line_) return Got::too_long;
        line = std::string_view(buf_.data() + begin_, len);
        begin_ += len;
        return Got::line;
      }
      if (end_ - begin_ > max_line_) return Got::too_long;
      if (eof_) return Got::end;
      if (begin_ > 0) {
        std::memmove(buf_.data(), buf_.data() + begin_, end_ - begin_);
        end_ -= begin_;
        begin_ = 0;
      }
      if (end_ == buf_.size()) buf_.resize(std::min(buf_.size() * 2, max_line_ + 1));
      const std::size_t n = src_->read(offset_, buf_.data() + end_, buf_.size() - end_);
      if (n == 0) eof_ = true;
      end_ += n;
      offset_ += n;
    }
  }
  /// Bytes after the last complete line (a torn line), once next() said `end`.
  [[nodiscard]] std::size_t rest() const { return end_ - begin_; }
  [[nodiscard]] const Source& source() const { return *src_; }

 private:
  std::unique_ptr<Source> src_;
  std::vector<char> buf_;
  std::size_t max_line_;
  std::size_t begin_ = 0, end_ = 0;
  std::uint64_t offset_ = 0;  ///< of buf_[end_] in the source
  bool eof_ = false;
};

/// Bytes a CSV of `rows` rows and its checksums can hold at most.
std::uint64_t max_csv_bytes(const Meta& m) { return std::min<std::uint64_t>(kMaxCsvBytes, (m.rows() + 1) * kMaxLineBytes); }
std::uint64_t sums_bytes(const Meta& m) { return (m.rows() + 1) * kSumLineBytes; }

std::string shard_text(const Shard& s) { return fmt::format("{}/{}", s.k, s.n); }

}  // namespace

// ---------------------------------------------------------------------------------------------
// The meta.

Meta meta_of(const scenario::SweepDef& d, const Shard& shard) {
  // The name as the meta.json will read back: bytes that are not UTF-8 become U+FFFD.
  const std::string name = Json::parse(Json(d.name).dump(-1, ' ', false, Json::error_handler_t::replace)).get<std::string>();
  return {sweep_id(d), name, d.points(), shard, column_names(d)};
}

std::string meta_json(const Meta& m) {
  Json j;
  j["format"] = kFormat;
  j["format_version"] = kFormatVersion;
  j["sweep_id"] = m.id;
  j["name"] = m.name;
  j["points"] = m.points;
  j["shard_index"] = m.shard.k;
  j["shard_count"] = m.shard.n;
  j["rows"] = m.rows();
  j["columns"] = m.columns;
  j["checksum"] = kChecksum;
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

std::string header_line(const Meta& m) {
  std::string h;
  for (const auto& c : m.columns) {
    if (!h.empty()) h += ',';
    h += csv_field(c);
  }
  return h + "\n";
}

std::string line_sum(const Meta& meta, std::uint64_t number, std::string_view line) {
  std::string out;
  Summer::put(out, Summer(meta)(number, line));
  return out;
}

MetaFile parse_meta(const std::string& path, std::string text) {
  MetaFile f{path, std::move(text), {}};
  if (f.text.size() > kMaxMetaBytes)
    fail(path, 0, fmt::format("{} bytes; a sweep's meta.json holds at most {}", f.text.size(), kMaxMetaBytes));
  std::vector<core::Diagnostic> problems;
  std::set<std::string> seen;
  std::vector<std::string> repeated;
  Json j;
  try {
    // Keys of the top object are checked for repeats as they are read (the parsed object keeps one).
    j = Json::parse(f.text, [&](int depth, Json::parse_event_t event, Json& parsed) {
      if (depth == 1 && event == Json::parse_event_t::key && parsed.is_string() && !seen.insert(parsed.get<std::string>()).second)
        repeated.push_back(parsed.get<std::string>());
      return true;
    });
  } catch (const Json::parse_error& e) {
    const auto [line, col] = position(f.text, e.byte > 0 ? e.byte - 1 : 0);
    std::string why = e.what();
    if (const auto at = why.find(": ", why.find("column")); at != std::string::npos) why = why.substr(at + 2);
    throw core::InputError({{path, line, col, "not valid JSON: " + why}});
  } catch (const Json::out_of_range& e) {
    // A number beyond a double (1e+393): the parser names the text but not where it stands.
    const std::string why = e.what();
    const auto open = why.find('\''), close = why.rfind('\'');
    const std::string number = open != std::string::npos && close > open ? why.substr(open + 1, close - open - 1) : "";
    // Where it stands as a value (after a colon), not inside a string that holds the same digits.
    auto at = number.empty() ? std::string::npos : f.text.find(": " + number);
    at = at != std::string::npos ? at + 2 : number.empty() ? std::string::npos : f.text.find(number);
    const auto [line, col] = position(f.text, at == std::string::npos ? 0 : at);
    throw core::InputError({{path, line, col, fmt::format("not valid JSON: the number {} is beyond the range of a double", number)}});
  }
  if (!j.is_object()) fail(path, 1, "must be a JSON object (the meta.json tillsim writes beside a sweep's CSV)");
  for (const auto& key : repeated) problems.push_back(at_key(f, key, fmt::format("duplicate key '{}'", key), 2));
  for (const auto& item : j.items())
    if (std::find(std::begin(kKeys), std::end(kKeys), item.key()) == std::end(kKeys))
      problems.push_back(at_key(f, item.key(), fmt::format("unknown key '{}'", item.key())));
  auto get = [&](const char* key) -> const Json* {
    if (!j.contains(key)) {
      problems.push_back({path, 1, 1, fmt::format("{}: required key is missing", key)});
      return nullptr;
    }
    return &j.at(key);
  };
  auto bad = [&](const char* key, const std::string& rule) {
    problems.push_back(at_key(f, key, fmt::format("{}: {} (got {})", key, rule, shown(j.at(key)))));
  };
  auto text_of = [&](const char* key, auto ok, const char* rule) -> std::string {
    const Json* v = get(key);
    if (v && v->is_string() && ok(v->get<std::string>())) return v->get<std::string>();
    if (v) bad(key, rule);
    return {};
  };
  auto whole = [&](const char* key, std::uint64_t lo, std::uint64_t hi) -> std::optional<std::uint64_t> {
    const Json* v = get(key);
    if (v && v->is_number_unsigned() && v->get<std::uint64_t>() >= lo && v->get<std::uint64_t>() <= hi)
      return v->get<std::uint64_t>();
    if (v) bad(key, fmt::format("must be a whole number from {} to {}", lo, hi));
    return std::nullopt;
  };
  (void)text_of("format", [](const std::string& t) { return t == kFormat; }, "must be \"tillsim sweep\"");
  (void)whole("format_version", kFormatVersion, kFormatVersion);
  Meta& m = f.meta;
  m.id = text_of("sweep_id", is_id, "must be 16 hex digits");
  m.name = text_of("name", [](const std::string&) { return true; }, "must be a string");
  const auto points = whole("points", 0, kMaxPoints);
  const auto n = whole("shard_count", 1, kMaxShards);
  const auto k = whole("shard_index", 0, n ? *n - 1 : kMaxShards - 1);
  if (points) m.points = *points;
  if (n && k) m.shard = {*k, *n};
  if (const auto rows = whole("rows", 0, kMaxPoints); rows && points && n && k && *rows != m.rows())
    bad("rows", fmt::format("must be the {} rows of shard {} of {} points", m.rows(), shard_text(m.shard), m.points));
  if (const Json* c = get("columns")) {
    if (c->is_array() && !c->empty() && std::all_of(c->begin(), c->end(), [](const Json& x) { return x.is_string(); }))
      for (const auto& x : *c) m.columns.push_back(x.get<std::string>());
    else
      bad("columns", "must be a list of column names");
  }
  (void)text_of("checksum", [](const std::string& t) { return t == kChecksum; }, fmt::format("must be \"{}\"", kChecksum).c_str());
  if (!problems.empty()) {
    core::sort_by_position(problems);
    throw core::InputError(std::move(problems));
  }
  return f;
}

MetaFile read_meta(const std::string& path) { return parse_meta(path, core::read_input_file(path, kMaxMetaBytes)); }

void expect_meta(const MetaFile& got, const Meta& want, std::string_view whose) {
  const Meta& g = got.meta;
  std::vector<core::Diagnostic> problems;
  auto differs = [&](const char* key, const std::string& here, const std::string& there) {
    problems.push_back(at_key(got, key, fmt::format("{}: {} here, but {} gives {}", key, here, whose, there)));
  };
  if (g.id != want.id)
    differs("sweep_id", g.id, want.id + " (another sweep, or the same one run by another tillsim build)");
  if (g.points != want.points) differs("points", std::to_string(g.points), std::to_string(want.points));
  if (g.shard != want.shard) differs("shard_count", shard_text(g.shard), shard_text(want.shard));
  if (g.name != want.name) differs("name", fmt::format("'{}'", g.name), fmt::format("'{}'", want.name));
  if (g.columns != want.columns) differs("columns", fmt::format("{} columns", g.columns.size()), fmt::format("{}", want.columns.size()));
  if (!problems.empty()) throw core::InputError(std::move(problems));
}

Files::Files(const fs::path& csv_path)
    : csv(csv_path), meta(csv_path.string() + ".meta.json"), sums(csv_path.string() + ".sums") {}

// ---------------------------------------------------------------------------------------------
// Reading rows back.

namespace {

/// A CSV and its checksums read line by line, each line checked as it comes.
class PartReader {
 public:
  PartReader(std::unique_ptr<Source> csv, std::unique_ptr<Source> sums, const Meta& meta, std::size_t buffer, bool complete)
      : meta_(meta), sum_(meta), header_(header_line(meta)), csv_name_(csv->name()), sums_name_(sums->name()),
        csv_(std::move(csv), buffer, kMaxLineBytes), sums_(std::move(sums), std::max<std::size_t>(4096, buffer / 8), 64) {
    check_sizes(complete);
  }
  PartReader(const Files& f, const Meta& meta, std::size_t buffer, bool complete)
      : PartReader(std::make_unique<FileSource>(f.csv), std::make_unique<FileSource>(f.sums), meta, buffer, complete) {}

  /// The next line (with its newline), or empty when either file has no further complete line.
  std::string_view next() {
    const std::uint64_t number = lines_ + 1;
    std::string_view line, sum;
    const auto got = csv_.next(line);
    if (got == LineReader::Got::too_long) fail(csv_name_, number, fmt::format("line longer than {} bytes", kMaxLineBytes));
    if (got == LineReader::Got::end) return {};
    const auto got_sum = sums_.next(sum);
    if (got_sum == LineReader::Got::end) {
      unsummed_ = true;
      return {};
    }
    if (got_sum == LineReader::Got::too_long || sum.size() != kSumLineBytes || sum.back() != '\n' || !is_id(sum.substr(0, 16)))
      fail(sums_name_, number, "not a checksum line (16 hex digits)");
    if (id_value(sum.substr(0, 16)) != sum_(number, line))
      fail(csv_name_, number,
           fmt::format("{} does not match its checksum ({} line {}){}: changed after it was written",
                       number == 1 ? std::string("the header line") : fmt::format("the row of point {}", point(number)), sums_name_,
                       number, number == 1 ? ", or the meta.json was" : ""));
    if (number == 1 && line != header_) fail(csv_name_, 1, "the header is not the one of the meta.json's columns");
    if (number > 1) {
      if (number - 2 >= meta_.rows())
        fail(csv_name_, number, fmt::format("more rows than the {} of shard {}", meta_.rows(), shard_text(meta_.shard)));
      const fmt::format_int p(point(number));
      if (line.size() <= p.size() || line.compare(0, p.size(), p.data(), p.size()) != 0 || line[p.size()] != ',')
        fail(csv_name_, number, fmt::format("expected the row of point {} here", point(number)));
    }
    ++lines_;
    csv_bytes_ += line.size();
    return line;
  }

  [[nodiscard]] Verified verified() const { return {lines_, csv_bytes_}; }

  void expect_complete() {
    while (!next().empty()) {
    }
    const std::uint64_t number = lines_ + 1;
    if (lines_ < meta_.rows() + 1) {
      const std::string torn = unsummed_ ? " (no checksum for it)" : csv_.rest() ? " (a torn line)" : "";
      fail(csv_name_, number,
           fmt::format("incomplete: {} of the {} rows of shard {}{}", verified().rows(), meta_.rows(), shard_text(meta_.shard), torn));
    }
    std::string_view sum;
    if (unsummed_ || csv_.rest()) fail(csv_name_, number, "bytes after the last row of the shard");
    if (sums_.next(sum) != LineReader::Got::end || sums_.rest()) fail(sums_name_, number, "more checksums than the CSV has lines");
  }

 private:
  [[nodiscard]] std::uint64_t point(std::uint64_t number) const { return meta_.shard.point(number - 2); }

  /// The limits, from the sizes alone: nothing is read of a file too large to be the part.
  void check_sizes(bool complete) {
    const std::uint64_t csv = csv_.source().size(), sums = sums_.source().size();
    if (csv > max_csv_bytes(meta_))
      fail(csv_name_, 0,
           fmt::format("{} bytes, more than a part of {} rows holds ({} at most: {} bytes a line, {} a file)", csv, meta_.rows(),
                       max_csv_bytes(meta_), kMaxLineBytes, kMaxCsvBytes));
    // Fewer checksums than lines is a part cut short, which reading names at its first missing line.
    if (const std::uint64_t most = sums_bytes(meta_) + (complete ? 0 : kSumLineBytes - 1); sums > most)
      fail(sums_name_, 0,
           fmt::format("{} bytes, more than the checksums of a part of {} rows take ({}: {} a line, header included)", sums,
                       meta_.rows(), most, kSumLineBytes));
  }

  Meta meta_;
  Summer sum_;
  std::string header_, csv_name_, sums_name_;
  LineReader csv_, sums_;
  std::uint64_t lines_ = 0, csv_bytes_ = 0;
  bool unsummed_ = false;  ///< the CSV had a line the checksums did not
};

constexpr std::size_t kBuffer = 256 * 1024;

}  // namespace

Verified verify_prefix(const Files& f, const Meta& meta) {
  PartReader r(f, meta, kBuffer, false);
  while (!r.next().empty()) {
  }
  return r.verified();
}

void verify_complete(const Files& f, const Meta& meta) { PartReader(f, meta, kBuffer, true).expect_complete(); }

Verified verify_texts(const std::string& name, const Meta& meta, std::string_view csv, std::string_view sums, bool complete) {
  PartReader r(std::make_unique<TextSource>(name, csv), std::make_unique<TextSource>(name + ".sums", sums), meta, kBuffer, complete);
  if (complete) {
    r.expect_complete();
  } else {
    while (!r.next().empty()) {
    }
  }
  return r.verified();
}

// ---------------------------------------------------------------------------------------------
// Writing.

struct PartWriter::Impl {
  Impl(fs::path t, const fs::path& in, const Meta& meta) : target(std::move(t)), files(in), sum(meta), header(header_line(meta)) {}
  fs::path target;
  Files files;
  Summer sum;
  std::string header;
  std::optional<core::AppendFile> csv, sums;
  std::uint64_t lines = 0;
};

PartWriter::PartWriter(fs::path target, fs::path in_progress, const Meta& meta)
    : impl_(std::make_unique<Impl>(std::move(target), in_progress, meta)) {
  // The CSV comes last: a partial CSV always stands beside its meta and checksums.
  core::write_file_atomically(impl_->files.meta, meta_json(meta));
  impl_->sums.emplace(impl_->files.sums, 0);
  impl_->csv.emplace(impl_->files.csv, 0);
  append(impl_->header);
}

PartWriter::PartWriter(fs::path target, fs::path in_progress, const Meta& meta, const Verified& kept)
    : impl_(std::make_unique<Impl>(std::move(target), in_progress, meta)) {
  // Checksums cut first: a kill between the two cuts leaves lines without checksums, recomputed.
  impl_->sums.emplace(impl_->files.sums, kept.lines * kSumLineBytes);
  impl_->csv.emplace(impl_->files.csv, kept.csv_bytes);
  impl_->lines = kept.lines;
  if (kept.lines == 0) append(impl_->header);
}

PartWriter::~PartWriter() = default;

void PartWriter::append(std::string_view text) {
  Impl& w = *impl_;
  w.csv->append(text);
  std::string sums;
  sums.reserve(text.size() / 8);
  while (!text.empty()) {
    const auto nl = text.find('\n');
    const std::string_view line = text.substr(0, nl == std::string_view::npos ? text.size() : nl + 1);
    Summer::put(sums, w.sum(++w.lines, line));
    text.remove_prefix(line.size());
  }
  w.sums->append(sums);
}

void PartWriter::close() {
  impl_->sums->close();
  impl_->csv->close();
}

void PartWriter::finish() {
  close();
  const Files to(impl_->target);
  auto move = [](const fs::path& from, const fs::path& onto) {
    std::error_code ec;
    fs::rename(from, onto, ec);
    if (ec) throw std::runtime_error(fmt::format("{}: cannot write: {}", onto.string(), ec.message()));
  };
  // No old target may stand beside the new sidecars: it goes first, the new CSV comes last.
  std::error_code ec;
  if (fs::remove(impl_->target, ec); ec)
    throw std::runtime_error(fmt::format("{}: cannot replace: {}", impl_->target.string(), ec.message()));
  move(impl_->files.sums, to.sums);
  move(impl_->files.meta, to.meta);
  move(impl_->files.csv, to.csv);
}

void PartWriter::discard() {
  impl_->csv.reset();
  impl_->sums.reset();
  std::error_code ignored;
  for (const auto& p : {impl_->files.csv, impl_->files.sums, impl_->files.meta}) fs::remove(p, ignored);
}

void restore_sidecars(const fs::path& target, const fs::path& in_progress) {
  std::error_code ec;
  if (fs::exists(target, ec)) return;
  const Files from(target), to(in_progress);
  for (const auto& [a, b] : {std::pair{from.meta, to.meta}, std::pair{from.sums, to.sums}})
    if (!fs::exists(b, ec) && fs::exists(a, ec)) fs::rename(a, b, ec);
}

fs::path partial_path(const fs::path& target) { return target.string() + ".partial"; }

Output open_output(const fs::path& target, const Meta& meta, bool resume, std::string_view whose) {
  const fs::path partial = partial_path(target);
  Output out;
  if (fs::is_directory(target) || fs::is_directory(partial))
    throw core::UsageError(fmt::format("--out: {} is a directory", fs::is_directory(target) ? target.string() : partial.string()));
  if (fs::exists(partial)) {
    if (!resume)
      throw core::UsageError(fmt::format("--out: {} holds an interrupted run; continue it with --resume, or delete it",
                                         partial.string()));
    restore_sidecars(target, partial);
    const Files files(partial);
    expect_meta(read_meta(files.meta.string()), meta, whose);
    const Verified kept = verify_prefix(files, meta);
    out.first = kept.rows();
    out.writer = std::make_unique<PartWriter>(target, partial, meta, kept);
    return out;
  }
  if (resume && fs::exists(target)) {
    // A finished target is kept only when every line of it checks out.
    const Files files(target);
    expect_meta(read_meta(files.meta.string()), meta, whose);
    verify_complete(files, meta);
    return out;
  }
  if (!target.parent_path().empty()) fs::create_directories(target.parent_path());
  out.writer = std::make_unique<PartWriter>(target, partial, meta);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Merging.

std::uint64_t merge(const std::vector<std::string>& part_csvs, const fs::path& out) {
  if (part_csvs.empty()) throw core::InputError({{"merge", 0, 0, "no parts given"}});
  if (fs::is_directory(out)) throw core::UsageError(fmt::format("tillsim merge: --out: {} is a directory", out.string()));
  std::vector<core::Diagnostic> problems;
  auto collect = [&](const auto& f) {
    try {
      f();
    } catch (const core::InputError& e) {
      problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  };
  std::vector<std::optional<MetaFile>> metas(part_csvs.size());
  for (std::size_t i = 0; i < part_csvs.size(); ++i) collect([&] { metas[i] = read_meta(Files(part_csvs[i]).meta.string()); });
  const auto first = std::find_if(metas.begin(), metas.end(), [](const auto& m) { return m.has_value(); });
  if (first == metas.end()) throw core::InputError(std::move(problems));
  const MetaFile& a = **first;
  const std::string& a_csv = part_csvs[static_cast<std::size_t>(first - metas.begin())];
  // The shard count is within kMaxShards (parse_meta): this is all that is allocated by it.
  std::vector<std::size_t> by_k(a.meta.shard.n, part_csvs.size());
  for (std::size_t i = 0; i < part_csvs.size(); ++i) {
    if (!metas[i]) continue;
    const MetaFile& f = *metas[i];
    const Meta& m = f.meta;
    if (m.id != a.meta.id || m.points != a.meta.points || m.columns != a.meta.columns || m.name != a.meta.name) {
      problems.push_back(at_key(f, "sweep_id", fmt::format("a part of another sweep (sweep_id {}, {} points) than {} (sweep_id {}, {} points)",
                                                           m.id, m.points, a_csv, a.meta.id, a.meta.points)));
    } else if (m.shard.n != a.meta.shard.n) {
      problems.push_back(at_key(f, "shard_count", fmt::format("shard {}, but {} is shard {}", shard_text(m.shard), a_csv, shard_text(a.meta.shard))));
    } else if (by_k[m.shard.k] != part_csvs.size()) {
      problems.push_back(at_key(f, "shard_index", fmt::format("shard {} again (also {})", shard_text(m.shard), part_csvs[by_k[m.shard.k]])));
    } else {
      by_k[m.shard.k] = i;
    }
  }
  std::string missing;
  std::uint64_t n_missing = 0;
  for (std::uint64_t k = 0; k < a.meta.shard.n; ++k)
    if (by_k[k] == part_csvs.size() && n_missing++ < 10) missing += fmt::format("{}{}/{}", missing.empty() ? "" : ", ", k, a.meta.shard.n);
  if (n_missing > 10) missing += fmt::format(" and {} more", n_missing - 10);
  if (n_missing) problems.push_back({"merge", 0, 0, fmt::format("missing shard {}", missing)});
  if (!problems.empty()) throw core::InputError(std::move(problems));
  // Every line of every part checks out before anything is written.
  for (std::uint64_t k = 0; k < a.meta.shard.n; ++k) collect([&] { verify_complete(Files(part_csvs[by_k[k]]), metas[by_k[k]]->meta); });
  if (!problems.empty()) throw core::InputError(std::move(problems));

  Meta whole = a.meta;
  whole.shard = {};
  if (!out.parent_path().empty()) fs::create_directories(out.parent_path());
  PartWriter w(out, out.string() + fmt::format(".tmp.{}", ::getpid()), whole);
  try {
    // Memory: one buffer a part, smaller the more parts there are, whatever their size.
    const std::size_t buffer = std::clamp<std::size_t>((16u << 20) / a.meta.shard.n, 16 * 1024, kBuffer);
    std::vector<PartReader> parts;
    parts.reserve(a.meta.shard.n);
    for (std::uint64_t k = 0; k < a.meta.shard.n; ++k) {
      parts.emplace_back(Files(part_csvs[by_k[k]]), metas[by_k[k]]->meta, buffer, true);
      (void)parts.back().next();  // its header: the merged file's is written by w
    }
    std::string rows;
    for (std::uint64_t p = 0; p < whole.points; ++p) {
      PartReader& r = parts[p % a.meta.shard.n];
      const std::string_view line = r.next();
      if (line.empty()) {
        r.expect_complete();  // changed since it was checked: says how
        throw std::logic_error("merge: a part ended before its last row");
      }
      rows += line;
      if (rows.size() >= (1u << 20)) w.append(rows), rows.clear();
    }
    w.append(rows);
    for (auto& r : parts) r.expect_complete();
    w.finish();
  } catch (...) {
    w.discard();
    throw;
  }
  return whole.points;
}

}  // namespace tillsim::sweep
