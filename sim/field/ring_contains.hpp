#pragma once
// Point in polygon by winding number, for any ring of points given by index (a boundary's
// vertices, or a stretch of them closed by a chord).
#include <cstddef>

#include <Eigen/Core>

#include "tillsim/field/shape.hpp"

namespace tillsim::field::detail {

/// Whether p lies inside the ring at(0), …, at(m − 1) (closed back to at(0)) or within 1e-12 m of
/// one of its edges.
template <class At>
[[nodiscard]] bool ring_contains(std::size_t m, At at, const Eigen::Vector2d& p) {
  int winding = 0;
  for (std::size_t k = 0; k < m; ++k) {
    const Eigen::Vector2d& a = at(k);
    const Eigen::Vector2d& b = at((k + 1) % m);
    if (point_segment(p, a, b) <= 1e-12) return true;
    const Eigen::Vector2d ab = b - a, ap = p - a;
    const double side = ab.x() * ap.y() - ab.y() * ap.x();
    if (a.y() <= p.y()) {
      if (b.y() > p.y() && side > 0) ++winding;
    } else if (b.y() <= p.y() && side < 0) {
      --winding;
    }
  }
  return winding != 0;
}

}  // namespace tillsim::field::detail
