// The Box2D clearance checker: the only file of tillsim that includes Box2D. It uses Box2D's
// collision routine b2Distance directly (no world stepping); Box2D works in float, so field
// coordinates must be local (metres from a field corner) to keep millimetre resolution.
#include <box2d/b2_distance.h>
#include <box2d/b2_math.h>

#include <mutex>
#include <vector>

#include "sweep.hpp"
#include "tillsim/check/clearance.hpp"

namespace tillsim::check {

namespace {

/// b2Distance bumps Box2D's global counters (b2_gjkCalls, …): one query at a time.
std::mutex& box2d_mutex() {
  static std::mutex m;
  return m;
}

class Box2dChecker final : public ClearanceChecker {
 public:
  explicit Box2dChecker(double step_m) : step_m_(step_m) {}

  Clearance check(const path::Path& p, const vehicle::Footprint& fp, const Boundary& field) const override {
    return detail::sweep(p, fp, field, step_m_, [](const auto& part, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      std::vector<b2Vec2> poly;
      for (const auto& v : part) poly.emplace_back(static_cast<float>(v.x()), static_cast<float>(v.y()));
      const b2Vec2 edge[2] = {b2Vec2(static_cast<float>(a.x()), static_cast<float>(a.y())),
                              b2Vec2(static_cast<float>(b.x()), static_cast<float>(b.y()))};
      b2DistanceInput in;
      in.proxyA.Set(poly.data(), static_cast<int32>(poly.size()), 0.0f);  // no skin radius: true distances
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
    });
  }

 private:
  double step_m_;
};

}  // namespace

std::unique_ptr<ClearanceChecker> make_box2d_checker(double step_m) { return std::make_unique<Box2dChecker>(step_m); }

}  // namespace tillsim::check
