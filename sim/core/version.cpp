#include "tillsim/core/version.hpp"

namespace tillsim::core {
std::string_view version() { return TILLSIM_VERSION; }
std::string_view source_revision() { return TILLSIM_SOURCE_REVISION; }
}  // namespace tillsim::core
