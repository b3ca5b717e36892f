#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Geometry>

#include "sweep.hpp"
#include "tillsim/check/clearance.hpp"
#include "tillsim/turn/turn_path.hpp"

namespace tillsim::check {

namespace detail {

Clearance sweep(const path::Path& p, const vehicle::Footprint& fp, const Boundary& field, double step_m,
                const PartEdgeDistance& distance) {
  std::vector<path::Pose> poses{p.start()};
  for (const auto& s : p.segments()) {
    const int n = std::max(1, static_cast<int>(std::ceil(s.length_m / step_m)));
    for (int k = 1; k <= n; ++k) poses.push_back(s.at(s.length_m * k / n));
  }
  Clearance out;
  out.min_clearance_m = std::numeric_limits<double>::infinity();
  const std::size_t m = field.size();
  std::vector<Eigen::Vector2d> outward(m);  // unit outward normals of the CCW boundary's edges
  for (std::size_t e = 0; e < m; ++e) {
    const Eigen::Vector2d t = (field[(e + 1) % m] - field[e]).normalized();
    outward[e] = {t.y(), -t.x()};
  }
  for (const auto& pose : poses) {
    const Eigen::Rotation2Dd rot(pose.heading_rad);
    double outside = 0.0;  // furthest vertex outside (> 0), from the edges' outward normals
    double inside = std::numeric_limits<double>::infinity();
    std::vector<std::vector<Eigen::Vector2d>> placed;
    for (const auto& part : fp.parts) {
      auto& w = placed.emplace_back();
      for (const auto& v : part) {
        w.push_back(pose.p + rot * v);
        for (std::size_t e = 0; e < m; ++e) outside = std::max(outside, (w.back() - field[e]).dot(outward[e]));
      }
    }
    double c;
    if (outside > 0.0) {
      c = -outside;
    } else {
      for (const auto& w : placed)
        for (std::size_t e = 0; e < m; ++e) inside = std::min(inside, distance(w, field[e], field[(e + 1) % m]));
      c = inside;
    }
    if (c < out.min_clearance_m) out.min_clearance_m = c, out.worst = pose;
    if (outside > 0.0) out.crosses = true;
  }
  return out;
}

}  // namespace detail

namespace {
double point_segment(const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (q - (a + t * ab)).norm();
}
}  // namespace

Clearance brute_force_clearance(const path::Path& p, const vehicle::Footprint& fp, const Boundary& field, double step_m) {
  // For a convex part wholly inside, the distance to an edge is attained at a part vertex or at an
  // edge end-point against a side of the part.
  return detail::sweep(p, fp, field, step_m, [](const auto& part, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < part.size(); ++i) {
      d = std::min(d, point_segment(part[i], a, b));
      if (part.size() > 1) {
        const auto& c = part[i];
        const auto& e = part[(i + 1) % part.size()];
        d = std::min({d, point_segment(a, c, e), point_segment(b, c, e)});
      }
    }
    return d;
  });
}

std::optional<double> min_headland_m(const ClearanceChecker& checker, turn::TurnType type, double r, double x,
                                     const vehicle::Footprint& fp, double tol) {
  const auto local = turn::local_turn_path(type, r, x);
  if (!local) return std::nullopt;
  // Local turn frame: the pass ends at x = 0 (the headland's inner edge), the bund at x = l; the
  // field reaches far behind and to both sides, so only the bund can be hit.
  const double far = 100.0 + 10.0 * r + x;
  auto fits = [&](double l) {
    const Boundary field{{-far, -far}, {l, -far}, {l, x + far}, {-far, x + far}};
    return !checker.check(*local, fp, field).crosses;
  };
  double lo = 0.0, hi = far / 2;
  if (!fits(hi)) return std::nullopt;
  while (hi - lo > tol) {
    const double mid = 0.5 * (lo + hi);
    (fits(mid) ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace tillsim::check
