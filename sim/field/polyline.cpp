// Polylines: arc length, fitted directions, offsets (GEOS) and crossings.
#include "tillsim/field/polyline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

#include "geos_handle.hpp"

namespace tillsim::field {

namespace {

using Eigen::Vector2d;

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// The arc length at each point.
std::vector<double> arc_lengths(const Polyline& line) {
  std::vector<double> s(line.size(), 0.0);
  for (std::size_t k = 1; k < line.size(); ++k) s[k] = s[k - 1] + (line[k] - line[k - 1]).norm();
  return s;
}

/// The segment that arc length s lies on (the one after a vertex; the last at the end).
std::size_t segment_at(const std::vector<double>& s, double at) {
  const auto it = std::upper_bound(s.begin(), s.end(), at);
  const std::size_t k = it == s.begin() ? 0 : static_cast<std::size_t>(it - s.begin()) - 1;
  return std::min(k, s.size() - 2);
}

/// The direction of the segment at arc length `at`, or of the nearest one with a length.
Vector2d segment_dir(const Polyline& line, const std::vector<double>& s, double at) {
  const std::size_t k = segment_at(s, at);
  for (std::size_t d = 0; d < line.size(); ++d) {  // the nearest segment with a length, after then before
    if (k + d + 1 < line.size())
      if (const Vector2d v = line[k + d + 1] - line[k + d]; v.squaredNorm() > 0) return v.normalized();
    if (d <= k)
      if (const Vector2d v = line[k - d + 1] - line[k - d]; v.squaredNorm() > 0) return v.normalized();
  }
  return {1.0, 0.0};
}

Vector2d at_length(const Polyline& line, const std::vector<double>& s, double at) {
  const std::size_t k = segment_at(s, at);
  const double len = s[k + 1] - s[k];
  const double t = len > 0 ? std::clamp((at - s[k]) / len, 0.0, 1.0) : 0.0;
  return line[k] + t * (line[k + 1] - line[k]);
}

void check_finite(const Polyline& line) {
  for (const auto& p : line)
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) throw std::invalid_argument("a polyline's point is not finite");
}

}  // namespace

double length_m(const Polyline& line) { return line.size() < 2 ? 0.0 : arc_lengths(line).back(); }

double nearest_s(const Polyline& line, const Vector2d& q) {
  double best = std::numeric_limits<double>::infinity(), at = 0.0, s = 0.0;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Vector2d a = line[i], d = line[i + 1] - a;
    const double len = d.norm();
    const double t = len > 0 ? std::clamp((q - a).dot(d) / (len * len), 0.0, 1.0) : 0.0;
    if (const double e = (a + t * d - q).norm(); e < best) best = e, at = s + t * len;
    s += len;
  }
  return at;
}

Polyline slice(const Polyline& line, double from_m, double to_m) {
  if (line.empty() || from_m > to_m) return {};
  if (line.size() == 1) return {line[0]};
  const std::vector<double> s = arc_lengths(line);
  const double lo = std::clamp(from_m, 0.0, s.back()), hi = std::clamp(to_m, 0.0, s.back());
  Polyline out{at_length(line, s, lo)};
  for (std::size_t k = 0; k < line.size(); ++k)
    if (s[k] > lo && s[k] < hi) out.push_back(line[k]);
  if (hi > lo) out.push_back(at_length(line, s, hi));
  return out;
}

Tangent fit_line(const Polyline& line, double from_m, double to_m) {
  if (line.size() < 2) return {line.empty() ? Vector2d(0, 0) : line[0], {1.0, 0.0}};
  const std::vector<double> s = arc_lengths(line);
  const double lo = std::clamp(std::min(from_m, to_m), 0.0, s.back()), hi = std::clamp(std::max(from_m, to_m), 0.0, s.back());
  if (!(hi > lo)) return {at_length(line, s, lo), segment_dir(line, s, lo)};
  // Moments of the stretch as a curve, about its first point (against cancellation): for a
  // segment p → q of length l, ∫x = l(p + q)/2 and ∫x xᵀ = l((p pᵀ + q qᵀ)/3 + (p qᵀ + q pᵀ)/6).
  const Vector2d origin = at_length(line, s, lo), last = at_length(line, s, hi);
  double total = 0, mx = 0, my = 0, xx = 0, xy = 0, yy = 0;
  for (std::size_t k = segment_at(s, lo); k + 1 < line.size() && s[k] < hi; ++k) {
    const double a = std::max(lo, s[k]), b = std::min(hi, s[k + 1]);
    if (!(b > a)) continue;
    const Vector2d p = at_length(line, s, a) - origin, q = at_length(line, s, b) - origin;
    const double l = b - a;
    total += l;
    mx += l * (p.x() + q.x()) / 2, my += l * (p.y() + q.y()) / 2;
    xx += l * ((p.x() * p.x() + q.x() * q.x()) / 3 + p.x() * q.x() / 3);
    yy += l * ((p.y() * p.y() + q.y() * q.y()) / 3 + p.y() * q.y() / 3);
    xy += l * ((p.x() * p.y() + q.x() * q.y()) / 3 + (p.x() * q.y() + q.x() * p.y()) / 6);
  }
  const Vector2d mean(mx / total, my / total);
  const double cxx = xx / total - mean.x() * mean.x(), cyy = yy / total - mean.y() * mean.y(), cxy = xy / total - mean.x() * mean.y();
  const double angle = 0.5 * std::atan2(2 * cxy, cxx - cyy);
  Vector2d dir(std::cos(angle), std::sin(angle));
  // Along the polyline: the chord of the stretch, or where it closes on itself, its first segment.
  Vector2d along = last - origin;
  if (along.squaredNorm() < 1e-18 * total * total) along = segment_dir(line, s, lo);
  if (dir.dot(along) < 0) dir = -dir;
  return {origin + mean, dir};
}

Tangent point_at(const Polyline& line, double s_m, double fit_m) {
  if (line.size() < 2 || length_m(line) <= 0) return {line.empty() ? Vector2d(0, 0) : line[0], {1.0, 0.0}};
  const std::vector<double> s = arc_lengths(line);
  const double at = std::clamp(s_m, 0.0, s.back());
  const Vector2d p = at_length(line, s, at);
  if (fit_m > 0) return {p, fit_line(line, at - fit_m / 2, at + fit_m / 2).dir};
  return {p, segment_dir(line, s, at)};
}

Polyline offset(const Polyline& line, double d_m, double extend_m, double fit_m) {
  check_finite(line);
  if (!std::isfinite(d_m) || !std::isfinite(extend_m) || !std::isfinite(fit_m) || extend_m < 0)
    throw std::invalid_argument("offset: the distances must be finite and extend_m ≥ 0");
  // Repeated points carry nothing and GEOS's offset need not take them.
  Polyline clean;
  for (const auto& p : line)
    if (clean.empty() || p != clean.back()) clean.push_back(p);
  if (clean.size() < 2) return {};
  const bool closed = clean.size() >= 4 && clean.front() == clean.back();
  Polyline out;
  if (d_m == 0.0) {
    out = clean;
  } else {
    const detail::GeometryPtr g(detail::line_string(clean));
    if (!g) return {};
    const detail::GeometryPtr moved(GEOSOffsetCurve_r(detail::geos(), g.get(), d_m, 8, GEOSBUF_JOIN_MITRE, kOffsetMitreLimit));
    if (!moved) throw std::runtime_error("GEOS could not offset a polyline");
    // A line string for a line string (GEOS 3.11); should parts come, the longest is the offset.
    const int parts = GEOSGetNumGeometries_r(detail::geos(), moved.get());
    double best = -1;
    for (int i = 0; i < parts; ++i) {
      const GEOSGeometry* part = GEOSGetGeometryN_r(detail::geos(), moved.get(), i);
      if (GEOSGeomTypeId_r(detail::geos(), part) != GEOS_LINESTRING) continue;
      Polyline pts = detail::line_points(part);
      if (const double len = length_m(pts); len > best) best = len, out = std::move(pts);
    }
    if (out.size() < 2) return {};
  }
  if (closed || extend_m <= 0) return out;
  const double len = length_m(clean);
  const Vector2d first_dir = fit_m > 0 ? fit_line(clean, 0, fit_m).dir : Vector2d((clean[1] - clean[0]).normalized());
  const Vector2d last_dir = fit_m > 0 ? fit_line(clean, len - fit_m, len).dir
                                      : Vector2d((clean.back() - clean[clean.size() - 2]).normalized());
  out.insert(out.begin(), Vector2d(out.front() - extend_m * first_dir));
  out.push_back(out.back() + extend_m * last_dir);
  return out;
}

std::vector<Crossing> intersections(const Polyline& a, const Polyline& b) {
  constexpr double kJointM = 1e-9;
  std::vector<Crossing> out;
  if (a.size() < 2 || b.size() < 2) return out;
  const std::vector<double> sa = arc_lengths(a), sb = arc_lengths(b);
  // Boxes of runs of segments first, so that long polylines meet in about n + m tests, not n·m.
  constexpr std::size_t kRun = 32;
  struct Box {
    Vector2d lo, hi;
    std::size_t first, last;  // segments first … last − 1
  };
  const auto boxes = [](const Polyline& l) {
    std::vector<Box> bs;
    for (std::size_t k = 0; k + 1 < l.size(); k += kRun) {
      Box box{l[k], l[k], k, std::min(k + kRun, l.size() - 1)};
      for (std::size_t j = k; j <= box.last; ++j) box.lo = box.lo.cwiseMin(l[j]), box.hi = box.hi.cwiseMax(l[j]);
      bs.push_back(box);
    }
    return bs;
  };
  const auto overlap = [](const Vector2d& lo1, const Vector2d& hi1, const Vector2d& lo2, const Vector2d& hi2) {
    return lo1.x() <= hi2.x() && lo2.x() <= hi1.x() && lo1.y() <= hi2.y() && lo2.y() <= hi1.y();
  };
  const std::vector<Box> ba = boxes(a), bb = boxes(b);
  const auto add = [&](std::size_t i, double t, std::size_t j, double u) {
    const Vector2d p = a[i] + t * (a[i + 1] - a[i]);
    out.push_back({p, sa[i] + t * (sa[i + 1] - sa[i]), sb[j] + u * (sb[j + 1] - sb[j])});
  };
  for (const Box& x : ba)
    for (const Box& y : bb) {
      if (!overlap(x.lo, x.hi, y.lo, y.hi)) continue;
      for (std::size_t i = x.first; i < x.last; ++i) {
        const Vector2d p = a[i], r = a[i + 1] - a[i];
        for (std::size_t j = y.first; j < y.last; ++j) {
          const Vector2d q = b[j], v = b[j + 1] - b[j];
          // A crossing at a joint of either line is kept within a nanometre of rounding (else a
          // line through a corner of the other could slip between its two segments).
          const Vector2d pad = Vector2d::Constant(kJointM);
          if (!overlap(p.cwiseMin(a[i + 1]) - pad, p.cwiseMax(a[i + 1]) + pad, q.cwiseMin(b[j + 1]), q.cwiseMax(b[j + 1]))) continue;
          const double den = cross(r, v);
          const double scale = r.norm() * v.norm();
          if (std::abs(den) > 1e-12 * scale) {
            const double t = cross(q - p, v) / den, u = cross(q - p, r) / den;
            const double et = kJointM / std::max(r.norm(), kJointM), eu = kJointM / std::max(v.norm(), kJointM);
            if (t >= -et && t <= 1 + et && u >= -eu && u <= 1 + eu) add(i, std::clamp(t, 0.0, 1.0), j, std::clamp(u, 0.0, 1.0));
            continue;
          }
          // Parallel: they meet only on one line, where the overlap's ends are the points.
          const double rr = r.squaredNorm(), vv = v.squaredNorm();
          if (rr == 0 && vv == 0) {
            if (p == q) add(i, 0, j, 0);
            continue;
          }
          if (rr == 0 || vv == 0) {  // a segment of no length: a point on the other or not
            const Vector2d& pt = rr == 0 ? p : q;
            const Vector2d& o = rr == 0 ? q : p;
            const Vector2d& d = rr == 0 ? v : r;
            const double w = (pt - o).dot(d) / d.squaredNorm();
            if (w >= 0 && w <= 1 && std::abs(cross(pt - o, d)) <= 1e-12 * d.squaredNorm()) {
              if (rr == 0) add(i, 0, j, w);
              else add(i, w, j, 0);
            }
            continue;
          }
          if (std::abs(cross(q - p, r)) > 1e-12 * rr) continue;  // parallel, apart
          const double t0 = (q - p).dot(r) / rr, t1 = (b[j + 1] - p).dot(r) / rr;
          const double lo = std::max(0.0, std::min(t0, t1)), hi = std::min(1.0, std::max(t0, t1));
          if (lo > hi) continue;
          for (const double t : {lo, hi}) {
            const Vector2d pt = p + t * r;
            add(i, t, j, std::clamp((pt - q).dot(v) / vv, 0.0, 1.0));
            if (hi == lo) break;
          }
        }
      }
    }
  std::sort(out.begin(), out.end(), [](const Crossing& x, const Crossing& y) { return std::tie(x.s_a_m, x.s_b_m) < std::tie(y.s_a_m, y.s_b_m); });
  // A point where segments end is found by both of them.
  std::vector<Crossing> unique;
  for (const auto& c : out)
    if (unique.empty() || std::abs(c.s_a_m - unique.back().s_a_m) > 1e-9 || std::abs(c.s_b_m - unique.back().s_b_m) > 1e-9)
      unique.push_back(c);
  return unique;
}

}  // namespace tillsim::field
