#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Geometry>

#include "sweep.hpp"
#include "tillsim/check/clearance.hpp"
#include "tillsim/turn/turn_path.hpp"

namespace tillsim::check {

const char* name(ClearanceMode m) {
  switch (m) {
    case ClearanceMode::off: return "off";
    case ClearanceMode::report: return "report";
    case ClearanceMode::error: return "error";
  }
  return "?";
}

namespace detail {

namespace {

/// The footprint at one pose against the boundary.
class PoseMeasure {
 public:
  PoseMeasure(const vehicle::Footprint& fp, const Boundary& field, const PartEdgeDistance& distance)
      : fp_(fp), field_(field), distance_(distance) {
    const std::size_t m = field.size();
    outward_.resize(m);  // unit outward normals of the CCW boundary's edges
    for (std::size_t e = 0; e < m; ++e) {
      const Eigen::Vector2d t = (field[(e + 1) % m] - field[e]).normalized();
      outward_[e] = {t.y(), -t.x()};
    }
  }

  struct Result {
    double clearance_m;
    std::size_t edge;
  };

  /// Clearance at `pose` and the edge it is measured to.
  Result operator()(const path::Pose& pose) {
    const Eigen::Rotation2Dd rot(pose.heading_rad);
    const std::size_t m = field_.size();
    double outside = 0.0;  // furthest vertex outside (> 0), from the edges' outward normals
    std::size_t outside_edge = 0;
    Result inside{std::numeric_limits<double>::infinity(), 0};
    placed_.resize(fp_.parts.size());
    line_.assign(fp_.parts.size() * m, std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < fp_.parts.size(); ++i) {
      auto& w = placed_[i];
      w.clear();
      for (const auto& v : fp_.parts[i]) {
        w.push_back(pose.p + rot * v);
        for (std::size_t e = 0; e < m; ++e) {
          const double d = (w.back() - field_[e]).dot(outward_[e]);
          if (d > outside) outside = d, outside_edge = e;
          line_[i * m + e] = std::min(line_[i * m + e], -d);
        }
      }
    }
    // A vertex on the bund within rounding (a reverse that ends exactly there) touches, not crosses.
    constexpr double kOnTheBund_m = 1e-9;
    if (outside > kOnTheBund_m) return {-outside, outside_edge};
    // Inside a convex field a part is no nearer an edge than its nearest vertex is to the edge's
    // line: edges whose line is already further than the best distance found need no query.
    for (std::size_t i = 0; i < placed_.size(); ++i)
      for (std::size_t e = 0; e < m; ++e)
        if (line_[i * m + e] < inside.clearance_m) {
          const double d = distance_(placed_[i], field_[e], field_[(e + 1) % m]);
          if (d < inside.clearance_m) inside = {d, e};
        }
    return inside;
  }

 private:
  const vehicle::Footprint& fp_;
  const Boundary& field_;
  const PartEdgeDistance& distance_;
  std::vector<Eigen::Vector2d> outward_;
  std::vector<Polygon> placed_;
  std::vector<double> line_;
};

}  // namespace

Clearance sweep(const path::Path& p, const vehicle::Footprint& fp, const Boundary& field, double step_m,
                const PartEdgeDistance& distance, const StepContact* contact, double contact_m) {
  PoseMeasure measure(fp, field, distance);
  Clearance out;
  out.min_clearance_m = std::numeric_limits<double>::infinity();
  auto take = [&](const path::Pose& pose, double s_m) {
    const auto r = measure(pose);
    if (r.clearance_m < out.min_clearance_m) out.min_clearance_m = r.clearance_m, out.worst = pose, out.edge = r.edge, out.s_m = s_m;
    if (r.clearance_m < 0.0) out.crosses = true;
    return r.clearance_m;
  };
  double reach_m = 0.0;  // the footprint's furthest vertex from the reference point
  for (const auto& part : fp.parts)
    for (const auto& v : part) reach_m = std::max(reach_m, v.norm());
  double c_prev = take(p.start(), 0.0);  // each segment starts where the previous one ended
  double s0_m = 0.0;                      // path length before the segment
  for (const auto& seg : p.segments()) {
    const int n = std::max(1, static_cast<int>(std::ceil(seg.length_m / step_m)));
    for (int k = 1; k <= n; ++k) {
      const double a_m = seg.length_m * (k - 1) / n, b_m = seg.length_m * k / n;
      const double c = take(seg.at(b_m), s0_m + b_m);
      // No vertex moves further than (1 + |κ|·reach) per metre of path, so a step whose ends
      // both clear the boundary by more than that cannot reach it in between.
      const double moved_m = (b_m - a_m) * (1.0 + std::abs(seg.curvature_1_m) * reach_m);
      if (contact && std::max(c_prev, c) - moved_m < contact_m) {
        // An end on or over the bund needs no sweep to say the step reaches it.
        std::optional<double> t = c_prev <= 0.0 ? std::optional(0.0) : c <= 0.0 ? std::optional(1.0) : std::nullopt;
        for (const auto& part : fp.parts)
          for (std::size_t e = 0; e < field.size() && !t; ++e) t = (*contact)(part, seg, a_m, b_m, field[e], field[(e + 1) % field.size()]);
        if (t) {
          // The step reaches the bund: find how far it goes, by sampling ever finer around the
          // best pose (the contact's, then each round's), until the spacing is under 0.1 mm.
          ++out.swept_contacts;
          double lo = a_m, hi = b_m, best_s = a_m + *t * (b_m - a_m), best = take(seg.at(best_s), s0_m + best_s);
          constexpr int kFine = 32;
          while (hi - lo > 1e-4 * kFine) {
            for (int j = 0; j <= kFine; ++j) {
              const double sj = lo + (hi - lo) * j / kFine;
              if (const double cj = take(seg.at(sj), s0_m + sj); cj < best) best = cj, best_s = sj;
            }
            const double h = (hi - lo) / kFine;
            lo = std::max(a_m, best_s - h), hi = std::min(b_m, best_s + h);
          }
        }
      }
      c_prev = c;
    }
    s0_m += seg.length_m;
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
