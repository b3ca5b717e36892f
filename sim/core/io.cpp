#include "tillsim/core/io.hpp"

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

#include "tillsim/core/diagnostic.hpp"
#include <unistd.h>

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

}  // namespace tillsim::core
