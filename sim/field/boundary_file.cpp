// Reading a boundary with GDAL/OGR and projecting it with OSR (PROJ underneath).
#include "tillsim/field/boundary_file.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>

#include <fmt/format.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

namespace tillsim::field {

namespace {

[[noreturn]] void fail(const std::string& where, const std::string& what) { throw BoundaryFileError(fmt::format("{}: {}", where, what)); }

/// GDAL's last error, for a message; GDAL's own printing to stderr is silenced once.
std::string gdal_error() {
  const char* m = CPLGetLastErrorMsg();
  return m && *m ? m : "no reason given";
}

void register_drivers() {
  static std::once_flag once;
  std::call_once(once, [] {
    GDALAllRegister();
    CPLSetErrorHandler(CPLQuietErrorHandler);
  });
}

/// WGS 84 longitude/latitude, longitude first (GDAL 3 reads EPSG:4326 latitude first otherwise).
void set_wgs84(OGRSpatialReference& srs) {
  srs.SetWellKnownGeogCS("WGS84");
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
}

struct Found {
  std::unique_ptr<OGRPolygon> polygon;
  std::string feature;
  const OGRSpatialReference* srs = nullptr;  // the layer's (owned by the dataset)
};

/// A feature's geometry as one polygon, or why it is not one; nullptr for a geometry that is no
/// polygon at all (a point, a line), which the search passes over.
std::unique_ptr<OGRPolygon> as_polygon(const OGRGeometry* g, const std::string& where) {
  if (!g) return nullptr;
  std::unique_ptr<OGRGeometry> linear(g->getLinearGeometry());  // curves to line strings
  if (!linear) return nullptr;
  const auto type = wkbFlatten(linear->getGeometryType());
  if (type == wkbMultiPolygon) {
    auto* multi = linear->toMultiPolygon();
    if (multi->getNumGeometries() != 1)
      fail(where, fmt::format("is a multipolygon of {} parts; a field is one polygon (give each part as a feature of its own)",
                              multi->getNumGeometries()));
    return std::unique_ptr<OGRPolygon>(multi->getGeometryRef(0)->clone());
  }
  if (type != wkbPolygon) return nullptr;
  return std::unique_ptr<OGRPolygon>(linear->toPolygon()->clone());
}

Found find_polygon(GDALDataset& ds, const std::string& path, const std::string& wanted) {
  for (int l = 0; l < ds.GetLayerCount(); ++l) {
    OGRLayer* layer = ds.GetLayer(l);
    layer->ResetReading();
    GIntBig index = 0;
    for (std::unique_ptr<OGRFeature> f(layer->GetNextFeature()); f; f.reset(layer->GetNextFeature()), ++index) {
      const int name_field = f->GetFieldIndex("name");
      const std::string name = name_field >= 0 && f->IsFieldSetAndNotNull(name_field) ? f->GetFieldAsString(name_field) : "";
      if (!wanted.empty() && name != wanted) continue;
      const std::string where = name.empty() ? fmt::format("{}: feature {} of layer '{}'", path, index, layer->GetName())
                                             : fmt::format("{}: feature '{}'", path, name);
      auto polygon = as_polygon(f->GetGeometryRef(), where);
      if (!polygon) {
        if (!wanted.empty()) fail(where, "is not a polygon");
        continue;
      }
      if (polygon->getNumInteriorRings() > 0)
        fail(where, fmt::format("has {} hole{} (obstacles inside the field); tillsim does not plan around obstacles: give the "
                                "outer boundary only, without its inner rings",
                                polygon->getNumInteriorRings(), polygon->getNumInteriorRings() == 1 ? "" : "s"));
      return {std::move(polygon), where, layer->GetSpatialRef()};
    }
  }
  if (!wanted.empty()) fail(path, fmt::format("no feature has the name '{}'", wanted));
  fail(path, "holds no polygon");
}

}  // namespace

bool reads_boundary_files() { return true; }

struct LonLat::Impl {
  OGRSpatialReference from, to;
  std::unique_ptr<OGRCoordinateTransformation> transform;
};

LonLat::LonLat(const std::string& crs) : impl_(std::make_unique<Impl>()) {
  register_drivers();
  if (impl_->from.SetFromUserInput(crs.c_str()) != OGRERR_NONE) throw BoundaryFileError(fmt::format("'{}' is not a CRS GDAL knows", crs));
  impl_->from.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  set_wgs84(impl_->to);
  impl_->transform.reset(OGRCreateCoordinateTransformation(&impl_->from, &impl_->to));
  if (!impl_->transform) throw BoundaryFileError(fmt::format("'{}' cannot be brought to longitude/latitude ({})", crs, gdal_error()));
}

LonLat::~LonLat() = default;

Eigen::Vector2d LonLat::operator()(const Eigen::Vector2d& projected) const {
  double x = projected.x(), y = projected.y();
  if (!impl_->transform->Transform(1, &x, &y))
    throw BoundaryFileError(fmt::format("({}, {}) cannot be brought to longitude/latitude", projected.x(), projected.y()));
  return {x, y};
}

FileBoundary read_boundary_file(const std::string& path, const std::string& feature, const std::string& crs) {
  register_drivers();
  CPLErrorReset();
  std::unique_ptr<GDALDataset> ds(
      GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr));
  if (!ds) fail(path, fmt::format("GDAL cannot read it as a vector file ({})", gdal_error()));
  Found found = find_polygon(*ds, path, feature);
  const OGRLinearRing* ring = found.polygon->getExteriorRing();
  if (!ring || ring->getNumPoints() < 4) fail(found.feature, "has no outer ring of at least 3 vertices");

  FileBoundary out;
  out.feature = found.feature;
  for (int k = 0; k < ring->getNumPoints(); ++k) out.source.emplace_back(ring->getX(k), ring->getY(k));
  if (out.source.size() > 1 && out.source.front() == out.source.back()) out.source.pop_back();  // the closing vertex
  for (std::size_t k = 0; k < out.source.size(); ++k)
    if (!std::isfinite(out.source[k].x()) || !std::isfinite(out.source[k].y()))
      fail(found.feature, fmt::format("vertex {} is not a finite point", k));

  // The source CRS: the layer's; GeoJSON without one is WGS 84 (GDAL says so itself); any other
  // file without one holds metres already.
  std::unique_ptr<OGRSpatialReference> source;
  if (found.srs) source.reset(found.srs->Clone());
  Polygon projected = out.source;
  if (source || !crs.empty()) {
    if (!source) fail(found.feature, fmt::format("has no coordinate reference system to project from to field.crs '{}'", crs));
    source->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);  // x = easting or longitude
    OGRSpatialReference target;
    if (!crs.empty()) {
      if (target.SetFromUserInput(crs.c_str()) != OGRERR_NONE) fail(path, fmt::format("field.crs '{}' is not a CRS GDAL knows", crs));
      if (!target.IsProjected()) fail(path, fmt::format("field.crs '{}' is not a projected CRS (in metres)", crs));
    } else {
      // The UTM zone of the centroid, found in longitude/latitude.
      OGRSpatialReference wgs84;
      set_wgs84(wgs84);
      OGRPoint centroid;
      if (found.polygon->Centroid(&centroid) != OGRERR_NONE) fail(found.feature, "has no centroid");
      std::unique_ptr<OGRCoordinateTransformation> to_lonlat(OGRCreateCoordinateTransformation(source.get(), &wgs84));
      double lon = centroid.getX(), lat = centroid.getY();
      if (!to_lonlat || !to_lonlat->Transform(1, &lon, &lat))
        fail(found.feature, fmt::format("its centroid cannot be brought to longitude/latitude ({})", gdal_error()));
      if (!(std::abs(lat) <= 84.0)) fail(found.feature, fmt::format("lies at latitude {:.6g}°, outside the UTM zones (±84°)", lat));
      const int zone = std::clamp(static_cast<int>(std::floor((lon + 180.0) / 6.0)) + 1, 1, 60);
      target.importFromEPSG((lat >= 0 ? 32600 : 32700) + zone);
    }
    target.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    std::unique_ptr<OGRCoordinateTransformation> project(OGRCreateCoordinateTransformation(source.get(), &target));
    if (!project) fail(found.feature, fmt::format("cannot be projected ({})", gdal_error()));
    for (std::size_t k = 0; k < projected.size(); ++k)
      if (!project->Transform(1, &projected[k].x(), &projected[k].y()))
        fail(found.feature, fmt::format("vertex {} ({:.9g}, {:.9g}) cannot be projected", k, out.source[k].x(), out.source[k].y()));
    const char* authority = target.GetAuthorityName(nullptr);
    const char* code = target.GetAuthorityCode(nullptr);
    out.crs = authority && code ? fmt::format("{}:{}", authority, code) : crs;
  }
  // Local metres from the whole metre below the south-west corner: small numbers keep
  // millimetres exact wherever the field lies.
  Eigen::Vector2d lo = projected.front();
  for (const auto& p : projected) lo = lo.cwiseMin(p);
  out.origin_m = {std::floor(lo.x()), std::floor(lo.y())};
  for (const auto& p : projected) out.vertices_m.push_back(p - out.origin_m);
  return out;
}

}  // namespace tillsim::field
