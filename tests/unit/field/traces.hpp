#pragma once
// Boundaries as a GPS receiver traces them: exact pieces (straights and arcs) sampled every
// 0.3–3 m, each sample moved by up to ±5 cm in x and in y, from a seeded generator whose raw
// output alone is used (std::mt19937 is specified to the bit; the distributions are not), so
// every vertex count below is the same on any platform.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "tillsim/field/shape.hpp"

namespace tillsim::field::test {

using Eigen::Vector2d;

inline double uniform(std::mt19937& rng, double lo, double hi) { return lo + (hi - lo) * (static_cast<double>(rng()) / 4294967296.0); }

inline double rad(double deg) { return deg * std::numbers::pi / 180.0; }

/// A closed path by a turtle: straights, arcs and sharp turns from (x0, y0) heading heading_deg.
class Turtle {
 public:
  Turtle(double x0, double y0, double heading_deg) : at_(x0, y0), heading_(rad(heading_deg)) {}
  /// A straight of `length_m`.
  Turtle& straight(double length_m) {
    pieces_.push_back({at_, heading_, length_m, 0.0});
    at_ += length_m * dir();
    return *this;
  }
  /// An arc of `radius_m` turning `turn_deg` (> 0 left).
  Turtle& arc(double radius_m, double turn_deg) {
    const double t = rad(turn_deg);
    pieces_.push_back({at_, heading_, radius_m * std::abs(t), t / (radius_m * std::abs(t))});
    const Vector2d centre = at_ + (t > 0 ? 1.0 : -1.0) * radius_m * Vector2d(-dir().y(), dir().x());
    heading_ += t;
    at_ = centre - (t > 0 ? 1.0 : -1.0) * radius_m * Vector2d(-dir().y(), dir().x());
    return *this;
  }
  /// A sharp turn of `turn_deg` (> 0 left) on the spot.
  Turtle& turn(double turn_deg) {
    heading_ += rad(turn_deg);
    return *this;
  }
  [[nodiscard]] const Vector2d& at() const { return at_; }
  [[nodiscard]] double heading_deg() const { return heading_ * 180.0 / std::numbers::pi; }

  /// Every piece sampled from its start every `lo_m`…`hi_m` (uniform), each sample moved by up to
  /// ±noise_m in x and y. A piece's start is always a sample: a sharp corner is a vertex.
  [[nodiscard]] Polygon trace(std::mt19937& rng, double lo_m, double hi_m, double noise_m) const {
    Polygon out;
    for (const Piece& p : pieces_) {
      for (double s = 0; s < p.length_m - 1e-9; s += uniform(rng, lo_m, hi_m)) {
        const Vector2d q = p.point(s);
        const double dx = uniform(rng, -noise_m, noise_m), dy = uniform(rng, -noise_m, noise_m);
        out.push_back(q + Vector2d(dx, dy));
      }
    }
    return out;
  }

 private:
  struct Piece {
    Vector2d from;
    double heading = 0, length_m = 0, curvature = 0;  // 1/m, > 0 left
    [[nodiscard]] Vector2d point(double s) const {
      if (curvature == 0) return from + s * Vector2d(std::cos(heading), std::sin(heading));
      const double r = 1.0 / curvature;  // signed
      const Vector2d centre = from + r * Vector2d(-std::sin(heading), std::cos(heading));
      const double a = heading + s * curvature;
      return centre + r * Vector2d(std::sin(a), -std::cos(a));
    }
  };
  [[nodiscard]] Vector2d dir() const { return {std::cos(heading_), std::sin(heading_)}; }
  Vector2d at_;
  double heading_;
  std::vector<Piece> pieces_;
};

/// The polygon's vertices, each edge given `counts[k]` vertices (its first one the corner) at
/// spacings drawn from weights 1…10 scaled to the edge, each vertex moved by up to ±noise_m.
inline Polygon densified(const Polygon& corners, const std::vector<int>& counts, std::mt19937& rng, double noise_m) {
  Polygon out;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const Vector2d a = corners[k], b = corners[(k + 1) % corners.size()];
    std::vector<double> w(static_cast<std::size_t>(counts[k]));
    double total = 0;
    for (auto& x : w) total += x = uniform(rng, 1.0, 10.0);
    double t = 0;
    for (const double x : w) {
      out.push_back(a + (t / total) * (b - a) + Vector2d(uniform(rng, -noise_m, noise_m), uniform(rng, -noise_m, noise_m)));
      t += x;
    }
  }
  return out;
}

}  // namespace tillsim::field::test
