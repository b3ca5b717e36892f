#include "tillsim/vehicle/footprint.hpp"

namespace tillsim::vehicle {

namespace {
std::vector<Eigen::Vector2d> rect(double x0, double x1, double half_width) {
  return {{x0, -half_width}, {x1, -half_width}, {x1, half_width}, {x0, half_width}};
}
}  // namespace

Footprint make_footprint(const TractorDef& t, const ImplementDef& i) {
  Footprint f;
  f.parts.push_back(rect(-t.rear_overhang_m, t.length_m - t.rear_overhang_m, t.width_m / 2));
  if (i.length_m > 0 && i.body_width_m > 0)
    f.parts.push_back(rect(-i.hitch_offset_m - i.length_m, -i.hitch_offset_m, i.body_width_m / 2));
  return f;
}

Footprint point_footprint() { return {{{Eigen::Vector2d(0, 0)}}}; }

}  // namespace tillsim::vehicle
