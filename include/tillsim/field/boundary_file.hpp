#pragma once
/// A field's boundary read from a GIS vector file (GDAL: GeoJSON, Shapefile, GeoPackage, KML, CSV
/// with WKT, ...), projected to metres. GDAL stays behind this header.

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "tillsim/field/shape.hpp"

namespace tillsim::field {

/// A boundary as read: its vertices in local metres of a projected CRS.
struct FileBoundary {
  Polygon vertices_m;  ///< projected coordinates less origin_m, the closing vertex dropped
  Polygon source;      ///< the same vertices in the file's own coordinates, for messages
  /// The projected CRS ("EPSG:32652", or the field.crs given); empty when the file has none and
  /// is not GeoJSON: its coordinates are taken as metres as they are.
  std::string crs;
  Eigen::Vector2d origin_m{0.0, 0.0};  ///< the projected point local (0, 0) stands for
  std::string feature;                 ///< which feature it was: "feature 'north plot'" or "feature 0 of layer 'fields'"
  /// The boundary's area on the WGS 84 ellipsoid, m², and its area in `crs` over that (1: the
  /// projection keeps the field's area); 0 and 1 when the file has no CRS (metres as they stand).
  double ground_area_m2 = 0.0;
  double area_ratio = 1.0;
};

/// A projection that scales the field's area by more than this (1 %) is warned of: the plan
/// and its times would be those of a field of another size.
inline constexpr double kMaxAreaDistortion = 0.01;

/// Why a file gave no boundary: the message names the file and, where one is to blame, the feature.
class BoundaryFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Whether this build reads boundary files (it was built with GDAL).
[[nodiscard]] bool reads_boundary_files();

/// The first polygon of `path`, or the feature whose `name` attribute is `feature` (when not
/// empty; two of that name are an error), projected to `crs` (a definition GDAL takes as text:
/// "EPSG:5186", WKT, PROJ; never a file or a URL) or, when empty, to the UTM zone of its
/// centroid. A file without a CRS is WGS 84 longitude/latitude when it is GeoJSON (RFC 7946) and
/// local metres otherwise. `path` must be a local regular file (core::input_file_problem), as must
/// every file beside it that shares its name (GDAL reads them: b.dbf, b.prj); GDAL reads it with
/// the drivers of local files only and never reaches the network. A polygon with holes, a
/// multipolygon of more than one part, a ring that is not closed, a longitude or latitude out of
/// range, a CRS that GDAL cannot read (a GeoJSON crs member, a Shapefile's .prj) or no polygon at
/// all is an error that names the file, and the feature and vertex where one is to blame.
[[nodiscard]] FileBoundary read_boundary_file(const std::string& path, const std::string& feature, const std::string& crs);

/// Points of a projected CRS ("EPSG:32652", as FileBoundary::crs) to WGS 84 longitude/latitude,
/// degrees, longitude first. Throws BoundaryFileError for a CRS GDAL does not know, or in a build
/// without GDAL.
class LonLat {
 public:
  explicit LonLat(const std::string& crs);
  ~LonLat();
  LonLat(const LonLat&) = delete;
  LonLat& operator=(const LonLat&) = delete;
  [[nodiscard]] Eigen::Vector2d operator()(const Eigen::Vector2d& projected) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tillsim::field
