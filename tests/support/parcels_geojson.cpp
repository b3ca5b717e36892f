// A parcel as GeoJSON in longitude/latitude, projected back from the UTM zone tillsim's reader
// projects it to (tillsim::field::LonLat, GDAL/PROJ underneath), so that reading it gives the
// parcel's own metres back.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "support/parcels.hpp"
#include "tillsim/field/boundary_file.hpp"

namespace parcels {

namespace {

using Eigen::Vector2d;

/// The UTM zone of a point as tillsim's reader finds it: 1–60 by longitude, EPSG:326zz north of
/// the equator, 327zz south.
std::string utm_crs(const Vector2d& lonlat) {
  const int zone = std::clamp(static_cast<int>(std::floor((lonlat.x() + 180.0) / 6.0)) + 1, 1, 60);
  return fmt::format("EPSG:{}", (lonlat.y() >= 0 ? 32600 : 32700) + zone);
}

/// The projected point of `lonlat`: LonLat goes the other way only, so Newton's method on it, from
/// a spherical guess, its Jacobian by 1 m differences (the projection is smooth at that scale).
Vector2d projected(const tillsim::field::LonLat& to_lonlat, const Vector2d& lonlat, const std::string& crs) {
  const int zone = std::stoi(crs.substr(crs.size() - 2));
  const double central_deg = zone * 6.0 - 183.0, rad = 3.14159265358979323846 / 180.0;
  Vector2d p(500000.0 + 0.9996 * 6378137.0 * std::cos(lonlat.y() * rad) * (lonlat.x() - central_deg) * rad,
             0.9996 * 6367449.0 * lonlat.y() * rad + (lonlat.y() < 0 ? 1e7 : 0.0));
  for (int iteration = 0; iteration < 20; ++iteration) {
    const Vector2d f = to_lonlat(p);
    const Vector2d de = to_lonlat(p + Vector2d(1, 0)) - f, dn = to_lonlat(p + Vector2d(0, 1)) - f;
    const Vector2d r = lonlat - f;
    const double det = de.x() * dn.y() - dn.x() * de.y();
    const Vector2d step((r.x() * dn.y() - dn.x() * r.y()) / det, (de.x() * r.y() - r.x() * de.y()) / det);
    p += step;
    if (step.norm() < 1e-7) return p;
  }
  throw std::runtime_error(fmt::format("parcels::geojson: ({}, {}) does not project to {}", lonlat.x(), lonlat.y(), crs));
}

/// A ring's area centroid (where GDAL finds a polygon's centroid), in its own coordinates.
Vector2d centroid(const Polygon& ring) {
  double twice = 0;
  Vector2d c(0, 0);
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const Vector2d& a = ring[k];
    const Vector2d& b = ring[(k + 1) % ring.size()];
    const double w = a.x() * b.y() - b.x() * a.y();
    twice += w;
    c += w * (a + b);
  }
  return c / (3 * twice);
}

}  // namespace

GeoJson geojson(const Parcel& parcel, const GeoOrigin& origin, std::string_view generator) {
  if (!(std::abs(origin.lat_deg) <= 80.0 && std::abs(origin.lon_deg) <= 180.0))
    throw std::invalid_argument(fmt::format("parcels::geojson: the origin ({}, {}) is not a longitude within ±180° and a latitude "
                                            "within ±80°",
                                            origin.lon_deg, origin.lat_deg));
  const Vector2d origin_lonlat(origin.lon_deg, origin.lat_deg);
  GeoJson out;
  std::vector<std::vector<std::string>> rings;
  // The zone of the origin, then of the parcel's centroid as tillsim's reader finds it (they differ
  // only for a parcel across a zone's edge).
  std::string crs = utm_crs(origin_lonlat);
  for (int pass = 0; pass < 3; ++pass) {
    const tillsim::field::LonLat to_lonlat(crs);
    const Vector2d p = projected(to_lonlat, origin_lonlat, crs);
    out.origin_m = {std::round(p.x()), std::round(p.y())};
    out.crs = crs;
    rings.clear();
    Polygon outer_lonlat;
    const auto ring_text = [&](const Polygon& ring, Polygon* lonlat) {
      std::vector<std::string> r;
      for (const auto& v : ring) {
        const Vector2d ll = to_lonlat(out.origin_m + v);
        if (lonlat) lonlat->push_back(ll);
        r.push_back(fmt::format("[{:.9f}, {:.9f}]", ll.x(), ll.y()));
      }
      r.push_back(r.front());  // closed, as GeoJSON's rings are
      return r;
    };
    rings.push_back(ring_text(parcel.outer, &outer_lonlat));
    for (const auto& ob : parcel.obstacles) rings.push_back(ring_text(ob.ring, nullptr));
    const std::string centroid_crs = utm_crs(centroid(outer_lonlat));
    if (centroid_crs == crs) break;
    crs = centroid_crs;
  }

  nlohmann::json holes = nlohmann::json::array();
  for (const auto& ob : parcel.obstacles) holes.push_back(name(ob.kind));
  std::string properties = fmt::format("\"name\": {}, \"kind\": \"{}\", \"seed\": {}, \"holes\": {}", nlohmann::json(parcel.name).dump(),
                                       name(parcel.kind), parcel.seed, holes.dump());
  if (!generator.empty()) properties += fmt::format(", \"generator\": {}", nlohmann::json(std::string(generator)).dump());
  std::string& s = out.text;
  s = "{\"type\": \"FeatureCollection\",\n \"features\": [\n  {\"type\": \"Feature\",\n";
  s += fmt::format("   \"properties\": {{{}}},\n", properties);
  s += "   \"geometry\": {\"type\": \"Polygon\", \"coordinates\": [\n";
  for (std::size_t r = 0; r < rings.size(); ++r) {
    s += "    [";
    for (std::size_t k = 0; k < rings[r].size(); ++k) s += (k ? ",\n     " : "") + rings[r][k];
    s += r + 1 < rings.size() ? "],\n" : "]\n";
  }
  s += "   ]}}\n ]}\n";
  return out;
}

}  // namespace parcels
