#pragma once
/// Running sweeps: the scenario of each point, its CSV row, the points of a shard, and the
/// parallel runner that hands rows out in point order whatever the number of threads. The part
/// files of shards and interrupted runs are read back here too (resume, merge).

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "tillsim/core/diagnostic.hpp"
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
};

/// The axis values of point p, one per axis (the first axis varies slowest).
[[nodiscard]] std::vector<std::string_view> values_at(const scenario::SweepDef& d, std::uint64_t point);
/// The base scenario with point p's values applied (ratio and area_m2 set W = √(A/ratio), L = ratio·W).
/// Derived values (scenario::derive) are set; their problems go to `problems` when it is given.
[[nodiscard]] scenario::Scenario scenario_at(const scenario::SweepDef& d, std::uint64_t point,
                                             std::vector<core::KeyProblem>* problems = nullptr);

/// Identifies the sweep: FNV-1a 64 (hex) of the tillsim version, the resolved base scenario and
/// the keys it was given, the axes and the outputs. Parts and partial files of another sweep are refused by it.
[[nodiscard]] std::string sweep_id(const scenario::SweepDef& d);
/// The first two lines of a sweep file: "# tillsim sweep id=… points=…[ shard=K/N] name=…" and the
/// column header. A merged file has no shard.
[[nodiscard]] std::string file_header(const scenario::SweepDef& d, const Shard& shard);
/// One CSV row (with its newline) for point p: the point, its values, W and L, status (ok or
/// skipped, with the reason), then the output groups' columns.
[[nodiscard]] std::string row(const scenario::SweepDef& d, std::uint64_t point);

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

/// A sweep file or part as read back: its header lines and its complete rows.
struct Part {
  std::string path;
  std::string id;            ///< sweep id
  std::string name;          ///< the sweep's name, as on the id line
  std::uint64_t points = 0;  ///< of the whole sweep
  Shard shard;               ///< {0, 1} for a whole file
  std::string text;          ///< the file
  std::size_t header_end = 0;         ///< the two header lines are text[0, header_end)
  std::vector<std::size_t> row_ends;  ///< row i is text[row_ends[i-1] (or header_end), row_ends[i])
  [[nodiscard]] std::string_view header() const { return std::string_view(text).substr(0, header_end); }
  [[nodiscard]] std::string_view row(std::size_t i) const {
    const std::size_t from = i == 0 ? header_end : row_ends[i - 1];
    return std::string_view(text).substr(from, row_ends[i] - from);
  }
  /// Bytes of the header and the complete rows: where an interrupted file is cut before resuming.
  [[nodiscard]] std::size_t complete_bytes() const { return row_ends.empty() ? header_end : row_ends.back(); }
};

/// Reads a part (or partial) file: its id line, header and rows; rows must be this shard's points
/// in order from the first, a torn last line (no newline) is dropped. Throws core::InputError
/// naming the file and line for anything else.
[[nodiscard]] Part read_part(const std::string& path);
/// The same from text in memory (an MPI rank's rows); `name` stands for the path in messages.
[[nodiscard]] Part parse_part(const std::string& name, std::string text);

/// Joins the parts of one sweep into the file an unsharded run writes, byte for byte. Throws
/// core::InputError naming the parts when they are of different sweeps, overlap, miss a shard or
/// are incomplete.
[[nodiscard]] std::string merge(const std::vector<Part>& parts);

}  // namespace tillsim::sweep
