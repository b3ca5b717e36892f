#include "tillsim/field/field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <fmt/format.h>

#include "ring_contains.hpp"

namespace tillsim::field {

namespace {
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

int strip_count(double extent_m, double strip_m, bool round_up) {
  const double ratio = extent_m / strip_m;
  // 1e-9 absorbs representation noise: 21/0.7 = 30.000000000000004 is 30 strips.
  const double n = round_up ? std::ceil(ratio - 1e-9) : std::floor(ratio + 0.5 + 1e-9);
  return std::max(1, static_cast<int>(n));
}

Boundary::Boundary(std::vector<Eigen::Vector2d> vertices, std::vector<std::string> edge_names)
    : vertices_(std::move(vertices)), names_(std::move(edge_names)) {
  const std::size_t n = vertices_.size();
  if (signed_area_m2(vertices_) < 0) {  // clockwise: turn it, keeping each edge's name with its edge
    std::reverse(vertices_.begin(), vertices_.end());
    std::rotate(vertices_.begin(), vertices_.end() - 1, vertices_.end());
    if (names_.size() == n) std::reverse(names_.begin(), names_.end());
  }
  if (names_.size() != n) {
    names_.clear();
    for (std::size_t k = 0; k < n; ++k) names_.push_back(fmt::format("edge {}", k));
  }
  reflex_.assign(n, false);
  for (std::size_t k = 0; k < n; ++k) {
    const auto& prev = vertices_[(k + n - 1) % n];
    const auto& next = vertices_[(k + 1) % n];
    reflex_[k] = cross(vertices_[k] - prev, next - vertices_[k]) < 0;
    convex_ = convex_ && !reflex_[k];
  }
}

bool Boundary::contains(const Eigen::Vector2d& p) const {
  return detail::ring_contains(vertices_.size(), [&](std::size_t k) -> const Eigen::Vector2d& { return vertices_[k]; }, p);
}

std::pair<double, std::size_t> Boundary::nearest_edge(const Eigen::Vector2d& p) const {
  std::pair<double, std::size_t> best{std::numeric_limits<double>::infinity(), 0};
  for (std::size_t k = 0; k < vertices_.size(); ++k)
    if (const double d = point_segment(p, vertices_[k], (*this)[k + 1]); d < best.first) best = {d, k};
  return best;
}

double Boundary::area_m2() const { return signed_area_m2(vertices_); }

Boundary boundary(const FieldDef& f) {
  if (is_polygon(f)) return Boundary(f.framed_m, f.edge_names);
  std::vector<std::string> names = f.side_names;
  if (names.size() != 4) names = {"south", "east", "north", "west"};
  return Boundary({{0.0, 0.0}, {f.width_m, 0.0}, {f.width_m, f.length_m}, {0.0, f.length_m}}, std::move(names));
}

Rect extent(const FieldDef& f) {
  if (!is_polygon(f)) return bounds(f);
  Rect r{f.framed_m[0].x(), f.framed_m[0].y(), f.framed_m[0].x(), f.framed_m[0].y()};
  for (const auto& p : f.framed_m) r.x0 = std::min(r.x0, p.x()), r.y0 = std::min(r.y0, p.y()), r.x1 = std::max(r.x1, p.x()), r.y1 = std::max(r.y1, p.y());
  return r;
}

double area_m2(const FieldDef& f) { return is_polygon(f) ? std::abs(signed_area_m2(f.framed_m)) : f.width_m * f.length_m; }

}  // namespace tillsim::field
