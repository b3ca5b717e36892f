#pragma once
/// The ground footprint of the tractor and its implement: convex polygons in the vehicle frame
/// (origin at the turning reference point, the rear-axle centre; x forward, y left; metres).

#include <vector>

#include <Eigen/Core>

#include "tillsim/vehicle/vehicle.hpp"

namespace tillsim::vehicle {

/// Convex parts, each at most 8 vertices, counter-clockwise.
struct Footprint {
  std::vector<std::vector<Eigen::Vector2d>> parts;
};

/// The tractor rectangle and, when it has a length and a width, the implement rectangle centred
/// behind it.
[[nodiscard]] Footprint make_footprint(const TractorDef& tractor, const ImplementDef& implement);
/// A single point at the reference point (the path itself).
[[nodiscard]] Footprint point_footprint();

}  // namespace tillsim::vehicle
