// The gap between two machines' footprints: exact for their convex parts. Box2D's b2Distance
// would give the distance apart in single precision, but not how deep two parts overlap, which
// the fleet's separation report states.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "sweep.hpp"
#include "tillsim/check/clearance.hpp"

namespace tillsim::check {
namespace {

using Poly = detail::Polygon;

/// The footprint's parts at a pose.
std::vector<Poly> placed(const vehicle::Footprint& f, const path::Pose& pose) {
  const double c = std::cos(pose.heading_rad), s = std::sin(pose.heading_rad);
  std::vector<Poly> out;
  for (const auto& part : f.parts) {
    Poly p;
    for (const auto& v : part) p.emplace_back(pose.p.x() + c * v.x() - s * v.y(), pose.p.y() + s * v.x() + c * v.y());
    out.push_back(std::move(p));
  }
  return out;
}

double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

/// The gap between two convex polygons (counter-clockwise), or minus the least push that parts
/// them when they overlap (the separating-axis overlap).
double gap(const Poly& a, const Poly& b) {
  double overlap = std::numeric_limits<double>::infinity();
  for (const Poly* p : {&a, &b})
    for (std::size_t i = 0; i < p->size(); ++i) {
      const Eigen::Vector2d e = (*p)[(i + 1) % p->size()] - (*p)[i];
      const Eigen::Vector2d axis = Eigen::Vector2d(e.y(), -e.x()).normalized();
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (const auto& v : a) amin = std::min(amin, v.dot(axis)), amax = std::max(amax, v.dot(axis));
      for (const auto& v : b) bmin = std::min(bmin, v.dot(axis)), bmax = std::max(bmax, v.dot(axis));
      const double o = std::min(amax, bmax) - std::max(amin, bmin);
      if (o < 0) {
        // Apart: the least vertex-to-edge distance.
        double d = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < a.size(); ++j)
          for (std::size_t m = 0; m < b.size(); ++m) {
            d = std::min(d, segment_distance(a[j], b[m], b[(m + 1) % b.size()]));
            d = std::min(d, segment_distance(b[m], a[j], a[(j + 1) % a.size()]));
          }
        return d;
      }
      overlap = std::min(overlap, o);
    }
  return -overlap;
}

}  // namespace

double footprint_gap(const vehicle::Footprint& a, const path::Pose& pa, const vehicle::Footprint& b, const path::Pose& pb) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& x : placed(a, pa))
    for (const auto& y : placed(b, pb)) d = std::min(d, gap(x, y));
  return d;
}

}  // namespace tillsim::check
