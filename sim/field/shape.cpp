// A boundary's checks (GEOS decides validity) and its field frame.
#include "tillsim/field/shape.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include "geos_handle.hpp"

namespace tillsim::field {

namespace {

constexpr double kPi = 3.14159265358979323846;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// The vertex nearest a point (where GEOS locates a crossing).
std::size_t nearest_vertex(const Polygon& v, const Eigen::Vector2d& p) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < v.size(); ++k)
    if ((v[k] - p).squaredNorm() < (v[best] - p).squaredNorm()) best = k;
  return best;
}

/// GEOS's verdict on the ring, or nothing when it is a valid polygon.
std::optional<BoundaryProblem> geos_validity(const Polygon& v) {
  GEOSContextHandle_t h = detail::geos();
  GEOSCoordSequence* seq = GEOSCoordSeq_create_r(h, static_cast<unsigned>(v.size() + 1), 2);
  for (std::size_t k = 0; k <= v.size(); ++k) {
    const auto& p = v[k % v.size()];
    GEOSCoordSeq_setXY_r(h, seq, static_cast<unsigned>(k), p.x(), p.y());
  }
  GEOSGeometry* ring = GEOSGeom_createLinearRing_r(h, seq);  // takes the sequence
  if (!ring) return BoundaryProblem{std::nullopt, "is not a closed ring GEOS can build"};
  GEOSGeometry* polygon = GEOSGeom_createPolygon_r(h, ring, nullptr, 0);  // takes the ring
  if (!polygon) return BoundaryProblem{std::nullopt, "is not a polygon GEOS can build"};
  char* reason = nullptr;
  GEOSGeometry* location = nullptr;
  const char valid = GEOSisValidDetail_r(h, polygon, 0, &reason, &location);
  GEOSGeom_destroy_r(h, polygon);
  if (valid == 1) return std::nullopt;
  BoundaryProblem problem{std::nullopt, "is not a valid polygon"};
  if (reason) {
    problem.message = fmt::format("is not a simple polygon: {}", reason);
    GEOSFree_r(h, reason);
  }
  if (location) {
    double x = 0, y = 0;
    if (GEOSGeomGetX_r(h, location, &x) == 1 && GEOSGeomGetY_r(h, location, &y) == 1) {
      // The edges through the point, where it is a crossing; else the vertex nearest it.
      const Eigen::Vector2d at{x, y};
      const std::size_t n = v.size();
      std::vector<std::size_t> through;
      for (std::size_t k = 0; k < n; ++k)
        if (point_segment(at, v[k], v[(k + 1) % n]) <= 1e-6) through.push_back(k);
      // Two edges that follow each other meet at their shared vertex as every ring's do: the pair
      // to name is one that meets elsewhere (a vertex on another edge, a crossing), or else two
      // that overlap (a spike, the ring running back along itself).
      const auto shared = [&](std::size_t i, std::size_t j) -> std::optional<std::size_t> {
        if ((i + 1) % n == j) return j;
        if ((j + 1) % n == i) return i;
        return std::nullopt;
      };
      std::optional<std::pair<std::size_t, std::size_t>> pair;
      for (std::size_t a = 0; a < through.size() && !pair; ++a)
        for (std::size_t b = a + 1; b < through.size() && !pair; ++b) {
          const auto at_vertex = shared(through[a], through[b]);
          if (!at_vertex || (v[*at_vertex] - at).norm() > 1e-6) pair = {through[a], through[b]};
        }
      if (!pair && through.size() >= 2) pair = {through[0], through[1]};
      if (pair) {
        const std::size_t i = pair->first, j = pair->second;
        // The vertex to blame: one of theirs lying on the other edge, else the first edge's start.
        problem.vertex = i;
        for (const std::size_t k : {i, (i + 1) % n, j, (j + 1) % n})
          if ((v[k] - at).norm() <= 1e-6) problem.vertex = k;
        // Overlapping: on one line, sharing more than a point of it.
        const Eigen::Vector2d di = v[(i + 1) % n] - v[i];
        const auto along = [&](const Eigen::Vector2d& p) { return (p - v[i]).dot(di) / di.norm(); };
        const auto off = [&](const Eigen::Vector2d& p) { return std::abs(cross(di, p - v[i])) / di.norm(); };
        const double a0 = along(v[j]), a1 = along(v[(j + 1) % n]);
        const bool overlap = off(v[j]) <= 1e-6 && off(v[(j + 1) % n]) <= 1e-6 &&
                             std::min(di.norm(), std::max(a0, a1)) - std::max(0.0, std::min(a0, a1)) > 1e-6;
        if (overlap)
          problem.message += fmt::format(" at ({:.6g}, {:.6g}), where edges {} and {} overlap", x, y, i, j);
        else if (const std::size_t k = *problem.vertex; (v[k] - at).norm() <= 1e-6 && k != i && k != (i + 1) % n)
          problem.message += fmt::format(" at ({:.6g}, {:.6g}), where vertex {} touches edge {}", x, y, k, i);
        else if ((v[k] - at).norm() <= 1e-6 && k != j && k != (j + 1) % n)
          problem.message += fmt::format(" at ({:.6g}, {:.6g}), where vertex {} touches edge {}", x, y, k, j);
        else
          problem.message += fmt::format(" at ({:.6g}, {:.6g}), where edges {} and {} meet", x, y, i, j);
      } else {
        problem.vertex = nearest_vertex(v, at);
        problem.message += fmt::format(" at ({:.6g}, {:.6g}), next to vertex {}", x, y, *problem.vertex);
      }
    }
    GEOSGeom_destroy_r(h, location);
  }
  return problem;
}

}  // namespace

std::vector<BoundaryProblem> check_boundary(const Polygon& v) {
  std::vector<BoundaryProblem> problems;
  if (v.size() < 3) return {{std::nullopt, fmt::format("needs at least 3 vertices (got {})", v.size())}};
  if (v.size() > kMaxBoundaryVertices)
    return {{std::nullopt, fmt::format("has {} vertices; at most {} are allowed", v.size(), kMaxBoundaryVertices)}};
  for (std::size_t k = 0; k < v.size(); ++k)
    if (!std::isfinite(v[k].x()) || !std::isfinite(v[k].y())) problems.push_back({k, fmt::format("vertex {} is not a finite point", k)});
  if (!problems.empty()) return problems;
  for (std::size_t k = 0; k < v.size(); ++k)
    if (v[k] == v[(k + 1) % v.size()])
      problems.push_back({(k + 1) % v.size(), fmt::format("vertex {} repeats vertex {}", (k + 1) % v.size(), k)});
  if (!problems.empty()) return problems;
  Eigen::Vector2d lo = v[0], hi = v[0];
  for (const auto& p : v) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  if ((hi - lo).maxCoeff() > kMaxBoundaryExtentM)
    return {{std::nullopt, fmt::format("spans {:.6g} m × {:.6g} m; a field may span at most {:g} m", hi.x() - lo.x(),
                                       hi.y() - lo.y(), kMaxBoundaryExtentM)}};
  // Every vertex on one line encloses nothing: GEOS would call it a self-intersection at some
  // vertex, which names no edge that is to blame.
  std::size_t far = 0;
  for (std::size_t k = 1; k < v.size(); ++k)
    if ((v[k] - v[0]).squaredNorm() > (v[far] - v[0]).squaredNorm()) far = k;
  if (std::all_of(v.begin(), v.end(), [&](const Eigen::Vector2d& p) {
        return std::abs(cross(v[far] - v[0], p - v[0])) <= 1e-6 * (v[far] - v[0]).norm();  // within a micrometre of the line
      }))
    return {{std::nullopt, "encloses 0 m²: its vertices all lie on one line"}};
  // GEOS first: a bow tie's signed area is near nothing too, but what is wrong with it is the crossing.
  if (auto p = geos_validity(v)) return {std::move(*p)};
  if (const double area_m2 = std::abs(signed_area_m2(v)); area_m2 < kMinBoundaryAreaM2)
    return {{std::nullopt, fmt::format("encloses {:.6g} m²; a field must have at least {:g} m² (are its vertices on one line?)",
                                       area_m2, kMinBoundaryAreaM2)}};
  return problems;
}

double longest_edge_angle_deg(const Polygon& v) {
  std::size_t best = 0;
  double best_len = -1;
  for (std::size_t k = 0; k < v.size(); ++k)
    if (const double len = (v[(k + 1) % v.size()] - v[k]).norm(); len > best_len) best = k, best_len = len;
  const Eigen::Vector2d d = v[(best + 1) % v.size()] - v[best];
  // Axis-parallel edges give their angle exactly, so that a rectangle given by its corners is
  // framed without rounding.
  if (d.x() == 0) return 90.0;
  if (d.y() == 0) return 0.0;
  double deg = std::atan2(d.y(), d.x()) * 180.0 / kPi;
  deg = std::fmod(deg, 180.0);
  return deg < 0 ? deg + 180.0 : deg;
}

double signed_area_m2(const Polygon& v) {
  double twice = 0.0;
  for (std::size_t k = 0; k < v.size(); ++k) twice += cross(v[k], v[(k + 1) % v.size()]);
  return twice / 2;
}

double point_segment(const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (q - (a + t * ab)).norm();
}

Eigen::Vector2d Frame::along() const {
  // The axis directions exactly (cos 90° is not 0 in floating point).
  if (driving_angle_deg == 90.0) return {0.0, 1.0};
  if (driving_angle_deg == 0.0) return {1.0, 0.0};
  const double a = driving_angle_deg * kPi / 180.0;
  return {std::cos(a), std::sin(a)};
}

Eigen::Vector2d Frame::across() const {
  const Eigen::Vector2d d = along();
  return {d.y(), 0.0 - d.x()};  // (0 - 0 is +0, where -0 would print as -0)
}

Eigen::Vector2d Frame::to_frame(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d r = p - origin_m;
  return {r.dot(across()), r.dot(along())};
}

Eigen::Vector2d Frame::from_frame(const Eigen::Vector2d& q) const { return origin_m + q.x() * across() + q.y() * along(); }

const char* compass(const Eigen::Vector2d& d) {
  static constexpr std::array<const char*, 8> kNames{"E", "NE", "N", "NW", "W", "SW", "S", "SE"};
  const double deg = std::atan2(d.y(), d.x()) * 180.0 / kPi;
  const auto sector = static_cast<long>(std::floor((deg + 22.5) / 45.0));
  return kNames[static_cast<std::size_t>(((sector % 8) + 8) % 8)];
}

FramedBoundary frame_boundary(const Polygon& v, double driving_angle_deg) {
  FramedBoundary out;
  double a = std::fmod(driving_angle_deg, 180.0);
  if (a < 0) a += 180.0;
  out.frame.driving_angle_deg = a == 0.0 ? 0.0 : a;  // -0 is 0
  // The frame with its origin at the boundary's (0, 0), then moved to the bounding box's corner.
  Eigen::Vector2d lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Eigen::Vector2d hi = -lo;
  for (const auto& p : v) {
    out.vertices.push_back(out.frame.to_frame(p));
    lo = lo.cwiseMin(out.vertices.back()), hi = hi.cwiseMax(out.vertices.back());
  }
  out.frame.origin_m = out.frame.from_frame(lo);
  for (auto& q : out.vertices) q -= lo;
  // To the nanometre: a turned rectangle's sides come out as 49.99999999999841 m from rounding
  // alone, which would show in every output; no field is known to a nanometre.
  const auto nm = [](double m) { return std::round(m * 1e9) / 1e9; };
  out.width_m = nm(hi.x() - lo.x());
  out.length_m = nm(hi.y() - lo.y());

  // A rectangle: every vertex near a side of the box, and each of the four corners at a vertex.
  const double tol = kRectangleToleranceM;
  const auto side_of = [&](const Eigen::Vector2d& q, int side) {
    switch (side) {
      case 0: return std::abs(q.y()) <= tol;
      case 1: return std::abs(q.x() - out.width_m) <= tol;
      case 2: return std::abs(q.y() - out.length_m) <= tol;
      default: return std::abs(q.x()) <= tol;
    }
  };
  bool rectangle = true;
  for (const auto& q : out.vertices) rectangle = rectangle && (side_of(q, 0) || side_of(q, 1) || side_of(q, 2) || side_of(q, 3));
  const std::array<Eigen::Vector2d, 4> corners{Eigen::Vector2d{0, 0}, {out.width_m, 0}, {out.width_m, out.length_m}, {0, out.length_m}};
  for (const auto& c : corners)
    rectangle = rectangle && std::any_of(out.vertices.begin(), out.vertices.end(), [&](const auto& q) { return (q - c).norm() <= tol; });
  // And its area the box's (a simple polygon with its vertices on the box's border, all four
  // corners among them, is the box; the area rules out what the border check alone would allow).
  rectangle = rectangle && std::abs(std::abs(signed_area_m2(out.vertices)) - out.width_m * out.length_m) <=
                               2 * tol * (out.width_m + out.length_m);
  out.rectangle = rectangle;
  const double turn = signed_area_m2(v) < 0 ? -1.0 : 1.0;  // outward is right of a counter-clockwise edge
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Eigen::Vector2d t = v[(k + 1) % v.size()] - v[k];
    out.edge_names.push_back(fmt::format("edge {} ({})", k, compass(turn * Eigen::Vector2d(t.y(), -t.x()))));
  }
  if (!rectangle) return out;

  // Name each side by the given edge that lies along it, the longest where several do.
  const std::array<Eigen::Vector2d, 4> outward{Eigen::Vector2d{0, -1}, {1, 0}, {0, 1}, {-1, 0}};
  for (int side = 0; side < 4; ++side) {
    std::size_t best = 0;
    double best_len = -1;
    for (std::size_t k = 0; k < v.size(); ++k) {
      const auto& q0 = out.vertices[k];
      const auto& q1 = out.vertices[(k + 1) % v.size()];
      if (side_of(q0, side) && side_of(q1, side) && (q1 - q0).norm() > best_len) best = k, best_len = (q1 - q0).norm();
    }
    const Eigen::Vector2d facing = out.frame.from_frame(outward[static_cast<std::size_t>(side)]) - out.frame.origin_m;
    out.side_names.push_back(fmt::format("edge {} ({})", best, compass(facing)));
  }
  return out;
}

}  // namespace tillsim::field
