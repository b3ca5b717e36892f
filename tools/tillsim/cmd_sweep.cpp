// `tillsim sweep` and `tillsim merge`: many fields from one file, on all cores, in shards, resumable.

#include <atomic>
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
#include "tillsim/core/parallel.hpp"
#include "tillsim/scenario/load.hpp"
#include "tillsim/sweep/part_files.hpp"
#include "tillsim/sweep/progress.hpp"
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

std::string threads(unsigned n) { return fmt::format("{} thread{}", n, n == 1 ? "" : "s"); }

int run_sweep(const SweepOptions& o) {
  sweep::Shard shard;
  if (!o.shard_text.empty()) {
    const auto s = sweep::parse_shard(o.shard_text);
    if (!s) {
      usage_error("sweep", "--shard",
                  fmt::format("must be K/N with 0 ≤ K < N ≤ {} (got '{}')", sweep::kMaxShards, o.shard_text));
      return kUsageError;
    }
    shard = *s;
  }
  const scenario::SweepDef d = scenario::load_sweep_file(o.sweep_path);
  std::vector<std::string> axis_keys;
  for (const auto& a : d.axes) axis_keys.push_back(a.key);
  for (const auto& w : scenario::warnings(d.base, axis_keys)) fmt::print(stderr, "tillsim sweep: {}\n", w);
  const fs::path target = sweep::part_path(o.out, shard);
  const sweep::Meta meta = sweep::meta_of(d, shard);
  const std::uint64_t rows = meta.rows();
  sweep::Output output;
  try {
    output = sweep::open_output(target, meta, o.resume, o.sweep_path);
  } catch (const core::UsageError& e) {
    fmt::print(stderr, "tillsim sweep: {}\n", e.what());
    return kUsageError;
  }
  if (!output.writer) {
    fmt::print("{}: already complete ({} points)\n", target.string(), rows);
    return kOk;
  }
  const std::uint64_t first = output.first;
  sweep::PartWriter& file = *output.writer;

  g_stop.store(false);
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  sweep::Progress bar(rows, first, !o.quiet);
  sweep::RunOptions ro;
  ro.jobs = o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  ro.shard = shard;
  ro.first = first;
  ro.stop = &g_stop;
  ro.progress = [&](std::uint64_t done) { bar.update(done); };
  const auto t0 = std::chrono::steady_clock::now();
  const std::uint64_t made = sweep::run(d, ro, [&](std::string_view text) { file.append(text); });
  bar.finish();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (first + made < rows) {
    file.close();
    fmt::print(stderr, "tillsim sweep: interrupted after {} of {} points; {} keeps them: rerun with --resume to finish\n",
               first + made, rows, sweep::partial_path(target).string());
    return 130;
  }
  file.finish();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fmt::print("wrote {}: {} points{} in {:.2f} s ({})\n", target.string(), rows,
             first ? fmt::format(" ({} resumed)", first) : std::string(), s, threads(ro.jobs));
  return kOk;
}

struct MergeOptions {
  std::vector<std::string> parts;
  std::string out;
};

int run_merge(const MergeOptions& o) {
  const std::uint64_t points = sweep::merge(o.parts, o.out);
  fmt::print("wrote {}: {} points from {} part{}\n", o.out, points, o.parts.size(), o.parts.size() == 1 ? "" : "s");
  return kOk;
}

}  // namespace

Runner add_sweep(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* sub = app.add_subcommand("sweep", "Run every point of a sweep file, in parallel, resumable, in shards");
  sub->add_option("sweep", o->sweep_path, "Sweep file (YAML)")->required()->check(input_path())->type_name("SWEEP");
  sub->add_option("--out", o->out, "Result CSV (a shard writes OUT's .part-K-of-N file)")
      ->required()
      ->check(output_path(sweep::kResultFile))
      ->type_name("PATH");
  sub->add_option("-j,--jobs", o->jobs, "Worker threads (default: every core)")->check(CLI::Range(1u, core::kMaxJobs));
  sub->add_option("--shard", o->shard_text, "Run only the points p with p % N == K")->type_name("K/N");
  sub->add_flag("--resume", o->resume, "Continue an interrupted run from its .partial file");
  sub->add_flag("-q,--quiet", o->quiet, "No progress bar");
  return [o] { return run_sweep(*o); };
}

Runner add_merge(CLI::App& app) {
  auto o = std::make_shared<MergeOptions>();
  CLI::App* sub = app.add_subcommand("merge", "Join the part files of a sharded sweep into the unsharded file");
  sub->add_option("parts", o->parts, "Part files (any order)")->required()->check(input_path())->type_name("PART...");
  sub->add_option("--out", o->out, "Merged CSV")->required()->check(output_path(sweep::kResultFile))->type_name("PATH");
  return [o] { return run_merge(*o); };
}

}  // namespace tillsim::cli
