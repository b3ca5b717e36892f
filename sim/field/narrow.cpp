// Narrow parts of a boundary: pairs of its points nearer each other than a width but far apart
// along it, found exactly on the edges. A grid of cells at least a width across holds pieces of
// the edges no longer than a cell; only pieces in neighbouring cells can be that near, and a run
// of pieces that follow each other along the boundary is skipped at once when all of it is near
// along the boundary too (a densely digitised side crowds a cell with one such run).
#include "tillsim/field/narrow.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <tuple>
#include <vector>

namespace tillsim::field {

namespace {

using Eigen::Vector2d;

/// A piece of edge `edge`, from t0 to t1 along it (metres from its first vertex).
struct Piece {
  std::size_t edge;
  double t0, t1;
};

/// The nearest points of two pieces among those whose distance along the boundary, s = (arc of
/// the second) − (arc of the first), lies in [s_lo, s_hi]: the minimum of a convex quadratic over
/// a convex polygon in (t, u), exact.
struct Nearest {
  double gap2 = std::numeric_limits<double>::infinity();
  double t = 0, u = 0;
};

Nearest nearest(const Vector2d& pa, const Vector2d& ea, double t0, double t1, const Vector2d& pb, const Vector2d& eb,
                double u0, double u1, double w_lo, double w_hi) {
  // The feasible region: t0 ≤ t ≤ t1, u0 ≤ u ≤ u1, w_lo ≤ u − t ≤ w_hi.
  std::vector<Vector2d> poly{{t0, u0}, {t1, u0}, {t1, u1}, {t0, u1}};
  const auto clip = [&](double sign, double bound) {  // keep sign·(u − t) ≤ sign·bound
    std::vector<Vector2d> out;
    const auto inside = [&](const Vector2d& p) { return sign * (p.y() - p.x()) <= sign * bound; };
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const Vector2d& a = poly[k];
      const Vector2d& b = poly[(k + 1) % poly.size()];
      const bool ia = inside(a), ib = inside(b);
      if (ia) out.push_back(a);
      if (ia != ib) {
        const double fa = (a.y() - a.x()) - bound, fb = (b.y() - b.x()) - bound;
        out.push_back(a + (b - a) * (fa / (fa - fb)));
      }
    }
    poly = std::move(out);
  };
  clip(-1.0, w_lo);
  if (!poly.empty()) clip(1.0, w_hi);
  Nearest best;
  if (poly.empty()) return best;
  const Vector2d d = pa - pb;
  const auto f = [&](const Vector2d& tu) { return (d + tu.x() * ea - tu.y() * eb).squaredNorm(); };
  const auto consider = [&](const Vector2d& tu) {
    if (const double v = f(tu); v < best.gap2) best = {v, tu.x(), tu.y()};
  };
  // The unconstrained minimum, where the edges are not parallel and it lies in the region.
  const double c = ea.dot(eb), det = 1 - c * c;
  if (det > 1e-12) {
    const double ra = -d.dot(ea), rb = d.dot(eb);
    const Vector2d tu((ra + c * rb) / det, (c * ra + rb) / det);
    bool in = true;
    for (std::size_t k = 0; k < poly.size() && in; ++k) {
      const Vector2d e = poly[(k + 1) % poly.size()] - poly[k], r = tu - poly[k];
      in = e.x() * r.y() - e.y() * r.x() >= -1e-12 * (1 + e.norm() * r.norm());
    }
    if (in) consider(tu);
  }
  // Otherwise on the region's border: each side's quadratic in λ, clamped to [0, 1].
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Vector2d& a = poly[k];
    const Vector2d step = poly[(k + 1) % poly.size()] - a;
    const Vector2d g = step.x() * ea - step.y() * eb, r = d + a.x() * ea - a.y() * eb;
    const double gg = g.squaredNorm();
    consider(a + step * (gg > 0 ? std::clamp(-r.dot(g) / gg, 0.0, 1.0) : 0.0));
  }
  return best;
}

}  // namespace

std::optional<NarrowPart> narrow_part(const Polygon& v, double width_m, double along_m) {
  const std::size_t n = v.size();
  if (n < 3 || !(width_m > 0)) return std::nullopt;
  std::vector<double> cum(n + 1, 0.0);  // the arc position of each vertex
  for (std::size_t k = 0; k < n; ++k) cum[k + 1] = cum[k] + (v[(k + 1) % n] - v[k]).norm();
  const double perimeter = cum[n];
  if (!(perimeter > 2 * along_m)) return std::nullopt;  // no two points are that far apart along it

  // Pieces no longer than h, at most about 9n of them; cells h + w across, so that two pieces
  // nearer than w have their midpoints in neighbouring cells.
  const double h = std::max(width_m, perimeter / (8.0 * static_cast<double>(n)));
  const double cell = h + width_m;
  std::vector<Piece> pieces;
  for (std::size_t k = 0; k < n; ++k) {
    const double len = cum[k + 1] - cum[k];
    const auto m = static_cast<std::size_t>(std::max(1.0, std::ceil(len / h)));
    for (std::size_t j = 0; j < m; ++j) pieces.push_back({k, len * static_cast<double>(j) / static_cast<double>(m),
                                                          len * static_cast<double>(j + 1) / static_cast<double>(m)});
  }
  const auto at = [&](const Piece& p, double t) {
    const Vector2d& a = v[p.edge];
    return Vector2d(a + (v[(p.edge + 1) % n] - a).normalized() * t);
  };
  const auto cell_of = [&](const Vector2d& p) {
    return std::pair<std::int64_t, std::int64_t>{static_cast<std::int64_t>(std::floor(p.x() / cell)),
                                                 static_cast<std::int64_t>(std::floor(p.y() / cell))};
  };
  std::vector<std::tuple<std::int64_t, std::int64_t, std::uint32_t>> in_cell;
  in_cell.reserve(pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const auto [cx, cy] = cell_of((at(pieces[i], pieces[i].t0) + at(pieces[i], pieces[i].t1)) / 2);
    in_cell.emplace_back(cx, cy, static_cast<std::uint32_t>(i));
  }
  std::sort(in_cell.begin(), in_cell.end());
  // Each cell's pieces as runs of consecutive pieces.
  struct Cell {
    std::int64_t x, y;
    std::size_t first_run, runs;
  };
  std::vector<Cell> cells;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> runs;  // first and last piece
  for (std::size_t k = 0; k < in_cell.size(); ++k) {
    const auto [cx, cy, i] = in_cell[k];
    if (cells.empty() || cells.back().x != cx || cells.back().y != cy) cells.push_back({cx, cy, runs.size(), 0});
    if (cells.back().runs > 0 && runs.back().second + 1 == i) {
      runs.back().second = i;
    } else {
      runs.emplace_back(i, i);
      ++cells.back().runs;
    }
  }
  const auto arc0 = [&](std::size_t i) { return cum[pieces[i].edge] + pieces[i].t0; };
  const auto arc1 = [&](std::size_t i) { return cum[pieces[i].edge] + pieces[i].t1; };
  const double s_hi = perimeter - along_m;
  const auto vertex_at = [&](std::size_t edge, double t) -> std::optional<std::size_t> {
    const double len = cum[edge + 1] - cum[edge], tol = 1e-6 * std::max(1.0, len);
    if (t <= tol) return edge;  // (to a millionth of the edge: its point printed to the millimetre is the vertex)
    if (t >= len - tol) return (edge + 1) % n;
    return std::nullopt;
  };

  for (std::size_t a = 0; a < pieces.size(); ++a) {
    const Piece& pa = pieces[a];
    const Vector2d a0 = at(pa, pa.t0), a1 = at(pa, pa.t1);
    const auto [cx, cy] = cell_of((a0 + a1) / 2);
    std::optional<NarrowPart> found;
    for (const std::int64_t dx : {-1, 0, 1})
      for (const std::int64_t dy : {-1, 0, 1}) {
        const auto it = std::lower_bound(cells.begin(), cells.end(), std::pair{cx + dx, cy + dy},
                                         [](const Cell& c, const std::pair<std::int64_t, std::int64_t>& k) {
                                           return std::pair{c.x, c.y} < k;
                                         });
        if (it == cells.end() || it->x != cx + dx || it->y != cy + dy) continue;
        for (std::size_t r = it->first_run; r < it->first_run + it->runs; ++r) {
          const std::size_t first = std::max<std::size_t>(runs[r].first, a + 1), last = runs[r].second;
          if (first > last) continue;
          // The whole run near along the boundary (either way round): nothing narrow in it.
          if (arc1(last) - arc0(a) <= along_m || arc0(first) - arc1(a) >= s_hi) continue;
          for (std::size_t b = first; b <= last; ++b) {
            const Piece& pb = pieces[b];
            if (pb.edge == pa.edge) continue;  // one straight edge is never nearer itself than along it
            if (arc1(b) - arc0(a) <= along_m || arc0(b) - arc1(a) >= s_hi) continue;
            const Vector2d b0 = at(pb, pb.t0), b1 = at(pb, pb.t1);
            const Vector2d lo = a0.cwiseMin(a1) - b0.cwiseMax(b1), hi = b0.cwiseMin(b1) - a0.cwiseMax(a1);
            if (lo.maxCoeff() > width_m || hi.maxCoeff() > width_m) continue;  // their boxes are a width apart
            // s = (cum_b + u) − (cum_a + t) in [along, P − along]: u − t in that range shifted.
            const double shift = cum[pb.edge] - cum[pa.edge];
            const Vector2d ea = (v[(pa.edge + 1) % n] - v[pa.edge]).normalized();
            const Vector2d eb = (v[(pb.edge + 1) % n] - v[pb.edge]).normalized();
            const Nearest q = nearest(v[pa.edge], ea, pa.t0, pa.t1, v[pb.edge], eb, pb.t0, pb.t1, along_m - shift, s_hi - shift);
            if (!(q.gap2 < width_m * width_m)) continue;
            const double gap = std::sqrt(q.gap2);
            if (found && gap >= found->gap_m) continue;
            const double s = shift + q.u - q.t;
            found = NarrowPart{pa.edge, pb.edge, v[pa.edge] + ea * q.t, v[pb.edge] + eb * q.u,
                               vertex_at(pa.edge, q.t), vertex_at(pb.edge, q.u), gap, std::min(s, perimeter - s)};
          }
        }
      }
    if (found) return found;
  }
  return std::nullopt;
}

std::optional<SharpCorner> sharpest_corner(const Polygon& v, double min_deg) {
  const std::size_t n = v.size();
  if (n < 3) return std::nullopt;
  const double orientation = signed_area_m2(v) < 0 ? -1.0 : 1.0;  // the field is left of a counter-clockwise edge
  std::optional<SharpCorner> out;
  for (std::size_t k = 0; k < n; ++k) {
    const Vector2d in = v[k] - v[(k + n - 1) % n], on = v[(k + 1) % n] - v[k];
    // The angle between the edges at the vertex (0 where the boundary turns straight back).
    const double turn = std::atan2(in.x() * on.y() - in.y() * on.x(), in.dot(on));
    const double angle_deg = (std::numbers::pi - std::abs(turn)) * 180.0 / std::numbers::pi;
    if (angle_deg < min_deg && (!out || angle_deg < out->angle_deg)) out = SharpCorner{k, angle_deg, orientation * turn < 0};
  }
  return out;
}

}  // namespace tillsim::field
