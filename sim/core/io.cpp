#include "tillsim/core/io.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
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

/// Writes `content` to `tmp`; throws naming `target` on failure (and removes `tmp`).
void write_temporary(const fs::path& tmp, const fs::path& target, std::string_view content) {
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", target.string()));
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.flush();
  if (!out) {
    out.close();
    remove_quietly(tmp);
    throw std::runtime_error(fmt::format("{}: write failed", target.string()));
  }
}
}  // namespace

std::string read_input_file(const fs::path& path) {
  const InputError cannot_open({{path.string(), 0, 0, "cannot open"}});
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw cannot_open;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw cannot_open;
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw cannot_open;
  return content;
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
