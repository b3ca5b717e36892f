#pragma once
// Private to sim/check: the sweep shared by the Box2D checker and the brute-force oracle.

#include <functional>
#include <optional>

#include "tillsim/check/clearance.hpp"

namespace tillsim::check::detail {

using Polygon = std::vector<Eigen::Vector2d>;

/// Distance between a convex polygon (field frame) and one boundary edge [a, b], both inside.
using PartEdgeDistance = std::function<double(const Polygon& part, const Eigen::Vector2d& a, const Eigen::Vector2d& b)>;

/// Whether a part (vehicle frame) driven along `seg` from s0 to s1 comes within contact distance
/// of edge [a, b] on the way; the fraction of the step where it first does, or nullopt.
using StepContact = std::function<std::optional<double>(const Polygon& part, const path::Segment& seg, double s0_m,
                                                        double s1_m, const Eigen::Vector2d& a, const Eigen::Vector2d& b)>;

/// Samples the path every ≤ step_m, places the footprint at each pose and takes the clearance:
/// the smallest part-edge distance while inside, minus the furthest outside vertex once outside.
/// With `contact`, every step between two samples that could come within `contact_m` of the
/// boundary is swept continuously, and a step that does is re-sampled finely.
[[nodiscard]] Clearance sweep(const path::Path& p, const vehicle::Footprint& fp, const Boundary& field, double step_m,
                              const PartEdgeDistance& distance, const StepContact* contact = nullptr,
                              double contact_m = 0.0);

}  // namespace tillsim::check::detail
