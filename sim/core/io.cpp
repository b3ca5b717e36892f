#include "tillsim/core/io.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

#include "tillsim/core/diagnostic.hpp"

namespace tillsim::core {

namespace {
namespace fs = std::filesystem;

fs::path temporary_for(const fs::path& path) { return path.string() + fmt::format(".tmp.{}", ::getpid()); }

void remove_quietly(const fs::path& p) {
  std::error_code ignored;
  fs::remove(p, ignored);
}

/// Removes the temporaries of `target` ("NAME.tmp.PID") that a process killed while writing left
/// behind: those whose process no longer exists. A live writer's temporary is left alone.
void remove_stale_temporaries(const fs::path& target) {
  const std::string prefix = target.filename().string() + ".tmp.";
  std::error_code ec;
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const auto pid = static_cast<pid_t>(std::stol(digits));
    if (pid > 0 && pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH) remove_quietly(it->path());
  }
}

/// Writes `content` to `tmp`; throws naming `target` and the system's reason on failure (and
/// removes `tmp`).
void write_temporary(const fs::path& tmp, const fs::path& target, std::string_view content) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(fmt::format("{}: cannot write: {}", target.string(), std::strerror(errno)));
  while (!content.empty()) {
    const ssize_t n = ::write(fd, content.data(), content.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      ::close(fd);
      remove_quietly(tmp);
      throw std::runtime_error(fmt::format("{}: cannot write: {}", target.string(), std::strerror(err)));
    }
    content.remove_prefix(static_cast<std::size_t>(n));
  }
  if (::close(fd) != 0) {
    const int err = errno;
    remove_quietly(tmp);
    throw std::runtime_error(fmt::format("{}: cannot write: {}", target.string(), std::strerror(err)));
  }
}
}  // namespace

namespace {
/// What a file that is not a regular one is, for "cannot open: ...".
std::string not_regular(mode_t mode) {
  if (S_ISDIR(mode)) return "is a directory, not a file";
  if (S_ISFIFO(mode)) return "is a FIFO (named pipe), not a regular file";
  if (S_ISSOCK(mode)) return "is a socket, not a regular file";
  if (S_ISCHR(mode)) return "is a character device, not a regular file";
  if (S_ISBLK(mode)) return "is a block device, not a regular file";
  return "is not a regular file";
}

/// Opens `path` by the input rule: the descriptor and its size, or why not.
struct Opened {
  int fd = -1;
  std::uint64_t size_bytes = 0;
  std::string problem;
};
Opened open_input(const fs::path& path) {
  // stat first, so that a FIFO or a device is never opened (opening one can block, or act);
  // it follows symbolic links and says ELOOP for a loop.
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return {-1, 0, std::strerror(errno)};
  if (!S_ISREG(st.st_mode)) return {-1, 0, not_regular(st.st_mode)};
  // O_NONBLOCK: should the file be swapped for a FIFO after the stat, open still returns at once
  // (it changes nothing for a regular file); what was opened is what fstat judges.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) return {-1, 0, std::strerror(errno)};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    const int err = errno;
    ::close(fd);
    return {-1, 0, S_ISREG(st.st_mode) ? std::strerror(err) : not_regular(st.st_mode)};
  }
  return {fd, static_cast<std::uint64_t>(st.st_size), {}};
}

[[noreturn]] void refuse_input(const fs::path& path, std::string why) { throw InputError({{path.string(), 0, 0, std::move(why)}}); }
}  // namespace

std::optional<std::string> input_file_problem(const fs::path& path) {
  Opened o = open_input(path);
  if (o.fd < 0) return std::move(o.problem);
  ::close(o.fd);
  return std::nullopt;
}

InputFile::InputFile(const fs::path& path) : path_(path) {
  Opened o = open_input(path);
  if (o.fd < 0) refuse_input(path, "cannot open: " + o.problem);
  fd_ = o.fd;
  size_bytes_ = o.size_bytes;
}

InputFile::~InputFile() { ::close(fd_); }

std::string InputFile::read_all(std::size_t max_bytes) {
  const auto too_large = [&] {
    refuse_input(path_, fmt::format("larger than {}, the limit for this kind of input file: refused", bytes_shown(max_bytes)));
  };
  if (size_bytes_ > max_bytes) too_large();
  std::string content;
  content.reserve(static_cast<std::size_t>(size_bytes_));
  char buf[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) refuse_input(path_, fmt::format("cannot read: {}", std::strerror(errno)));
    if (n == 0) break;
    if (content.size() + static_cast<std::size_t>(n) > max_bytes) too_large();
    content.append(buf, static_cast<std::size_t>(n));
  }
  return content;
}

std::string read_input_file(const fs::path& path, std::size_t max_bytes) { return InputFile(path).read_all(max_bytes); }

std::string bytes_shown(std::size_t bytes) {
  if (bytes >= (std::size_t{1} << 20) && bytes % (std::size_t{1} << 20) == 0) return fmt::format("{} MiB", bytes >> 20);
  if (bytes >= (std::size_t{1} << 10) && bytes % (std::size_t{1} << 10) == 0) return fmt::format("{} KiB", bytes >> 10);
  return fmt::format("{} bytes", bytes);
}

void write_file_atomically(const fs::path& path, std::string_view content) {
  write_files_atomically({{path, std::string(content)}});
}

void write_files_atomically(const std::vector<std::pair<fs::path, std::string>>& files) {
  // The temporaries sit beside their targets so the renames cannot cross file systems.
  for (const auto& [path, content] : files) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw std::runtime_error(fmt::format("{}: is a directory", path.string()));
  }
  for (const auto& [path, content] : files) remove_stale_temporaries(path);
  std::vector<fs::path> written;
  try {
    for (const auto& [path, content] : files) {
      write_temporary(temporary_for(path), path, content);
      written.push_back(temporary_for(path));
    }
  } catch (...) {
    for (const auto& t : written) remove_quietly(t);
    throw;
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::error_code ec;
    fs::rename(written[i], files[i].first, ec);
    if (ec) {
      for (std::size_t j = i; j < written.size(); ++j) remove_quietly(written[j]);
      throw std::runtime_error(fmt::format("{}: cannot replace: {}", files[i].first.string(), ec.message()));
    }
  }
}

AppendFile::AppendFile(const std::filesystem::path& path, std::size_t keep_bytes) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0 || ::ftruncate(fd_, static_cast<off_t>(keep_bytes)) != 0 || ::lseek(fd_, 0, SEEK_END) < 0) {
    const int err = errno;
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    throw std::runtime_error(fmt::format("{}: cannot write: {}", path.string(), std::strerror(err)));
  }
}

AppendFile::~AppendFile() {
  if (fd_ >= 0) ::close(fd_);
}

void AppendFile::append(std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = ::write(fd_, text.data(), text.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(fmt::format("{}: cannot write: {}", path_.string(), std::strerror(errno)));
    text.remove_prefix(static_cast<std::size_t>(n));
  }
}

void AppendFile::close() {
  if (fd_ < 0) return;
  const bool ok = ::fsync(fd_) == 0;
  const int err = errno;
  ::close(fd_);
  fd_ = -1;
  if (!ok) throw std::runtime_error(fmt::format("{}: cannot write: {}", path_.string(), std::strerror(err)));
}

void AppendFile::finish_as(const std::filesystem::path& target) {
  close();
  std::error_code ec;
  std::filesystem::rename(path_, target, ec);
  if (ec) throw std::runtime_error(fmt::format("{}: cannot write: {}", target.string(), ec.message()));
}

}  // namespace tillsim::core
