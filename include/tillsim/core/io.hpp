#pragma once
/// File output that never leaves a half-written file behind.

#include <filesystem>
#include <string_view>

namespace tillsim::core {

/// Writes `content` to a temporary file beside `path`, then renames it over `path`, so a reader
/// sees the old file or the whole new one. Throws std::runtime_error naming the path on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace tillsim::core
