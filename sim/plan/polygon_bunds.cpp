#include "polygon_bunds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "tillsim/field/shape.hpp"

namespace tillsim::plan::detail {

using Eigen::Vector2d;

namespace {

thread_local std::uint64_t tested = 0;

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// The distance from q to segment a-b, and where along it (0…1) the nearest point lies.
double segment_distance(const Vector2d& q, const Vector2d& a, const Vector2d& b, double* t_out) {
  const Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  if (t_out) *t_out = t;
  return (q - (a + t * ab)).norm();
}

/// Whether the centre of each cell of a grid (nx × ny cells of `cell` m from `lo`, row after row)
/// lies inside the ring: along each row, the crossings of its centre line to the left of the cell's.
std::vector<signed char> centres_inside(const std::vector<Vector2d>& v, const Vector2d& lo, double cell, int nx, int ny) {
  const std::size_t n = v.size();
  std::vector<signed char> out(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), 0);
  std::vector<double> xs;
  for (int j = 0; j < ny; ++j) {
    const double y = lo.y() + (j + 0.5) * cell;
    xs.clear();
    for (std::size_t k = 0; k < n; ++k) {
      const Vector2d a = v[k], b = v[(k + 1) % n];
      if ((a.y() > y) != (b.y() > y)) xs.push_back(a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x()));
    }
    std::sort(xs.begin(), xs.end());
    auto left = xs.begin();
    for (int i = 0; i < nx; ++i) {
      left = std::lower_bound(left, xs.end(), lo.x() + (i + 0.5) * cell);
      out[static_cast<std::size_t>(j) * nx + i] = static_cast<signed char>((left - xs.begin()) % 2);
    }
  }
  return out;
}

}  // namespace

PolygonBunds::PolygonBunds(const std::vector<Vector2d>& vertices) : v_(vertices) {
  if (field::signed_area_m2(v_) < 0) std::reverse(v_.begin(), v_.end());
  const std::size_t n = v_.size();
  beside_.resize(n);
  Vector2d lo = v_.front(), hi = v_.front();
  for (std::size_t k = 0; k < n; ++k) {
    const Vector2d e = v_[(k + 1) % n] - v_[k];
    beside_[k] = std::abs(e.y()) > std::abs(e.x());
    lo = lo.cwiseMin(v_[k]), hi = hi.cwiseMax(v_[k]);
  }
  // Cells of about 2 m, at most 256 a side; a margin of cells all round for paths that leave.
  const Vector2d size = hi - lo;
  cell_m_ = std::max({2.0, size.x() / 256.0, size.y() / 256.0});
  const double pad = 8 * cell_m_;
  lo_ = lo - Vector2d(pad, pad);
  nx_ = static_cast<int>(std::ceil((size.x() + 2 * pad) / cell_m_)) + 1;
  ny_ = static_cast<int>(std::ceil((size.y() + 2 * pad) / cell_m_)) + 1;
  cells_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), {});
  for (std::size_t k = 0; k < n; ++k) {
    const Vector2d a = v_[k], b = v_[(k + 1) % n];
    // Every cell the edge's bounding box touches (edges are short against the field).
    const int i0 = std::clamp(static_cast<int>((std::min(a.x(), b.x()) - lo_.x()) / cell_m_), 0, nx_ - 1);
    const int i1 = std::clamp(static_cast<int>((std::max(a.x(), b.x()) - lo_.x()) / cell_m_), 0, nx_ - 1);
    const int j0 = std::clamp(static_cast<int>((std::min(a.y(), b.y()) - lo_.y()) / cell_m_), 0, ny_ - 1);
    const int j1 = std::clamp(static_cast<int>((std::max(a.y(), b.y()) - lo_.y()) / cell_m_), 0, ny_ - 1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) cells_[static_cast<std::size_t>(j) * nx_ + i].push_back(k);
  }
  // Whether each cell's centre is inside (for cells without edges).
  inside_ = centres_inside(v_, lo_, cell_m_, nx_, ny_);
  build_fine_grid();
  for (std::size_t k = 0; k < n; ++k) {
    if (cross(v_[k] - v_[(k + n - 1) % n], v_[(k + 1) % n] - v_[k]) >= 0) continue;  // convex
    if (reflex_cells_.empty()) reflex_cells_.assign(cells_.size(), {});
    const int i = std::clamp(static_cast<int>((v_[k].x() - lo_.x()) / cell_m_), 0, nx_ - 1);
    const int j = std::clamp(static_cast<int>((v_[k].y() - lo_.y()) / cell_m_), 0, ny_ - 1);
    reflex_cells_[static_cast<std::size_t>(j) * nx_ + i].push_back(k);
  }
}

void PolygonBunds::build_fine_grid() {
  const std::size_t n = v_.size();
  fine_m_ = cell_m_ / 4;
  fx_ = 4 * nx_, fy_ = 4 * ny_;
  const std::size_t cells = static_cast<std::size_t>(fx_) * static_cast<std::size_t>(fy_);
  // Cells an edge may pass through: those whose centre lies within half a diagonal of it.
  constexpr unsigned char kFar = 255;
  fine_rings_.assign(cells, kFar);
  const double reach = fine_m_ * 0.7072;
  for (std::size_t k = 0; k < n; ++k) {
    const Vector2d a = v_[k], b = v_[(k + 1) % n];
    const int i0 = std::clamp(static_cast<int>(std::floor((std::min(a.x(), b.x()) - reach - lo_.x()) / fine_m_)), 0, fx_ - 1);
    const int i1 = std::clamp(static_cast<int>(std::floor((std::max(a.x(), b.x()) + reach - lo_.x()) / fine_m_)), 0, fx_ - 1);
    const int j0 = std::clamp(static_cast<int>(std::floor((std::min(a.y(), b.y()) - reach - lo_.y()) / fine_m_)), 0, fy_ - 1);
    const int j1 = std::clamp(static_cast<int>(std::floor((std::max(a.y(), b.y()) + reach - lo_.y()) / fine_m_)), 0, fy_ - 1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const Vector2d c = lo_ + Vector2d((i + 0.5) * fine_m_, (j + 0.5) * fine_m_);
        if (segment_distance(c, a, b, nullptr) <= reach) fine_rings_[static_cast<std::size_t>(j) * fx_ + i] = 0;
      }
  }
  // Chebyshev distance in cells to the nearest such cell: two passes of the chamfer.
  auto at = [&](int i, int j) -> unsigned char& { return fine_rings_[static_cast<std::size_t>(j) * fx_ + i]; };
  auto relax = [](unsigned char& to, unsigned char from) { to = std::min<int>(to, std::min<int>(from + 1, kFar)); };
  for (int j = 0; j < fy_; ++j)
    for (int i = 0; i < fx_; ++i) {
      unsigned char& c = at(i, j);
      if (i > 0) relax(c, at(i - 1, j));
      if (j > 0) {
        relax(c, at(i, j - 1));
        if (i > 0) relax(c, at(i - 1, j - 1));
        if (i + 1 < fx_) relax(c, at(i + 1, j - 1));
      }
    }
  for (int j = fy_ - 1; j >= 0; --j)
    for (int i = fx_ - 1; i >= 0; --i) {
      unsigned char& c = at(i, j);
      if (i + 1 < fx_) relax(c, at(i + 1, j));
      if (j + 1 < fy_) {
        relax(c, at(i, j + 1));
        if (i + 1 < fx_) relax(c, at(i + 1, j + 1));
        if (i > 0) relax(c, at(i - 1, j + 1));
      }
    }
  fine_inside_ = centres_inside(v_, lo_, fine_m_, fx_, fy_);
}

void PolygonBunds::cells_near(const Vector2d& q, double r, std::vector<std::size_t>& edges) const {
  edges.clear();
  const int i0 = std::clamp(static_cast<int>(std::floor((q.x() - r - lo_.x()) / cell_m_)), 0, nx_ - 1);
  const int i1 = std::clamp(static_cast<int>(std::floor((q.x() + r - lo_.x()) / cell_m_)), 0, nx_ - 1);
  const int j0 = std::clamp(static_cast<int>(std::floor((q.y() - r - lo_.y()) / cell_m_)), 0, ny_ - 1);
  const int j1 = std::clamp(static_cast<int>(std::floor((q.y() + r - lo_.y()) / cell_m_)), 0, ny_ - 1);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const auto& c = cells_[static_cast<std::size_t>(j) * nx_ + i];
      edges.insert(edges.end(), c.begin(), c.end());
    }
}

double PolygonBunds::signed_distance(const Vector2d& q, bool* beside, double cap_m) const {
  // Far from every edge (most of the machine, most of the time): the fine grid says so, and the side.
  {
    const int i = static_cast<int>(std::floor((q.x() - lo_.x()) / fine_m_)), j = static_cast<int>(std::floor((q.y() - lo_.y()) / fine_m_));
    if (i >= 0 && j >= 0 && i < fx_ && j < fy_) {
      const std::size_t c = static_cast<std::size_t>(j) * fx_ + i;
      // No edge passes the cells fewer than `rings` away: between q and any edge lie rings − 1 whole cells.
      if ((fine_rings_[c] - 1) * fine_m_ > cap_m) return fine_inside_[c] ? cap_m : -cap_m;
    }
  }
  thread_local std::vector<std::size_t> near;
  const std::size_t n = v_.size();
  cells_near(q, cap_m, near);
  double best = std::numeric_limits<double>::infinity(), best_t = 0;
  std::size_t best_k = 0;
  for (const std::size_t k : near) {
    double t;
    const double d = segment_distance(q, v_[k], v_[(k + 1) % n], &t);
    if (d < best) best = d, best_k = k, best_t = t;
  }
  if (best > cap_m) {
    // No bund within the cap: which side q lies on is the side its cell's centre lies on, changed
    // by every edge between the two (they lie in the cell).
    const int i = static_cast<int>(std::floor((q.x() - lo_.x()) / cell_m_)), j = static_cast<int>(std::floor((q.y() - lo_.y()) / cell_m_));
    if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return -cap_m;
    const std::size_t c = static_cast<std::size_t>(j) * nx_ + i;
    const Vector2d centre = lo_ + Vector2d((i + 0.5) * cell_m_, (j + 0.5) * cell_m_);
    bool in = inside_[c] == 1;
    for (const std::size_t k : cells_[c]) {
      const Vector2d a = v_[k], b = v_[(k + 1) % n];
      const double d1 = cross(q - centre, a - centre), d2 = cross(q - centre, b - centre);
      const double d3 = cross(b - a, centre - a), d4 = cross(b - a, q - a);
      if ((d1 > 0) != (d2 > 0) && (d3 > 0) != (d4 > 0)) in = !in;
    }
    return in ? cap_m : -cap_m;
  }
  if (beside) *beside = beside_[best_k];
  // The side q lies on: of the nearest edge where the nearest point is inside it; at a vertex,
  // inside when left of both edges at a convex vertex, of either at a reflex one.
  const Vector2d a = v_[best_k], b = v_[(best_k + 1) % n];
  bool in;
  if (best_t > 1e-12 && best_t < 1 - 1e-12) {
    in = cross(b - a, q - a) > 0;
  } else {
    const std::size_t at = best_t <= 1e-12 ? best_k : (best_k + 1) % n;
    const Vector2d p0 = v_[(at + n - 1) % n], p1 = v_[at], p2 = v_[(at + 1) % n];
    const bool l0 = cross(p1 - p0, q - p0) > 0, l1 = cross(p2 - p1, q - p1) > 0;
    in = cross(p1 - p0, p2 - p1) >= 0 ? (l0 && l1) : (l0 || l1);
  }
  return in ? best : -best;
}

double PolygonBunds::to_bund(const Vector2d& p, const Vector2d& d) const {
  // Along the ray to where it meets the bund (the bund's point is any point of its line, and an
  // edge at an angle to the ray meets it elsewhere).
  Vector2d normal, point;
  if (!bund_ahead(p, d, &normal, &point)) return std::numeric_limits<double>::infinity();
  const double facing = d.dot(normal);
  return facing > 1e-15 ? std::max(0.0, (point - p).dot(normal) / facing) : 0.0;
}

bool PolygonBunds::bund_ahead(const Vector2d& p, const Vector2d& d, Vector2d* normal, Vector2d* point) const {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = v_.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vector2d a = v_[k], e = v_[(k + 1) % n] - a;
    const double den = cross(d, e);
    if (std::abs(den) < 1e-15) continue;
    const double t = cross(a - p, e) / den, s = cross(a - p, d) / den;
    if (t < -1e-12 || s < -1e-12 || s > 1 + 1e-12 || t >= best) continue;
    // The ray leaves the field through the edge (its outward normal ahead): at a reflex vertex it
    // only grazes the edge that faces back.
    if (d.x() * e.y() - d.y() * e.x() <= 0) continue;
    best = std::max(t, 0.0);
    *normal = Vector2d(e.y(), -e.x()).normalized();
    *point = a;
  }
  return std::isfinite(best);
}

double PolygonBunds::pose_over(const path::Pose& pose, const vehicle::Footprint& fp, double margin_m, bool* beside) const {
  ++tested;
  const Eigen::Rotation2Dd rot(pose.heading_rad);
  double worst = -std::numeric_limits<double>::infinity();
  const std::size_t n = v_.size();
  for (const auto& part : fp.parts) {
    Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
    thread_local std::vector<Vector2d> w;
    w.clear();
    for (const Vector2d& v : part) {
      const Vector2d q = pose.p + rot * v;
      w.push_back(q);
      lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
      bool b = false;
      const double over = margin_m - signed_distance(q, &b, margin_m + 1.0);
      if (over > worst) worst = over, *beside = b;
    }
    // A reflex corner of the field within the margin of the part (or inside it).
    if (reflex_cells_.empty() || w.size() < 3) continue;
    const int i0 = std::clamp(static_cast<int>(std::floor((lo.x() - margin_m - lo_.x()) / cell_m_)), 0, nx_ - 1);
    const int i1 = std::clamp(static_cast<int>(std::floor((hi.x() + margin_m - lo_.x()) / cell_m_)), 0, nx_ - 1);
    const int j0 = std::clamp(static_cast<int>(std::floor((lo.y() - margin_m - lo_.y()) / cell_m_)), 0, ny_ - 1);
    const int j1 = std::clamp(static_cast<int>(std::floor((hi.y() + margin_m - lo_.y()) / cell_m_)), 0, ny_ - 1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        for (const std::size_t k : reflex_cells_[static_cast<std::size_t>(j) * nx_ + i]) {
          const Vector2d c = v_[k];
          // Signed distance from the corner to the convex part: negative inside it.
          double out = -std::numeric_limits<double>::infinity(), near = std::numeric_limits<double>::infinity();
          for (std::size_t e = 0; e < w.size(); ++e) {
            const Vector2d a = w[e], b2 = w[(e + 1) % w.size()];
            out = std::max(out, cross(c - a, b2 - a) / (b2 - a).norm());  // > 0: outside this edge (CCW part)
            near = std::min(near, segment_distance(c, a, b2, nullptr));
          }
          const double dist = out > 0 ? near : -near;
          const double over = margin_m - dist;
          if (over > worst) {
            worst = over;
            const Vector2d e0 = v_[k] - v_[(k + n - 1) % n], e1 = v_[(k + 1) % n] - v_[k];
            *beside = std::abs(e0.y()) + std::abs(e1.y()) > std::abs(e0.x()) + std::abs(e1.x());
          }
        }
  }
  return worst;
}

template <class Note>
void PolygonBunds::straight_over(const path::Pose& a, const path::Pose& b, const vehicle::Footprint& fp, double margin_m,
                                 Note&& note) const {
  // Along a straight every part moves without turning: what it sweeps is the convex hull of the
  // part at the two ends. The machine keeps the margin iff every hull vertex does and no bund comes
  // within the margin of the hull (a reflex corner between the ends).
  const Eigen::Rotation2Dd rot(a.heading_rad);
  const std::size_t n = v_.size();
  thread_local std::vector<std::size_t> near;
  thread_local std::vector<Vector2d> hull;
  for (const auto& part : fp.parts) {
    bool beside = false;
    note(pose_over(a, vehicle::Footprint{{part}}, margin_m, &beside), beside);
    note(pose_over(b, vehicle::Footprint{{part}}, margin_m, &beside), beside);
    // The hull: the part's vertices at both ends, those that lie outermost on either side of the motion.
    const Vector2d d = b.p - a.p;
    if (d.norm() < 1e-9) continue;
    hull.clear();
    for (const Vector2d& v : part) hull.push_back(a.p + rot * v);
    for (const Vector2d& v : part) hull.push_back(b.p + rot * v);
    Vector2d lo = hull.front(), hi = hull.front();
    for (const auto& q : hull) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    const Vector2d mid = (lo + hi) / 2;
    cells_near(mid, (hi - lo).norm() / 2 + margin_m, near);
    std::sort(near.begin(), near.end());
    near.erase(std::unique(near.begin(), near.end()), near.end());
    // Each edge against the swept band: the distance from the edge to the segments that the part's
    // vertices and edges sweep is at least the distance to the swept polygon; it is found exactly
    // as the least distance from the edge's ends to the band's sides and from the band's sides to
    // the edge.
    const std::size_t m = part.size();
    for (const std::size_t k : near) {
      const Vector2d e0 = v_[k], e1 = v_[(k + 1) % n];
      double least = std::numeric_limits<double>::infinity();
      bool cut = false;
      for (std::size_t i = 0; i < m; ++i) {
        const Vector2d p0 = a.p + rot * part[i], p1 = b.p + rot * part[i];
        const Vector2d q0 = a.p + rot * part[(i + 1) % m];
        // The vertex's track, and the part's edge at the start (the one at the end is the same moved).
        for (const auto& [s0, s1] : {std::pair{p0, p1}, std::pair{p0, q0}, std::pair{Vector2d(p1), Vector2d(b.p + rot * part[(i + 1) % m])}}) {
          const double d1 = cross(s1 - s0, e0 - s0), d2 = cross(s1 - s0, e1 - s0);
          const double d3 = cross(e1 - e0, s0 - e0), d4 = cross(e1 - e0, s1 - e0);
          if (((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0))) cut = true;
          least = std::min({least, segment_distance(e0, s0, s1, nullptr), segment_distance(e1, s0, s1, nullptr),
                            segment_distance(s0, e0, e1, nullptr), segment_distance(s1, e0, e1, nullptr)});
        }
      }
      // A bund that crosses what the part sweeps: the part goes over it (by the margin at least).
      const double over = cut ? margin_m + std::max(least, 1e-6) : margin_m - least;
      if (over > -1.0) note(over, beside_[k]);
    }
  }
}

PolygonBunds::Over PolygonBunds::over(const path::Path& p, const vehicle::Footprint& fp, double body_m, double margin_m,
                                      double stop_above_m, double tol_m) const {
  tol_m = std::max(tol_m, 0.01);
  Over out;
  bool done = false;
  auto note = [&](double over, bool beside) {
    double& slot = beside ? out.beside_m : out.across_m;
    slot = std::max(slot, over);
    done = done || over > stop_above_m;
  };
  // Every pose a step apart; between two, no vertex moves further than the step times (1 + body /
  // radius) on an arc (the step on a straight): where a sample's overreach is within that of 0,
  // the step is sampled finer, to tol_m.
  auto visit = [&](const path::Segment& seg) {
    if (!seg.is_arc()) {
      straight_over(seg.start, seg.end(), fp, margin_m, note);
      return;
    }
    const double stretch = 1.0 + body_m * std::abs(seg.curvature_1_m);
    const double L = seg.length_m;
    const double step = std::max(0.05, std::min(0.5, 0.25 / stretch));
    const int n = std::max(1, static_cast<int>(std::ceil(L / step)));
    for (int i = 0; i <= n && !done; ++i) {
      const double s = L * i / n;
      bool b = false;
      const double o = pose_over(seg.at(s), fp, margin_m, &b);
      note(o, b);
      const double h = L / n;
      if (i < n && o > -h * stretch) {
        // This step could hold a deeper pose: sampled so finely that none lies tol_m beyond.
        const int m = std::min(64, static_cast<int>(std::ceil(h * stretch / tol_m)));
        for (int q = 1; q < m && !done; ++q) {
          const double o2 = pose_over(seg.at(s + q * h / m), fp, margin_m, &b);
          note(o2, b);
        }
      }
    }
  };
  if (p.segments().empty()) {
    bool b = false;
    note(pose_over(p.start(), fp, margin_m, &b), b);
  }
  for (const auto& seg : p.segments()) {
    if (done) break;
    visit(seg);
  }
  return out;
}

std::uint64_t poses_tested() { return tested; }

std::shared_ptr<const PolygonBunds> polygon_bunds(const std::vector<Vector2d>& vertices) {
  thread_local std::vector<Vector2d> key;
  thread_local std::shared_ptr<const PolygonBunds> last;
  if (!last || key != vertices) {
    key = vertices;
    last = std::make_shared<const PolygonBunds>(vertices);
  }
  return last;
}

}  // namespace tillsim::plan::detail
