#pragma once
/// A field given by its boundary polygon (`field.boundary_m`, or a GIS file read by
/// field/boundary_file.hpp): the checks a boundary must pass, and the field frame the planners
/// work in, turned so that the passes run along its y axis.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace tillsim::field {

/// A simple polygon, its vertices in order (either orientation), not closed (the last vertex is
/// not the first again), metres.
using Polygon = std::vector<Eigen::Vector2d>;

/// Limits checked before any work: a boundary's vertices, its extent (as field.length_m's) and its
/// smallest area. The polygon planner's work grows with the vertices (plan::estimated_plan_work):
/// at 10 000 a run of every method takes some tens of seconds, and a GPS trace of a field that
/// large is simplified without losing its shape.
inline constexpr std::size_t kMaxBoundaryVertices = 10000;
inline constexpr double kMaxBoundaryExtentM = 1e4;
inline constexpr double kMinBoundaryAreaM2 = 1.0;
/// A boundary whose vertices all lie within this of a rectangle's is that rectangle (a vertex on
/// an edge's line within it is no corner).
inline constexpr double kRectangleToleranceM = 1e-3;

/// A problem of a boundary, at the vertex to blame where there is one (its index as given).
struct BoundaryProblem {
  std::optional<std::size_t> vertex;
  std::string message;
};

/// Every problem of a boundary, checked by GEOS where geometry decides: too few or too many
/// vertices, a coordinate that is not finite, a vertex repeated, edges that cross or touch, an
/// area below kMinBoundaryAreaM2, an extent above kMaxBoundaryExtentM. Empty: a valid field.
[[nodiscard]] std::vector<BoundaryProblem> check_boundary(const Polygon& vertices);

/// The polygon's area by the shoelace formula, m²: positive when its vertices run counter-clockwise.
[[nodiscard]] double signed_area_m2(const Polygon& vertices);

/// The distance from q to the segment a-b, m.
[[nodiscard]] double point_segment(const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

/// The direction of the boundary's longest edge (the first of equal ones), degrees in [0, 180).
[[nodiscard]] double longest_edge_angle_deg(const Polygon& vertices);

/// Where the field frame lies in the boundary's coordinates. The frame's y axis runs along the
/// passes (the driving direction), its x axis across them, 90° clockwise of it, and its origin is
/// the lower-left corner of the boundary's bounding box in the frame: a rectangle given by
/// length_m and width_m and driven at 90° is its own frame.
struct Frame {
  double driving_angle_deg = 90.0;  ///< the passes' direction, counter-clockwise from +x, [0, 180)
  Eigen::Vector2d origin_m{0.0, 0.0};  ///< the frame's origin, in the boundary's coordinates
  /// With plan.driving_angle_deg: best, the directions the run tried to find this one; 0 when the
  /// angle was given or is the default.
  int angles_tried = 0;
  [[nodiscard]] Eigen::Vector2d along() const;   ///< the frame's y axis in the boundary's coordinates
  [[nodiscard]] Eigen::Vector2d across() const;  ///< its x axis
  [[nodiscard]] Eigen::Vector2d to_frame(const Eigen::Vector2d& p) const;
  [[nodiscard]] Eigen::Vector2d from_frame(const Eigen::Vector2d& q) const;
};

/// A boundary in the field frame of a driving direction.
struct FramedBoundary {
  Frame frame;
  Polygon vertices;  ///< in the frame, as given (order and orientation)
  double width_m = 0;   ///< the bounding box across the passes, to the nanometre
  double length_m = 0;  ///< and along them
  /// The boundary is the rectangle width_m × length_m of the frame (kRectangleToleranceM): its
  /// edges run along and across the passes.
  bool rectangle = false;
  /// For a rectangle, the names of its sides south (y = 0), east, north and west in the frame, each
  /// "edge K (D)": K the given edge that lies along it (the longest, where several do) and D the
  /// compass direction it faces, taking the boundary's +y as north.
  std::vector<std::string> side_names;
  /// Every edge's name, "edge K (D)", D the compass direction it faces (any shape).
  std::vector<std::string> edge_names;
};

/// The boundary in the frame of passes at `driving_angle_deg` (any real; taken modulo 180).
[[nodiscard]] FramedBoundary frame_boundary(const Polygon& vertices, double driving_angle_deg);

/// The eight-point compass direction (N, NE, E, …) of a direction given as a vector, +y north.
[[nodiscard]] const char* compass(const Eigen::Vector2d& direction);

}  // namespace tillsim::field
