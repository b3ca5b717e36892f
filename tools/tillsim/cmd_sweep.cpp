// `tillsim sweep` and `tillsim merge`: many fields from one file, on all cores, in shards, resumable.
#include <unistd.h>

#include <atomic>
#include <charconv>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "commands.hpp"
#include "tillsim/core/diagnostic.hpp"
#include "tillsim/core/io.hpp"
#include "tillsim/scenario/load.hpp"
#include "tillsim/sweep/sweep.hpp"

namespace tillsim::cli {
namespace {

namespace fs = std::filesystem;

std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) { g_stop.store(true); }

struct SweepOptions {
  std::string sweep_path;
  std::string out;
  unsigned jobs = 0;  // 0: every core
  std::string shard_text;
  bool resume = false;
  bool quiet = false;
};

/// "K/N" with 0 ≤ K < N.
std::optional<sweep::Shard> parse_shard(const std::string& t) {
  const auto slash = t.find('/');
  if (slash == std::string::npos) return std::nullopt;
  std::uint64_t k = 0, n = 0;
  const auto a = std::from_chars(t.data(), t.data() + slash, k);
  const auto b = std::from_chars(t.data() + slash + 1, t.data() + t.size(), n);
  if (a.ec != std::errc() || a.ptr != t.data() + slash || b.ec != std::errc() || b.ptr != t.data() + t.size() || n < 1 || k >= n)
    return std::nullopt;
  return sweep::Shard{k, n};
}

/// OUT, or for shard K/N of OUT = "dir/name.csv" the part "dir/name.part-K-of-N.csv".
fs::path part_path(const fs::path& out, const sweep::Shard& s) {
  if (s.whole()) return out;
  const fs::path ext = out.extension();
  return out.parent_path() / fmt::format("{}.part-{}-of-{}{}", out.stem().string(), s.k, s.n, ext.string());
}

/// A one-line progress bar on a terminal's stderr, redrawn at most ten times a second.
class Progress {
 public:
  Progress(std::uint64_t total, bool on) : total_(total), on_(on && ::isatty(STDERR_FILENO)), start_(Clock::now()) {}
  void update(std::uint64_t done, std::uint64_t first) {
    if (!on_) return;
    const auto now = Clock::now();
    if (done < total_ && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const double s = std::chrono::duration<double>(now - start_).count();
    const double rate = s > 0 ? static_cast<double>(done - first) / s : 0.0;
    const double left = rate > 0 ? static_cast<double>(total_ - done) / rate : 0.0;
    constexpr int kWidth = 30;
    const int filled = total_ ? static_cast<int>(kWidth * static_cast<double>(done) / static_cast<double>(total_)) : kWidth;
    fmt::print(stderr, "\r[{:<{}}] {}/{} points  {:.0f}/s  {:.0f} s left ", std::string(filled, '#'), kWidth, done, total_,
               rate, left);
  }
  void finish() {
    if (on_) fmt::print(stderr, "\n");
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::uint64_t total_;
  bool on_;
  Clock::time_point start_, last_{};
};

int run_sweep(const SweepOptions& o) {
  sweep::Shard shard;
  if (!o.shard_text.empty()) {
    const auto s = parse_shard(o.shard_text);
    if (!s) {
      usage_error("sweep", "--shard", fmt::format("must be K/N with 0 ≤ K < N (got '{}')", o.shard_text));
      return kUsageError;
    }
    shard = *s;
  }
  const scenario::SweepDef d = scenario::load_sweep_file(o.sweep_path);
  const fs::path target = part_path(o.out, shard);
  const fs::path partial = target.string() + ".partial";
  const std::string header = sweep::file_header(d, shard);
  const std::uint64_t rows = shard.size(d.points());

  std::uint64_t first = 0;
  std::size_t keep = 0;
  if (fs::exists(partial)) {
    if (!o.resume) {
      usage_error("sweep", "--out", fmt::format("{} holds an interrupted run; continue it with --resume, or delete it",
                                                partial.string()));
      return kUsageError;
    }
    // Killed while the header was being written: nothing to keep, start afresh.
    const std::string text = core::read_input_file(partial);
    if (header.compare(0, text.size(), text) == 0 && text.size() <= header.size()) {
      keep = 0;
    } else if (const sweep::Part p = sweep::parse_part(partial.string(), text); p.header() != header) {
      usage_error("sweep", "--resume", fmt::format("{} was written by another sweep, shard or tillsim version (id {})",
                                                   partial.string(), p.id));
      return kUsageError;
    } else {
      first = p.row_ends.size();
      keep = p.complete_bytes();
    }
  } else if (o.resume && fs::exists(target)) {
    const sweep::Part p = sweep::read_part(target.string());
    if (p.header() == header && p.row_ends.size() == rows) {
      fmt::print("{}: already complete ({} points)\n", target.string(), rows);
      return kOk;
    }
  }
  if (!target.parent_path().empty()) fs::create_directories(target.parent_path());
  core::AppendFile file(partial, keep);
  if (keep == 0) file.append(header);  // a kill in here leaves a prefix of the header: see above

  g_stop.store(false);
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  Progress bar(rows, !o.quiet);
  sweep::RunOptions ro;
  ro.jobs = o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  ro.shard = shard;
  ro.first = first;
  ro.stop = &g_stop;
  ro.progress = [&](std::uint64_t done) { bar.update(done, first); };
  const auto t0 = std::chrono::steady_clock::now();
  const std::uint64_t made = sweep::run(d, ro, [&](std::string_view text) { file.append(text); });
  bar.finish();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (first + made < rows) {
    file.close();
    fmt::print(stderr, "tillsim sweep: interrupted after {} of {} points; {} keeps them: rerun with --resume to finish\n",
               first + made, rows, partial.string());
    return 130;
  }
  file.finish_as(target);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fmt::print("wrote {}: {} points{} in {:.2f} s ({} threads)\n", target.string(), rows,
             first ? fmt::format(" ({} resumed)", first) : std::string(), s, ro.jobs);
  return kOk;
}

struct MergeOptions {
  std::vector<std::string> parts;
  std::string out;
};

int run_merge(const MergeOptions& o) {
  std::vector<sweep::Part> parts;
  std::vector<core::Diagnostic> problems;
  for (const auto& p : o.parts) {
    try {
      parts.push_back(sweep::read_part(p));
    } catch (const core::InputError& e) {
      problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  }
  if (!problems.empty()) throw core::InputError(std::move(problems));
  const std::string merged = sweep::merge(parts);
  if (const auto dir = fs::path(o.out).parent_path(); !dir.empty()) fs::create_directories(dir);
  core::write_file_atomically(o.out, merged);
  fmt::print("wrote {}: {} points from {} parts\n", o.out, parts.front().points, parts.size());
  return kOk;
}

}  // namespace

Runner add_sweep(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* sub = app.add_subcommand("sweep", "Run every point of a sweep file, in parallel, resumable, in shards");
  sub->add_option("sweep", o->sweep_path, "Sweep file (YAML)")->required()->type_name("SWEEP");
  sub->add_option("--out", o->out, "Result CSV (a shard writes OUT's .part-K-of-N file)")->required()->type_name("PATH");
  sub->add_option("-j,--jobs", o->jobs, "Worker threads (default: every core)")->check(CLI::Range(1u, 1024u));
  sub->add_option("--shard", o->shard_text, "Run only the points p with p % N == K")->type_name("K/N");
  sub->add_flag("--resume", o->resume, "Continue an interrupted run from its .partial file");
  sub->add_flag("-q,--quiet", o->quiet, "No progress bar");
  return [o] { return run_sweep(*o); };
}

Runner add_merge(CLI::App& app) {
  auto o = std::make_shared<MergeOptions>();
  CLI::App* sub = app.add_subcommand("merge", "Join the part files of a sharded sweep into the unsharded file");
  sub->add_option("parts", o->parts, "Part files (any order)")->required()->type_name("PART...");
  sub->add_option("--out", o->out, "Merged CSV")->required()->type_name("PATH");
  return [o] { return run_merge(*o); };
}

}  // namespace tillsim::cli
