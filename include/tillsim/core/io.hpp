#pragma once
/// File output that never leaves a half-written file behind.

#include <filesystem>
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

/// Reads a whole input file (scenario, data) in bounded memory. Throws InputError naming the path
/// and the system's reason when it is missing, unreadable or a directory ("PATH: cannot open: No
/// such file or directory"), or when it holds more than `max_bytes` (then nothing past the limit
/// is read, so /dev/zero is refused at once).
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
