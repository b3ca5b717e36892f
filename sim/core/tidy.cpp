#include "tillsim/core/tidy.hpp"

#include <charconv>
#include <cmath>
#include <string>

#include <fmt/format.h>

namespace tillsim::core {

double tidy(double x) {
  if (!std::isfinite(x) || x == 0.0) return x;
  const std::string s = fmt::format("{:.12g}", x);
  double v = x;
  std::from_chars(s.data(), s.data() + s.size(), v);
  return v;
}

}  // namespace tillsim::core
