#include "tillsim/field/field.hpp"

#include <algorithm>
#include <cmath>

namespace tillsim::field {

int strip_count(double extent_m, double strip_m, bool round_up) {
  const double ratio = extent_m / strip_m;
  // 1e-9 absorbs representation noise: 21/0.7 = 30.000000000000004 is 30 strips.
  const double n = round_up ? std::ceil(ratio - 1e-9) : std::floor(ratio + 0.5 + 1e-9);
  return std::max(1, static_cast<int>(n));
}

std::vector<Eigen::Vector2d> bunds(const FieldDef& f) {
  return {{0.0, 0.0}, {f.width_m, 0.0}, {f.width_m, f.length_m}, {0.0, f.length_m}};
}

const char* bund_name(std::size_t edge) {
  static constexpr const char* kNames[] = {"south", "east", "north", "west"};
  return edge < 4 ? kNames[edge] : "?";
}

}  // namespace tillsim::field
