// Reading a boundary with GDAL/OGR and projecting it with OSR (PROJ underneath).
#include "tillsim/field/boundary_file.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <memory>
#include <mutex>
#include <vector>

#include <fmt/format.h>
#include <cpl_http.h>
#include <cpl_json.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <ogr_srs_api.h>
#include <ogrsf_frmts.h>

#include "tillsim/core/io.hpp"

namespace tillsim::field {

namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;

[[noreturn]] void fail(const std::string& where, const std::string& what) { throw BoundaryFileError(fmt::format("{}: {}", where, what)); }

/// GDAL's last error, for a message; GDAL's own printing to stderr is silenced once.
std::string gdal_error() {
  const char* m = CPLGetLastErrorMsg();
  return m && *m ? m : "no reason given";
}

/// The drivers of local files that hold their features themselves. Left out: those that reach a
/// server (WFS, PostgreSQL, HTTP, ...), run a program (GPSBabel), or open other data sources
/// named inside the file (VRT; GML and its schemas), any of which could read a URL or /vsistdin/.
constexpr const char* kDrivers[] = {"GeoJSON", "ESRI Shapefile", "GPKG", "KML", "LIBKML", "CSV", "FlatGeobuf", "GPX", nullptr};
constexpr const char* kFormats = "GeoJSON, Shapefile, GeoPackage, KML, CSV with a WKT column, FlatGeobuf, GPX";

/// Every HTTP request GDAL would make (a GeoJSON crs member of type link, a CRS given as a URL)
/// fails here without touching the network.
CPLHTTPResult* refuse_http(const char*, CSLConstList, GDALProgressFunc, void*, CPLHTTPFetchWriteFunc, void*, void*) {
  auto* r = static_cast<CPLHTTPResult*>(CPLCalloc(1, sizeof(CPLHTTPResult)));
  r->nStatus = 1;
  r->pszErrBuf = CPLStrdup("tillsim reads no URLs");
  return r;
}

void register_drivers() {
  static std::once_flag once;
  std::call_once(once, [] {
    GDALAllRegister();
    CPLSetErrorHandler(CPLQuietErrorHandler);
    // GDAL is given only paths tillsim checked; these keep it off the network all the same.
    CPLHTTPSetFetchCallback(refuse_http, nullptr);
    CPLSetConfigOption("CPL_VSIL_CURL_ALLOWED_EXTENSIONS", ".tillsim-reads-no-urls");
    CPLSetConfigOption("GDAL_DISABLE_READDIR_ON_OPEN", "TRUE");
    OSRSetPROJEnableNetwork(FALSE);
  });
}

/// A CRS from text ("EPSG:5186", WKT, PROJ), never from a file or a URL.
bool crs_from_text(OGRSpatialReference& srs, const std::string& text) {
  return srs.SetFromUserInput(text.c_str(), OGRSpatialReference::SET_FROM_USER_INPUT_LIMITATIONS_get()) == OGRERR_NONE;
}

/// WGS 84 longitude/latitude, longitude first (GDAL 3 reads EPSG:4326 latitude first otherwise).
void set_wgs84(OGRSpatialReference& srs) {
  srs.SetWellKnownGeogCS("WGS84");
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// A boundary file checked by the input rule (core::input_file_problem), with the files beside it
/// that GDAL may read too (those that share its name: b.shx, b.dbf and b.prj beside b.shp, b.csvt
/// beside b.csv, b.gpkg-wal, ...). Returns the path GDAL opens: the file's own, with every
/// symbolic link resolved.
struct Checked {
  std::string path;
  std::vector<fs::path> beside;  ///< the regular files that share its name
};

Checked check_local_file(const std::string& path) {
  // Names GDAL would not take as a file's: a virtual file system (/vsicurl/, /vsistdin/, ...) or a URL.
  if (path.rfind("/vsi", 0) == 0)
    fail(path, "names one of GDAL's virtual file systems; tillsim reads local files only (give the file's path)");
  if (path.find("://") != std::string::npos) fail(path, "is a URL; tillsim reads local files only (download it and give its path)");
  if (const auto why = core::input_file_problem(path)) fail(path, "cannot open: " + *why);
  std::error_code ec;
  const fs::path real = fs::canonical(path, ec);
  if (ec) fail(path, "cannot open: " + ec.message());
  if (real.string().rfind("/vsi", 0) == 0)
    fail(path, fmt::format("lies at {}, which GDAL would take for one of its virtual file systems", real.string()));
  Checked out{real.string(), {}};
  const std::string stem = lower(real.stem().string()) + ".";
  const fs::path dir = real.parent_path();
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path p = it->path();
    const std::string name = lower(p.filename().string());
    if (p.filename() == real.filename() || name.compare(0, stem.size(), stem) != 0) continue;
    std::error_code is_dir;
    if (fs::is_directory(p, is_dir)) continue;  // GDAL opens none of these as a part of the file
    if (const auto why = core::input_file_problem(p))
      fail(p.string(), fmt::format("cannot open: {} (GDAL reads the files beside {} that share its name)", *why, path));
    out.beside.push_back(p);
  }
  if (ec) fail(path, fmt::format("its folder cannot be listed to check the files GDAL reads beside it ({})", ec.message()));
  return out;
}

struct Found {
  std::unique_ptr<OGRPolygon> polygon;
  std::string feature;
  const OGRSpatialReference* srs = nullptr;  // the layer's (owned by the dataset)
  OGRLayer* layer = nullptr;
};

/// A feature's geometry as one polygon, or what it is instead ("is a point"), for the messages.
struct Shape {
  std::unique_ptr<OGRPolygon> polygon;
  std::string instead;
};

Shape as_polygon(const OGRGeometry* g, const std::string& where, const std::string& read_error) {
  if (!g) return {nullptr, read_error.empty() ? "has no geometry" : fmt::format("has a geometry GDAL cannot read ({})", read_error)};
  std::unique_ptr<OGRGeometry> linear(g->getLinearGeometry());  // curves to line strings
  if (!linear) return {nullptr, fmt::format("has a {} GDAL cannot turn into straight edges", OGRGeometryTypeToName(g->getGeometryType()))};
  const auto type = wkbFlatten(linear->getGeometryType());
  if (type == wkbMultiPolygon) {
    auto* multi = linear->toMultiPolygon();
    if (multi->getNumGeometries() != 1)
      fail(where, fmt::format("is a multipolygon of {} parts; a field is one polygon (give each part as a feature of its own)",
                              multi->getNumGeometries()));
    return {std::unique_ptr<OGRPolygon>(multi->getGeometryRef(0)->clone()), {}};
  }
  // A triangle is a polygon of three vertices.
  if (type == wkbPolygon || type == wkbTriangle) {
    std::unique_ptr<OGRGeometry> p(OGRGeometryFactory::forceToPolygon(linear.release()));
    if (!p || wkbFlatten(p->getGeometryType()) != wkbPolygon) return {nullptr, "has a polygon GDAL cannot read as one"};
    return {std::unique_ptr<OGRPolygon>(p.release()->toPolygon()), {}};
  }
  if (type == wkbGeometryCollection) {
    const auto* c = linear->toGeometryCollection();
    return {nullptr, fmt::format("is a geometry collection of {} geometr{}; a field is one polygon (give the polygon itself)",
                                 c->getNumGeometries(), c->getNumGeometries() == 1 ? "y" : "ies")};
  }
  return {nullptr, fmt::format("is a {}, not a polygon", OGRGeometryTypeToName(linear->getGeometryType()))};
}

Found find_polygon(GDALDataset& ds, const std::string& path, const std::string& wanted) {
  Found found;
  std::string found_numbered;            // the wanted feature by its number, should another share its name
  std::vector<std::string> passed_over;  // what the file held instead, for "holds no polygon"
  std::size_t others = 0;
  for (int l = 0; l < ds.GetLayerCount(); ++l) {
    OGRLayer* layer = ds.GetLayer(l);
    layer->ResetReading();
    GIntBig index = 0;
    for (;; ++index) {
      CPLErrorReset();
      std::unique_ptr<OGRFeature> f(layer->GetNextFeature());
      if (!f) break;
      const std::string read_error = CPLGetLastErrorType() != CE_None ? gdal_error() : "";
      const int name_field = f->GetFieldIndex("name");
      const std::string name = name_field >= 0 && f->IsFieldSetAndNotNull(name_field) ? f->GetFieldAsString(name_field) : "";
      if (!wanted.empty() && name != wanted) continue;
      const std::string numbered = fmt::format("feature {} of layer '{}'", index, layer->GetName());
      if (found.polygon)  // a second feature of the wanted name: which one was meant?
        fail(path, fmt::format("{} and {} both have the name '{}' (field.boundary_feature): give each feature a name of its own",
                               found_numbered, numbered, wanted));
      const std::string where = fmt::format("{}: {}", path, name.empty() ? numbered : fmt::format("feature '{}'", name));
      Shape shape = as_polygon(f->GetGeometryRef(), where, read_error);
      if (!shape.polygon) {
        if (!wanted.empty()) fail(where, shape.instead);
        if (passed_over.size() < 3)
          passed_over.push_back(numbered + " " + shape.instead);
        else
          ++others;
        continue;
      }
      if (shape.polygon->getNumInteriorRings() > 0)
        fail(where, fmt::format("has {} hole{} (obstacles inside the field); tillsim does not plan around obstacles: give the "
                                "outer boundary only, without its inner rings",
                                shape.polygon->getNumInteriorRings(), shape.polygon->getNumInteriorRings() == 1 ? "" : "s"));
      found = {std::move(shape.polygon), where, layer->GetSpatialRef(), layer};
      if (wanted.empty()) return found;  // the first polygon
      found_numbered = numbered;         // read on: no other feature may have its name
    }
  }
  if (found.polygon) return found;
  if (!wanted.empty()) fail(path, fmt::format("no feature has the name '{}'", wanted));
  if (passed_over.empty()) fail(path, "holds no feature");
  std::string held;
  for (const auto& p : passed_over) held += (held.empty() ? "" : "; ") + p;
  if (others > 0) held += fmt::format("; and {} more feature{} without a polygon", others, others == 1 ? "" : "s");
  fail(path, "holds no polygon: " + held);
}

/// A GeoJSON file's own crs member (the 2008 specification's; RFC 7946 dropped it) must be one
/// GDAL read: GDAL takes a file whose crs it cannot read as WGS 84 longitude/latitude, silently.
void check_geojson_crs(OGRLayer& layer, const std::string& path) {
  const char* native = layer.GetMetadataItem("NATIVE_DATA", "NATIVE_DATA");
  if (!native) return;
  CPLJSONDocument doc;
  if (!doc.LoadMemory(std::string(native))) return;
  const CPLJSONObject crs = doc.GetRoot().GetObj("crs");
  if (!crs.IsValid() || crs.GetType() == CPLJSONObject::Type::Null) return;
  const std::string type = crs.GetString("type");
  const CPLJSONObject properties = crs.GetObj("properties");
  OGRSpatialReference srs;
  std::string named;
  if (lower(type) == "name") {
    named = properties.GetString("name");
    if (crs_from_text(srs, named)) return;
  } else if (lower(type) == "epsg") {
    named = "EPSG:" + properties.GetObj("code").ToString();
    if (srs.importFromEPSG(properties.GetInteger("code")) == OGRERR_NONE) return;
  } else {
    fail(path, fmt::format("its crs member is of type '{}'; tillsim reads a crs of type 'name' (\"urn:ogc:def:crs:EPSG::32652\") or "
                           "'epsg' (a link would be fetched from the network)",
                           type));
  }
  fail(path, fmt::format("its crs member names '{}', which is not a CRS GDAL knows (GDAL would take the coordinates as WGS 84 "
                         "longitude/latitude)",
                         named));
}

/// The polygon's area by the shoelace formula, m² (either orientation).
double area_of(const Polygon& v) { return std::abs(signed_area_m2(v)); }

/// The area of a polygon of WGS 84 longitude/latitude vertices on the ellipsoid, m²: its area in
/// the Lambert azimuthal equal-area projection centred on it, which keeps every area of the
/// ellipsoid (what differs is only which lines join the vertices, nothing over a field's 10 km).
double ground_area_m2(const Polygon& lonlat) {
  Eigen::Vector2d mean{0, 0};
  for (const auto& p : lonlat) mean += p;
  mean /= static_cast<double>(lonlat.size());
  OGRSpatialReference wgs84, laea;
  set_wgs84(wgs84);
  if (laea.importFromProj4(fmt::format("+proj=laea +lat_0={:.12g} +lon_0={:.12g} +datum=WGS84 +units=m +no_defs", mean.y(), mean.x()).c_str()) !=
      OGRERR_NONE)
    return 0;
  laea.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  std::unique_ptr<OGRCoordinateTransformation> t(OGRCreateCoordinateTransformation(&wgs84, &laea));
  if (!t) return 0;
  Polygon flat = lonlat;
  for (auto& p : flat)
    if (!t->Transform(1, &p.x(), &p.y())) return 0;
  return area_of(flat);
}

}  // namespace

bool reads_boundary_files() { return true; }

struct LonLat::Impl {
  OGRSpatialReference from, to;
  std::unique_ptr<OGRCoordinateTransformation> transform;
};

LonLat::LonLat(const std::string& crs) : impl_(std::make_unique<Impl>()) {
  register_drivers();
  if (!crs_from_text(impl_->from, crs)) throw BoundaryFileError(fmt::format("'{}' is not a CRS GDAL knows", crs));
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
  const Checked file = check_local_file(path);
  CPLErrorReset();
  // NATIVE_DATA: the GeoJSON driver keeps the members beside the features (its crs), which
  // check_geojson_crs reads; the other drivers pass the option over.
  const char* const options[] = {"NATIVE_DATA=YES", nullptr};
  std::unique_ptr<GDALDataset> ds(GDALDataset::Open(file.path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, kDrivers, options, nullptr));
  if (!ds) {
    if (CPLGetLastErrorMsg()[0] == '\0') fail(path, fmt::format("is not a vector file of a format tillsim reads ({})", kFormats));
    fail(path, fmt::format("GDAL cannot read it as a vector file ({})", gdal_error()));
  }
  Found found = find_polygon(*ds, path, feature);
  const std::string driver = ds->GetDriverName();
  if (driver == "GeoJSON") check_geojson_crs(*found.layer, path);
  if (driver == "ESRI Shapefile" && !found.srs)
    for (const auto& p : file.beside)
      if (lower(p.extension().string()) == ".prj")
        fail(p.string(), "is not a coordinate reference system GDAL can read (without it the boundary's coordinates would be taken "
                         "as metres as they stand): give the .prj its data source wrote, or remove it");

  const OGRLinearRing* ring = found.polygon->getExteriorRing();
  const int n = ring ? ring->getNumPoints() : 0;
  // GDAL accepts a ring that does not end where it starts (with a warning to no one); every format's
  // specification requires it to.
  if (n >= 2 && !ring->get_IsClosed())
    fail(found.feature, fmt::format("its outer ring is not closed: its last vertex {} ({:.10g}, {:.10g}) is not its first ({:.10g}, {:.10g}) "
                                    "again (a ring ends where it starts)",
                                    n - 1, ring->getX(n - 1), ring->getY(n - 1), ring->getX(0), ring->getY(0)));
  if (n < 4) fail(found.feature, fmt::format("has no outer ring of at least 3 vertices (got {})", std::max(n - 1, 0)));

  FileBoundary out;
  out.feature = found.feature;
  for (int k = 0; k < n; ++k) out.source.emplace_back(ring->getX(k), ring->getY(k));
  out.source.pop_back();  // the closing vertex
  for (std::size_t k = 0; k < out.source.size(); ++k)
    if (!std::isfinite(out.source[k].x()) || !std::isfinite(out.source[k].y()))
      fail(found.feature, fmt::format("vertex {} is not a finite point", k));

  // The source CRS: the layer's; GeoJSON without one is WGS 84 (GDAL says so itself); any other
  // file without one holds metres already.
  std::unique_ptr<OGRSpatialReference> source;
  if (found.srs) source.reset(found.srs->Clone());
  if (source && source->IsGeographic()) {
    // A longitude past ±180° is projected by PROJ as the same meridian, but to the UTM zone of
    // the number as written: a wrong zone, a wrong area. Nothing in a file is a field there.
    const double per_degree = source->GetAngularUnits() / (kPi / 180);  // radians per unit over radians per degree
    for (std::size_t k = 0; k < out.source.size(); ++k) {
      const double lon_deg = out.source[k].x() * per_degree, lat_deg = out.source[k].y() * per_degree;
      if (!(std::abs(lon_deg) <= 180.0 && std::abs(lat_deg) <= 90.0))
        fail(found.feature, fmt::format("vertex {} ({:.10g}, {:.10g}) is not a longitude and latitude: a longitude lies within "
                                        "[-180°, 180°] and a latitude within [-90°, 90°]",
                                        k, out.source[k].x(), out.source[k].y()));
    }
  }
  Polygon projected = out.source;
  if (source || !crs.empty()) {
    if (!source) fail(found.feature, fmt::format("has no coordinate reference system to project from to field.crs '{}'", crs));
    source->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);  // x = easting or longitude
    OGRSpatialReference wgs84;
    set_wgs84(wgs84);
    std::unique_ptr<OGRCoordinateTransformation> to_lonlat(OGRCreateCoordinateTransformation(source.get(), &wgs84));
    if (!to_lonlat) fail(found.feature, fmt::format("cannot be brought to longitude/latitude ({})", gdal_error()));
    Polygon lonlat = out.source;
    for (std::size_t k = 0; k < lonlat.size(); ++k)
      if (!to_lonlat->Transform(1, &lonlat[k].x(), &lonlat[k].y()))
        fail(found.feature, fmt::format("vertex {} ({:.9g}, {:.9g}) cannot be brought to longitude/latitude", k, out.source[k].x(),
                                        out.source[k].y()));
    OGRSpatialReference target;
    if (!crs.empty()) {
      if (!crs_from_text(target, crs)) fail(path, fmt::format("field.crs '{}' is not a CRS GDAL knows", crs));
      if (!target.IsProjected()) fail(path, fmt::format("field.crs '{}' is not a projected CRS (in metres)", crs));
      const char* unit = nullptr;
      if (const double m = target.GetLinearUnits(&unit); std::abs(m - 1.0) > 1e-9)
        fail(path, fmt::format("field.crs '{}' measures in {} ({:.9g} m), not in metres", crs, unit ? unit : "its own unit", m));
    } else {
      // The UTM zone of the centroid, found in longitude/latitude.
      OGRPoint centroid;
      if (found.polygon->Centroid(&centroid) != OGRERR_NONE) fail(found.feature, fmt::format("has no centroid ({})", gdal_error()));
      double lon = centroid.getX(), lat = centroid.getY();
      if (!to_lonlat->Transform(1, &lon, &lat))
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
    // How far the projection scales the field's area, against its area on the ellipsoid.
    out.ground_area_m2 = ground_area_m2(lonlat);
    if (out.ground_area_m2 > 0) out.area_ratio = area_of(projected) / out.ground_area_m2;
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
