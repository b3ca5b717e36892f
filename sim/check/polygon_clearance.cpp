// The polygon clearance checker: the footprint swept along a path against any simple polygon
// (with holes), exactly, through the boundary index's grid (boundary_index.hpp says how). Every
// point of the footprint or of the boundary moves, relative to the other, on a line (along a
// straight) or a circle about the turn centre (along an arc), so each distance it needs between a
// point and a segment over a stretch of path has a closed form: its least value, its largest, and
// when the point passes through the segment's line.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "polygon_index.hpp"

namespace tillsim::check {

namespace {

using poly::Box;
using poly::cross;
using poly::kInf;
using poly::point_segment;
using V = poly::V;
using Impl = BoundaryIndex::Impl;

/// A vertex past the bund by no more than this touches it, as the sampled checkers count it.
constexpr double kOnTheBund_m = 1e-9;
/// A point within this of a segment over a stretch may pass through it there.
constexpr double kContact_m = 1e-9;
/// The outside search stops where no pose of a stretch can be deeper than the deepest found by
/// more than this, or the stretch is shorter than kMinStretch_m.
constexpr double kTolerance_m = 1e-5;
constexpr double kMinStretch_m = 1e-5;
/// Stretches of path (chunks) checked at once: at most this long and this much turn, so that the
/// box swept over one holds few edges, and each arc of a chunk spans less than half a circle.
constexpr double kMaxChunkTurn_rad = std::numbers::pi / 4;

V rotate(const V& v, double c, double s) { return {c * v.x() - s * v.y(), s * v.x() + c * v.y()}; }

/// A point's motion along one segment, t the distance driven from the segment's start: on a line,
/// o + t·d; on a circle about o, o + R(w·t)·d.
struct Track {
  V o{0, 0}, d{0, 0};
  double w = 0.0;
  double rho = 0.0;  ///< the circle's radius, |d|
  bool back = false; ///< turning against the segment's curvature (a field point in the vehicle frame)
  [[nodiscard]] bool arc() const { return w != 0.0; }
  [[nodiscard]] V at(double t) const { return arc() ? o + rotate(d, std::cos(w * t), std::sin(w * t)) : V(o + t * d); }
  /// The same with cos and sin of the segment's turn by t given (one pair for every track).
  [[nodiscard]] V at(double t, double c, double s) const { return arc() ? o + rotate(d, c, back ? -s : s) : V(o + t * d); }
};

/// cos and sin of the segment's heading change after t.
struct Turned {
  double c = 1.0, s = 0.0;
};

/// When, from t0 on, an arc track's bearing from its centre is u's, if by t1 (±slack): the arcs
/// here span less than half a circle, so the signed angle from the bearing at t0 decides.
std::optional<double> arc_time(const Track& tr, double t0, double t1, const V& u0, const V& u, double slack = 0.0) {
  const double dt = std::atan2(cross(u0, u), u0.dot(u)) / tr.w;
  if (dt < -slack || dt > t1 - t0 + slack) return std::nullopt;
  return std::clamp(t0 + dt, t0, t1);
}

/// An arc track from t0 to t1 (less than half a circle): whether a bearing lies on it is two signs.
struct Span {
  const Track& tr;
  double t0, t1;
  V u0, u1;
  double sense;
  Span(const Track& track, double a, double b, const V& p0, const V& p1)
      : tr(track), t0(a), t1(b), u0(p0 - track.o), u1(p1 - track.o), sense(track.w > 0 ? 1.0 : -1.0) {}
  [[nodiscard]] bool holds(const V& u) const { return sense * cross(u0, u) >= 0 && sense * cross(u, u1) >= 0; }
  [[nodiscard]] double time(const V& u) const { return *arc_time(tr, t0, t1, u0, u, kInf); }
  [[nodiscard]] std::optional<double> when(const V& u) const {
    if (!holds(u)) return std::nullopt;
    return time(u);
  }
};

struct Hit {
  double d;
  double t;
};

/// A track from t0 to t1 with its ends, and its box (an arc's chord box grown by its sagitta).
struct Stretch {
  const Track& tr;
  double t0, t1;
  V p0, p1;
  Box box;
  Stretch(const Track& track, double a, double b) : Stretch(track, a, b, track.at(a), track.at(b)) {}
  Stretch(const Track& track, double a, double b, const Turned& ra, const Turned& rb)
      : Stretch(track, a, b, track.at(a, ra.c, ra.s), track.at(b, rb.c, rb.s)) {}
  Stretch(const Track& track, double a, double b, const V& pa, const V& pb) : tr(track), t0(a), t1(b), p0(pa), p1(pb) {
    box.add(p0), box.add(p1);
    if (tr.arc()) box = box.expanded(tr.rho * (1.0 - std::cos(0.5 * std::abs(tr.w) * (t1 - t0))));
  }
};

/// The least distance from the track between t0 and t1 to the segment [a, b], and the first t
/// where it is reached. Closed form: an end of the track against the segment, an end of the
/// segment against the track, a crossing (0), or, on a circle, the points where its normal is the
/// segment's.
Hit min_distance(const Stretch& st, const V& a, const V& b) {
  const Track& tr = st.tr;
  const double t0 = st.t0, t1 = st.t1;
  const V& p0 = st.p0;
  const V& p1 = st.p1;
  Hit best{point_segment(p0, a, b), t0};
  auto take = [&](double d, double t) {
    if (d < best.d || (d == best.d && t < best.t)) best = {d, t};
  };
  take(point_segment(p1, a, b), t1);
  if (!tr.arc()) {
    const double o1 = cross(b - a, p0 - a), o2 = cross(b - a, p1 - a);
    const double o3 = cross(p1 - p0, a - p0), o4 = cross(p1 - p0, b - p0);
    if (((o1 < 0 && o2 > 0) || (o1 > 0 && o2 < 0)) && ((o3 < 0 && o4 > 0) || (o3 > 0 && o4 < 0)))
      take(0.0, t0 + (t1 - t0) * o1 / (o1 - o2));
    for (const V* q : {&a, &b}) {
      double u = 0.0;
      const double d = point_segment(*q, p0, p1, &u);
      take(d, t0 + u * (t1 - t0));
    }
    return best;
  }
  // On the circle: the time of a bearing only for a candidate that could be the least.
  const Span span(tr, t0, t1, p0, p1);
  auto take_at = [&](double d, const V& u) {
    if (d <= best.d && span.holds(u)) take(d, span.time(u));
  };
  for (const V* q : {&a, &b}) {
    const V dq = *q - tr.o;
    const double r = dq.norm();
    if (r > 0) take_at(std::abs(r - tr.rho), dq);
  }
  const V ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0) return best;
  const V n = V(-ab.y(), ab.x()) / std::sqrt(len2);
  for (const double side : {1.0, -1.0}) {
    const V q = tr.o + side * tr.rho * n;
    const double u = (q - a).dot(ab) / len2;
    if (u >= 0 && u <= 1) take_at(std::abs(n.dot(q - a)), side * n);
  }
  // The circle through the segment.
  const V ao = a - tr.o;
  const double B = ab.dot(ao), C = ao.squaredNorm() - tr.rho * tr.rho;
  const double disc = B * B - len2 * C;
  if (disc >= 0) {
    const double sq = std::sqrt(disc);
    for (const double u : {(-B - sq) / len2, (-B + sq) / len2})
      if (u >= 0 && u <= 1) take_at(0.0, ao + u * ab);
  }
  return best;
}

/// The largest distance from the track between t0 and t1 to the segment [a, b], and where. On a
/// line the distance to a convex set is convex: an end. On a circle also where the bearing from
/// the centre is an end's of the segment, its opposite, or the segment's normal.
Hit max_distance(const Stretch& st, const V& a, const V& b) {
  Hit best{point_segment(st.p0, a, b), st.t0};
  if (const double d1 = point_segment(st.p1, a, b); d1 > best.d) best = {d1, st.t1};
  if (!st.tr.arc()) return best;
  const Span span(st.tr, st.t0, st.t1, st.p0, st.p1);
  const V& o = st.tr.o;
  const V ab = b - a;
  const V n = ab.squaredNorm() > 0 ? V(V(-ab.y(), ab.x()).normalized()) : V(1, 0);
  for (const V& u : {V(a - o), V(o - a), V(b - o), V(o - b), n, V(-n)})
    if (u.squaredNorm() > 0 && span.holds(u))
      if (const double d = point_segment(o + st.tr.rho * u.normalized(), a, b); d > best.d) best = {d, span.time(u)};
  return best;
}

/// The largest of n·(x − a) for x on the track between t0 and t1, and where.
Hit max_along(const Stretch& st, const V& n, const V& a) {
  Hit best{n.dot(st.p0 - a), st.t0};
  if (const double f1 = n.dot(st.p1 - a); f1 > best.d) best = {f1, st.t1};
  if (st.tr.arc())
    if (const auto t = Span(st.tr, st.t0, st.t1, st.p0, st.p1).when(n)) best = {std::max(best.d, n.dot(st.tr.o - a) + st.tr.rho), *t};
  return best;
}

/// Where between t0 and t1 (±slack) the track passes through the line of [a, b] (normal n) at a
/// point of the segment: the only places where a footprint vertex can cross a bund or a field
/// corner a part's side.
void crossings(const Track& tr, double t0, double t1, const V& n, const V& a, const V& b, std::vector<double>& out) {
  const double slack = 1e-9 * (1.0 + t1 - t0);
  const V ab = b - a;
  auto on_segment = [&](double t) {
    const double u = (tr.at(t) - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300);
    return u >= -1e-9 && u <= 1 + 1e-9;
  };
  const double k = n.dot(tr.o - a);
  if (!tr.arc()) {
    const double slope = n.dot(tr.d);
    if (slope == 0.0) return;  // along the line: through it nowhere, or on it throughout
    const double t = -k / slope;
    if (t >= t0 - slack && t <= t1 + slack) {
      const double tc = std::clamp(t, t0, t1);
      if (on_segment(tc)) out.push_back(tc);
    }
    return;
  }
  // k + ρ·cos(bearing − bearing of n) = 0.
  const double c = -k / tr.rho;
  if (c < -1 || c > 1) return;
  const double alpha = std::acos(c);
  const V u0 = tr.at(t0) - tr.o;
  for (const double s : {alpha, -alpha})
    if (const auto t = arc_time(tr, t0, t1, u0, rotate(n, std::cos(s), std::sin(s)), slack))
      if (on_segment(*t)) out.push_back(*t);
}

/// A footprint part in the vehicle frame.
struct Part {
  std::vector<V> v;       ///< counter-clockwise
  std::vector<V> inward;  ///< side j (v[j] → v[j + 1]): its inward unit normal
  Box box;
};

enum class Kind { clean, straddle, outside };

/// One pose measured as the sampled checkers measure it (sim/check/clearance.cpp,
/// PoseMeasure::general), and what the sweep needs to go on from it.
struct Sample {
  double value = kInf;  ///< exact over the bund; inside, only if measured exactly (else +∞), or 0 straddling
  std::size_t edge = 0;
  Kind kind = Kind::clean;
  std::vector<std::uint32_t> out_vertices;                       ///< footprint vertices outside…
  std::vector<std::uint32_t> out_edges;                          ///< …and the edge each is measured to
  std::vector<std::pair<std::uint32_t, std::uint32_t>> corners;  ///< (reflex vertex, part) inside
};

class Sweep {
 public:
  /// Values of `interest_m` and above need not be exact (a query about a margin); the sweep
  /// stops as soon as a value below `stop_below_m` is found.
  Sweep(const Impl& ix, const vehicle::Footprint& fp, double interest_m, double stop_below_m)
      : ix_(ix), interest_(interest_m), stop_below_(stop_below_m) {
    for (const auto& given : fp.parts) {
      Part part;
      part.v = given;
      const std::size_t n = given.size();
      for (std::size_t j = 0; j < n; ++j) {
        const V t = given[(j + 1) % n] - given[j];
        part.inward.push_back(t.squaredNorm() > 0 ? V(V(-t.y(), t.x()).normalized()) : V(0, 0));
        part.box.add(given[j]);
        body_.push_back(given[j]);
      }
      parts_.push_back(std::move(part));
    }
    placed_.resize(parts_.size());
    best_.value = interest_;
  }

  Clearance run(const path::Path& p) {
    // A first bound that keeps the edges looked at few: the clearance at the start is no more than
    // any footprint vertex's distance to its nearest edge. Every pose after the start, the start
    // included, is measured by the stretch it lies in; the start's measure gives its kind.
    if (interest_ == kInf) {
      place(p.start());
      for (const auto& part : placed_)
        for (const auto& q : part) seed_ = std::min(seed_, ix_.nearest_edge(q).first);
    }
    const Sample& first = measure(p.start(), p.segments().empty());
    take(first.value, first.edge, nullptr, 0.0, 0.0);
    status_ = first.kind, status_edge_ = first.edge, carried_ = true;
    double s0 = 0.0;
    for (const auto& seg : p.segments()) {
      if (stopped_) break;
      segment(seg, s0);
      s0 += seg.length_m;
    }
    // The stretches outside, the one that could reach deepest first: most end at their first bound.
    std::sort(outside_.begin(), outside_.end(), [](const Outside& x, const Outside& y) { return x.bound_m > y.bound_m; });
    for (auto& o : outside_) {
      if (stopped_ || -o.bound_m >= best_.value - kTolerance_m) break;
      if (o.seg != seg_) start_segment(*o.seg, o.s0_m);
      deepest(o);
    }
    Clearance c;
    c.min_clearance_m = best_.value;
    c.edge = best_.edge;
    c.s_m = best_.s;
    c.worst = best_.seg ? best_.seg->at(best_.t) : p.start();
    c.crosses = best_.value < 0.0;
    c.swept_contacts = searched_;
    return c;
  }

  [[nodiscard]] double least() const { return best_.value; }

 private:
  struct Best {
    double value = kInf;
    std::size_t edge = 0;
    const path::Segment* seg = nullptr;
    double t = 0.0, s = 0.0;
  };

  /// Values at and above this need not be exact: the least found so far, or the interest.
  [[nodiscard]] double cap() const { return std::min({best_.value, interest_, seed_}); }

  void take(double value, std::size_t edge, const path::Segment* seg, double t, double s) {
    // The first pose of the least clearance (values within rounding of each other are equal).
    if (!(value < best_.value - 1e-12 || (value <= best_.value + 1e-12 && s < best_.s))) return;
    best_ = {std::min(value, best_.value), edge, seg, t, s};
    if (best_.value < stop_below_) stopped_ = true;
  }
  void take_at(double value, std::size_t edge, double t) { take(value, edge, seg_, t, s0_ + t); }

  // --- One pose -------------------------------------------------------------------------------

  void place(const path::Pose& pose) {
    const double c = std::cos(pose.heading_rad), s = std::sin(pose.heading_rad);
    for (std::size_t i = 0; i < parts_.size(); ++i) {
      auto& w = placed_[i];
      w.clear();
      for (const auto& v : parts_[i].v) w.push_back(pose.p + rotate(v, c, s));
    }
  }

  /// Whether q lies inside the convex counter-clockwise part (placed), and how far from its sides.
  static std::pair<bool, double> depth_in(const std::vector<V>& part, const V& q) {
    if (part.size() < 3) return {false, 0.0};
    double depth = kInf;
    for (std::size_t j = 0; j < part.size(); ++j) {
      const V a = part[j], b = part[(j + 1) % part.size()];
      const V t = (b - a).normalized();
      const double inward = (q - a).dot(V(-t.y(), t.x()));
      if (inward <= 0) return {false, 0.0};
      depth = std::min(depth, inward);
    }
    return {true, depth};
  }

  /// The distance between a placed part and the edge [a, b], 0 when they meet; and whether they
  /// cross with no vertex of either on the other (the edge straddles the part).
  static std::pair<double, bool> part_edge(const std::vector<V>& part, const V& a, const V& b) {
    double d = kInf;
    const std::size_t n = part.size();
    for (std::size_t i = 0; i < n; ++i) {
      d = std::min(d, point_segment(part[i], a, b));
      if (n > 1) d = std::min({d, point_segment(a, part[i], part[(i + 1) % n]), point_segment(b, part[i], part[(i + 1) % n])});
    }
    bool meet = n >= 3 && (depth_in(part, a).first || depth_in(part, b).first);
    for (std::size_t i = 0; i + (n == 2 ? 1 : 0) < n && n > 1 && !meet; ++i) {
      const V& c = part[i];
      const V& e = part[(i + 1) % n];
      const double o1 = cross(e - c, a - c), o2 = cross(e - c, b - c), o3 = cross(b - a, c - a), o4 = cross(b - a, e - a);
      meet = ((o1 < 0 && o2 > 0) || (o1 > 0 && o2 < 0)) && ((o3 < 0 && o4 > 0) || (o3 > 0 && o4 < 0));
    }
    if (!meet) return {d, false};
    return {0.0, d > kContact_m};
  }

  /// The clearance at `pose` as the sampled checkers define it: a footprint vertex outside the field,
  /// or a reflex field corner inside a part, crosses by its distance to the other's boundary;
  /// otherwise the least distance between a part and an edge: exact over the bund (value < 0); when
  /// inside, only with `exact`, else +∞ (the sweep measures inside stretches by their pairs) or 0 for
  /// an edge that straddles a part.
  const Sample& measure(const path::Pose& pose, bool exact = false) {
    place(pose);
    Sample& out = sample_;  // reused: its vectors keep their room
    out.out_vertices.clear(), out.out_edges.clear(), out.corners.clear();
    out.kind = Kind::clean;
    double outside = 0.0;
    std::size_t outside_edge = 0;
    std::uint32_t vertex = 0;
    for (std::size_t i = 0; i < parts_.size(); ++i) {
      const auto& w = placed_[i];
      for (const auto& q : w) {
        if (!ix_.contains(q)) {
          const auto [d, e] = ix_.depth(q);
          out.out_vertices.push_back(vertex), out.out_edges.push_back(e);
          if (d > outside) outside = d, outside_edge = e;
        }
        ++vertex;
      }
      Box box;
      for (const auto& q : w) box.add(q);
      corners_.clear();
      ix_.for_reflex_in(box, [&](std::uint32_t k) { corners_.push_back(k); });
      std::sort(corners_.begin(), corners_.end());
      for (const std::uint32_t k : corners_) {
        const auto [inside, depth] = depth_in(w, ix_.pt[k]);
        if (!inside) continue;
        out.corners.emplace_back(k, static_cast<std::uint32_t>(i));
        if (depth > outside) outside = depth, outside_edge = k;
      }
    }
    if (outside > kOnTheBund_m) {
      out.value = -outside, out.edge = outside_edge, out.kind = Kind::outside;
      return out;
    }
    out.out_vertices.clear(), out.out_edges.clear(), out.corners.clear();
    // Inside: the kind needs only the edges that meet a part (they pass through its box); the value,
    // when asked for, the nearest edge to each part, looked for in a box grown until it holds it.
    struct Near {
      double d = kInf;
      std::size_t part = 0, edge = 0;
      bool straddle = false;
    } near;
    double unknown = kInf;  // no part whose search stopped short is nearer than this
    for (std::size_t i = 0; i < parts_.size(); ++i) {
      Box box;
      for (const auto& q : placed_[i]) box.add(q);
      for (double r = exact ? 0.5 * ix_.cell : 0.0;; r *= 2) {
        double part_d = kInf;
        ix_.for_edges_in(box.expanded(r), [&](std::uint32_t e) {
          if (box.gap(ix_.edge_box[e]) > std::min(r, near.d)) return;  // no nearer than the best
          const auto [d, straddle] = part_edge(placed_[i], ix_.a(e), ix_.b(e));
          part_d = std::min(part_d, d);
          if (d < near.d || (d == near.d && (i < near.part || (i == near.part && e < near.edge))))
            near = {d, i, e, straddle || (d == 0.0 && near.d == 0.0 && near.straddle)};
          else if (d == 0.0 && straddle)
            near.straddle = true;
        });
        if (part_d <= r || r > ix_.cell * (ix_.nx + ix_.ny)) break;
        if (!exact || r >= near.d) {  // the part is no nearer than r
          unknown = std::min(unknown, r);
          break;
        }
      }
    }
    out.value = near.d <= unknown ? near.d : kInf, out.edge = near.edge;
    out.kind = near.d == 0.0 && near.straddle ? Kind::straddle : Kind::clean;
    return out;
  }

  // --- Along a segment ------------------------------------------------------------------------

  void segment(const path::Segment& seg, double s0) {
    const double len = seg.length_m;
    if (!(len > 0)) return;
    start_segment(seg, s0);
    const double chunk_m = std::max(2.0 * ix_.cell, 1.0);
    const int n = std::max({1, static_cast<int>(std::ceil(len / chunk_m)),
                            static_cast<int>(std::ceil(std::abs(seg.curvature_1_m) * len / kMaxChunkTurn_rad))});
    for (int i = 0; i < n && !stopped_; ++i) chunk(len * i / n, len * (i + 1) / n);
  }

  /// The motion of every footprint vertex along the segment.
  void start_segment(const path::Segment& seg, double s0) {
    seg_ = &seg, s0_ = s0;
    const double len = seg.length_m;
    const double dir = seg.drive == path::Drive::forward ? 1.0 : -1.0;
    const double h0 = seg.start.heading_rad, k = seg.curvature_1_m;
    const double ch = std::cos(h0), sh = std::sin(h0);
    arc_ = std::abs(k) * len > 1e-12;
    // Footprint vertices in the field frame; the field's corners are placed per chunk.
    vertex_tracks_.clear();
    if (arc_) {
      centre_ = seg.start.p + (dir / k) * V(-sh, ch);
      centre_body_ = V(0.0, dir / k);
      for (const auto& v : body_) {
        Track tr{centre_, seg.start.p + rotate(v, ch, sh) - centre_, k};
        tr.rho = tr.d.norm();
        vertex_tracks_.push_back(tr);
      }
    } else {
      for (const auto& v : body_) vertex_tracks_.push_back({seg.start.p + rotate(v, ch, sh), dir * V(ch, sh), 0.0, 0.0});
    }
    seg_ch_ = ch, seg_sh_ = sh, seg_dir_ = dir, seg_k_ = k;
  }

  [[nodiscard]] Turned turned(double t) const { return arc_ ? Turned{std::cos(seg_k_ * t), std::sin(seg_k_ * t)} : Turned{}; }

  /// A field point's track in the vehicle frame along the current segment.
  [[nodiscard]] Track body_track(const V& q) const {
    const V rel = q - seg_->start.p;
    const V qb(seg_ch_ * rel.x() + seg_sh_ * rel.y(), -seg_sh_ * rel.x() + seg_ch_ * rel.y());
    if (!arc_) return {qb, V(-seg_dir_, 0.0), 0.0, 0.0};
    Track tr{centre_body_, qb - centre_body_, -seg_k_};
    tr.rho = tr.d.norm(), tr.back = true;
    return tr;
  }

  struct Scan {
    double d = kInf;
    double t = 0.0;
    std::size_t edge = 0;
    void take(double dd, double tt, std::size_t e) {
      if (dd < d - 1e-12 || (dd <= d + 1e-12 && (tt < t || (tt == t && e < edge)))) d = std::min(d, dd), t = tt, edge = e;
    }
  };

  /// The least distance over [t0, t1] between the footprint's vertices and the chunk's edges and
  /// between the edges' ends and the parts' sides, of those pairs that could come within `thr`;
  /// with `roots`, where a pair in contact passes through the other's line.
  Scan scan(double t0, double t1, double thr, std::vector<double>* roots) {
    Scan s;
    const Turned r0 = turned(t0), r1 = turned(t1);
    const bool whole = !stretches_.empty() && stretches_[0].t0 == t0 && stretches_[0].t1 == t1;  // the chunk's
    for (std::size_t i = 0; i < vertex_tracks_.size(); ++i) {
      const Track& tr = vertex_tracks_[i];
      const Stretch st = whole ? stretches_[i] : Stretch(tr, t0, t1, r0, r1);
      for (const std::uint32_t e : edges_) {
        // Only pairs that could be nearer than the nearest so far, or touch.
        const double gap = st.box.gap(ix_.edge_box[e]);
        if (gap >= thr || gap > s.d) continue;
        if (tr.arc()) {  // the track runs on a circle: no nearer to the segment than that allows
          const double centre = point_segment(tr.o, ix_.a(e), ix_.b(e));
          const double far = std::max((ix_.a(e) - tr.o).norm(), (ix_.b(e) - tr.o).norm());
          const double ring = std::max(centre - tr.rho, tr.rho - far) - 1e-12 * tr.rho;  // less rounding
          if (ring >= thr || ring > s.d) continue;
        }
        const Hit h = min_distance(st, ix_.a(e), ix_.b(e));
        s.take(h.d, h.t, e);
        if (roots && h.d <= kContact_m) crossings(tr, t0, t1, ix_.outward[e], ix_.a(e), ix_.b(e), *roots);
      }
    }
    for (std::size_t c = 0; c < edges_.size(); ++c) {
      const std::uint32_t q = edges_[c];
      const Track& tr = corner_tracks_[c];
      const std::size_t edge = std::min(q, ix_.prev[q]);  // the first of the corner's two edges
      std::optional<Stretch> st;
      for (const auto& part : parts_) {
        if (part.v.size() < 2) continue;
        if (!st) st.emplace(tr, t0, t1, r0, r1);
        if (const double gap = st->box.gap(part.box); gap >= thr || gap > s.d) continue;
        const std::size_t n = part.v.size();
        for (std::size_t j = 0; j < (n == 2 ? 1 : n); ++j) {
          const V& a = part.v[j];
          const V& b = part.v[(j + 1) % n];
          const Hit h = min_distance(*st, a, b);
          s.take(h.d, h.t, edge);
          if (roots && h.d <= kContact_m) crossings(tr, t0, t1, part.inward[j], a, b, *roots);
        }
      }
    }
    return s;
  }

  void chunk(double t0, double t1) {
    // The edges that could come within the least clearance found so far of the footprint here.
    const double reach = std::max(cap(), 0.0);
    Box swept;
    const Turned r0 = turned(t0), r1 = turned(t1);
    stretches_.clear();
    for (const auto& tr : vertex_tracks_) {
      const Stretch& st = stretches_.emplace_back(tr, t0, t1, r0, r1);
      swept.add(st.box.lo), swept.add(st.box.hi);
    }
    edges_.clear();
    const double thr = std::max(reach, kContact_m) + 1e-9;
    ix_.for_edges_in(swept.expanded(thr), [&](std::uint32_t e) { edges_.push_back(e); });
    // Nearest first, so that the pairs further than the nearest found are passed over.
    gaps_.clear();
    for (const std::uint32_t e : edges_) gaps_.emplace_back(swept.gap(ix_.edge_box[e]), e);
    std::sort(gaps_.begin(), gaps_.end());
    for (std::size_t k = 0; k < gaps_.size(); ++k) edges_[k] = gaps_[k].second;
    corner_tracks_.clear();
    for (const std::uint32_t e : edges_) corner_tracks_.push_back(body_track(ix_.pt[e]));
    roots_.clear();
    const Scan whole = scan(t0, t1, thr, &roots_);
    if (roots_.empty()) {
      // Nothing passes through a line here: the footprint is inside, straddling or outside throughout.
      if (!carried_) {
        const Sample& m = measure(seg_->at(0.5 * (t0 + t1)));
        take_at(m.value, m.edge, 0.5 * (t0 + t1));
        status_ = m.kind, status_edge_ = m.edge, carried_ = true;
      }
      piece(t0, t1, status_, whole, nullptr);
      return;
    }
    // Cut at each crossing; every piece between them is one of the three throughout.
    std::sort(roots_.begin(), roots_.end());
    std::vector<double> cuts{t0};
    for (const double r : roots_)
      if (r > cuts.back() + 1e-12) cuts.push_back(r);
    const bool ends_on_crossing = t1 - cuts.back() <= 1e-12;
    if (ends_on_crossing) cuts.back() = t1;
    else cuts.push_back(t1);
    for (std::size_t i = 0; i + 1 < cuts.size() && !stopped_; ++i) {
      const double a = cuts[i], b = cuts[i + 1];
      const double mid = 0.5 * (a + b);
      const Sample& m = measure(seg_->at(mid));
      take_at(m.value, m.edge, mid);
      if (m.kind == Kind::clean) piece(a, b, Kind::clean, scan(a, b, thr, nullptr), nullptr);
      else piece(a, b, m.kind, Scan{}, &m);
      status_ = m.kind, status_edge_ = m.edge;
    }
    carried_ = !ends_on_crossing;
  }

  /// A piece of one kind throughout: its least clearance exactly (inside), 0 (straddling), or its
  /// deepest pose searched (outside).
  void piece(double a, double b, Kind kind, const Scan& scan, const Sample* sample) {
    switch (kind) {
      case Kind::clean:
        if (scan.d < kInf) take_at(scan.d, scan.edge, scan.t);
        return;
      case Kind::straddle: take_at(0.0, sample ? sample->edge : status_edge_, a); return;
      case Kind::outside: {
        if (sample) {
          defer(a, b, *sample);
        } else {
          const Sample& m = measure(seg_->at(0.5 * (a + b)));
          take_at(m.value, m.edge, 0.5 * (a + b));
          if (m.kind == Kind::outside) defer(a, b, m);
        }
        return;
      }
    }
  }

  /// A stretch outside, measured inside it, to be searched once the whole path has been swept.
  struct Outside {
    const path::Segment* seg;
    double s0_m, a, b, mid;
    Sample m;
    double bound_m;  ///< no pose of the stretch is deeper
  };

  /// How deep the stretch from a to b could reach: for each footprint vertex outside, the furthest
  /// it gets from the nearest edges at the stretch's ends (or from the one edge given), and for each
  /// field corner inside a part, the furthest it gets inside the part's side; and where.
  [[nodiscard]] Hit bound(double a, double b, const Sample& m, const std::vector<std::uint32_t>& near_a,
                          const std::vector<std::uint32_t>& near_b) {
    Hit worst{0.0, 0.5 * (a + b)};
    const Turned ra = turned(a), rb = turned(b);
    for (std::size_t i = 0; i < m.out_vertices.size(); ++i) {
      const Stretch st(vertex_tracks_[m.out_vertices[i]], a, b, ra, rb);
      Hit h{kInf, worst.t};
      if (ix_.convex) {  // the furthest past any edge's line
        h.d = -kInf;
        for (std::uint32_t e = 0; e < ix_.edges(); ++e)
          if (const Hit x = max_along(st, ix_.outward[e], ix_.a(e)); x.d > h.d) h = x;
      } else {  // its depth is its distance to the nearest edge, no more than to any edge
        for (const std::uint32_t e : {near_a[i], near_b[i]}) {
          if (const Hit x = max_distance(st, ix_.a(e), ix_.b(e)); x.d < h.d) h = x;
          if (near_a[i] == near_b[i]) break;
        }
      }
      if (h.d > worst.d) worst = h;
    }
    for (std::size_t c = 0; c < m.corners.size(); ++c) {
      const Part& part = parts_[m.corners[c].second];
      const Track tr = body_track(ix_.pt[m.corners[c].first]);
      const Stretch st(tr, a, b, ra, rb);
      Hit h{kInf, worst.t};
      for (std::size_t j = 0; j < part.v.size(); ++j)
        if (const Hit x = max_along(st, part.inward[j], part.v[j]); x.d < h.d) h = x;
      if (h.d > worst.d) worst = h;
    }
    return worst;
  }

  void defer(double a, double b, const Sample& m) {
    const double mid = 0.5 * (a + b);
    const Hit h = bound(a, b, m, m.out_edges, m.out_edges);
    if (-h.d < best_.value - kTolerance_m) outside_.push_back({seg_, s0_, a, b, mid, m, h.d});
  }

  /// The deepest pose of a stretch where the same footprint vertices are outside and the same
  /// field corners inside parts throughout (those of its sample): branch and bound on bound(), each
  /// piece split where its bound is reached (a pose there is often the deepest) or in its middle,
  /// until no piece could be deeper than the deepest pose found by more than kTolerance_m.
  void deepest(const Outside& o) {
    ++searched_;
    const Sample& m = o.m;
    const std::size_t nv = m.out_vertices.size();
    // The edge each of the stretch's outside vertices is measured to at a sample.
    auto edges_at = [&](const Sample& at, std::vector<std::uint32_t>& near, double t) {
      near.resize(nv);
      std::size_t k = 0;
      for (std::size_t i = 0; i < nv; ++i) {
        while (k < at.out_vertices.size() && at.out_vertices[k] < m.out_vertices[i]) ++k;
        if (k < at.out_vertices.size() && at.out_vertices[k] == m.out_vertices[i]) {
          near[i] = at.out_edges[k];
        } else {  // on the bund at this sample, within rounding
          const path::Pose pose = seg_->at(t);
          near[i] = ix_.depth(pose.p + rotate(body_[m.out_vertices[i]], std::cos(pose.heading_rad), std::sin(pose.heading_rad))).second;
        }
      }
    };
    struct Piece {
      double a, b;
      std::vector<std::uint32_t> near_a, near_b;
      bool seen_a, seen_b;  // measured there
    };
    std::vector<Piece> todo{{o.mid, o.b, m.out_edges, m.out_edges, true, false}, {o.a, o.mid, m.out_edges, m.out_edges, false, true}};
    std::vector<std::uint32_t> near;
    while (!todo.empty() && !stopped_) {
      Piece pc = std::move(todo.back());
      todo.pop_back();
      const Hit h = bound(pc.a, pc.b, m, pc.near_a, pc.near_b);
      const double w = pc.b - pc.a;
      if (-h.d >= best_.value - kTolerance_m || w < kMinStretch_m) continue;
      // The bound reached at an end not yet measured (the path's end, a cusp): measure it there.
      if ((h.t == pc.a && !pc.seen_a) || (h.t == pc.b && !pc.seen_b)) {
        const bool at_a = h.t == pc.a;
        const Sample& end = measure(seg_->at(h.t));
        take_at(end.value, end.edge, h.t);
        edges_at(end, at_a ? pc.near_a : pc.near_b, h.t);
        (at_a ? pc.seen_a : pc.seen_b) = true;
        todo.push_back(std::move(pc));
        continue;
      }
      // Else split where the bound is reached (a pose there is often the deepest), or in the middle.
      const double split = (h.t > pc.a + 0.05 * w && h.t < pc.b - 0.05 * w) ? h.t : pc.a + 0.5 * w;
      const Sample& at = measure(seg_->at(split));
      take_at(at.value, at.edge, split);
      edges_at(at, near, split);
      todo.push_back({split, pc.b, near, pc.near_b, true, pc.seen_b});
      todo.push_back({pc.a, split, pc.near_a, near, pc.seen_a, true});
    }
  }

  const Impl& ix_;
  double interest_, stop_below_;
  std::vector<Part> parts_;
  std::vector<V> body_;                  // every part's vertices, part after part
  std::vector<std::vector<V>> placed_;
  std::vector<std::uint32_t> corners_;
  Sample sample_;
  double seed_ = kInf;  // no more than the clearance at the path's start
  Best best_;
  bool stopped_ = false;
  int searched_ = 0;
  // The segment being swept.
  const path::Segment* seg_ = nullptr;
  double s0_ = 0.0, seg_ch_ = 1.0, seg_sh_ = 0.0, seg_dir_ = 1.0, seg_k_ = 0.0;
  bool arc_ = false;
  V centre_{0, 0}, centre_body_{0, 0};
  std::vector<Track> vertex_tracks_, corner_tracks_;
  std::vector<Stretch> stretches_;  // the vertices' over the current chunk
  std::vector<std::uint32_t> edges_;
  std::vector<std::pair<double, std::uint32_t>> gaps_;
  std::vector<double> roots_;
  std::vector<Outside> outside_;
  // The kind of the footprint's state where the last chunk ended, if known without a measure.
  Kind status_ = Kind::clean;
  std::size_t status_edge_ = 0;
  bool carried_ = false;
};

class PolygonChecker final : public ClearanceChecker {
 public:
  Clearance check(const path::Path& p, const vehicle::Footprint& fp, const Boundary& field) const override {
    // The index of the last boundary this thread checked, kept for the next call.
    thread_local std::vector<Eigen::Vector2d> key;
    thread_local std::optional<BoundaryIndex> index;
    if (!index || key != field.vertices()) {
      index.emplace(field);
      key = field.vertices();
    }
    return index->clearance(p, fp);
  }
};

}  // namespace

Clearance BoundaryIndex::clearance(const path::Path& p, const vehicle::Footprint& fp) const {
  return Sweep(*impl_, fp, kInf, -kInf).run(p);
}

double BoundaryIndex::leaves_by(const path::Path& p, const vehicle::Footprint& fp, double margin_m, double stop_above_m,
                                double slack_m) const {
  Sweep sweep(*impl_, fp, margin_m + std::max(slack_m, 0.0) + kTolerance_m, margin_m - stop_above_m);
  (void)sweep.run(p);
  return std::max(margin_m - sweep.least(), -std::max(slack_m, 0.0));
}

std::unique_ptr<ClearanceChecker> make_polygon_checker() { return std::make_unique<PolygonChecker>(); }

}  // namespace tillsim::check
