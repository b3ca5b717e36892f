#pragma once
// Private to sim/check: the data of a BoundaryIndex (its rings' edges in a uniform grid of
// buckets) and its queries at one point or box. The sweep along paths is polygon_clearance.cpp.

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "tillsim/check/boundary_index.hpp"

namespace tillsim::check::poly {

using V = Eigen::Vector2d;
constexpr double kInf = std::numeric_limits<double>::infinity();

inline double cross(const V& a, const V& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Distance from q to the segment [a, b], and where its nearest point lies on it (0 at a, 1 at b).
inline double point_segment(const V& q, const V& a, const V& b, double* u = nullptr) {
  const V ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  if (u) *u = t;
  return (q - (a + t * ab)).norm();
}

/// An axis-aligned box; empty until a point is added.
struct Box {
  V lo{kInf, kInf}, hi{-kInf, -kInf};
  void add(const V& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); }
  [[nodiscard]] Box expanded(double d) const { return {lo - V(d, d), hi + V(d, d)}; }
  /// The larger of the gaps between the two boxes along x and y (0 when they overlap): no point of
  /// one is nearer the other than this.
  [[nodiscard]] double gap(const Box& o) const {
    return std::max({0.0, o.lo.x() - hi.x(), lo.x() - o.hi.x(), o.lo.y() - hi.y(), lo.y() - o.hi.y()});
  }
};

/// Marks for visiting each edge once per query: a generation counter, so nothing is cleared
/// between queries. One per thread.
struct Marks {
  std::vector<std::uint32_t> mark;
  std::uint32_t gen = 0;
  void begin(std::size_t n) {
    if (mark.size() < n) mark.resize(n, 0);
    if (++gen == 0) std::fill(mark.begin(), mark.end(), 0), gen = 1;
  }
  bool first(std::uint32_t i) {
    if (mark[i] == gen) return false;
    mark[i] = gen;
    return true;
  }
};
Marks& thread_marks();

}  // namespace tillsim::check::poly

namespace tillsim::check {

struct BoundaryIndex::Impl {
  using V = poly::V;
  // Vertices ring after ring; edge e runs from pt[e] to pt[next[e]] with the field on its left.
  std::vector<V> pt;
  std::vector<std::uint32_t> next, prev;
  std::vector<char> reflex;        // an inner corner of the field (a hole's corners are)
  std::vector<poly::Box> edge_box;
  std::vector<V> outward;          // each edge's unit normal pointing out of the field
  std::vector<std::vector<V>> rings;
  /// One ring without a reflex corner: a vertex outside is then measured, as the sampled checkers
  /// measure it in a convex field, by how far it lies past an edge's line (the furthest).
  bool convex = false;

  // The grid: cell (i, j) covers [lo.x + i·cell, …) × [lo.y + j·cell, …); an edge is listed in
  // every cell it passes within kPad_m of, a reflex vertex in the cell holding it.
  V lo{0, 0};
  double cell = 1.0;
  int nx = 1, ny = 1;
  std::vector<std::uint32_t> edge_first, edge_items, reflex_first, reflex_items;
  // A reference point in each cell, away from its edges, and whether the field holds it:
  // a point's containment is then the parity of the cell's edges crossing the way to it.
  std::vector<V> ref;
  std::vector<char> ref_inside;
  // Per cell, every edge that is the nearest to some point of the cell, in edge order (a cell
  // that would list more than kMaxNear of them searches rings of cells instead).
  std::vector<std::uint32_t> near_first, near_items;
  std::vector<char> near_listed;

  explicit Impl(std::vector<std::vector<V>> rings);

  [[nodiscard]] std::size_t edges() const { return pt.size(); }
  [[nodiscard]] const V& a(std::size_t e) const { return pt[e]; }
  [[nodiscard]] const V& b(std::size_t e) const { return pt[next[e]]; }
  [[nodiscard]] int col(double x) const;
  [[nodiscard]] int row(double y) const;
  [[nodiscard]] bool in_grid(const V& p) const;

  /// Calls f(edge) once for each edge listed in a cell the box overlaps (a superset of the edges
  /// that pass through the box).
  template <class F>
  void for_edges_in(const poly::Box& box, F&& f) const {
    if (!(box.lo.x() <= box.hi.x())) return;
    const int i0 = col(box.lo.x()), i1 = col(box.hi.x()), j0 = row(box.lo.y()), j1 = row(box.hi.y());
    auto& marks = poly::thread_marks();
    marks.begin(edges());
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const std::size_t c = static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i);
        for (std::uint32_t k = edge_first[c]; k < edge_first[c + 1]; ++k)
          if (marks.first(edge_items[k])) f(edge_items[k]);
      }
  }
  /// Calls f(vertex) for each reflex vertex in the box.
  template <class F>
  void for_reflex_in(const poly::Box& box, F&& f) const {
    if (!(box.lo.x() <= box.hi.x())) return;
    const int i0 = col(box.lo.x()), i1 = col(box.hi.x()), j0 = row(box.lo.y()), j1 = row(box.hi.y());
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const std::size_t c = static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i);
        for (std::uint32_t k = reflex_first[c]; k < reflex_first[c + 1]; ++k) {
          const V& q = pt[reflex_items[k]];
          if (q.x() >= box.lo.x() && q.x() <= box.hi.x() && q.y() >= box.lo.y() && q.y() <= box.hi.y()) f(reflex_items[k]);
        }
      }
  }

  /// Strictly inside or within 1e-12 m of an edge (as field::Boundary::contains).
  [[nodiscard]] bool contains(const V& p) const;
  /// The nearest edge to p and its distance; of equal ones the first.
  [[nodiscard]] std::pair<double, std::uint32_t> nearest_edge(const V& p) const;
  /// The same by rings of cells about p's.
  [[nodiscard]] std::pair<double, std::uint32_t> nearest_by_rings(const V& p) const;
  /// How far a point outside lies outside: its distance to the nearest edge, or in a convex field
  /// the furthest it lies past an edge's line; and that edge (of equal ones the first).
  [[nodiscard]] std::pair<double, std::uint32_t> depth(const V& p) const;
};

}  // namespace tillsim::check
