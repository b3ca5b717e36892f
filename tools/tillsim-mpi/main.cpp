// tillsim-mpi: `tillsim sweep` across MPI ranks. Rank r of n computes shard r/n (the same points a
// `--shard r/n` run computes), rank 0 gathers the rows and writes the file an unsharded run
// writes, byte for byte. No resume: a failed MPI job is rerun whole (or run as shards instead).
#include <mpi.h>

#include <climits>
#include <filesystem>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "tillsim/core/memory.hpp"
#include "tillsim/core/diagnostic.hpp"
#include "tillsim/core/io.hpp"
#include "tillsim/scenario/load.hpp"
#include "tillsim/sweep/sweep.hpp"

namespace {

using namespace tillsim;

/// The rows of this rank's shard, with the shard's header lines: a part file in memory.
std::string compute(const scenario::SweepDef& d, const sweep::Shard& shard, unsigned jobs) {
  std::string text = sweep::file_header(d, shard);
  sweep::RunOptions o;
  o.jobs = jobs;
  o.shard = shard;
  sweep::run(d, o, [&](std::string_view rows) { text += rows; });
  return text;
}

int run(int argc, char** argv, int rank, int size) {
  CLI::App app("tillsim-mpi: a sweep across MPI ranks (mpirun -n N tillsim-mpi sweep SWEEP.yaml --out PATH)");
  app.require_subcommand(1);
  std::string sweep_path, out;
  unsigned jobs = 1;
  CLI::App* sub = app.add_subcommand("sweep", "Run every point of a sweep file, shared out over the ranks");
  sub->add_option("sweep", sweep_path, "Sweep file (YAML)")->required();
  sub->add_option("--out", out, "Result CSV (written by rank 0)")->required();
  sub->add_option("-j,--jobs", jobs, "Worker threads per rank")->check(CLI::Range(1u, 1024u));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (rank == 0) app.exit(e);
    return e.get_exit_code() == 0 ? 0 : 2;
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
  // Rank 0 makes the output folder before anyone computes; a rank that fails says so to all
  // before the gather, so no rank waits in it for one that will never come.
  if (rank == 0 && !std::filesystem::path(out).parent_path().empty())
    std::filesystem::create_directories(std::filesystem::path(out).parent_path());
  const sweep::Shard shard{static_cast<std::uint64_t>(rank), static_cast<std::uint64_t>(size)};
  std::string mine;
  int ok = 1;
  try {
    mine = compute(d, shard, jobs);
  } catch (const std::exception& e) {
    fmt::print(stderr, "tillsim-mpi: rank {}: {}\n", rank, e.what());
    ok = 0;
  }
  int all_ok = 0;
  MPI_Allreduce(&ok, &all_ok, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (!all_ok) return 1;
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
  std::vector<sweep::Part> parts;
  for (int r = 0; r < size; ++r)
    parts.push_back(sweep::parse_part(fmt::format("rank {}", r), all.substr(offsets[r], sizes[r])));
  core::write_file_atomically(out, sweep::merge(parts));
  fmt::print("wrote {}: {} points from {} ranks\n", out, d.points(), size);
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
