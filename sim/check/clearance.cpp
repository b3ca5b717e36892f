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
  Result operator()(const path::Pose& pose) { return field_.convex() ? convex(pose) : general(pose); }

 private:
  /// A convex field: a vertex is outside iff it is beyond some edge's line, and a part is no
  /// nearer an edge than its nearest vertex is to the edge's line.
  Result convex(const path::Pose& pose) {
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

  /// Any simple polygon: a part vertex outside the field, or a field corner (reflex, pointing into
  /// the field) inside a part, crosses by its distance to the other's boundary; otherwise the
  /// nearest part-edge distance of all.
  Result general(const path::Pose& pose) {
    const Eigen::Rotation2Dd rot(pose.heading_rad);
    double outside = 0.0;
    std::size_t outside_edge = 0;
    placed_.resize(fp_.parts.size());
    for (std::size_t i = 0; i < fp_.parts.size(); ++i) {
      auto& w = placed_[i];
      w.clear();
      for (const auto& v : fp_.parts[i]) {
        w.push_back(pose.p + rot * v);
        if (field_.contains(w.back())) continue;
        const auto [d, e] = field_.nearest_edge(w.back());
        if (d > outside) outside = d, outside_edge = e;
      }
      for (std::size_t k = 0; k < field_.size(); ++k) {
        if (!field_.reflex(k)) continue;
        const auto [inside_part, depth] = depth_in(w, field_[k]);
        if (inside_part && depth > outside) outside = depth, outside_edge = k;
      }
    }
    constexpr double kOnTheBund_m = 1e-9;
    if (outside > kOnTheBund_m) return {-outside, outside_edge};
    Result inside{std::numeric_limits<double>::infinity(), 0};
    for (const auto& part : placed_)
      for (std::size_t e = 0; e < field_.size(); ++e)
        if (const double d = distance_(part, field_[e], field_[e + 1]); d < inside.clearance_m) inside = {d, e};
    return inside;
  }

  /// Whether q lies inside the convex counter-clockwise part, and how far from its sides.
  static std::pair<bool, double> depth_in(const Polygon& part, const Eigen::Vector2d& q) {
    if (part.size() < 3) return {false, 0.0};
    double depth = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < part.size(); ++j) {
      const Eigen::Vector2d a = part[j], b = part[(j + 1) % part.size()];
      const Eigen::Vector2d t = (b - a).normalized();
      const double inward = (q - a).dot(Eigen::Vector2d(-t.y(), t.x()));
      if (inward <= 0) return {false, 0.0};
      depth = std::min(depth, inward);
    }
    return {true, depth};
  }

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
  // Steps that reach the bund, with a lower bound on the clearance inside them.
  struct Reaching {
    const path::Segment* seg;
    double a_m, b_m, s0_m, bound_m;
  };
  std::vector<Reaching> reaching;
  double c_prev = take(p.start(), 0.0);  // each segment starts where the previous one ended
  double s0_m = 0.0;                      // path length before the segment
  for (const auto& seg : p.segments()) {
    // In a convex field the clearance along a straight is the least of linear functions of the
    // distance driven (each vertex against each bund's line), so its minimum is at an end: the ends
    // are all the samples it needs.
    const bool straight_in_convex = field.convex() && !seg.is_arc();
    const int n = straight_in_convex ? 1 : std::max(1, static_cast<int>(std::ceil(seg.length_m / step_m)));
    for (int k = 1; k <= n; ++k) {
      const double a_m = seg.length_m * (k - 1) / n, b_m = seg.length_m * k / n;
      const double c = take(seg.at(b_m), s0_m + b_m);
      // The clearance is the smallest signed distance of a footprint vertex to a bund's line (the
      // field is convex). On a straight each of those is linear along the step, so the step's
      // minimum is at an end; on an arc each deviates below its chord by at most the vertex's
      // sagitta ρ(1 − cos(Δθ/2)), ρ ≤ 1/|κ| + reach. Hence a bound on the minimum inside the step.
      const double k_abs = std::abs(seg.curvature_1_m);
      const double sagitta_m = k_abs > 0 ? (1.0 / k_abs + reach_m) * (1.0 - std::cos(k_abs * (b_m - a_m) / 2)) : 0.0;
      // A field that is not convex has no such lines: the clearance is then only 1-Lipschitz in the
      // vertices' positions, each of which moves at most (1 + reach·|κ|) per metre of path.
      const double moved_m = (b_m - a_m) * (1.0 + reach_m * k_abs);
      const double bound_m = field.convex() ? std::min(c_prev, c) - sagitta_m : (c_prev + c - moved_m) / 2;
      if (contact && bound_m < contact_m) {
        if (c_prev <= 0.0 || c <= 0.0) {
          reaching.push_back({&seg, a_m, b_m, s0_m, bound_m});  // an end on or over the bund: it reaches
        } else {
          bool touches = false;  // both ends inside: only the sweep can tell
          for (const auto& part : fp.parts)
            for (std::size_t e = 0; e < field.size() && !touches; ++e)
              touches = (*contact)(part, seg, a_m, b_m, field[e], field[e + 1]).has_value();
          // It may hide a crossing between its inside ends: always searched.
          if (touches) reaching.push_back({&seg, a_m, b_m, s0_m, -std::numeric_limits<double>::infinity()});
        }
      }
      c_prev = c;
    }
    s0_m += seg.length_m;
  }
  // Search the steps that could hold a pose deeper than the deepest sample, most promising first,
  // by sampling ever finer around the best pose of each round until the spacing is under 0.1 mm.
  std::sort(reaching.begin(), reaching.end(), [](const Reaching& x, const Reaching& y) { return x.bound_m < y.bound_m; });
  for (const auto& r : reaching) {
    if (r.bound_m >= out.min_clearance_m) break;
    ++out.swept_contacts;
    constexpr int kFine = 32;
    double lo = r.a_m, hi = r.b_m, best_s = r.a_m, best = std::numeric_limits<double>::infinity();
    while (true) {
      for (int j = 0; j <= kFine; ++j) {
        const double sj = lo + (hi - lo) * j / kFine;
        if (const double cj = take(r.seg->at(sj), r.s0_m + sj); cj < best) best = cj, best_s = sj;
      }
      const double h = (hi - lo) / kFine;
      if (h < 1e-4) break;
      lo = std::max(r.a_m, best_s - h), hi = std::min(r.b_m, best_s + h);
    }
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
                                     const vehicle::Footprint& fp, double lift_ahead_m, double tol) {
  auto local = turn::local_turn_path(type, r, x);
  if (!local) return std::nullopt;
  // Local turn frame: the turn starts lift_ahead_m past x = 0 (the headland's inner edge), the bund
  // at x = l; the field reaches far behind and to both sides, so only the bund can be hit.
  if (lift_ahead_m != 0.0) {
    path::Path shifted({{lift_ahead_m, 0.0}, 0.0});
    for (const auto& seg : local->segments()) {
      if (seg.is_arc()) shifted.arc(1.0 / std::abs(seg.curvature_1_m), seg.curvature_1_m * seg.length_m, seg.drive, seg.working);
      else shifted.straight(seg.length_m, seg.drive, seg.working);
    }
    local = shifted;
  }
  const double far = 100.0 + 10.0 * r + x + std::abs(lift_ahead_m);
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
