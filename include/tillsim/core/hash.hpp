#pragma once
/// A hash to identify a text: FNV-1a 64, deterministic and dependency-free. An identifier (of a
/// scenario, a sweep, a line), not a security hash.

#include <cstdint>
#include <string_view>

namespace tillsim::core {

[[nodiscard]] std::uint64_t fnv1a64(std::string_view text);

}  // namespace tillsim::core
