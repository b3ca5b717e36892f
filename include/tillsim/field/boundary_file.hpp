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
};

/// Why a file gave no boundary: the message names the file and, where one is to blame, the feature.
class BoundaryFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Whether this build reads boundary files (it was built with GDAL).
[[nodiscard]] bool reads_boundary_files();

/// The first polygon of `path`, or the feature whose `name` attribute is `feature` (when not
/// empty), projected to `crs` (any definition GDAL takes: "EPSG:5186", WKT, PROJ) or, when empty,
/// to the UTM zone of its centroid. A file without a CRS is WGS 84 longitude/latitude when it is
/// GeoJSON (RFC 7946) and local metres otherwise. A polygon with holes, a multipolygon of more
/// than one part, or no polygon at all is an error.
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
