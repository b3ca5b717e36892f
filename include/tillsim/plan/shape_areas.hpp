#pragma once
/// How a field that is not a rectangle is cut for planning, in its frame (passes along y): the
/// boundary as given, the simplified one the plan is laid out on (never outside the given one), its
/// corners and sides, the inner area of the passes and the headland bands at their ends. The
/// region planner reads it; a plan keeps its inner area for the map.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "tillsim/field/field.hpp"
#include "tillsim/field/region.hpp"
#include "tillsim/field/sides.hpp"
#include "tillsim/plan/method.hpp"

namespace tillsim::plan {

/// A headland band along a side the passes end on: every side but those that run along the
/// passes (whose points lie within half the implement's width across them).
struct EndBand {
  std::size_t side = 0;  ///< in outline.sides
  field::Region area;    ///< field.headland_m wide inward from its line and that far ahead of every pass ending on it, less the bands before it
  field::Polyline line;  ///< what it lies along: the side, on round the bends of the corners at its ends
};

struct ShapeAreas {
  field::Boundary boundary;  ///< the field's boundary as given, counter-clockwise (field::boundary)
  field::Polygon planned;    ///< simplified within field.simplify_m, inside `boundary`, counter-clockwise
  std::size_t vertices_removed = 0;
  double area_removed_m2 = 0.0;
  field::Outline outline;  ///< the corners and sides of `planned` (window: the turning diameter)
  field::Region field;     ///< `planned` as a region
  field::Region inner;     ///< where the inner passes run
  /// The headland methods' bands at the passes' ends; empty for the ring methods, whose headland
  /// is the field less the inner area (field.headland_m all round).
  std::vector<EndBand> bands;
};

/// The areas of a polygon field (field::is_polygon) for a method whose inner block lies `inner`,
/// a tractor of turning radius `radius_m` (its diameter is the corner window) and an implement
/// `width_m` wide.
[[nodiscard]] ShapeAreas shape_areas(const field::FieldDef& f, InnerBlock inner, double radius_m, double width_m);

}  // namespace tillsim::plan
