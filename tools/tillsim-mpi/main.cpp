// tillsim-mpi: `tillsim sweep` across MPI ranks, with the same flags. Rank r of R computes every
// R-th row of the shard still to do (the points of a finer shard, so each row is the one a serial
// run computes), rank 0 gathers the rows and writes the files an unsharded (or --shard) run
// writes, byte for byte, through the same writer: PATH, PATH.meta.json, PATH.sums.
#include <mpi.h>

#include <climits>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "tillsim/core/diagnostic.hpp"
#include "tillsim/core/memory.hpp"
#include "tillsim/core/parallel.hpp"
#include "tillsim/scenario/load.hpp"
#include "tillsim/sweep/part_files.hpp"
#include "tillsim/sweep/progress.hpp"
#include "tillsim/sweep/sweep.hpp"

namespace {

using namespace tillsim;

/// What rank 0 tells the others before anyone computes.
enum Go : std::uint64_t { kCompute = 0, kDone = 1, kFailed = 2 };

/// Rank r's rows: rows first + r, first + r + R, … of `shard`, which are the points of the shard
/// {(K + (first + r)·N) mod N·R, N·R} from its row (K + (first + r)·N) div N·R on.
sweep::RunOptions rows_of_rank(const sweep::Shard& shard, std::uint64_t first, int rank, int size, unsigned jobs) {
  const std::uint64_t n = shard.n * static_cast<std::uint64_t>(size);
  const std::uint64_t p0 = shard.k + (first + static_cast<std::uint64_t>(rank)) * shard.n;
  sweep::RunOptions o;
  o.jobs = jobs;
  o.shard = {p0 % n, n};
  o.first = p0 / n;
  return o;
}

int run(int argc, char** argv, int rank, int size) {
  CLI::App app("tillsim-mpi: a sweep across MPI ranks (mpirun -n N tillsim-mpi sweep SWEEP.yaml --out PATH)");
  app.require_subcommand(1);
  std::string sweep_path, out, shard_text;
  unsigned jobs = 1;
  bool resume = false, quiet = false;
  CLI::App* sub = app.add_subcommand("sweep", "Run every point of a sweep file, shared out over the ranks");
  sub->add_option("sweep", sweep_path, "Sweep file (YAML)")
      ->required()
      ->check(CLI::Validator([](std::string& p) { return core::input_path_problem(p); }, ""))
      ->type_name("SWEEP");
  sub->add_option("--out", out, "Result CSV, written by rank 0 (a shard writes OUT's .part-K-of-N file)")
      ->required()
      ->check(CLI::Validator([](std::string& p) { return core::output_path_problem(p, sweep::kResultFile); }, "*.csv"))
      ->type_name("PATH");
  sub->add_option("-j,--jobs", jobs, "Worker threads per rank (default 1)")->check(CLI::Range(1u, core::kMaxJobs));
  sub->add_option("--shard", shard_text, "Run only the points p with p % N == K")->type_name("K/N");
  sub->add_flag("--resume", resume, "Continue an interrupted run from its .partial file");
  sub->add_flag("-q,--quiet", quiet, "No progress bar");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (rank == 0) app.exit(e);
    return e.get_exit_code() == 0 ? 0 : 2;
  }
  sweep::Shard shard;
  if (!shard_text.empty()) {
    const auto s = sweep::parse_shard(shard_text);
    if (!s) {
      if (rank == 0)
        fmt::print(stderr, "tillsim-mpi sweep: --shard: must be K/N with 0 ≤ K < N ≤ {} (got '{}')\n", sweep::kMaxShards, shard_text);
      return 2;
    }
    shard = *s;
  }
  // Every rank reads the sweep; they all fail alike on a bad file, rank 0 says why.
  scenario::SweepDef d;
  try {
    d = scenario::load_sweep_file(sweep_path);
  } catch (const core::InputError& e) {
    if (rank == 0)
      for (const auto& diag : e.diagnostics()) fmt::print(stderr, "{}\n", diag.str());
    return 3;
  }
  const std::filesystem::path target = sweep::part_path(out, shard);
  const sweep::Meta meta = sweep::meta_of(d, shard);
  // Rank 0 opens the output (checking a partial file to resume) before anyone computes, and tells
  // the others where to start; a failure there ends every rank before the gather.
  sweep::Output output;
  std::uint64_t go[2] = {kCompute, 0};  // what, first row
  int rc = 0;
  if (rank == 0) {
    try {
      output = sweep::open_output(target, meta, resume, sweep_path);
      go[0] = output.writer ? kCompute : kDone;
      go[1] = output.first;
    } catch (const core::UsageError& e) {
      fmt::print(stderr, "tillsim-mpi sweep: {}\n", e.what());
      go[0] = kFailed, rc = 2;
    } catch (const core::InputError& e) {
      for (const auto& diag : e.diagnostics()) fmt::print(stderr, "{}\n", diag.str());
      go[0] = kFailed, rc = 3;
    }
  }
  MPI_Bcast(go, 2, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  if (go[0] == kFailed) return rc;
  if (go[0] == kDone) {
    if (rank == 0) fmt::print("{}: already complete ({} points)\n", target.string(), meta.rows());
    return 0;
  }
  const std::uint64_t first = go[1];
  const sweep::RunOptions ro = rows_of_rank(shard, first, rank, size, jobs);
  std::string mine;
  int ok = 1;
  try {
    // Rank 0's bar shows its own share, a like mix of the points.
    sweep::Progress bar(ro.shard.size(d.points()), ro.first, rank == 0 && !quiet);
    sweep::RunOptions with_bar = ro;
    with_bar.progress = [&](std::uint64_t done) { bar.update(done); };
    sweep::run(d, with_bar, [&](std::string_view rows) { mine += rows; });
    bar.finish();
  } catch (const std::exception& e) {
    fmt::print(stderr, "tillsim-mpi: rank {}: {}\n", rank, e.what());
    ok = 0;
  }
  int all_ok = 0;
  MPI_Allreduce(&ok, &all_ok, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (!all_ok) {
    if (output.writer) output.writer->close();  // the rows kept stay resumable
    return 1;
  }
  if (mine.size() > static_cast<std::size_t>(INT_MAX)) {
    fmt::print(stderr, "tillsim-mpi: rank {}: {} bytes of rows is more than one MPI message holds; use more ranks\n", rank,
               mine.size());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  const int n = static_cast<int>(mine.size());
  std::vector<int> sizes(rank == 0 ? size : 0), offsets(rank == 0 ? size : 0);
  MPI_Gather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::string all;
  if (rank == 0) {
    long long total = 0;
    for (int r = 0; r < size; ++r) offsets[r] = static_cast<int>(total), total += sizes[r];
    if (total > INT_MAX) {
      fmt::print(stderr, "tillsim-mpi: {} bytes of rows is more than one gather holds; run shards and merge instead\n", total);
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
    all.resize(static_cast<std::size_t>(total));
  }
  MPI_Gatherv(mine.data(), n, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
  if (rank != 0) return 0;
  // Row first + t of the shard is row t / R of rank t % R.
  std::vector<std::size_t> at(offsets.begin(), offsets.end());
  std::string rows;
  for (std::uint64_t t = 0; first + t < meta.rows(); ++t) {
    const auto r = static_cast<std::size_t>(t % static_cast<std::uint64_t>(size));
    const std::size_t end = all.find('\n', at[r]);
    if (end == std::string::npos || end >= static_cast<std::size_t>(offsets[r] + sizes[r]))
      throw std::logic_error(fmt::format("rank {} gave fewer rows than its share", r));
    rows.append(all, at[r], end + 1 - at[r]);
    at[r] = end + 1;
    if (rows.size() >= (1u << 20)) output.writer->append(rows), rows.clear();
  }
  output.writer->append(rows);
  output.writer->finish();
  fmt::print("wrote {}: {} points{} from {} rank{}\n", target.string(), meta.rows(),
             first ? fmt::format(" ({} resumed)", first) : std::string(), size, size == 1 ? "" : "s");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  tillsim::core::keep_freed_memory();
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  int rc = 1;
  try {
    rc = run(argc, argv, rank, size);
  } catch (const core::InputError& e) {
    for (const auto& diag : e.diagnostics()) fmt::print(stderr, "{}\n", diag.str());
    rc = 3;
  } catch (const std::exception& e) {
    fmt::print(stderr, "tillsim-mpi: rank {}: {}\n", rank, e.what());
    rc = 1;
  }
  // Every rank agrees on the exit code: the worst one.
  int worst = rc;
  MPI_Allreduce(&rc, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return worst;
}
