#pragma once
/// Areas of the field frame built from polygons — a boundary, its headland bands, the strips the
/// implement works — for clipping, offsetting and measuring them. GEOS does the geometry; this is
/// the interface the planners and maps see.

#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "tillsim/field/shape.hpp"

namespace tillsim::field {

/// A piece of a straight line inside a region, from `from` to `to` in the line's direction.
struct Segment {
  Eigen::Vector2d from{0, 0}, to{0, 0};
  [[nodiscard]] double length_m() const { return (to - from).norm(); }
};

/// Part of the plane: none, one polygon or several, possibly with holes. Cheap to copy (shared,
/// never changed in place).
class Region {
 public:
  Region();  ///< empty
  /// A simple polygon (either orientation).
  explicit Region(const Polygon& ring);
  /// The rectangle `width_m` wide centred on the segment a → b.
  [[nodiscard]] static Region strip(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width_m);
  /// The band `width_m` wide centred on the arc of `radius_m` about `centre` from angle `from_rad`
  /// through `turn_rad` (either sign); its curves as chords of at most 0.5°.
  [[nodiscard]] static Region arc_strip(const Eigen::Vector2d& centre, double radius_m, double from_rad, double turn_rad,
                                        double width_m);
  /// The union of many; with `grid_m` > 0, its vertices snapped to a grid of that size
  /// (snap-rounding, which cannot fail): GEOS 3.11's floating union of many strips that share
  /// edges at an angle has been seen to drop whole strips from its result.
  [[nodiscard]] static Region union_of(const std::vector<Region>& parts, double grid_m = 0.0);

  /// The region shrunk by d_m all round, corners kept sharp (mitred).
  [[nodiscard]] Region inset(double d_m) const;
  [[nodiscard]] Region minus(const Region& other) const;
  [[nodiscard]] Region intersection(const Region& other) const;
  [[nodiscard]] Region united(const Region& other) const;
  /// The region swept by moving it along the segment from −half to +half (the Minkowski sum with
  /// that segment); holes are not kept.
  [[nodiscard]] Region swept(const Eigen::Vector2d& half) const;

  [[nodiscard]] bool empty() const;
  [[nodiscard]] double area_m2() const;
  /// One of the polygons a region consists of: its outer ring, counter-clockwise, how many holes
  /// it has, and its area (holes left out).
  struct Piece {
    Polygon ring;
    int holes = 0;
    double area_m2 = 0.0;
  };
  [[nodiscard]] std::vector<Piece> polygons() const;
  /// The pieces of the segment a → b inside the region (its boundary included), in order from a.
  [[nodiscard]] std::vector<Segment> clip(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  /// The smallest x and y of the region and the largest; zeros when empty.
  [[nodiscard]] std::pair<Eigen::Vector2d, Eigen::Vector2d> bounds() const;

 private:
  struct Geometry;
  explicit Region(std::shared_ptr<const Geometry> g) : g_(std::move(g)) {}
  std::shared_ptr<const Geometry> g_;
};

}  // namespace tillsim::field
