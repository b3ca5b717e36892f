#include "tillsim/core/version.hpp"

namespace tillsim::core {
std::string_view version() { return TILLSIM_VERSION; }
}  // namespace tillsim::core
