#include "tillsim/vehicle/footprint.hpp"

#include <algorithm>

namespace tillsim::vehicle {

namespace {
std::vector<Eigen::Vector2d> rect(double x0, double x1, double y0, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }
bool has_body(const ImplementDef& i) { return i.length_m > 0 && i.body_width_m > 0; }
}  // namespace

Footprint make_footprint(const TractorDef& t, const ImplementDef& i) {
  Footprint f;
  f.parts.push_back(rect(-t.rear_overhang_m, t.length_m - t.rear_overhang_m, -t.width_m / 2, t.width_m / 2));
  // The vehicle frame's y is to the left: the cut's centre lies at y = −lateral_offset_m.
  if (has_body(i))
    f.parts.push_back(rect(-i.hitch_offset_m - i.length_m, -i.hitch_offset_m, -i.lateral_offset_m - i.body_width_m / 2,
                           -i.lateral_offset_m + i.body_width_m / 2));
  return f;
}

Footprint point_footprint() { return {{{Eigen::Vector2d(0, 0)}}}; }

Reach reach(const TractorDef& t, const ImplementDef& i) {
  Reach r;
  r.front_m = t.length_m - t.rear_overhang_m;
  r.implement_front_m = i.hitch_offset_m;
  r.implement_rear_m = i.hitch_offset_m + i.length_m;
  r.rear_m = std::max(t.rear_overhang_m, has_body(i) ? r.implement_rear_m : 0.0);
  r.cut_offset_m = i.lateral_offset_m;
  const double body = has_body(i) ? i.body_width_m / 2 : 0.0, cut = i.width_m / 2;
  r.right_of_cut_m = std::max({t.width_m / 2 - i.lateral_offset_m, body, cut});
  r.left_of_cut_m = std::max({t.width_m / 2 + i.lateral_offset_m, body, cut});
  return r;
}

}  // namespace tillsim::vehicle
