#pragma once
/// The ground footprint of the tractor and its implement: convex polygons in the vehicle frame
/// (origin at the turning reference point, the rear-axle centre; x forward, y left; metres).

#include <vector>

#include <Eigen/Core>

namespace tillsim::vehicle {

/// Sizes of the footprint. Defaults: approximately a Ford NAA (overall length about 2.9 m, width
/// about 1.6 m; the seed gives no dimensions) with a two-bottom 14" plow trailing behind the hitch.
/// They are placeholders to be replaced by measured dimensions, not values from the paper.
struct FootprintDef {
  double tractor_length_m = 2.9;     ///< overall length
  double tractor_width_m = 1.6;      ///< overall width
  double rear_overhang_m = 0.5;      ///< from the rear axle back to the rear of the tractor
  double hitch_offset_m = 0.6;       ///< from the rear axle back to the front of the implement
  double implement_length_m = 1.6;   ///< implement length along the tractor
  double implement_width_m = 0.9;    ///< implement width across
};

/// Convex parts, each at most 8 vertices, counter-clockwise.
struct Footprint {
  std::vector<std::vector<Eigen::Vector2d>> parts;
};

/// The tractor rectangle and the implement rectangle behind it.
[[nodiscard]] Footprint make_footprint(const FootprintDef& def);
/// A single point at the reference point (the path itself).
[[nodiscard]] Footprint point_footprint();

}  // namespace tillsim::vehicle
