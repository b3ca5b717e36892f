#include "tillsim/vehicle/footprint.hpp"

namespace tillsim::vehicle {

namespace {
std::vector<Eigen::Vector2d> rect(double x0, double x1, double half_width) {
  return {{x0, -half_width}, {x1, -half_width}, {x1, half_width}, {x0, half_width}};
}
}  // namespace

Footprint make_footprint(const FootprintDef& d) {
  Footprint f;
  f.parts.push_back(rect(-d.rear_overhang_m, d.tractor_length_m - d.rear_overhang_m, d.tractor_width_m / 2));
  if (d.implement_length_m > 0 && d.implement_width_m > 0)
    f.parts.push_back(rect(-d.hitch_offset_m - d.implement_length_m, -d.hitch_offset_m, d.implement_width_m / 2));
  return f;
}

Footprint point_footprint() { return {{{Eigen::Vector2d(0, 0)}}}; }

}  // namespace tillsim::vehicle
