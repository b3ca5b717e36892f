#include "polygon_bunds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "tillsim/field/shape.hpp"

namespace tillsim::plan::detail {

using Eigen::Vector2d;

namespace {

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// The distance from q to segment a-b, and where along it (0…1) the nearest point lies.
double segment_distance(const Vector2d& q, const Vector2d& a, const Vector2d& b, double* t_out) {
  const Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  if (t_out) *t_out = t;
  return (q - (a + t * ab)).norm();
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
  // Whether each cell without edges is inside: along each row of cells, the crossings of the row's
  // centre line to the left of each cell's centre.
  inside_.assign(cells_.size(), -1);
  std::vector<double> xs;
  for (int j = 0; j < ny_; ++j) {
    const double y = lo_.y() + (j + 0.5) * cell_m_;
    xs.clear();
    for (std::size_t k = 0; k < n; ++k) {
      const Vector2d a = v_[k], b = v_[(k + 1) % n];
      if ((a.y() > y) != (b.y() > y)) xs.push_back(a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x()));
    }
    std::sort(xs.begin(), xs.end());
    for (int i = 0; i < nx_; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * nx_ + i;
      if (!cells_[c].empty()) continue;
      const double x = lo_.x() + (i + 0.5) * cell_m_;
      const auto left = std::lower_bound(xs.begin(), xs.end(), x) - xs.begin();
      inside_[c] = static_cast<signed char>(left % 2);
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (cross(v_[k] - v_[(k + n - 1) % n], v_[(k + 1) % n] - v_[k]) >= 0) continue;  // convex
    if (reflex_cells_.empty()) reflex_cells_.assign(cells_.size(), {});
    const int i = std::clamp(static_cast<int>((v_[k].x() - lo_.x()) / cell_m_), 0, nx_ - 1);
    const int j = std::clamp(static_cast<int>((v_[k].y() - lo_.y()) / cell_m_), 0, ny_ - 1);
    reflex_cells_[static_cast<std::size_t>(j) * nx_ + i].push_back(k);
  }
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

bool PolygonBunds::inside_by_ray(const Vector2d& q) const {
  bool in = false;
  const std::size_t n = v_.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vector2d a = v_[k], b = v_[(k + 1) % n];
    if ((a.y() > q.y()) != (b.y() > q.y()) && q.x() < a.x() + (q.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x())) in = !in;
  }
  return in;
}

double PolygonBunds::signed_distance(const Vector2d& q, bool* beside) const {
  thread_local std::vector<std::size_t> near;
  const std::size_t n = v_.size();
  // Search rings of cells outward until an edge is found within the searched radius.
  for (double r = cell_m_;; r *= 2) {
    cells_near(q, r, near);
    double best = std::numeric_limits<double>::infinity(), best_t = 0;
    std::size_t best_k = 0;
    for (const std::size_t k : near) {
      double t;
      const double d = segment_distance(q, v_[k], v_[(k + 1) % n], &t);
      if (d < best) best = d, best_k = k, best_t = t;
    }
    const bool covered = r >= std::max(nx_, ny_) * cell_m_;
    if (best <= r || covered) {
      if (!std::isfinite(best)) {  // no edge anywhere near: a cell of its own says
        const int i = static_cast<int>((q.x() - lo_.x()) / cell_m_), j = static_cast<int>((q.y() - lo_.y()) / cell_m_);
        const bool in = i >= 0 && j >= 0 && i < nx_ && j < ny_ ? inside_[static_cast<std::size_t>(j) * nx_ + i] == 1 : false;
        return in ? r : -r;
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
  }
}

double PolygonBunds::to_bund(const Vector2d& p, const Vector2d& d) const {
  Vector2d normal, point;
  if (!bund_ahead(p, d, &normal, &point)) return std::numeric_limits<double>::infinity();
  return (point - p).dot(d);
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
    best = std::max(t, 0.0);
    *normal = Vector2d(e.y(), -e.x()).normalized();
    *point = a;
  }
  return std::isfinite(best);
}

double PolygonBunds::pose_over(const path::Pose& pose, const vehicle::Footprint& fp, double margin_m, bool* beside) const {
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
      const double over = margin_m - signed_distance(q, &b);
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

PolygonBunds::Over PolygonBunds::over(const path::Path& p, const vehicle::Footprint& fp, double body_m, double margin_m,
                                      double tol_m) const {
  Over out;
  auto note = [&](double over, bool beside) {
    double& slot = beside ? out.beside_m : out.across_m;
    slot = std::max(slot, over);
  };
  // Every pose a step apart; between two, no vertex moves further than the step times (1 + body /
  // radius) on an arc (the step on a straight): where a sample's overreach is within that of 0,
  // the step is sampled finer, to tol_m.
  auto visit = [&](const path::Segment& seg) {
    const double k = std::abs(seg.curvature_1_m);
    const double stretch = 1.0 + body_m * k;
    const double L = seg.length_m;
    const double step = std::max(0.05, std::min(0.5, 0.25 / stretch));
    const int n = std::max(1, static_cast<int>(std::ceil(L / step)));
    for (int i = 0; i <= n; ++i) {
      const double s = L * i / n;
      bool b = false;
      const double o = pose_over(seg.at(s), fp, margin_m, &b);
      note(o, b);
      const double h = L / n;
      if (i < n && o > -h * stretch) {
        // This step could hold a deeper pose: sampled so finely that none lies tol_m beyond.
        const int m = std::min(512, static_cast<int>(std::ceil(h * stretch / tol_m)));
        for (int q = 1; q < m; ++q) {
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
  for (const auto& seg : p.segments()) visit(seg);
  return out;
}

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
