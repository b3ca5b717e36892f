#pragma once
/// path.geojson: the chosen plan as GIS features, for QGIS or guidance software.

#include <string>

#include "tillsim/field/field.hpp"
#include "tillsim/run/run.hpp"

namespace tillsim::report {

/// A GeoJSON FeatureCollection: the field's boundary (a Polygon, `kind: boundary`), then every
/// operation as a LineString of its path as driven (straights by their ends, arcs by points at
/// most 0.25 m apart along them) with its `seq`, `kind`, `part`, `turn_type`, `agent`, `start_s`,
/// `end_s`, `duration_s` and `direction` (forward, reverse, or both for a manoeuvre with cusps).
/// Coordinates are WGS 84 longitude/latitude to 1e-9° (RFC 7946) for a field read from a file with
/// a CRS; otherwise the boundary's local metres to 0.1 mm, with no CRS (a rectangle by its sides is
/// in its field frame).
[[nodiscard]] std::string path_geojson(const field::FieldDef& field, const run::MethodResult& r);

/// The largest distance between consecutive points of an arc in path.geojson, m.
inline constexpr double kGeoJsonArcStepM = 0.25;

}  // namespace tillsim::report
