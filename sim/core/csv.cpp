#include "tillsim/core/csv.hpp"

#include <optional>

#include <fmt/format.h>

#include "tillsim/core/utf8.hpp"

namespace tillsim::core {

namespace {

/// A position in the text that knows its physical line and column.
class Cursor {
 public:
  explicit Cursor(std::string_view text) : text_(text) {}
  [[nodiscard]] bool done() const { return pos_ >= text_.size(); }
  [[nodiscard]] char peek() const { return text_[pos_]; }
  [[nodiscard]] bool at(char c) const { return !done() && peek() == c; }
  /// A line end: LF, or CR before LF or before the end of the text.
  [[nodiscard]] bool at_line_end() const {
    return done() || peek() == '\n' || (peek() == '\r' && (pos_ + 1 == text_.size() || text_[pos_ + 1] == '\n'));
  }
  [[nodiscard]] std::size_t pos() const { return pos_; }
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] int col() const { return static_cast<int>(pos_ - line_start_) + 1; }
  void advance() {
    if (text_[pos_] == '\n') ++line_, line_start_ = pos_ + 1;
    ++pos_;
  }
  void skip_line() {
    while (!done() && peek() != '\n') advance();
    if (!done()) advance();
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0, line_start_ = 0;
  int line_ = 1;
};

/// One field as read, with the extent of its bytes in the text (quotes included) and its place in the record.
struct RawField {
  CsvField field;
  std::size_t begin = 0, end = 0;
  std::size_t index = 0;
};

/// One record: its first `keep` fields and how many it has (a line of a million commas is counted,
/// not stored).
struct Record {
  std::vector<RawField> fields;
  std::size_t count = 0;
};

/// A record, or nothing when it is malformed (the error appended, the cursor past it); only the
/// fields i with keep(i) are stored. `name(i)` prefixes messages about field i.
template <class Keep, class Name>
std::optional<Record> read_record(Cursor& c, Keep keep, const std::string& file, Name name, std::vector<Diagnostic>& errors) {
  Record r;
  for (;; ++r.count) {
    const bool kept = keep(r.count);
    RawField f{{{}, c.line(), c.col()}, c.pos(), c.pos(), r.count};
    if (c.at('"')) {
      c.advance();
      for (;;) {
        if (c.done()) {
          errors.push_back(at(file, f.field, fmt::format("{}unterminated quoted field: no closing '\"' before the end of the file",
                                                         name(r.count))));
          return std::nullopt;
        }
        if (c.at('"')) {
          c.advance();
          if (!c.at('"')) break;  // the closing quote; a doubled one stands for one quote
        }
        if (kept) f.field.text += c.peek();
        c.advance();
      }
      if (!c.at(',') && !c.at_line_end()) {
        const auto b = static_cast<unsigned char>(c.peek());
        errors.push_back({file, c.line(), c.col(),
                          fmt::format("{}after a quoted field's closing '\"' must come ',' or the end of the line (got {})",
                                      name(r.count), b >= 0x20 && b < 0x7F ? fmt::format("'{}'", c.peek())
                                                                                  : fmt::format("byte 0x{:02X}", b))});
        c.skip_line();
        return std::nullopt;
      }
    } else {
      while (!c.at(',') && !c.at_line_end()) {
        if (kept) f.field.text += c.peek();
        c.advance();
      }
    }
    f.end = c.pos();
    if (kept) r.fields.push_back(std::move(f));
    if (c.at(',')) {
      c.advance();
      continue;
    }
    c.skip_line();  // the CR, if any, and the LF
    ++r.count;
    return r;
  }
}

/// The line and column of byte `offset`, which lies in `f` after its first byte.
std::pair<int, int> position_in(std::string_view text, const RawField& f, std::size_t offset) {
  int line = f.field.line, col = f.field.col;
  for (std::size_t i = f.begin; i < offset; ++i) {
    if (text[i] == '\n') ++line, col = 1;
    else ++col;
  }
  return {line, col};
}

std::vector<std::string_view> split(std::string_view s) {
  std::vector<std::string_view> out;
  for (std::size_t start = 0;;) {
    const std::size_t comma = s.find(',', start);
    out.push_back(s.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

}  // namespace

Diagnostic at(const std::string& file_name, const CsvField& field, std::string message) {
  return {file_name, field.line, field.col, std::move(message)};
}

CsvTable read_csv(std::string_view text, std::string_view header, std::size_t fields, const std::string& file_name,
                  std::vector<Diagnostic>& errors, const CsvRowLimit& limit) {
  CsvTable table;
  table.header_line =
      read_csv_rows(text, header, fields, file_name, errors, limit, {}, [&](CsvRow&& row) {
        table.rows.push_back(std::move(row));
        return true;
      });
  return table;
}

int read_csv_rows(std::string_view text, std::string_view header, std::size_t fields, const std::string& file_name,
                  std::vector<Diagnostic>& errors, const CsvRowLimit& limit, const std::vector<bool>& keep,
                  const std::function<bool(CsvRow&&)>& sink) {
  int header_line = 1;
  // A UTF-8 byte-order mark (Excel's "CSV UTF-8") is not part of the header; columns count after it.
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  const std::vector<std::string_view> names = split(header);
  const auto header_name = [](std::size_t) { return std::string("header: "); };
  const auto field_name = [&](std::size_t i) {
    return i < names.size() ? fmt::format("{}: ", names[i]) : fmt::format("field {}: ", i + 1);
  };
  bool header_seen = false;
  bool rejected = false;  // a record was left out since the last row taken
  std::size_t records = 0;
  Cursor c(text);
  while (!c.done()) {
    if (c.at('#') || c.at_line_end()) {  // a comment or a blank line
      c.skip_line();
      continue;
    }
    const int line = c.line();
    if (!header_seen) {
      header_seen = true;
      header_line = line;
      const auto got = read_record(c, [&](std::size_t i) { return i < names.size(); }, file_name, header_name, errors);
      bool same = got && got->count == names.size();
      for (std::size_t i = 0; same && i < names.size(); ++i) same = got->fields[i].field.text == names[i];
      if (got && !same) errors.push_back({file_name, line, 1, fmt::format("header must be '{}'", header)});
      continue;
    }
    if (++records > limit.max_rows) {  // before the rows beyond are read, let alone worked on
      errors.push_back({file_name, line, 1, fmt::format("more than {} data rows: {}", limit.max_rows, limit.why)});
      break;
    }
    auto got = read_record(
        c, [&](std::size_t i) { return i < fields && (keep.empty() || (i < keep.size() && keep[i])); }, file_name, field_name, errors);
    if (got && got->count != fields) {
      errors.push_back({file_name, line, 1,
                        fmt::format("expected {} comma-separated fields ({}), found {}", fields, header, got->count)});
      got.reset();
    }
    // Every field's bytes are UTF-8, so no text a row gives can make an output writer fail later.
    bool valid = got.has_value();
    for (std::size_t i = 0; got && i < got->fields.size(); ++i) {
      const RawField& f = got->fields[i];
      if (const auto bad = first_invalid_utf8(text.substr(f.begin, f.end - f.begin))) {
        const auto [l, col] = position_in(text, f, f.begin + *bad);
        errors.push_back({file_name, l, col,
                          fmt::format("{}byte 0x{:02X} is not UTF-8 (tillsim reads CSV files as UTF-8)", field_name(f.index),
                                      static_cast<unsigned char>(text[f.begin + *bad]))});
        valid = false;
      }
    }
    if (!valid) {
      rejected = true;
      continue;
    }
    CsvRow row{line, {}, rejected};
    for (RawField& f : got->fields) row.fields.push_back(std::move(f.field));
    if (!sink(std::move(row))) break;
    rejected = false;
  }
  if (!header_seen)
    errors.push_back({file_name, 1, 1, fmt::format("no header '{}' found: the file has no data", header)});
  else if (records == 0)
    errors.push_back({file_name, header_line, 1, "no data rows after the header"});
  return header_line;
}

}  // namespace tillsim::core
