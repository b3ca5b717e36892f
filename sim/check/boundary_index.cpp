// The boundary index: a field's rings with their edges in a uniform grid of buckets, and its
// queries at a point (containment, the nearest edge). Built once per boundary; immutable after.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "polygon_index.hpp"
#include "tillsim/field/shape.hpp"

namespace tillsim::check {

namespace poly {
Marks& thread_marks() {
  thread_local Marks marks;
  return marks;
}
}  // namespace poly

namespace {

using poly::Box;
using poly::kInf;
using poly::cross;
using poly::point_segment;
using V = poly::V;

/// How far past a cell an edge still counts as passing through it, m: edges on a cell's border
/// are listed on both sides, and every edge within 1e-12 m of a point is in the point's cell.
constexpr double kPad_m = 1e-9;

/// Whether the segment r → p crosses the edge a → b, a vertex on the line r–p counted on one side
/// only (the half-open rule of ray casting), so that a vertex the way passes through counts once.
bool crosses(const V& r, const V& p, const V& a, const V& b) {
  const V rp = p - r;
  if ((cross(rp, a - r) > 0) == (cross(rp, b - r) > 0)) return false;
  const V ab = b - a;
  return (cross(ab, r - a) > 0) != (cross(ab, p - a) > 0);
}

}  // namespace

BoundaryIndex::Impl::Impl(std::vector<std::vector<V>> given) : rings(std::move(given)) {
  if (rings.empty()) throw std::invalid_argument("BoundaryIndex: no ring");
  for (std::size_t r = 0; r < rings.size(); ++r) {
    auto& ring = rings[r];
    if (ring.size() < 3) throw std::invalid_argument("BoundaryIndex: a ring of fewer than 3 vertices");
    // The field on the left of every edge: the outer ring counter-clockwise, holes clockwise.
    // Turned as field::Boundary turns a ring, its first vertex kept first.
    const double area = field::signed_area_m2(ring);
    if ((r == 0) != (area > 0)) {
      std::reverse(ring.begin(), ring.end());
      std::rotate(ring.begin(), ring.end() - 1, ring.end());
    }
    const auto base = static_cast<std::uint32_t>(pt.size());
    const auto n = static_cast<std::uint32_t>(ring.size());
    for (std::uint32_t k = 0; k < n; ++k) {
      pt.push_back(ring[k]);
      next.push_back(base + (k + 1) % n);
      prev.push_back(base + (k + n - 1) % n);
    }
  }
  const std::size_t m = pt.size();
  reflex.resize(m);
  edge_box.resize(m);
  outward.resize(m);
  Box all;
  for (std::size_t e = 0; e < m; ++e) {
    reflex[e] = cross(pt[e] - pt[prev[e]], pt[next[e]] - pt[e]) < 0;
    edge_box[e].add(a(e)), edge_box[e].add(b(e));
    const V t = (b(e) - a(e)).normalized();
    outward[e] = {t.y(), -t.x()};
    all.add(pt[e]);
  }
  convex = rings.size() == 1 && std::none_of(reflex.begin(), reflex.end(), [](char r) { return r != 0; });

  // About four cells an edge over the rings' box, and a border of empty cells 10 m wide (half the
  // box, if less) round it, where a machine over the bund has its nearest edges listed too.
  const double w = all.hi.x() - all.lo.x(), h = all.hi.y() - all.lo.y();
  const double span = std::max({w, h, 1e-6});
  const double target = std::max(64.0, 4.0 * static_cast<double>(m));
  cell = std::sqrt(std::max(w * h, span * span * 1e-3) / target);
  cell = std::max(cell, span / 1000.0);
  const double border = std::ceil(std::max(std::min(10.0, 0.5 * span) / cell, 1.0)) * cell;
  lo = all.lo - V(border, border);
  nx = static_cast<int>(std::floor((w + 2 * border) / cell)) + 1;
  ny = static_cast<int>(std::floor((h + 2 * border) / cell)) + 1;
  const auto cells = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);

  // Each edge into the cells it passes through: per row, the stretch of x it covers there.
  auto rasterise = [&](auto&& put) {
    for (std::size_t e = 0; e < m; ++e) {
      const V p = a(e), q = b(e);
      const int j0 = row(std::min(p.y(), q.y()) - kPad_m), j1 = row(std::max(p.y(), q.y()) + kPad_m);
      for (int j = j0; j <= j1; ++j) {
        double x0 = std::min(p.x(), q.x()), x1 = std::max(p.x(), q.x());
        if (j0 != j1 && p.y() != q.y()) {
          const double ya = lo.y() + j * cell - kPad_m, yb = ya + cell + 2 * kPad_m;
          const double ta = std::clamp((ya - p.y()) / (q.y() - p.y()), 0.0, 1.0);
          const double tb = std::clamp((yb - p.y()) / (q.y() - p.y()), 0.0, 1.0);
          const double xa = p.x() + ta * (q.x() - p.x()), xb = p.x() + tb * (q.x() - p.x());
          x0 = std::min(xa, xb), x1 = std::max(xa, xb);
        }
        for (int i = col(x0 - kPad_m); i <= col(x1 + kPad_m); ++i)
          put(static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i), static_cast<std::uint32_t>(e));
      }
    }
  };
  std::vector<std::uint32_t> count(cells + 1, 0);
  rasterise([&](std::size_t c, std::uint32_t) { ++count[c + 1]; });
  edge_first.assign(cells + 1, 0);
  for (std::size_t c = 0; c < cells; ++c) edge_first[c + 1] = edge_first[c] + count[c + 1];
  edge_items.resize(edge_first[cells]);
  std::vector<std::uint32_t> fill(edge_first.begin(), edge_first.end() - 1);
  rasterise([&](std::size_t c, std::uint32_t e) { edge_items[fill[c]++] = e; });

  std::fill(count.begin(), count.end(), 0);
  auto cell_of = [&](const V& p) {
    return static_cast<std::size_t>(row(p.y())) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(col(p.x()));
  };
  for (std::size_t k = 0; k < m; ++k)
    if (reflex[k]) ++count[cell_of(pt[k]) + 1];
  reflex_first.assign(cells + 1, 0);
  for (std::size_t c = 0; c < cells; ++c) reflex_first[c + 1] = reflex_first[c] + count[c + 1];
  reflex_items.resize(reflex_first[cells]);
  fill.assign(reflex_first.begin(), reflex_first.end() - 1);
  for (std::size_t k = 0; k < m; ++k)
    if (reflex[k]) reflex_items[fill[cell_of(pt[k])]++] = static_cast<std::uint32_t>(k);

  // Reference points: the first of a fixed list of places in the cell that keeps clear of the
  // cell's edges, and whether it is inside by a ray to the left along its row.
  ref.resize(cells);
  ref_inside.resize(cells);
  static constexpr double kTry[][2] = {{0.5, 0.5},   {0.5, 0.25},  {0.25, 0.5},  {0.75, 0.5},  {0.5, 0.75},
                                       {0.3, 0.7},   {0.7, 0.3},   {0.2, 0.2},   {0.8, 0.8},   {0.13, 0.61},
                                       {0.61, 0.87}, {0.87, 0.13}, {0.37, 0.11}, {0.11, 0.37}, {0.93, 0.57}};
  auto& marks = poly::thread_marks();
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i);
      V best_p = lo + cell * V(i + 0.5, j + 0.5);
      double best_d = -1.0;
      for (const auto& f : kTry) {
        const V p = lo + cell * V(i + f[0], j + f[1]);
        double d = kInf;
        for (std::uint32_t k = edge_first[c]; k < edge_first[c + 1]; ++k)
          d = std::min(d, point_segment(p, a(edge_items[k]), b(edge_items[k])));
        if (d > best_d) best_d = d, best_p = p;
        if (d >= 1e-3 * cell) break;
      }
      ref[c] = best_p;
      bool inside = false;
      marks.begin(m);
      for (int ii = 0; ii <= i; ++ii) {
        const std::size_t cc = static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(ii);
        for (std::uint32_t k = edge_first[cc]; k < edge_first[cc + 1]; ++k) {
          const std::uint32_t e = edge_items[k];
          if (!marks.first(e)) continue;
          const V p = a(e), q = b(e);
          if ((p.y() > best_p.y()) == (q.y() > best_p.y())) continue;
          const double x = p.x() + (best_p.y() - p.y()) * (q.x() - p.x()) / (q.y() - p.y());
          if (x < best_p.x()) inside = !inside;
        }
      }
      ref_inside[c] = inside;
    }

  // The edges that can be nearest to a point of each cell: no point of it is further than
  // d + h from the edge nearest its centre (d away; h the half diagonal), so an edge nearest to
  // one is within d + 2h of the centre.
  constexpr std::size_t kMaxNear = 24;
  near_first.assign(cells + 1, 0);
  near_listed.assign(cells, 0);
  std::vector<std::uint32_t> list;
  const double half_diagonal = 0.5 * std::sqrt(2.0) * cell;
  for (std::size_t c = 0; c < cells; ++c) {
    const int i = static_cast<int>(c % static_cast<std::size_t>(nx)), j = static_cast<int>(c / static_cast<std::size_t>(nx));
    const V centre = lo + cell * V(i + 0.5, j + 0.5);
    const double reach = nearest_by_rings(centre).first + 2 * half_diagonal;
    list.clear();
    Box box;
    box.add(centre);
    bool listed = true;
    for_edges_in(box.expanded(reach + kPad_m), [&](std::uint32_t e) {
      if (point_segment(centre, a(e), b(e)) <= reach + kPad_m) list.push_back(e);
    });
    if (list.size() > kMaxNear) listed = false, list.clear();
    std::sort(list.begin(), list.end());
    near_listed[c] = listed;
    near_items.insert(near_items.end(), list.begin(), list.end());
    near_first[c + 1] = static_cast<std::uint32_t>(near_items.size());
  }
}

int BoundaryIndex::Impl::col(double x) const {
  const double f = std::floor((x - lo.x()) / cell);
  return static_cast<int>(std::clamp(f, 0.0, static_cast<double>(nx - 1)));
}
int BoundaryIndex::Impl::row(double y) const {
  const double f = std::floor((y - lo.y()) / cell);
  return static_cast<int>(std::clamp(f, 0.0, static_cast<double>(ny - 1)));
}
bool BoundaryIndex::Impl::in_grid(const V& p) const {
  return p.x() >= lo.x() && p.y() >= lo.y() && p.x() < lo.x() + nx * cell && p.y() < lo.y() + ny * cell;
}

bool BoundaryIndex::Impl::contains(const V& p) const {
  if (!in_grid(p)) return false;  // the grid holds every ring with cells to spare
  const std::size_t c = static_cast<std::size_t>(row(p.y())) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(col(p.x()));
  for (std::uint32_t k = edge_first[c]; k < edge_first[c + 1]; ++k)
    if (point_segment(p, a(edge_items[k]), b(edge_items[k])) <= 1e-12) return true;
  bool inside = ref_inside[c];
  for (std::uint32_t k = edge_first[c]; k < edge_first[c + 1]; ++k)
    if (crosses(ref[c], p, a(edge_items[k]), b(edge_items[k]))) inside = !inside;
  return inside;
}

std::pair<double, std::uint32_t> BoundaryIndex::Impl::nearest_edge(const V& p) const {
  if (in_grid(p)) {
    const std::size_t c = static_cast<std::size_t>(row(p.y())) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(col(p.x()));
    if (near_listed[c]) {
      std::pair<double, std::uint32_t> best{kInf, 0};
      for (std::uint32_t k = near_first[c]; k < near_first[c + 1]; ++k)
        if (const double d = point_segment(p, a(near_items[k]), b(near_items[k])); d < best.first) best = {d, near_items[k]};
      return best;
    }
  }
  return nearest_by_rings(p);
}

std::pair<double, std::uint32_t> BoundaryIndex::Impl::nearest_by_rings(const V& p) const {
  std::pair<double, std::uint32_t> best{kInf, 0};
  auto take = [&](std::uint32_t e) {
    const double d = point_segment(p, a(e), b(e));
    if (d < best.first || (d == best.first && e < best.second)) best = {d, e};
  };
  if (!in_grid(p)) {
    for (std::uint32_t e = 0; e < edges(); ++e) take(e);
    return best;
  }
  // Rings of cells about p's until no cell outside them can hold a nearer edge.
  const int i = col(p.x()), j = row(p.y());
  auto& marks = poly::thread_marks();
  marks.begin(edges());
  for (int k = 0;; ++k) {
    for (int jj = j - k; jj <= j + k; ++jj) {
      if (jj < 0 || jj >= ny) continue;
      const bool edge_row = jj == j - k || jj == j + k;
      for (int ii = i - k; ii <= i + k; ii += (edge_row || k == 0) ? 1 : 2 * k) {
        if (ii < 0 || ii >= nx) continue;
        const std::size_t c = static_cast<std::size_t>(jj) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(ii);
        for (std::uint32_t q = edge_first[c]; q < edge_first[c + 1]; ++q)
          if (marks.first(edge_items[q])) take(edge_items[q]);
      }
    }
    // The distance from p to the nearest cell outside the block of rings 0…k.
    double out = kInf;
    if (i - k > 0) out = std::min(out, p.x() - (lo.x() + (i - k) * cell));
    if (i + k < nx - 1) out = std::min(out, lo.x() + (i + k + 1) * cell - p.x());
    if (j - k > 0) out = std::min(out, p.y() - (lo.y() + (j - k) * cell));
    if (j + k < ny - 1) out = std::min(out, lo.y() + (j + k + 1) * cell - p.y());
    if (best.first < out || out == kInf) return best;
  }
}

std::pair<double, std::uint32_t> BoundaryIndex::Impl::depth(const V& p) const {
  if (!convex) return nearest_edge(p);
  std::pair<double, std::uint32_t> best{-kInf, 0};
  for (std::uint32_t e = 0; e < edges(); ++e)
    if (const double d = outward[e].dot(p - a(e)); d > best.first) best = {d, e};
  return best;
}

BoundaryIndex::BoundaryIndex(const Boundary& field)
    : impl_(std::make_shared<const Impl>(std::vector<std::vector<V>>{field.vertices()})) {}
BoundaryIndex::BoundaryIndex(const std::vector<std::vector<Eigen::Vector2d>>& rings) : impl_(std::make_shared<const Impl>(rings)) {}

std::size_t BoundaryIndex::edge_count() const { return impl_->edges(); }
std::pair<Eigen::Vector2d, Eigen::Vector2d> BoundaryIndex::edge(std::size_t e) const { return {impl_->a(e), impl_->b(e)}; }
bool BoundaryIndex::contains(const Eigen::Vector2d& p) const { return impl_->contains(p); }

}  // namespace tillsim::check
