#pragma once
// The GEOS context of the calling thread: the reentrant API keeps threads apart, and one handle a
// thread serves every geometry it builds (sweeps plan field after field on one thread).
#include <geos_c.h>

#include <memory>
#include <vector>

#include <Eigen/Core>

namespace tillsim::field::detail {

[[nodiscard]] GEOSContextHandle_t geos();

/// Owns a geometry of the calling thread's context (null stays null).
struct GeometryDeleter {
  void operator()(GEOSGeometry* g) const { GEOSGeom_destroy_r(geos(), g); }
};
using GeometryPtr = std::unique_ptr<GEOSGeometry, GeometryDeleter>;

/// The polygon of a ring of vertices (not closed, either orientation); null when GEOS cannot build it.
[[nodiscard]] GEOSGeometry* ring_polygon(const std::vector<Eigen::Vector2d>& v);
/// The line string through the points; null when GEOS cannot build it (fewer than two).
[[nodiscard]] GEOSGeometry* line_string(const std::vector<Eigen::Vector2d>& points);
/// Every point of a line string or linear ring, in order (a ring's closing point included).
[[nodiscard]] std::vector<Eigen::Vector2d> line_points(const GEOSGeometry* line);

}  // namespace tillsim::field::detail
