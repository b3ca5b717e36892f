// The analytic clearance checker: exact, without sampling, in a convex field. There a part is
// outside iff one of its vertices is beyond some edge's line, and inside it is no nearer an edge
// than its nearest vertex is to the edge's line, so the clearance at a pose is minus the largest
// signed distance of a footprint vertex past an edge's line (the convex case of the sampled
// checkers, sweep.hpp). Along a straight each such distance is linear in the distance driven:
// its largest value is at an end. Along an arc the body turns rigidly about the arc's centre, so
// each vertex runs on a circle and its distance past a line is d(c) + ρ cos(φ − θ): largest where
// its bearing φ from the centre points along the line's outward normal θ, when the arc sweeps
// that bearing, else at an end (turn::furthest). A field that is not convex goes to the polygon
// checker (check/boundary_index.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "tillsim/check/boundary_index.hpp"
#include "tillsim/check/clearance.hpp"
#include "tillsim/turn/turn_path.hpp"

namespace tillsim::check {

namespace {

class AnalyticChecker final : public ClearanceChecker {
 public:
  explicit AnalyticChecker(std::unique_ptr<ClearanceChecker> fallback) : fallback_(std::move(fallback)) {}

  Clearance check(const path::Path& p, const vehicle::Footprint& fp, const Boundary& field) const override {
    if (!field.convex()) return fallback_->check(p, fp, field);
    const std::size_t m = field.size();
    // Each edge's outward unit normal n: a point q lies past the edge's line by n·q − n·a. The
    // buffers are the thread's, reused from operation to operation.
    thread_local std::vector<Eigen::Vector2d> normals, vertices;
    thread_local std::vector<turn::Furthest> reach;
    normals.resize(m);
    reach.resize(m);
    vertices.clear();
    for (std::size_t e = 0; e < m; ++e) {
      const Eigen::Vector2d t = (field[e + 1] - field[e]).normalized();
      normals[e] = {t.y(), -t.x()};
    }
    for (const auto& part : fp.parts) vertices.insert(vertices.end(), part.begin(), part.end());
    turn::furthest(p, vertices, normals, reach);
    // The edge reached furthest past; of equal ones the first along the path, then the first edge.
    std::size_t worst = 0;
    double past_m = -std::numeric_limits<double>::infinity();
    for (std::size_t e = 0; e < m; ++e) {
      const double past = reach[e].along_m - normals[e].dot(field[e]);
      if (past > past_m || (past == past_m && reach[e].s_m < reach[worst].s_m)) past_m = past, worst = e;
    }
    // A vertex on the bund within rounding (a reverse that ends exactly there) touches, not crosses.
    constexpr double kOnTheBund_m = 1e-9;
    Clearance c;
    c.crosses = past_m > kOnTheBund_m;
    c.min_clearance_m = c.crosses ? -past_m : std::max(0.0, -past_m);
    c.worst = reach[worst].pose;
    c.s_m = reach[worst].s_m;
    c.edge = worst;
    return c;
  }

 private:
  std::unique_ptr<ClearanceChecker> fallback_;
};

}  // namespace

std::unique_ptr<ClearanceChecker> make_checker() { return std::make_unique<AnalyticChecker>(make_polygon_checker()); }

}  // namespace tillsim::check
