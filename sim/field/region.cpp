// Regions as GEOS geometries: one context a thread, every result checked (GEOS returns null on a
// topology it cannot resolve; the caller hears of it as an exception, never as a wrong area).
#include "tillsim/field/region.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "geos_handle.hpp"

namespace tillsim::field {

namespace detail {
GEOSContextHandle_t geos() {
  struct Context {
    GEOSContextHandle_t h = GEOS_init_r();
    ~Context() { GEOS_finish_r(h); }
  };
  thread_local Context c;
  return c.h;
}

GEOSGeometry* ring_polygon(const std::vector<Eigen::Vector2d>& v) {
  if (v.empty()) return nullptr;
  GEOSContextHandle_t h = geos();
  GEOSCoordSequence* seq = GEOSCoordSeq_create_r(h, static_cast<unsigned>(v.size() + 1), 2);
  for (std::size_t k = 0; k <= v.size(); ++k) {
    const auto& p = v[k % v.size()];
    GEOSCoordSeq_setXY_r(h, seq, static_cast<unsigned>(k), p.x(), p.y());
  }
  GEOSGeometry* ring = GEOSGeom_createLinearRing_r(h, seq);
  return ring ? GEOSGeom_createPolygon_r(h, ring, nullptr, 0) : nullptr;
}

GEOSGeometry* line_string(const std::vector<Eigen::Vector2d>& points) {
  if (points.size() < 2) return nullptr;
  GEOSContextHandle_t h = geos();
  GEOSCoordSequence* seq = GEOSCoordSeq_create_r(h, static_cast<unsigned>(points.size()), 2);
  for (std::size_t k = 0; k < points.size(); ++k) GEOSCoordSeq_setXY_r(h, seq, static_cast<unsigned>(k), points[k].x(), points[k].y());
  return GEOSGeom_createLineString_r(h, seq);
}

std::vector<Eigen::Vector2d> line_points(const GEOSGeometry* line) {
  GEOSContextHandle_t h = geos();
  std::vector<Eigen::Vector2d> out;
  const GEOSCoordSequence* seq = GEOSGeom_getCoordSeq_r(h, line);
  unsigned n = 0;
  if (!seq || !GEOSCoordSeq_getSize_r(h, seq, &n)) return out;
  for (unsigned k = 0; k < n; ++k) {
    double x = 0, y = 0;
    GEOSCoordSeq_getXY_r(h, seq, k, &x, &y);
    out.emplace_back(x, y);
  }
  return out;
}
}  // namespace detail

using detail::geos;
using detail::ring_polygon;

struct Region::Geometry {
  GEOSGeometry* g;
  explicit Geometry(GEOSGeometry* geometry) : g(geometry) {
    if (!g) throw std::runtime_error("GEOS could not resolve the geometry of a field region");
  }
  ~Geometry() { GEOSGeom_destroy_r(geos(), g); }
  Geometry(const Geometry&) = delete;
  Geometry& operator=(const Geometry&) = delete;
};

namespace {

Polygon ring_points(const GEOSGeometry* ring) {
  Polygon out = detail::line_points(ring);
  if (!out.empty()) out.pop_back();  // the last point closes the ring
  if (signed_area_m2(out) < 0) std::reverse(out.begin(), out.end());
  return out;
}

/// Calls f on every polygon, or every line, of a geometry and of the collections in it.
template <class F>
void each_part(const GEOSGeometry* g, int type, F&& f) {
  GEOSContextHandle_t h = geos();
  const int id = GEOSGeomTypeId_r(h, g);
  if (id == GEOS_MULTIPOLYGON || id == GEOS_MULTILINESTRING || id == GEOS_GEOMETRYCOLLECTION) {
    const int n = GEOSGetNumGeometries_r(h, g);
    for (int i = 0; i < n; ++i) each_part(GEOSGetGeometryN_r(h, g, i), type, f);
  } else if (id == type && !GEOSisEmpty_r(h, g)) {
    f(g);
  }
}

}  // namespace

Region::Region() : g_(std::make_shared<const Geometry>(GEOSGeom_createEmptyPolygon_r(geos()))) {}

Region::Region(const Polygon& ring) : g_(std::make_shared<const Geometry>(ring_polygon(ring))) {}

Region Region::strip(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width_m) {
  const Eigen::Vector2d d = b - a;
  const double len = d.norm();
  if (len <= 0 || width_m <= 0) return Region();
  const Eigen::Vector2d n = Eigen::Vector2d(-d.y(), d.x()) * (width_m / 2 / len);
  return Region(Polygon{a - n, b - n, b + n, a + n});
}

Region Region::arc_strip(const Eigen::Vector2d& centre, double radius_m, double from_rad, double turn_rad, double width_m) {
  const double outer = radius_m + width_m / 2, inner = std::max(0.0, radius_m - width_m / 2);
  if (width_m <= 0 || turn_rad == 0.0 || !(radius_m > 0)) return Region();
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(turn_rad) / (std::numbers::pi / 360))));
  const auto at = [&](double r, int k) {
    const double a = from_rad + turn_rad * k / n;
    return Eigen::Vector2d(centre + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
  };
  Polygon ring;
  for (int k = 0; k <= n; ++k) ring.push_back(at(outer, k));
  if (inner > 0)
    for (int k = n; k >= 0; --k) ring.push_back(at(inner, k));
  else
    ring.push_back(centre);
  return Region(ring);
}

Region Region::union_of(const std::vector<Region>& parts, double grid_m) {
  if (parts.empty()) return Region();
  GEOSContextHandle_t h = geos();
  std::vector<GEOSGeometry*> clones;
  clones.reserve(parts.size());
  for (const auto& p : parts) clones.push_back(GEOSGeom_clone_r(h, p.g_->g));
  GEOSGeometry* all = GEOSGeom_createCollection_r(h, GEOS_GEOMETRYCOLLECTION, clones.data(), static_cast<unsigned>(clones.size()));
  GEOSGeometry* u = grid_m > 0 ? GEOSUnaryUnionPrec_r(h, all, grid_m) : GEOSUnaryUnion_r(h, all);
  GEOSGeom_destroy_r(h, all);
  return Region(std::make_shared<const Geometry>(u));
}

Region Region::inset(double d_m) const {
  // Flat caps do not matter for polygons; a mitre limit of 10 keeps every corner down to ~11°.
  return Region(std::make_shared<const Geometry>(GEOSBufferWithStyle_r(geos(), g_->g, -d_m, 8, GEOSBUF_CAP_FLAT, GEOSBUF_JOIN_MITRE, 10.0)));
}

Region Region::minus(const Region& o) const { return Region(std::make_shared<const Geometry>(GEOSDifference_r(geos(), g_->g, o.g_->g))); }
Region Region::intersection(const Region& o) const {
  return Region(std::make_shared<const Geometry>(GEOSIntersection_r(geos(), g_->g, o.g_->g)));
}
Region Region::united(const Region& o) const { return Region(std::make_shared<const Geometry>(GEOSUnion_r(geos(), g_->g, o.g_->g))); }

Region Region::swept(const Eigen::Vector2d& half) const {
  std::vector<Region> parts;
  for (const auto& [ring, holes, area] : polygons()) {
    Polygon lo = ring, hi = ring;
    for (auto& p : lo) p -= half;
    for (auto& p : hi) p += half;
    parts.emplace_back(lo), parts.emplace_back(hi);
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const Eigen::Vector2d& a = ring[k];
      const Eigen::Vector2d& b = ring[(k + 1) % ring.size()];
      const Polygon quad{a - half, b - half, b + half, a + half};
      if (std::abs(signed_area_m2(quad)) > 1e-12) parts.emplace_back(quad);
    }
  }
  return union_of(parts);
}

bool Region::empty() const { return GEOSisEmpty_r(geos(), g_->g) == 1; }

double Region::area_m2() const {
  double a = 0;
  if (GEOSArea_r(geos(), g_->g, &a) != 1) throw std::runtime_error("GEOS could not measure the area of a field region");
  return a;
}

std::vector<Region::Piece> Region::polygons() const {
  std::vector<Piece> out;
  each_part(g_->g, GEOS_POLYGON, [&](const GEOSGeometry* p) {
    double a = 0;
    GEOSArea_r(geos(), p, &a);
    out.push_back({ring_points(GEOSGetExteriorRing_r(geos(), p)), GEOSGetNumInteriorRings_r(geos(), p), a});
  });
  return out;
}

std::vector<Segment> Region::clip(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  GEOSContextHandle_t h = geos();
  GEOSCoordSequence* seq = GEOSCoordSeq_create_r(h, 2, 2);
  GEOSCoordSeq_setXY_r(h, seq, 0, a.x(), a.y());
  GEOSCoordSeq_setXY_r(h, seq, 1, b.x(), b.y());
  const Geometry line(GEOSGeom_createLineString_r(h, seq));
  const Geometry in(GEOSIntersection_r(h, line.g, g_->g));
  const Eigen::Vector2d u = (b - a).normalized();
  std::vector<Segment> out;
  each_part(in.g, GEOS_LINESTRING, [&](const GEOSGeometry* l) {
    const GEOSCoordSequence* s = GEOSGeom_getCoordSeq_r(h, l);
    unsigned n = 0;
    GEOSCoordSeq_getSize_r(h, s, &n);
    double lo = 1e300, hi = -1e300;
    for (unsigned k = 0; k < n; ++k) {
      double x = 0, y = 0;
      GEOSCoordSeq_getXY_r(h, s, k, &x, &y);
      const double t = (Eigen::Vector2d(x, y) - a).dot(u);
      lo = std::min(lo, t), hi = std::max(hi, t);
    }
    if (hi > lo) out.push_back({a + lo * u, a + hi * u});
  });
  std::sort(out.begin(), out.end(), [&](const Segment& p, const Segment& q) { return (p.from - a).dot(u) < (q.from - a).dot(u); });
  // Pieces that touch are one (GEOS may return a line split at a vertex it passes through).
  std::vector<Segment> merged;
  for (const auto& s : out) {
    if (!merged.empty() && (s.from - a).dot(u) <= (merged.back().to - a).dot(u) + 1e-9) {
      if ((s.to - a).dot(u) > (merged.back().to - a).dot(u)) merged.back().to = s.to;
    } else {
      merged.push_back(s);
    }
  }
  return merged;
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> Region::bounds() const {
  if (empty()) return {{0, 0}, {0, 0}};
  GEOSContextHandle_t h = geos();
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  GEOSGeom_getXMin_r(h, g_->g, &x0), GEOSGeom_getYMin_r(h, g_->g, &y0);
  GEOSGeom_getXMax_r(h, g_->g, &x1), GEOSGeom_getYMax_r(h, g_->g, &y1);
  return {{x0, y0}, {x1, y1}};
}

}  // namespace tillsim::field
