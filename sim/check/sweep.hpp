#pragma once
// Private to sim/check: the sweep shared by the Box2D checker and the brute-force oracle.

#include <functional>

#include "tillsim/check/clearance.hpp"

namespace tillsim::check::detail {

/// Distance between a convex polygon (field frame) and one boundary edge [a, b], both inside.
using PartEdgeDistance = std::function<double(const std::vector<Eigen::Vector2d>& part, const Eigen::Vector2d& a,
                                              const Eigen::Vector2d& b)>;

/// Samples the path every ≤ step_m, places the footprint at each pose and takes the clearance:
/// the smallest part-edge distance while inside, minus the furthest outside vertex once outside.
[[nodiscard]] Clearance sweep(const path::Path& p, const vehicle::Footprint& fp, const Boundary& field, double step_m,
                              const PartEdgeDistance& distance);

}  // namespace tillsim::check::detail
