#pragma once
#include <string_view>

namespace tillsim::core {
/// tillsim's version, "MAJOR.MINOR.PATCH" (from the CMake project).
[[nodiscard]] std::string_view version();
}  // namespace tillsim::core
