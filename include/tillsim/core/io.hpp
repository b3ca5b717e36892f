#pragma once
/// File output that never leaves a half-written file behind, and the one rule by which input
/// files are opened.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tillsim::core {

/// Writes `content` to a temporary file beside `path`, then renames it over `path`, so a reader
/// sees the old file or the whole new one. Throws std::runtime_error naming the path on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// The largest input file tillsim reads unless a reader sets its own limit (data files).
inline constexpr std::size_t kMaxInputBytes = std::size_t{64} << 20;

/// The one rule for every file tillsim reads (scenario, sweep, data and CSV files, part files,
/// boundary files and the files beside them): a regular file, symbolic links followed (a loop is
/// the system's "Too many levels of symbolic links"). A directory, a FIFO, a socket or a device is
/// refused before it is opened, and the file is opened without blocking, so that no input can
/// make tillsim wait for a writer or read a terminal. Returns why `path` is no such file, as the
/// words after "cannot open: " ("No such file or directory", "Permission denied", "is a directory,
/// not a file", "is a FIFO (named pipe), not a regular file"), or nothing when it is one.
[[nodiscard]] std::optional<std::string> input_file_problem(const std::filesystem::path& path);

/// A file opened by that rule, read-only. Throws InputError "PATH: cannot open: REASON".
class InputFile {
 public:
  explicit InputFile(const std::filesystem::path& path);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  [[nodiscard]] int fd() const { return fd_; }
  /// The size fstat gave as it was opened.
  [[nodiscard]] std::uint64_t size_bytes() const { return size_bytes_; }
  /// The whole file, in bounded memory: one that holds more than `max_bytes` is refused
  /// (InputError naming the path and the limit) by its size before anything is read, or, where
  /// the size says nothing (/proc), as soon as the read passes the limit.
  [[nodiscard]] std::string read_all(std::size_t max_bytes);

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::uint64_t size_bytes_ = 0;
};

/// Reads a whole input file (scenario, data) by the rule above, at most `max_bytes`:
/// InputFile(path).read_all(max_bytes).
[[nodiscard]] std::string read_input_file(const std::filesystem::path& path, std::size_t max_bytes = kMaxInputBytes);

/// "64 MiB", "4 MiB", "512 KiB": a byte limit as messages state it.
[[nodiscard]] std::string bytes_shown(std::size_t bytes);

/// Writes every file to a temporary first; only when all of them are written are they renamed
/// into place, so a failure leaves every target as it was.
void write_files_atomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

/// A file that grows by appends, each written whole with write(2) before append() returns: a
/// process killed at any moment (SIGKILL included) leaves what was appended, and at most the last
/// append torn. For results written as they are computed (sweeps).
class AppendFile {
 public:
  /// Opens (creating if needed) `path` for appending, after cutting it to `keep_bytes` (0: empty).
  /// Throws std::runtime_error naming the path.
  AppendFile(const std::filesystem::path& path, std::size_t keep_bytes);
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;
  void append(std::string_view text);
  /// fsync and close, then rename over `target` (atomic on one file system).
  void finish_as(const std::filesystem::path& target);
  /// fsync and close, leaving the file where it is.
  void close();

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace tillsim::core
