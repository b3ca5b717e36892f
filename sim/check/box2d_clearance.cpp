// The Box2D clearance checker: the only file of tillsim that includes Box2D. It uses Box2D's
// collision routines b2Distance and b2TimeOfImpact directly (no world stepping); Box2D works in
// float, so field coordinates must be local (metres from a field corner) to keep millimetre
// resolution.
#include <box2d/b2_common.h>
#include <box2d/b2_distance.h>
#include <box2d/b2_math.h>
#include <box2d/b2_time_of_impact.h>

#include <cmath>
#include <algorithm>
#include <array>
#include <mutex>
#include <vector>

#include "sweep.hpp"
#include "tillsim/check/clearance.hpp"

namespace tillsim::check {

namespace {

/// b2Distance and b2TimeOfImpact bump Box2D's global counters (b2_gjkCalls, b2_toiCalls, …):
/// one query at a time.
std::mutex& box2d_mutex() {
  static std::mutex m;
  return m;
}

b2Vec2 to_b2(const Eigen::Vector2d& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y())}; }

/// A footprint part as Box2D's float vertices (at most b2_maxPolygonVertices, as footprint.hpp
/// promises), without a heap allocation per query.
struct B2Polygon {
  std::array<b2Vec2, b2_maxPolygonVertices> v;
  int32 count = 0;
  explicit B2Polygon(const detail::Polygon& poly) {
    for (const auto& p : poly)
      if (count < b2_maxPolygonVertices) v[static_cast<std::size_t>(count++)] = to_b2(p);
  }
};

double distance(const detail::Polygon& part, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const B2Polygon poly(part);
  const b2Vec2 edge[2] = {to_b2(a), to_b2(b)};
  b2DistanceInput in;
  in.proxyA.Set(poly.v.data(), poly.count, 0.0f);  // no skin radius: true distances
  in.proxyB.Set(edge, 2, 0.0f);
  in.transformA.SetIdentity();
  in.transformB.SetIdentity();
  in.useRadii = false;
  b2SimplexCache cache;
  cache.count = 0;
  b2DistanceOutput out;
  const std::lock_guard<std::mutex> lock(box2d_mutex());
  b2Distance(&out, &cache, &in);
  return static_cast<double>(out.distance);
}

/// The step from s0 to s1 along `seg` as a Box2D sweep: a straight step translates the reference
/// point; an arc step turns the vehicle about the turn centre, which stays put in the field, so
/// Box2D's linear interpolation of centre and angle is the true motion.
b2Sweep sweep_of(const path::Segment& seg, double s0_m, double s1_m) {
  const auto p0 = seg.at(s0_m), p1 = seg.at(s1_m);
  b2Sweep sw;
  sw.alpha0 = 0.0f;
  sw.a0 = static_cast<float>(p0.heading_rad);
  sw.a = static_cast<float>(p0.heading_rad + seg.curvature_1_m * (s1_m - s0_m));
  if (seg.is_arc()) {
    // The centre stays put: at (0, ρ) in the vehicle frame, ρ = ±1/κ (left when κ > 0 forward).
    const double rho = (seg.drive == path::Drive::forward ? 1.0 : -1.0) / seg.curvature_1_m;
    const Eigen::Vector2d centre = p0.p + rho * Eigen::Vector2d(-std::sin(p0.heading_rad), std::cos(p0.heading_rad));
    sw.localCenter = b2Vec2(0.0f, static_cast<float>(rho));
    sw.c0 = sw.c = to_b2(centre);
  } else {
    sw.localCenter.SetZero();
    sw.c0 = to_b2(p0.p);
    sw.c = to_b2(p1.p);
  }
  return sw;
}

/// Box2D's time of impact from the pose at s0 to the pose at s1: the fraction of the step where
/// the part first comes within b2_linearSlop of the edge, or nullopt.
std::optional<double> time_of_impact(const B2Polygon& poly, const b2Vec2 (&edge)[2], const path::Segment& seg,
                                     double s0_m, double s1_m) {
  b2TOIInput in;
  in.proxyA.Set(poly.v.data(), poly.count, 0.0f);
  in.proxyB.Set(edge, 2, 0.0f);
  in.sweepA = sweep_of(seg, s0_m, s1_m);
  in.sweepB.localCenter.SetZero();
  in.sweepB.c0 = in.sweepB.c = b2Vec2(0.0f, 0.0f);
  in.sweepB.a0 = in.sweepB.a = 0.0f;
  in.sweepB.alpha0 = 0.0f;
  in.tMax = 1.0f;
  b2TOIOutput out;
  {
    const std::lock_guard<std::mutex> lock(box2d_mutex());
    b2TimeOfImpact(&out, &in);
  }
  switch (out.state) {
    case b2TOIOutput::e_separated: return std::nullopt;
    case b2TOIOutput::e_touching: return static_cast<double>(out.t);
    default: return 0.0;  // overlapped at the start, or failed to converge: treat the whole step as suspect
  }
}

std::optional<double> contact(const detail::Polygon& part, const path::Segment& seg, double s0_m, double s1_m,
                              const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const B2Polygon poly(part);
  const b2Vec2 edge[2] = {to_b2(a), to_b2(b)};
  // b2TimeOfImpact judges a step by the separation at its end along the axis found at its start.
  // That is exact for a translation (the separation along a fixed axis is then linear in time) but
  // a rotating vertex can dip towards the edge and back within the step, by at most its sagitta
  // ρ(1 − cos(Δθ/2)). Arc steps are therefore cut so that no vertex's sagitta exceeds half of
  // Box2D's tolerance (b2_linearSlop / 4); the answer is then exact to that tolerance.
  int pieces = 1;
  if (seg.is_arc()) {
    const double rho = 1.0 / std::abs(seg.curvature_1_m);
    double reach_m = 0.0;  // furthest vertex from the turn centre, which is at (0, ±ρ)
    for (const auto& v : part) reach_m = std::max(reach_m, std::hypot(v.x(), std::abs(v.y()) + rho));
    const double sagitta_m = 0.125 * static_cast<double>(b2_linearSlop);
    const double max_turn_rad = 2.0 * std::acos(std::max(-1.0, 1.0 - sagitta_m / reach_m));
    pieces = std::max(1, static_cast<int>(std::ceil(std::abs(seg.curvature_1_m) * (s1_m - s0_m) / max_turn_rad)));
  }
  for (int i = 0; i < pieces; ++i) {
    const double a_m = s0_m + (s1_m - s0_m) * i / pieces, b_m = s0_m + (s1_m - s0_m) * (i + 1) / pieces;
    if (const auto t = time_of_impact(poly, edge, seg, a_m, b_m)) return (i + *t) / pieces;
  }
  return std::nullopt;
}

class Box2dChecker final : public ClearanceChecker {
 public:
  explicit Box2dChecker(double step_m) : step_m_(step_m) {}

  Clearance check(const path::Path& p, const vehicle::Footprint& fp, const Boundary& field) const override {
    static const detail::StepContact kContact = contact;
    return detail::sweep(p, fp, field, step_m_, distance, &kContact, static_cast<double>(b2_linearSlop));
  }

 private:
  double step_m_;
};

}  // namespace

std::unique_ptr<ClearanceChecker> make_box2d_checker(double step_m) { return std::make_unique<Box2dChecker>(step_m); }

}  // namespace tillsim::check
