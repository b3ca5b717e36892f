#pragma once
/// Paths of arcs and straights in the field frame, with the driving direction of every segment.
/// A segment has constant curvature dheading/ds (0 for a straight); its pose at arc length s is
/// closed form, so there is no integration anywhere.

#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace tillsim::path {

/// Position (m) and heading (rad, 0 = +x, counter-clockwise) of the vehicle's reference point.
struct Pose {
  Eigen::Vector2d p{0.0, 0.0};
  double heading_rad = 0.0;
};

/// Driving direction of a segment.
enum class Drive { forward = 1, reverse = -1 };

/// One primitive: length ≥ 0 along the path, constant heading change per metre.
struct Segment {
  Pose start;
  double length_m = 0.0;
  double curvature_1_m = 0.0;  ///< dheading/ds: + turns the heading counter-clockwise
  Drive drive = Drive::forward;
  bool working = false;        ///< implement lowered and working

  /// The pose after s metres (0 ≤ s ≤ length_m).
  [[nodiscard]] Pose at(double s_m) const;
  [[nodiscard]] Pose end() const { return at(length_m); }
  [[nodiscard]] bool is_arc() const { return curvature_1_m != 0.0; }
};

/// A sequence of segments, each starting where the previous ended.
class Path {
 public:
  Path() = default;
  explicit Path(Pose start) : end_(start) {}

  /// Appends a straight of `length_m`.
  Path& straight(double length_m, Drive drive = Drive::forward, bool working = false);
  /// Appends an arc of `radius_m` that turns the heading by `turn_rad` (+ counter-clockwise).
  Path& arc(double radius_m, double turn_rad, Drive drive = Drive::forward, bool working = false);
  /// Appends every segment of `other` (which must start at this path's end).
  Path& append(const Path& other);

  [[nodiscard]] const std::vector<Segment>& segments() const { return segments_; }
  [[nodiscard]] Pose start() const { return segments_.empty() ? end_ : segments_.front().start; }
  [[nodiscard]] Pose end() const { return end_; }
  [[nodiscard]] double length_m() const;
  [[nodiscard]] double forward_m() const;
  [[nodiscard]] double reverse_m() const;
  /// Changes of driving direction between consecutive segments of non-zero length.
  [[nodiscard]] int cusps() const;
  /// The pose after s metres along the whole path.
  [[nodiscard]] Pose at(double s_m) const;

 private:
  std::vector<Segment> segments_;
  Pose end_;
};

/// A path's lengths by what the vehicle does on them (m), and its cusps.
struct Breakdown {
  double working_straight_m = 0.0;
  double working_arc_m = 0.0;
  double forward_straight_m = 0.0;  ///< implement lifted
  double forward_arc_m = 0.0;       ///< implement lifted
  double reverse_straight_m = 0.0;
  double reverse_arc_m = 0.0;
  int cusps = 0;
  [[nodiscard]] double reverse_m() const { return reverse_straight_m + reverse_arc_m; }
};
[[nodiscard]] Breakdown breakdown(const Path& p);

/// The segments of `p` driven again from `start`, each turning the other way when `mirrored`: the
/// path moved rigidly to `start`, or its mirror image.
[[nodiscard]] Path replayed(const Path& p, const Pose& start, bool mirrored = false);

/// `p` driven back over itself from its end to its start, each segment the other way (forward
/// becomes reverse), the implement lifted: how a tractor backs along a run it is about to plow.
[[nodiscard]] Path retraced(const Path& p);

/// Heading difference a − b wrapped to (−π, π]. Inline, and without fmod for a difference within
/// one turn (where fmod returns it unchanged): the planner compares headings at every operation.
[[nodiscard]] inline double angle_diff(double a_rad, double b_rad) {
  constexpr double kTurn = 2 * std::numbers::pi;
  double d = a_rad - b_rad;
  if (!(std::abs(d) < kTurn)) d = std::fmod(d, kTurn);
  if (d <= -std::numbers::pi) d += kTurn;
  if (d > std::numbers::pi) d -= kTurn;
  return d;
}

/// The shortest forward path of curvature ≤ 1/r between two poses (Dubins: one of LSL, RSR, LSR,
/// RSL, RLR, LRL), plow lifted. Used for transfers between operations.
[[nodiscard]] Path dubins(const Pose& from, const Pose& to, double radius_m);

/// A sideways shift to a pose with the same heading, `to` beside `from` (no offset along the
/// heading) and at most 4r away: two reverse arcs of opposite curvature, then forward back to the
/// line; empty when the poses are not so placed. This is how a tractor moves from one reverse run
/// to the next; a forward-only path would loop.
[[nodiscard]] std::optional<Path> sideways_shift(const Pose& from, const Pose& to, double radius_m);

/// The same shift to a pose with the same heading that lies beside `from` and anywhere along it:
/// the two arcs (reverse, or forward where `drive` says), then straight along the heading (forward
/// or back) to `to`. Headings that differ by at most 0.15 rad (lines of a traced boundary, its
/// noise, a bend between them) are taken as the same, the second arc turning the difference more.
/// Empty unless `to` lies within 4r beside (and not on the line of) `from`.
[[nodiscard]] std::optional<Path> shift(const Pose& from, const Pose& to, double radius_m, Drive drive = Drive::reverse);

/// A 90° change of heading as a driver makes it beside a bund: on (or back) along the heading to
/// where a quarter arc of r lands on `to`'s line, the arc, then along that line (reversing where
/// `to` lies behind) to `to`. Empty unless the headings differ by ±90°.
[[nodiscard]] std::optional<Path> quarter_turn(const Pose& from, const Pose& to, double radius_m);
/// The same manoeuvre for any change of heading but none and a half turn: on (or back) to where an
/// arc of r turning that way lands on `to`'s line, the arc, then along that line to `to`. Empty
/// when the headings are (within 1e-6 rad) the same or opposite.
[[nodiscard]] std::optional<Path> corner_turn(const Pose& from, const Pose& to, double radius_m);
/// A lane change to a pose with the same heading: forward on two opposite arcs, each turning at
/// most `max_angle_rad` (of radius r or more), onto `to`'s line, then straight along it to `to`.
/// A small angle keeps the machine's ends from swinging wider than the lane it moves into. Empty
/// unless the headings are the same.
[[nodiscard]] std::optional<Path> lane_change(const Pose& from, const Pose& to, double radius_m, double max_angle_rad);
/// The transfer between two poses: a sideways shift where one applies, else the Dubins path.
[[nodiscard]] Path transfer(const Pose& from, const Pose& to, double radius_m);

/// A path along the points of a line as a vehicle of turning radius `radius_m` follows it: the
/// straights between them, each bend rounded by an arc of that radius tangent to both (the arc
/// cuts the corner by radius·(1/cos(θ/2) − 1) for a bend of θ); where two bends lie too close
/// for their arcs, they are taken as one: at the meeting point of the straights before and after
/// where they bend the same way, at the middle between them where they bend opposite ways (a jog).
/// Driven `drive` from the first point to the last (heading along the first segment, or against
/// it in reverse), working or not. Empty for fewer than two distinct points.
[[nodiscard]] Path along(const std::vector<Eigen::Vector2d>& points, double radius_m, Drive drive = Drive::forward,
                         bool working = false);

}  // namespace tillsim::path
