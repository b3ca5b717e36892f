#pragma once
/// How a field that is not a rectangle is cut for planning, in its frame (passes along y): its
/// sides, the inner area of the passes and the headland bands at their ends. The shape planner and
/// the field map both read it.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "tillsim/field/field.hpp"
#include "tillsim/field/region.hpp"
#include "tillsim/plan/method.hpp"

namespace tillsim::plan {

/// A run of the boundary's edges on one line (turning by less than 1e-6 rad), counter-clockwise.
struct Side {
  Eigen::Vector2d a{0, 0}, b{0, 0};      ///< from, to
  Eigen::Vector2d along{1, 0}, inward{0, 1};  ///< unit vectors: a → b, and into the field
  std::size_t first_edge = 0, edges = 1;  ///< of the boundary's (counter-clockwise) edges
  bool reflex_at_a = false, reflex_at_b = false;
};
[[nodiscard]] std::vector<Side> sides(const field::Boundary& b);

/// A headland band along a side the passes end on (within 45° of across them).
struct EndBand {
  std::size_t side = 0;  ///< in sides()
  field::Region area;
};

struct ShapeAreas {
  field::Boundary boundary;  ///< the field's boundary, counter-clockwise (field::boundary)
  std::vector<Side> sides;   ///< its sides
  field::Region field;  ///< the whole field
  field::Region inner;  ///< where the inner passes run
  /// The headland methods' bands at the passes' ends; empty for the ring methods, whose headland
  /// is the field less the inner area (field.headland_m all round).
  std::vector<EndBand> bands;
};
/// The areas of a polygon field (field::is_polygon) for a method whose inner block lies `inner`.
[[nodiscard]] ShapeAreas shape_areas(const field::FieldDef& f, InnerBlock inner);

}  // namespace tillsim::plan
