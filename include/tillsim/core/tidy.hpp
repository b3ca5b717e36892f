#pragma once

namespace tillsim::core {

/// x rounded to 12 significant digits, so JSON shows 5822.88 rather than 5822.879999999999.
[[nodiscard]] double tidy(double x);

}  // namespace tillsim::core
