#pragma once
/// Where a boundary comes near itself: a slit, a thin notch or a thin spike, which no implement
/// wider than it can enter or work, and which no planner can lay laps or passes around.

#include <cstddef>
#include <optional>

#include <Eigen/Core>

#include "tillsim/field/shape.hpp"

namespace tillsim::field {

/// Two points of a boundary nearer each other than a width, though far apart along it.
struct NarrowPart {
  std::size_t edge_a = 0, edge_b = 0;  ///< the edges they lie on (edge k runs from vertex k to k + 1), edge_a < edge_b
  Eigen::Vector2d at_a{0, 0}, at_b{0, 0};
  /// The vertex each point is, where it is one (the end of its edge, or its start).
  std::optional<std::size_t> vertex_a, vertex_b;
  double gap_m = 0.0;    ///< their distance
  double along_m = 0.0;  ///< their distance along the boundary, the shorter way round
};

/// How far apart along the boundary, in widths, two points nearer each other than the width must
/// be for the boundary to be narrow there. Within one corner of angle θ two points nearer than w
/// are at most w / sin(θ/2) apart along it: 5.8·w at 20°, so every corner down to 11.5° passes
/// (a GPS trace's jitter makes its corners' sides a little longer than the straight lines), while
/// a slit, notch or spike narrower than w over more than 5 widths of its depth does not.
inline constexpr double kNarrowAlongWidths = 10.0;

/// The first place (in the order of the edges) where two points of the boundary lie nearer each
/// other than `width_m` but more than `along_m` apart along it; nothing when there is none.
/// Exact on the edges (no sampling); O(n + P/w) for n vertices and perimeter P, for shapes whose
/// edges do not crowd (a grid of cells a width or more across finds the pairs to compare).
[[nodiscard]] std::optional<NarrowPart> narrow_part(const Polygon& vertices, double width_m, double along_m);

/// The sharpest corner a boundary may have, convex (a spike) or reflex (a notch): where its sides
/// meet at less than this, every part of it nearer its tip than a width is narrower than one,
/// however short its sides (2·asin(1 / kNarrowAlongWidths), 11.5°, the corner narrow_part
/// finds once its sides are long enough), and laps a headland away from its sides meet far off.
inline constexpr double kMinCornerDeg = 11.478340954533572;

/// A vertex where the boundary's sides meet at the smallest angle, inside or outside (a spike's
/// tip or a notch's), when that is less than `min_deg`; nothing otherwise.
struct SharpCorner {
  std::size_t vertex = 0;
  double angle_deg = 0.0;  ///< between its two edges, on the side where it is smaller than 180°
  bool notch = false;      ///< the narrow side is outside the field (a notch or slit), not inside (a spike)
};
[[nodiscard]] std::optional<SharpCorner> sharpest_corner(const Polygon& vertices, double min_deg);

}  // namespace tillsim::field
