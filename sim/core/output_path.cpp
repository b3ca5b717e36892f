#include "tillsim/core/output_path.hpp"

#include <filesystem>
#include <system_error>

#include <fmt/format.h>

namespace tillsim::core {

std::string output_path_problem(const std::string& path, const OutputKind& kind) {
  namespace fs = std::filesystem;
  const bool directory = kind.extensions.empty();
  const char* noun = directory ? "a directory" : "a file";
  // An empty path is what an unset shell variable gives: it names nothing, so nothing would be written.
  if (path.empty()) return directory ? "must name a directory, not an empty path (got '')" : input_path_problem(path);
  if (path == "-" && !kind.standard_output)
    return fmt::format("must name {}: '-' (standard output) is not one here (got '-')", noun);
  if (path == "-") return {};
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (directory) {
    if (fs::exists(st) && !fs::is_directory(st)) return fmt::format("must name a directory, and this is a file (got '{}')", path);
    return {};
  }
  bool known = false;
  for (const auto e : kind.extensions) known |= path.size() > e.size() && path.ends_with(e);
  if (!known) {
    std::string allowed;
    for (std::size_t i = 0; i < kind.extensions.size(); ++i)
      allowed += fmt::format("{}{}", i == 0 ? "" : i + 1 == kind.extensions.size() ? " or " : ", ", kind.extensions[i]);
    const auto dot = path.find_last_of("./");
    if (dot == std::string::npos || path[dot] != '.')
      return fmt::format("{} is {}: the path has no extension (got '{}')", kind.what, allowed, path);
    return fmt::format("{} is {}, not {} (got '{}')", kind.what, allowed, path.substr(dot), path);
  }
  if (fs::is_directory(st)) return fmt::format("must name a file, and this is a directory (got '{}')", path);
  return {};
}

std::string input_path_problem(const std::string& path) {
  return path.empty() ? "must name a file, not an empty path (got '')" : "";
}

}  // namespace tillsim::core
