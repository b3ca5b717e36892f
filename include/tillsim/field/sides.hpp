#pragma once
/// A boundary traced by GPS (hundreds of vertices 0.3–3 m apart, each off by a few centimetres)
/// made into what a planner drives along: an inside-only simplification, and the boundary cut into
/// its corners (where it turns within the tractor's turning diameter) and the sides between them.
/// Metres, radians; polygons as field::Polygon (not closed, the last vertex not repeated).

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "tillsim/field/polyline.hpp"
#include "tillsim/field/shape.hpp"

namespace tillsim::field {

// ---------------------------------------------------------------------------------------------
// Simplification

struct Simplified {
  Polygon polygon;  ///< the simplified polygon: in the given orientation, its vertices given ones
  /// kept[i] is the given vertex that polygon[i] is, ascending from the given vertex 0 on: the
  /// simplified edge i stands for the given edges kept[i] … kept[i + 1] − 1.
  std::vector<std::size_t> kept;
  std::size_t vertices_removed = 0;  ///< given vertices less kept ones
  double area_removed_m2 = 0.0;      ///< the given area less the simplified one, ≥ 0
};

/// The polygon simplified within tol_m, never outside it. Douglas–Peucker from its lowest vertex
/// and the vertex furthest from that, but a chain of vertices is replaced by the chord between its
/// ends only where every vertex of it lies within tol_m of the chord and outside it (to within a
/// nanometre: a straight run in floating point is not exactly straight), and no other vertex of
/// the polygon lies in the pocket between chain and chord; else it is split at its vertex furthest
/// from the chord, or furthest inside it. So every chord lies inside the polygon, every point of
/// the result is inside or on it, and the result is one simple polygon (GEOS checks it). A
/// straight run loses the vertices on it; a noisy one keeps the vertices of its inner edge (on
/// ±5 cm of noise at 0.15 m, a 100 m square of 244 vertices keeps 30 and loses 16.6 m²).
/// Unchanged: tol_m ≤ 0 or not finite, a triangle, a polygon GEOS finds invalid, and where GEOS
/// finds the result invalid at tol_m, tol_m / 2, tol_m / 4 and tol_m / 8.
/// (A GEOSTopologyPreserveSimplify result clipped to the polygon would not do: a noisy trace dips
/// inside every chord, and the clip gives nearly every vertex back: 219 of that square's 244.)
[[nodiscard]] Simplified simplify(const Polygon& polygon, double tol_m);

// ---------------------------------------------------------------------------------------------
// Corners and sides

/// The default of outline()'s corner_deg.
inline constexpr double kCornerDeg = 30.0;
/// A side runs on into a corner's bend while the boundary stays within this of the side's line:
/// ±5 cm of GPS noise plus the error of the line fitted over the side's end.
inline constexpr double kBendToleranceM = 0.15;

/// Where the boundary turns by at least corner_deg within window_m.
struct Corner {
  /// The bend: the vertices first_vertex … last_vertex counter-clockwise (last_vertex < first_vertex
  /// where it runs over vertex 0; equal for a corner at one vertex). They belong to the corner.
  std::size_t first_vertex = 0, last_vertex = 0;
  std::size_t edges = 0;  ///< the bend's edges, first_vertex's on (0 at one vertex; all for a whole ring)
  double length_m = 0.0;  ///< the bend's length along the boundary
  /// The corner's turn: from the end direction of the side before to the start direction of the
  /// side after; > 0 left (convex), < 0 right (reflex); π/2 for a square's corner.
  double turn_rad = 0.0;
  /// Where the two sides' tangent lines meet; where they are near parallel (within 10°) or meet
  /// further from the bend than window_m plus the bend's length, the bend's middle vertex (by arc
  /// length) instead, and apex_meets is false.
  Eigen::Vector2d apex{0.0, 0.0};
  bool apex_meets = false;
  double peak_turn_rad = 0.0;  ///< the largest windowed turn of the corner's run (signed)
};

/// The boundary between two corners.
struct Side {
  /// The side's vertices, from the last vertex of the corner before's bend to the first of the
  /// corner after's (those two are the corners'; the ones between are the side's). Closed (last
  /// point the first, vertex 0) when the boundary has no corner.
  Polyline points;
  /// The given edges it spans: first_edge … first_edge + edges − 1, modulo the vertex count.
  std::size_t first_edge = 0, edges = 0;
  double length_m = 0.0;  ///< along its points
  /// Its direction at its start and at its end: the least-squares line (fit_line) over the
  /// window_m / 2 at that end of the stretch between the two corners' runs (all of it when
  /// shorter; a closed side: after and before vertex 0), and the side's end vertex projected on
  /// it; dir counter-clockwise along the boundary.
  Tangent start, end;
  /// How much it bends: the largest turn (signed, as Corner::turn_rad) within window_m along it
  /// (within its whole length when shorter), measured as the windowed turn of outline().
  double turn_rad = 0.0;
  bool closed = false;  ///< the whole boundary, which has no corner
};

/// The boundary as corners and sides, counter-clockwise. Side i runs from corner i to corner
/// i + 1 (the last to corner 0); corner 0 is the one whose bend starts first from vertex 0. The
/// corners' bends and the sides' own vertices partition the vertices; the corners' and sides'
/// edges partition the edges.
struct Outline {
  std::vector<Corner> corners;
  std::vector<Side> sides;
};

/// The corners and sides of a simple counter-clockwise polygon (field::Boundary's vertices are;
/// a clockwise one is refused, std::invalid_argument, as are fewer than 3 vertices, points or
/// arguments not finite, window_m ≤ 0 and corner_deg outside (0°, 180°]).
///
/// window_m is the tractor's turning diameter 2r: a turn spread over less than it is one corner.
/// The rule, exactly:
/// - The windowed turn at a point of the boundary is how far its direction turns across the
///   window window_m long centred there: the mean direction over the window's last third less
///   that over its first third (the edges' directions, unwrapped, weighted by length: ±5 cm of
///   noise moves it by a few degrees, where it moves one 0.3 m edge's direction by 20°). A sharp
///   turn counts in full within the window's middle third and fades out over the outer thirds; a
///   steady curve of radius R shows (2/3)·window_m / R (a 50 m circle: 6.9° at 9 m). It is taken
///   at every vertex and, along an edge longer than window_m / 6, at points that far apart (at
///   most a million of them: further apart on a boundary over 6 · 10⁶ windows long).
/// - A corner is a maximal run of those points whose windowed turns, all of one sign, are at least
///   corner_deg / 2, at least one of which reaches corner_deg, and which holds a vertex (the
///   hysteresis keeps noise at the threshold from splitting a bend, and two corners closer than
///   about window_m are one); its run is the vertices among them.
/// - Between two corners the side's line is fitted over window_m / 2 of its end outside the
///   corners' runs, and the side runs on, vertex by vertex, into the next corner's run while the
///   boundary stays within kBendToleranceM of that line; so does the next side, backwards. What
///   lies between is the bend (one vertex for a sharp corner); where the two overlap, the bend is
///   the vertex of the overlap nearest the lines' meeting point.
/// - No corner: one closed side from vertex 0. A boundary turning at least corner_deg / 2 in every
///   window, in one direction, with a vertex reaching corner_deg (a field smaller than the window):
///   one corner, its bend the whole ring (turn 2π), and no side.
[[nodiscard]] Outline outline(const Polygon& ccw, double window_m, double corner_deg = kCornerDeg);

/// The direction of a boundary's longest side, degrees in [0, 180): of its sides (outline of the
/// polygon simplified within simplify_m, window_m and corner_deg as outline's), the longest, its
/// direction fitted over its whole length (a side of one edge: that edge's, exactly, as
/// longest_edge_angle_deg gives it). A polygon with no corner: its longest edge. A GPS trace's
/// longest edge is any one of its noisy pieces; its longest side is the field's.
[[nodiscard]] double longest_side_angle_deg(const Polygon& vertices, double window_m, double corner_deg, double simplify_m);

}  // namespace tillsim::field
