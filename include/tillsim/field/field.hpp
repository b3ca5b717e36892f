#pragma once
/// The field: its definition (the rectangle L × W with headlands of width l at both ends, and a
/// ring of width l for the ring methods) and its geometry, a boundary polygon with named edges.
/// Field frame: origin at the lower-left corner, x across (0…W), y along the passes (0…L), metres.

#include <cstddef>
#include <initializer_list>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tillsim/field/shape.hpp"

namespace tillsim::field {

/// Scenario section `field`.
struct FieldDef {
  double length_m = 200.0;  ///< L, along the inner passes
  double width_m = 50.0;    ///< W, across the passes
  double headland_m = 7.0;  ///< l, headland width (both ends) and ring width
  /// The soil, for a rotary pass's soil outcomes (seed 002, soil::Soil): alluvial_paddy (SiC, the
  /// thesis' Kawasato paddy) or diluvial_upland (CL–LiC Andosol).
  std::string soil = "alluvial_paddy";

  /// The field as a polygon instead of length_m × width_m: `field.boundary_m`, or what
  /// `field.boundary_file` held, in local metres (see boundary_origin_m). Empty: the rectangle.
  Polygon boundary_m;
  /// A parametric shape of length_m and width_m instead of the rectangle: `parallelogram` (its
  /// ends, width_m wide, across the passes, its sides leaning skew_deg from them) or `trapezoid`
  /// (ends across the passes, the far one `taper` times the near one, mean width width_m); either
  /// way the area is width_m · length_m.
  std::string shape = "rectangle";
  double skew_deg = 0.0;
  double taper = 1.0;
  std::string boundary_file;     ///< a vector file GDAL reads, relative to the scenario file
  std::string boundary_feature;  ///< the feature of that file whose `name` is this; empty: the first polygon
  std::string crs;               ///< the CRS the file's boundary is projected to; empty: its centroid's UTM zone
  /// Where boundary_m's (0, 0) lies in `boundary_crs` (a file's boundary; zero otherwise).
  Eigen::Vector2d boundary_origin_m{0.0, 0.0};
  std::string boundary_crs;  ///< the CRS of a file's boundary, as "EPSG:32652"; empty: local metres
  /// A boundary (or shape) is planned simplified within this, inside the boundary as given
  /// (field::simplify), m; 0 keeps every vertex. Clearance and areas are judged on the given one.
  double simplify_m = 0.25;
  /// A corner of a boundary is where it turns by this or more within the tractor's turning
  /// diameter (field::outline); the sides between corners are driven along, bends and all, deg.
  double corner_deg = 30.0;
  /// A file's boundary: its area on the WGS 84 ellipsoid, m², and its area in boundary_crs over
  /// that (field::FileBoundary); 0 and 1 when it has no CRS, and for any other field.
  double boundary_ground_area_m2 = 0.0;
  double boundary_area_ratio = 1.0;

  /// Derived (scenario::derive) for a boundary or a driving direction: where the field frame lies
  /// in the boundary's coordinates, and the names of the frame rectangle's sides (south, east,
  /// north, west of the frame) as edges of the given boundary. Identity and empty otherwise.
  Frame frame;
  std::vector<std::string> side_names;
  /// Derived too: a boundary or shape that is not the rectangle width_m × length_m of its frame, in
  /// the frame (passes along y), its vertices as given, and each edge's name "edge K (D)". Empty:
  /// the field is the rectangle.
  Polygon framed_m;
  std::vector<std::string> edge_names;
};

/// The field length_m × width_m with headlands of headland_m, every other key at its default.
[[nodiscard]] inline FieldDef rectangle(double length_m, double width_m, double headland_m) {
  FieldDef f;
  f.length_m = length_m, f.width_m = width_m, f.headland_m = headland_m;
  return f;
}

/// An axis-aligned rectangle in the field frame, m.
struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  [[nodiscard]] double width() const { return x1 - x0; }
  [[nodiscard]] double height() const { return y1 - y0; }
  [[nodiscard]] double area() const { return width() * height(); }
};

/// The whole field.
[[nodiscard]] inline Rect bounds(const FieldDef& f) { return {0.0, 0.0, f.width_m, f.length_m}; }

/// The field is a polygon other than its frame's rectangle (FieldDef::framed_m).
[[nodiscard]] inline bool is_polygon(const FieldDef& f) { return !f.framed_m.empty(); }
/// The field's bounding box in its frame: the rectangle's, or the polygon's.
[[nodiscard]] Rect extent(const FieldDef& f);
/// The field's area, m².
[[nodiscard]] double area_m2(const FieldDef& f);

/// A field's boundary, its bunds: a simple polygon, counter-clockwise in the field frame (given
/// either way, it is turned), each edge named. Edge k runs from vertex k to vertex k + 1.
class Boundary {
 public:
  Boundary() = default;
  /// Edges named "edge 0", "edge 1", … unless `edge_names` gives one name per edge.
  explicit Boundary(std::vector<Eigen::Vector2d> vertices, std::vector<std::string> edge_names = {});
  Boundary(std::initializer_list<Eigen::Vector2d> vertices) : Boundary(std::vector<Eigen::Vector2d>(vertices)) {}

  [[nodiscard]] const std::vector<Eigen::Vector2d>& vertices() const { return vertices_; }
  [[nodiscard]] std::size_t size() const { return vertices_.size(); }
  /// Vertex k (taken modulo the count, so vertex(k + 1) ends edge k).
  [[nodiscard]] const Eigen::Vector2d& operator[](std::size_t k) const { return vertices_[k % vertices_.size()]; }
  [[nodiscard]] const std::string& edge_name(std::size_t edge) const { return names_[edge]; }
  /// No reflex vertex: a point is inside iff it is on the inner side of every edge's line.
  [[nodiscard]] bool convex() const { return convex_; }
  /// Vertex k is reflex (an inner corner of a non-convex field).
  [[nodiscard]] bool reflex(std::size_t k) const { return reflex_[k]; }
  /// Strictly inside or on the boundary.
  [[nodiscard]] bool contains(const Eigen::Vector2d& p) const;
  /// Distance from p to the nearest edge, and that edge.
  [[nodiscard]] std::pair<double, std::size_t> nearest_edge(const Eigen::Vector2d& p) const;
  [[nodiscard]] double area_m2() const;

 private:
  std::vector<Eigen::Vector2d> vertices_;
  std::vector<std::string> names_;
  std::vector<bool> reflex_;
  bool convex_ = true;
};

/// The field's boundary: the rectangle (0,0), (W,0), (W,L), (0,L), its edges 0 south (y = 0), 1
/// east (x = W), 2 north (y = L), 3 west (x = 0); the two ends of the passes are south and north.
/// A field given by its boundary names them by its own edges (FieldDef::side_names); a polygon
/// field is its framed polygon, its edges named as given (FieldDef::edge_names).
[[nodiscard]] Boundary boundary(const FieldDef& f);

/// Number of strips of width `strip_m` that cover `extent_m`: rounded up (`ceil`, the last strip
/// narrower) or to the nearest whole number (at least 1). Robust to floating-point noise:
/// 21 m at 0.7 m is 30 strips, not 31.
[[nodiscard]] int strip_count(double extent_m, double strip_m, bool round_up);

}  // namespace tillsim::field
