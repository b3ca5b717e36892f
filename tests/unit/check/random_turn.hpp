#pragma once
// Shared by the clearance tests: a random 180° turn from a pose.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "tillsim/turn/turn_path.hpp"

namespace tillsim::check::test {

/// A turn of a random type at a random interval of its domain (up to 4r), to the left or the right
/// of `from` (the Dubins path there, should the type have no path).
inline path::Path random_turn(std::mt19937& rng, double r, const path::Pose& from) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const Eigen::Vector2d left(-std::sin(from.heading_rad), std::cos(from.heading_rad));
  const auto type = turn::kTurnTypes[static_cast<std::size_t>(U(rng) * turn::kTurnTypes.size()) % turn::kTurnTypes.size()];
  const auto d = turn::domain(type, r);
  const double x = d.min_m + (std::min(d.max_m, 4 * r) - d.min_m) * U(rng);
  const path::Pose to{from.p + (U(rng) < 0.5 ? x : -x) * left, from.heading_rad + std::numbers::pi};
  if (auto t = turn::turn_path(type, r, from, to)) return *t;
  return path::dubins(from, to, r);
}

}  // namespace tillsim::check::test
