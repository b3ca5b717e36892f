#pragma once
/// Seeded field parcels like the ones engineers bring from a GIS, for the tests and the shipped
/// examples: an outer ring traced by GPS (every side densified to vertices 0.3–3 m apart, each
/// vertex moved by up to ±5 cm, either orientation, starting anywhere) and 0–3 obstacles inside it
/// (a pond, a pylon, a well), in local metres (x east, y north), and the same as a GeoJSON file in
/// WGS 84 longitude/latitude. Part of the tests, not of the installed library.
///
/// Deterministic: the same seed, kind and options give the same parcel, bit for bit, with any
/// standard library (std::mt19937_64's sequence is fixed by the standard; the mapping to numbers is
/// this library's own, not std's distributions, whose results differ between libraries).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "tillsim/field/shape.hpp"

namespace parcels {

using tillsim::field::Polygon;

enum class Kind {
  rectangle,       ///< L/W 1–5
  l_shape,         ///< a block with one corner cut off, arms at least 25 m wide
  u_shape,         ///< a block with a gap cut into one side: the gap at least 3 implement widths
  trapezoid,       ///< ends of different widths, the sides leaning either way
  curved_side,     ///< one side a circular arc or a smooth bulge, outwards or inwards
  rounded_corner,  ///< one corner an arc of radius 5–30 m
  reflex_corner,   ///< a block with one side bent in (one corner of 195°–240°)
  irregular,       ///< 5–8 corners, none sharper than 35°, no part narrower than 20 m
  any,             ///< one of the above, picked by the seed
};

/// Every kind but `any`, in the order above.
[[nodiscard]] const std::vector<Kind>& kinds();
/// "rectangle", "l_shape", … , "any".
[[nodiscard]] const char* name(Kind kind);
/// The kind of a name(), or nothing.
[[nodiscard]] std::optional<Kind> kind_named(std::string_view name);

enum class ObstacleKind {
  pond,   ///< a circle or an ellipse of 16–32 vertices, radius (each semi-axis) 5–15 m
  pylon,  ///< a 2 m square
  well,   ///< an octagon 1.5 m across its corners
};
[[nodiscard]] const char* name(ObstacleKind kind);
[[nodiscard]] std::optional<ObstacleKind> obstacle_kind_named(std::string_view name);

struct Options {
  /// Obstacles at all; false gives none (the outer ring is the same either way).
  bool obstacles = true;
  /// Exactly these obstacles, in this order (generate throws when they do not fit); empty: 0–3 of
  /// random kinds, as many of them as fit.
  std::vector<ObstacleKind> obstacle_kinds;
  /// Each obstacle at least this far from the boundary and from every other obstacle, so that an
  /// obstacle headland fits around it.
  double obstacle_margin_m = 25.0;
  /// The implement the parcel is for: a U's gap is at least 3 of its widths.
  double implement_width_m = 3.0;
  /// The parcel's area is drawn between these (log-uniformly; equal: that area).
  double min_area_m2 = 3000.0;
  double max_area_m2 = 30000.0;
  /// Corners of an irregular parcel (5–8) or of a curved_side one's polygon (4–8); 0: drawn
  /// (irregular 5–8, curved_side 4).
  int corners = 0;
  /// The densified vertices' spacing along the boundary: each parcel draws a range of its own
  /// within these bounds (a GPS's logging rate and a walker's or a quad's speed), each gap uniform
  /// in it.
  double min_spacing_m = 0.3;
  double max_spacing_m = 3.0;
  /// Each coordinate of each vertex moved by a uniform amount within ± this.
  double noise_m = 0.05;
  /// The parcel's name; empty: "KIND parcel SEED".
  std::string name;
};

struct Obstacle {
  ObstacleKind kind = ObstacleKind::pond;
  Eigen::Vector2d centre_m{0.0, 0.0};
  double radius_m = 0.0;  ///< the farthest vertex from the centre before the noise
  Polygon ring;           ///< not closed, either orientation
  Polygon exact;          ///< the same vertices before the noise
};

struct Parcel {
  std::uint64_t seed = 0;
  Kind kind = Kind::rectangle;  ///< the kind generated (never `any`)
  std::string name;
  Polygon outer;  ///< the boundary, not closed (the last vertex is not the first again), either orientation
  /// The same vertices before the noise: on the parcel's true sides and curves. A vertex whose
  /// noise is zero (snapped to its line, as a GIS leaves some) is the same in both.
  Polygon exact;
  int corners = 0;  ///< corners of the polygon before densifying (a rounded corner or a curve counts none of its own)
  double spacing_min_m = 0.0, spacing_max_m = 0.0;  ///< the spacing range this parcel drew
  std::vector<Obstacle> obstacles;
};

/// A parcel of `kind` from `seed`. Every parcel passes tillsim::field::check_boundary (its outer
/// ring and each obstacle's ring), its obstacles lie inside it at options.obstacle_margin_m from
/// the boundary and from each other. Throws std::invalid_argument for options out of range and
/// std::runtime_error when the options admit no such parcel (an area too small for a U, obstacles
/// that do not fit).
[[nodiscard]] Parcel generate(std::uint64_t seed, Kind kind, const Options& options = {});

/// The area inside the outer ring less the obstacles, m².
[[nodiscard]] double area_m2(const Parcel& parcel);

/// Where local metres (0, 0) lies, WGS 84 degrees.
struct GeoOrigin {
  double lon_deg = 127.03;
  double lat_deg = 37.50;
};

struct GeoJson {
  std::string text;            ///< the file
  std::string crs;             ///< the UTM zone projected from, "EPSG:32652"
  Eigen::Vector2d origin_m{0.0, 0.0};  ///< the whole metre of that zone local (0, 0) stands for
};

/// The parcel as GeoJSON (RFC 7946: WGS 84 longitude/latitude, no crs member): a FeatureCollection
/// of one Feature, a Polygon whose first ring is the outer boundary and the others its obstacles
/// (holes), each ring closed (its first vertex repeated), in the parcel's own orientation; its
/// properties `name`, `kind`, `seed`, `holes` (each hole's obstacle kind) and, when not empty,
/// `generator` (the command that wrote it). Local metres are brought back the way tillsim reads
/// such a file: from the UTM zone of the parcel's centroid (the whole metre nearest the origin's
/// projection is local (0, 0)), so tillsim's reader gives the parcel back to a fraction of a
/// millimetre. Throws tillsim::field::BoundaryFileError in a build without GDAL.
[[nodiscard]] GeoJson geojson(const Parcel& parcel, const GeoOrigin& origin = {}, std::string_view generator = {});

}  // namespace parcels
