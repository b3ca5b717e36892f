#pragma once
// The shortest way through a polygon between two points: the visibility graph of its reflex
// corners, searched by Dijkstra. A transfer across a field that is not convex is driven along it,
// so that it goes round the field's inner corners instead of over a neighbour's land. Private to
// the plan module.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace tillsim::plan::detail {

class InsideRouter {
 public:
  /// The region the way must keep to: one simple polygon, either orientation.
  explicit InsideRouter(std::vector<Eigen::Vector2d> ring);
  /// The points of the shortest way from a to b inside the polygon, a and b included; empty when a
  /// or b lies outside it or no way joins them.
  [[nodiscard]] std::vector<Eigen::Vector2d> way(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  /// Whether the segment p-q lies inside the polygon (its boundary included).
  [[nodiscard]] bool sees(const Eigen::Vector2d& p, const Eigen::Vector2d& q) const;
  /// Whether q lies inside the polygon.
  [[nodiscard]] bool contains(const Eigen::Vector2d& q) const;
  /// The point of the polygon's boundary nearest q.
  [[nodiscard]] Eigen::Vector2d nearest_on_boundary(const Eigen::Vector2d& q) const;

 private:
  std::vector<Eigen::Vector2d> v_;     ///< counter-clockwise
  std::vector<std::size_t> reflex_;    ///< the reflex vertices: the graph's nodes
  mutable std::vector<signed char> seen_;  ///< node-node visibility, computed on demand (-1: not yet)
};

}  // namespace tillsim::plan::detail
