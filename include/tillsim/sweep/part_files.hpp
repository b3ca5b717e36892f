#pragma once
/// The files of a sweep result or shard part, how they are written so that a kill at any byte
/// leaves a state that resumes correctly, and how they are read back and verified, in bounded
/// memory, by resume and merge (docs/sweeps.md, "The files").
///
///   PATH            the CSV: a header line, then one row per point of the shard (RFC 4180, LF)
///   PATH.meta.json  which sweep and shard the CSV holds (Meta)
///   PATH.sums       one checksum line per line of PATH, header included: 16 hex digits and LF
///
/// A run writes PATH.partial with its own sidecars, appending each batch of rows and then their
/// checksums: every line that has its checksum is known good, the rest is recomputed. Finishing
/// removes an old PATH, moves the sidecars over PATH's and renames the CSV last, so PATH never
/// stands beside a sidecar that is not its own.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "tillsim/sweep/sweep.hpp"

namespace tillsim::sweep {

/// Limits of what is read back, checked before any row is read (an InputError otherwise).
inline constexpr std::uint64_t kMaxPoints = scenario::kMaxSweepPoints;  ///< as a sweep file
inline constexpr std::uint64_t kMaxShards = 1000;          ///< also the limit of --shard K/N
inline constexpr std::size_t kMaxLineBytes = 64 * 1024;    ///< a CSV line; rows are far shorter
inline constexpr std::size_t kMaxMetaBytes = 64 * 1024;    ///< a meta.json file
inline constexpr std::uint64_t kMaxCsvBytes = 64ull << 30;  ///< a CSV file (64 GiB)
/// One line of PATH.sums: 16 hex digits and a newline.
inline constexpr std::size_t kSumLineBytes = 17;

/// What PATH.meta.json says.
struct Meta {
  std::string id;    ///< sweep_id
  std::string name;  ///< the sweep's name
  std::uint64_t points = 0;
  Shard shard;
  std::vector<std::string> columns;
  [[nodiscard]] std::uint64_t rows() const { return shard.size(points); }
  bool operator==(const Meta&) const = default;
};

/// The meta of shard `shard` of sweep `d` (a whole run: Shard{}).
[[nodiscard]] Meta meta_of(const scenario::SweepDef& d, const Shard& shard);
/// The JSON text of PATH.meta.json, keys in a fixed order.
[[nodiscard]] std::string meta_json(const Meta& m);
/// The CSV's first line: the columns, with its newline.
[[nodiscard]] std::string header_line(const Meta& m);
/// The checksum line of CSV line `number` (1-based; the line with its newline): FNV-1a 64 of the
/// line XOR the sweep id, so that a line of another sweep does not verify; line 1's also covers
/// the meta (as meta_json writes it), so that a changed meta.json does not verify either.
[[nodiscard]] std::string line_sum(const Meta& meta, std::uint64_t number, std::string_view line);

/// A meta.json file read back: its text (for locating keys in messages) and what it says.
struct MetaFile {
  std::string path;
  std::string text;
  Meta meta;
};
/// Parses a meta.json text. Throws core::InputError at FILE:LINE:COL for bad JSON, a missing,
/// unknown or mistyped key, or a value outside the limits.
[[nodiscard]] MetaFile parse_meta(const std::string& path, std::string text);
/// Reads and parses PATH.meta.json (at most kMaxMetaBytes).
[[nodiscard]] MetaFile read_meta(const std::string& path);
/// Throws core::InputError at each key of `got` that differs from `want` ("…: `whose`").
void expect_meta(const MetaFile& got, const Meta& want, std::string_view whose);

/// The paths of one CSV and its sidecars.
struct Files {
  std::filesystem::path csv, meta, sums;
  explicit Files(const std::filesystem::path& csv_path);
};

/// How much of a file set checked out: its first `lines` lines (header included), `csv_bytes`
/// bytes of the CSV, each line matching its checksum and standing where it should.
struct Verified {
  std::uint64_t lines = 0;
  std::uint64_t csv_bytes = 0;
  [[nodiscard]] std::uint64_t rows() const { return lines ? lines - 1 : 0; }
};

/// The longest prefix of an interrupted file set that checks out (every line of it; a damaged
/// line is an error, not a place to cut). For --resume.
[[nodiscard]] Verified verify_prefix(const Files& f, const Meta& meta);
/// Checks every line of a finished file set. For merge and --resume of a finished target.
void verify_complete(const Files& f, const Meta& meta);
/// The same from text in memory: a complete part, or the prefix kept of a partial one. Before a
/// row is read, the sizes are checked against the meta (the limits above; a finished set's
/// checksum file has exactly one line per line of the CSV), as for files.
[[nodiscard]] Verified verify_texts(const std::string& name, const Meta& meta, std::string_view csv, std::string_view sums,
                                    bool complete);

/// A file set being written for `target` through `in_progress` (PATH.partial for a sweep, a
/// temporary for merge and MPI) and its sidecars.
class PartWriter {
 public:
  /// A fresh set: the meta first (atomically), then empty checksums and CSV, then the header;
  /// a kill before the CSV exists leaves no partial file at all.
  PartWriter(std::filesystem::path target, std::filesystem::path in_progress, const Meta& meta);
  /// Continues a set that verify_prefix checked, cut to what it kept (the checksums first).
  PartWriter(std::filesystem::path target, std::filesystem::path in_progress, const Meta& meta, const Verified& kept);
  ~PartWriter();
  PartWriter(const PartWriter&) = delete;
  PartWriter& operator=(const PartWriter&) = delete;
  /// Whole lines: written to the CSV, then their checksums.
  void append(std::string_view lines);
  /// fsync; remove an old target; move the sidecars over the target's; rename the CSV last.
  void finish();
  /// fsync and leave the set in progress (an interrupted run).
  void close();
  /// Removes the files in progress (a merge that failed part way).
  void discard();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// PATH.partial: where a run of `target` writes as it goes.
[[nodiscard]] std::filesystem::path partial_path(const std::filesystem::path& target);

/// Where a run of `target` starts: `first` rows of the shard kept, and the writer to append the
/// rest to (none when `resume` finds the target complete already).
struct Output {
  std::uint64_t first = 0;
  std::unique_ptr<PartWriter> writer;
};
/// A fresh PATH.partial; or with `resume`, the checked prefix of an interrupted one, or nothing
/// to do for a finished target whose every line checks out. Throws core::UsageError ("--out: …")
/// for a partial file without `resume` (it is never overwritten), core::InputError for a partial or
/// target of another sweep (`whose` names the sweep file) or one that does not check out.
[[nodiscard]] Output open_output(const std::filesystem::path& target, const Meta& meta, bool resume, std::string_view whose);

/// When a finish was cut after moving the sidecars of `in_progress` to `target`'s names (and
/// before renaming the CSV), moves them back; no-op otherwise. Call before reading a partial set.
void restore_sidecars(const std::filesystem::path& target, const std::filesystem::path& in_progress);

/// Joins complete parts (shards k/n of one sweep, any order) into the whole sweep's file set at
/// `out`, which equals an unsharded run's byte for byte. Every problem of every part (meta,
/// sizes, the first damaged line of each) is found before anything is written and thrown as one
/// core::InputError; nothing is written then. Returns the points merged.
std::uint64_t merge(const std::vector<std::string>& part_csvs, const std::filesystem::path& out);

}  // namespace tillsim::sweep
