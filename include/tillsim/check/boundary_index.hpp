#pragma once
/// A field's boundary held for clearance queries: the edges of its closed rings (the outer
/// boundary, and holes for obstacles) in a uniform grid of buckets, so that a query looks only at
/// the edges near the footprint. Built once per boundary and reused by every query; it is
/// immutable, so any number of threads may query one index at once (copies share it).
///
/// The measure is the sampled checkers' (sim/check/clearance.cpp) at every pose, found exactly
/// along the path instead of at samples: while the footprint is inside, its distance to the
/// boundary is the least distance of a footprint vertex to an edge or of a boundary vertex to a
/// part's side, and each of those along a straight or an arc is a point on a line or a circle
/// against a segment, whose least value has a closed form. The footprint can only come to cross
/// the boundary where one of those points passes through a line (a root in closed form), so the
/// path is cut there and each piece is inside, outside or straddling throughout. Outside, the
/// clearance is minus the deepest vertex outside (its distance to the boundary) or field corner
/// inside a part (its distance to the part's sides), searched by branch and bound with exact upper
/// bounds on each piece (the furthest a point on a line or circle gets from one edge) to 0.01 mm.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "tillsim/check/clearance.hpp"

namespace tillsim::check {

class BoundaryIndex {
 public:
  /// The field's one ring, its edges numbered as the Boundary's.
  explicit BoundaryIndex(const Boundary& field);
  /// Closed rings, the first the field's outer boundary and every other a hole in it (an
  /// obstacle), as simple polygons that neither cross nor touch; each is turned so that the field
  /// lies on its edges' left (the outer ring counter-clockwise, holes clockwise). Edges are numbered
  /// ring after ring: edge k of ring r is edge (size of the rings before r) + k.
  /// Throws std::invalid_argument for a ring of fewer than 3 vertices or none at all.
  explicit BoundaryIndex(const std::vector<std::vector<Eigen::Vector2d>>& rings);

  /// Number of edges of all rings.
  [[nodiscard]] std::size_t edge_count() const;
  /// Start and end of edge `edge` (in its ring's turned order).
  [[nodiscard]] std::pair<Eigen::Vector2d, Eigen::Vector2d> edge(std::size_t edge) const;
  /// Whether the field holds p (inside the outer ring and outside every hole; on an edge counts).
  [[nodiscard]] bool contains(const Eigen::Vector2d& p) const;

  /// The footprint's clearance along the path, as the sampled checkers define it and to 0.01 mm:
  /// min_clearance_m, crosses, the first worst pose and its s_m, the edge it is measured to (a
  /// hole's edges numbered after the outer ring's). swept_contacts counts the stretches of path
  /// where the footprint is over the boundary, each searched for its deepest pose. An empty path is
  /// checked at its start pose.
  [[nodiscard]] Clearance clearance(const path::Path& p, const vehicle::Footprint& fp) const;

  /// For a planner's candidate paths: how far the footprint comes inside `margin_m` of the
  /// boundary, margin_m − the least clearance (> margin_m when it crosses), clipped below at
  /// −slack_m. Exact to 0.1 mm at or below `stop_above_m`; the query stops as soon as the answer
  /// is known to exceed stop_above_m, and then returns a value above stop_above_m that is no more
  /// than the true one. A value ≤ 0 means the path keeps the margin. Only edges within
  /// margin_m + slack_m of the footprint are looked at, so a small margin and slack is fast.
  [[nodiscard]] double leaves_by(const path::Path& p, const vehicle::Footprint& fp, double margin_m,
                                 double stop_above_m = 0.0, double slack_m = 0.0) const;

  struct Impl;

 private:
  std::shared_ptr<const Impl> impl_;
};

/// A ClearanceChecker on BoundaryIndex for any simple polygon: each thread keeps the index of the
/// last boundary it checked, so a run checking hundreds of operations against one field builds it
/// once. Thread-safe without a lock.
[[nodiscard]] std::unique_ptr<ClearanceChecker> make_polygon_checker();

}  // namespace tillsim::check
