#pragma once
/// Polylines of the field frame (a side of a boundary, a lap that follows it): arc length, the
/// point and direction at an arc length, a direction fitted over a stretch (robust to the
/// centimetres of noise of a GPS trace), offsets and crossings. Metres and unit vectors; a
/// polyline runs from its first point to its last, and "left" is left of that direction.

#include <vector>

#include <Eigen/Core>

namespace tillsim::field {

/// Points in order, at least two for any length. Closed when its last point is its first.
using Polyline = std::vector<Eigen::Vector2d>;

/// A line through `point` in the unit direction `dir`.
struct Tangent {
  Eigen::Vector2d point{0.0, 0.0};
  Eigen::Vector2d dir{1.0, 0.0};
};

/// The polyline's length, m.
[[nodiscard]] double length_m(const Polyline& line);

/// The point at arc length `s_m` from the first point (clamped to [0, length]) and the direction
/// there: with fit_m ≤ 0 that of the segment s_m lies on (at a vertex the one after it, at the
/// end the last); with fit_m > 0 the direction fitted (fit_line) over the stretch fit_m long
/// centred on s_m, clipped to the polyline. A polyline of no length gives its first point and +x.
[[nodiscard]] Tangent point_at(const Polyline& line, double s_m, double fit_m = 0.0);

/// The part of the polyline between arc lengths from_m and to_m (clamped to it, from_m ≤ to_m),
/// its ends interpolated: a lap cut where it crosses its neighbours (intersections' s_a_m).
/// Empty when from_m > to_m; one point when they are equal.
[[nodiscard]] Polyline slice(const Polyline& line, double from_m, double to_m);

/// The arc length along the polyline of its point nearest q (the first, where several are).
[[nodiscard]] double nearest_s(const Polyline& line, const Eigen::Vector2d& q);

/// The least-squares line of the stretch of the polyline between arc lengths from_m and to_m
/// (clipped to it): the line through the stretch's centroid along its principal axis, the stretch
/// taken as a curve (each piece weighted by its length, so that uneven vertex spacing does not
/// tilt it), directed along the polyline. `point` is the centroid. A stretch of no length gives
/// the direction of the segment it lies on.
[[nodiscard]] Tangent fit_line(const Polyline& line, double from_m, double to_m);

/// The mitre limit of offset(): a mitre longer than this times |d_m| is cut square.
inline constexpr double kOffsetMitreLimit = 5.0;

/// The polyline moved |d_m| to its left (d_m > 0) or right (d_m < 0), by GEOS's offset curve:
/// mitred joins (kOffsetMitreLimit), and no loops where the polyline bends towards the side it is
/// moved to (there the offset is the part of the polyline's buffer boundary at distance |d_m|, so
/// the noise of a GPS trace leaves no swallowtails). Its direction is the polyline's. Then both
/// ends are extended straight on by extend_m (≥ 0) along the polyline's own end directions,
/// fitted (fit_line) over its first and last fit_m metres (fit_m ≤ 0: its end segments). A closed
/// polyline is moved as a ring and not extended. Empty when the polyline has no length or nothing
/// is left at that distance. Where the polyline turns back within 2|d_m| (a U narrower than the
/// offset) GEOS keeps only what lies at that distance, which may be little. d_m = 0: the polyline,
/// extended.
[[nodiscard]] Polyline offset(const Polyline& line, double d_m, double extend_m = 0.0, double fit_m = 0.0);

/// A point where two polylines meet, and its arc length along each, m.
struct Crossing {
  Eigen::Vector2d point{0.0, 0.0};
  double s_a_m = 0.0;
  double s_b_m = 0.0;
};

/// Every point where polyline a crosses or touches polyline b, ordered by s_a_m, then s_b_m (a
/// point met at a vertex, where two segments end, is listed once). Where segments of the two
/// overlap along one line, both ends of the overlap are listed.
[[nodiscard]] std::vector<Crossing> intersections(const Polyline& a, const Polyline& b);

}  // namespace tillsim::field
