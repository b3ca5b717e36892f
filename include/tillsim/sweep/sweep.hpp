#pragma once
/// Running sweeps: the scenario of each point, its CSV row, the points of a shard, and the
/// parallel runner that hands rows out in point order whatever the number of threads. Their files
/// are written and read back by part_files.hpp.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tillsim/core/diagnostic.hpp"
#include "tillsim/core/output_path.hpp"
#include "tillsim/scenario/sweep_def.hpp"

namespace tillsim::sweep {

/// The points p with p % n == k (interleaved, so every shard gets a like mix of fields).
struct Shard {
  std::uint64_t k = 0;
  std::uint64_t n = 1;
  /// How many of `points` belong to this shard.
  [[nodiscard]] std::uint64_t size(std::uint64_t points) const { return points / n + (k < points % n ? 1 : 0); }
  /// The point of this shard's i-th row.
  [[nodiscard]] std::uint64_t point(std::uint64_t i) const { return k + i * n; }
  [[nodiscard]] bool whole() const { return n == 1; }
  bool operator==(const Shard&) const = default;
};

/// "K/N" with 0 ≤ K < N ≤ kMaxShards (part_files.hpp: merge reads no more parts than that).
[[nodiscard]] std::optional<Shard> parse_shard(std::string_view text);
/// What a sweep's --out names (tillsim and tillsim-mpi check it alike): a CSV file.
inline const core::OutputKind kResultFile{"a sweep's result", {".csv"}};
/// OUT, or for shard K/N of OUT = "dir/name.csv" the part "dir/name.part-K-of-N.csv".
[[nodiscard]] std::filesystem::path part_path(const std::filesystem::path& out, const Shard& shard);

/// The axis values of point p, one per axis (the first axis varies slowest).
[[nodiscard]] std::vector<std::string_view> values_at(const scenario::SweepDef& d, std::uint64_t point);
/// The base scenario with point p's values applied (ratio and area_m2 or area_ha set W = √(A/ratio), L = ratio·W).
/// Derived values (scenario::derive) are set; their problems go to `problems` when it is given.
[[nodiscard]] scenario::Scenario scenario_at(const scenario::SweepDef& d, std::uint64_t point,
                                             std::vector<core::KeyProblem>* problems = nullptr);

/// Identifies the sweep: FNV-1a 64 (hex) of the tillsim version, the resolved base scenario and
/// the keys it was given, the axes and the outputs. Parts and partial files of another sweep are refused by it.
[[nodiscard]] std::string sweep_id(const scenario::SweepDef& d);
/// A CSV field: quoted when it holds a comma, a quote or a line break (RFC 4180).
[[nodiscard]] std::string csv_field(std::string_view text);
/// The columns of the CSV: point, the axes, width_m, length_m, status, reason, then the output
/// groups' columns.
[[nodiscard]] std::vector<std::string> column_names(const scenario::SweepDef& d);
/// One CSV row (with its newline) for point p: the point, its values, W and L, status (ok or
/// skipped, with the reason), then the output groups' columns. Always one line, shorter than
/// kMaxLineBytes (values are at most 200 bytes, the reason is cut at kMaxReasonBytes).
[[nodiscard]] std::string row(const scenario::SweepDef& d, std::uint64_t point);

/// The longest reason a skipped row gives (longer ones are cut, with "…").
inline constexpr std::size_t kMaxReasonBytes = 4096;

struct RunOptions {
  unsigned jobs = 1;                        ///< worker threads
  Shard shard;
  std::uint64_t first = 0;                  ///< the shard's first row to compute (rows before are done)
  const std::atomic<bool>* stop = nullptr;  ///< set (by a signal handler) to stop after the rows in hand
  /// Called by the calling thread after each batch of rows is handed on: rows of the shard done so far.
  std::function<void(std::uint64_t done)> progress;
};

/// Computes the shard's rows from options.first on and gives them to `sink` in point order, in
/// batches, on the calling thread. Returns the rows handed on; fewer than asked when stopped.
std::uint64_t run(const scenario::SweepDef& d, const RunOptions& options, const std::function<void(std::string_view)>& sink);

}  // namespace tillsim::sweep
