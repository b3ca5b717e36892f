#pragma once
#include <string_view>

namespace tillsim::core {
/// tillsim's version, "MAJOR.MINOR.PATCH" (from the CMake project).
[[nodiscard]] std::string_view version();
/// The source revision the binary was configured from (git's short commit id, "unknown" outside a
/// git checkout): sweeps put it in their id, so results of different engines are never joined.
[[nodiscard]] std::string_view source_revision();
}  // namespace tillsim::core
