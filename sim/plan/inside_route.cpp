#include "inside_route.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "tillsim/field/shape.hpp"

namespace tillsim::plan::detail {

using Eigen::Vector2d;

namespace {

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Whether segments p-q and a-b cross at a point inside both (not at an end of either).
bool crosses(const Vector2d& p, const Vector2d& q, const Vector2d& a, const Vector2d& b) {
  const double d1 = cross(q - p, a - p), d2 = cross(q - p, b - p), d3 = cross(b - a, p - a), d4 = cross(b - a, q - a);
  const double eps = 1e-9 * (1.0 + (q - p).norm() * (b - a).norm());
  return ((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) && ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps));
}

}  // namespace

InsideRouter::InsideRouter(std::vector<Vector2d> ring) : v_(std::move(ring)) {
  if (field::signed_area_m2(v_) < 0) std::reverse(v_.begin(), v_.end());
  const std::size_t n = v_.size();
  for (std::size_t k = 0; k < n; ++k)
    if (cross(v_[k] - v_[(k + n - 1) % n], v_[(k + 1) % n] - v_[k]) < 0) reflex_.push_back(k);
  seen_.assign(reflex_.size() * reflex_.size(), -1);
}

bool InsideRouter::contains(const Vector2d& q) const {
  bool in = false;
  const std::size_t n = v_.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vector2d a = v_[k], b = v_[(k + 1) % n];
    if ((a.y() > q.y()) != (b.y() > q.y()) && q.x() < a.x() + (q.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x())) in = !in;
  }
  return in;
}

bool InsideRouter::sees(const Vector2d& p, const Vector2d& q) const {
  const std::size_t n = v_.size();
  for (std::size_t k = 0; k < n; ++k)
    if (crosses(p, q, v_[k], v_[(k + 1) % n])) return false;
  // No edge crosses it: it lies inside or outside as a whole but where it runs through a vertex;
  // points along it decide.
  for (const double t : {0.5, 0.25, 0.75})
    if (!contains(p + t * (q - p))) {
      // On the boundary counts as inside (a way along an edge).
      const Vector2d m = p + t * (q - p);
      if ((nearest_on_boundary(m) - m).norm() > 1e-7) return false;
    }
  return true;
}

Vector2d InsideRouter::nearest_on_boundary(const Vector2d& q) const {
  const std::size_t n = v_.size();
  Vector2d best = v_.front();
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < n; ++k) {
    const Vector2d a = v_[k], ab = v_[(k + 1) % n] - a;
    const double t = ab.squaredNorm() > 0 ? std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    const Vector2d p = a + t * ab;
    if (const double e = (q - p).squaredNorm(); e < d) d = e, best = p;
  }
  return best;
}

std::vector<Vector2d> InsideRouter::way(const Vector2d& a, const Vector2d& b) const {
  // On the boundary counts as inside (an end brought onto it from outside).
  auto inside = [&](const Vector2d& q) { return contains(q) || (nearest_on_boundary(q) - q).norm() <= 1e-7; };
  if (!inside(a) || !inside(b)) return {};
  if (sees(a, b)) return {a, b};
  // Nodes: the reflex vertices, then a and b.
  const std::size_t m = reflex_.size(), na = m, nb = m + 1;
  auto point = [&](std::size_t i) { return i == na ? a : i == nb ? b : v_[reflex_[i]]; };
  auto visible = [&](std::size_t i, std::size_t j) {
    if (i < m && j < m) {
      signed char& s = seen_[i * m + j];
      if (s < 0) s = seen_[j * m + i] = static_cast<signed char>(sees(point(i), point(j)));
      return s == 1;
    }
    return sees(point(i), point(j));
  };
  std::vector<double> dist(m + 2, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> from(m + 2, m + 2);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[na] = 0, open.push({0.0, na});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    if (i == nb) break;
    for (std::size_t j = 0; j < m + 2; ++j) {
      if (j == i || j == na) continue;
      const double nd = d + (point(j) - point(i)).norm();
      if (nd >= dist[j] || !visible(i, j)) continue;
      dist[j] = nd, from[j] = i, open.push({nd, j});
    }
  }
  if (!std::isfinite(dist[nb])) return {};
  std::vector<Vector2d> out;
  for (std::size_t i = nb; i != na; i = from[i]) out.push_back(point(i));
  out.push_back(a);
  std::reverse(out.begin(), out.end());
  return out;
}

}  // namespace tillsim::plan::detail
