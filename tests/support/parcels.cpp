// Seeded parcels: a polygon of the kind's corners (with a rounded corner or a curved side where the
// kind has one), densified along its sides, turned, mirrored and noised as a GPS trace exported
// from a GIS is, and checked by tillsim's own boundary check.
#include "support/parcels.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <fmt/format.h>

#include "tillsim/field/field.hpp"
#include "tillsim/field/region.hpp"

namespace parcels {

namespace field = tillsim::field;
using Eigen::Vector2d;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
/// The bounds the kinds are drawn to (see parcels.hpp).
constexpr double kMinCornerDeg = 35.0;
constexpr double kMaxReflexDeg = 271.0;   // an L's or a U's inner corner is 270°
constexpr double kMinPartWidthM = 20.0;   // no neck or finger narrower
constexpr double kMinArmM = 25.0;         // an L's or a U's arms and a U's base
constexpr double kFineStepM = 0.02;       // curves sampled this finely before densifying
constexpr int kAttempts = 10000;

/// SplitMix64's finaliser: independent streams from one seed.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// Numbers from std::mt19937_64 (its sequence fixed by the standard) by our own mapping: std's
/// distributions give different numbers in different standard libraries.
class Random {
 public:
  Random(std::uint64_t seed, std::uint64_t stream) : engine_(mix(seed ^ mix(stream))) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double log_uniform(double lo, double hi) { return lo == hi ? lo : std::exp(uniform(std::log(lo), std::log(hi))); }
  int integer(int lo, int hi) { return std::min(hi, lo + static_cast<int>(uniform() * (hi - lo + 1))); }  // inclusive
  bool chance(double p) { return uniform() < p; }

 private:
  std::mt19937_64 engine_;
};

// Streams of one seed: the kind `any` picks, each kind's outer ring, the obstacles.
constexpr std::uint64_t kStreamAny = 1, kStreamOuter = 100, kStreamObstacles = 200;

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

Vector2d rotated(const Vector2d& p, double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return {c * p.x() - s * p.y(), s * p.x() + c * p.y()};
}

/// A side's curve: none (straight), a circular arc, or a bulge h·sin²(π (t − t0)/(t1 − t0)) over
/// the part t0…t1 of it (smooth where it meets the straight); `h_m` positive outwards.
struct Curve {
  enum class Type { none, arc, bulge } type = Type::none;
  double h_m = 0.0;
  double t0 = 0.0, t1 = 1.0;
};

/// The parcel before densifying: its corners counter-clockwise, a fillet radius at each (0: a sharp
/// corner), a curve on each side (side k runs from corner k to corner k + 1).
struct Skeleton {
  Polygon corners;
  std::vector<double> fillet_m;
  std::vector<Curve> curves;
  explicit Skeleton(Polygon c) : corners(std::move(c)), fillet_m(corners.size(), 0.0), curves(corners.size()) {}
};

/// One stretch of the boundary as a fine polyline (two points when straight).
struct Piece {
  Polygon points;
  bool straight = true;
};

/// Interior angle at each corner of a counter-clockwise polygon, degrees (above 180: reflex).
double interior_deg(const Polygon& v, std::size_t k) {
  const std::size_t n = v.size();
  const Vector2d e1 = v[k] - v[(k + n - 1) % n], e2 = v[(k + 1) % n] - v[k];
  return 180.0 - std::atan2(cross(e1, e2), e1.dot(e2)) / kDeg;
}

Polygon arc_points(const Vector2d& centre, double radius_m, double from_rad, double turn_rad) {
  const int steps = std::max(8, static_cast<int>(std::ceil(std::abs(turn_rad) * radius_m / kFineStepM)));
  Polygon pts;
  for (int k = 0; k <= steps; ++k) {
    const double a = from_rad + turn_rad * k / steps;
    pts.push_back(centre + radius_m * Vector2d(std::cos(a), std::sin(a)));
  }
  return pts;
}

Piece side_piece(const Vector2d& a, const Vector2d& b, const Curve& c) {
  if (c.type == Curve::Type::none || c.h_m == 0.0) return {{a, b}, true};
  const double chord = (b - a).norm();
  const Vector2d d = (b - a) / chord;
  const Vector2d out(d.y(), -d.x());  // right of a counter-clockwise side: outwards
  if (c.type == Curve::Type::arc) {
    const double h = std::abs(c.h_m);
    const double radius = (chord * chord / 4 + h * h) / (2 * h);
    const double sign = c.h_m > 0 ? 1.0 : -1.0;
    const Vector2d centre = (a + b) / 2 - sign * (radius - h) * out;
    const double from = std::atan2(a.y() - centre.y(), a.x() - centre.x());
    double turn = std::atan2(b.y() - centre.y(), b.x() - centre.x()) - from;
    while (turn > kPi) turn -= 2 * kPi;
    while (turn <= -kPi) turn += 2 * kPi;  // the arc is less than a half circle (h < chord / 2)
    Piece p{arc_points(centre, radius, from, turn), false};
    p.points.front() = a, p.points.back() = b;  // exactly, where the straight sides meet it
    return p;
  }
  const int steps = std::max(8, static_cast<int>(std::ceil((chord + 4 * std::abs(c.h_m)) / kFineStepM)));
  Piece p{{}, false};
  for (int k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    double w = 0.0;
    if (t > c.t0 && t < c.t1) w = std::pow(std::sin(kPi * (t - c.t0) / (c.t1 - c.t0)), 2);
    p.points.push_back(a + t * (b - a) + c.h_m * w * out);
  }
  p.points.front() = a, p.points.back() = b;
  return p;
}

/// The skeleton's boundary as pieces, in order: each fillet's arc, then the side after it.
std::vector<Piece> pieces_of(const Skeleton& s) {
  const std::size_t n = s.corners.size();
  std::vector<Vector2d> enter(n), leave(n);  // where the boundary reaches a corner and leaves it
  std::vector<Piece> fillets(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vector2d& v = s.corners[k];
    enter[k] = leave[k] = v;
    if (s.fillet_m[k] <= 0) continue;
    const Vector2d u1 = (s.corners[(k + n - 1) % n] - v).normalized(), u2 = (s.corners[(k + 1) % n] - v).normalized();
    const double half = std::acos(std::clamp(u1.dot(u2), -1.0, 1.0)) / 2;
    const double r = s.fillet_m[k];
    enter[k] = v + r / std::tan(half) * u1;
    leave[k] = v + r / std::tan(half) * u2;
    const Vector2d centre = v + r / std::sin(half) * (u1 + u2).normalized();
    const double from = std::atan2(enter[k].y() - centre.y(), enter[k].x() - centre.x());
    fillets[k] = {arc_points(centre, r, from, kPi - 2 * half), false};  // a convex corner turns left
    fillets[k].points.front() = enter[k], fillets[k].points.back() = leave[k];
  }
  std::vector<Piece> out;
  for (std::size_t k = 0; k < n; ++k) {
    if (s.fillet_m[k] > 0) out.push_back(fillets[k]);
    out.push_back(side_piece(leave[k], enter[(k + 1) % n], s.curves[k]));
  }
  return out;
}

double polyline_length(const Polygon& p) {
  double len = 0;
  for (std::size_t k = 1; k < p.size(); ++k) len += (p[k] - p[k - 1]).norm();
  return len;
}

/// The pieces' fine points in order, each piece's end left to the next.
Polygon fine_ring(const std::vector<Piece>& pieces) {
  Polygon out;
  for (const auto& piece : pieces) out.insert(out.end(), piece.points.begin(), piece.points.end() - 1);
  return out;
}

/// A vertex of the densified ring, before the noise.
struct Vertex {
  Vector2d p;
  bool on_straight = false;  // within a straight side (not its first point, a corner)
};

/// Each piece's points along it, the gaps uniform in [lo, hi] (hi ≥ 2 lo, so that any length above
/// lo splits into such gaps), the piece's end left to the next piece.
std::vector<Vertex> densify(const std::vector<Piece>& pieces, double lo, double hi, Random& rnd) {
  std::vector<Vertex> out;
  for (const auto& piece : pieces) {
    const Polygon& pts = piece.points;
    const double total = polyline_length(pts);
    if (total < lo) throw std::logic_error(fmt::format("a stretch of boundary of {:.3g} m is shorter than the spacing", total));
    out.push_back({pts.front(), false});
    std::size_t seg = 0;
    double seg_start = 0.0;  // the arc length where segment seg begins
    double at = 0.0, left = total;
    while (left > hi) {
      const double gap = rnd.uniform(lo, std::min(hi, left - lo));
      at += gap, left -= gap;
      while (seg + 2 < pts.size() && seg_start + (pts[seg + 1] - pts[seg]).norm() < at) seg_start += (pts[seg + 1] - pts[seg]).norm(), ++seg;
      const double len = (pts[seg + 1] - pts[seg]).norm();
      const double t = std::clamp((at - seg_start) / len, 0.0, 1.0);
      out.push_back({pts[seg] + t * (pts[seg + 1] - pts[seg]), piece.straight});
    }
  }
  return out;
}

Polygon points_of(const std::vector<Vertex>& v) {
  Polygon out;
  for (const auto& x : v) out.push_back(x.p);
  return out;
}

/// No corner sharper than kMinCornerDeg nor a reflex one beyond kMaxReflexDeg, and no part
/// narrower than kMinPartWidthM: taking half that off all round leaves one piece, without holes,
/// that gives back all but a trace of the parcel when grown again (a neck would part it, a finger
/// would vanish). On the ring before the noise, counter-clockwise.
bool well_formed(const Polygon& ring) {
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const double a = interior_deg(ring, k);
    if (a < kMinCornerDeg || a > kMaxReflexDeg) return false;
  }
  const field::Region region(ring);
  const field::Region core = region.inset(kMinPartWidthM / 2);
  const auto parts = core.polygons();
  if (parts.size() != 1 || parts[0].holes != 0) return false;
  const double lost_m2 = region.minus(core.inset(-kMinPartWidthM / 2)).area_m2();
  return lost_m2 <= 1e-3 * region.area_m2();
}

/// Corners scaled about the origin to `area_m2`.
Polygon scaled_to(Polygon corners, double area_m2) {
  const double k = std::sqrt(area_m2 / std::abs(field::signed_area_m2(corners)));
  for (auto& p : corners) p *= k;
  return corners;
}

Polygon rectangle(double w, double l) { return {{0, 0}, {w, 0}, {w, l}, {0, l}}; }

/// A trapezoid of mean width 1 and length `ratio`: ends across y, the far end `taper` times the
/// near one, shifted by `skew` (−1…1) of the difference.
Polygon trapezoid(double ratio, double taper, double skew) {
  const double w1 = 2.0 / (1 + taper), w2 = taper * w1;
  const double x2 = (w1 - w2) / 2 * (1 + skew);
  return {{0, 0}, {w1, 0}, {x2 + w2, ratio}, {x2, ratio}};
}

/// 5–8 corners round a centre (so never crossing), their angles and distances drawn, stretched.
Polygon irregular_corners(int n, Random& rnd) {
  std::vector<double> gaps(n);
  double sum = 0;
  for (auto& g : gaps) sum += (g = rnd.uniform(0.5, 1.5));
  const double start = rnd.uniform(0, 2 * kPi), stretch = rnd.uniform(1.0, 2.2);
  Polygon c;
  double a = start;
  for (int k = 0; k < n; ++k) {
    const double r = rnd.uniform(0.55, 1.0);
    c.emplace_back(stretch * r * std::cos(a), r * std::sin(a));
    a += 2 * kPi * gaps[k] / sum;
  }
  return c;
}

/// Every corner a visible one (not nearly straight), within the corner bounds, no side shorter
/// than 10 m.
bool distinct_corners(const Polygon& c) {
  for (std::size_t k = 0; k < c.size(); ++k) {
    const double a = interior_deg(c, k);
    if (a < kMinCornerDeg || a > kMaxReflexDeg || std::abs(a - 180.0) < 15.0) return false;
    if ((c[(k + 1) % c.size()] - c[k]).norm() < 10.0) return false;
  }
  return true;
}

/// The area a fillet of radius r takes off a corner of interior angle 2·half.
double fillet_loss_m2(double r, double half) { return r * r * (1 / std::tan(half) - (kPi / 2 - half)); }

/// One draw of the kind's skeleton in metres of about `area_m2`, or nothing when the draw breaks
/// the kind's own rules (the caller draws again).
std::optional<Skeleton> draw_skeleton(Kind kind, double area_m2, const Options& o, Random& rnd) {
  switch (kind) {
    case Kind::rectangle: {
      const double ratio = rnd.uniform(1.0, 5.0);
      const double w = std::sqrt(area_m2 / ratio);
      return Skeleton(rectangle(w, ratio * w));
    }
    case Kind::l_shape: {
      const double ratio = rnd.uniform(1.0, 3.0), a = rnd.uniform(0.3, 0.65), b = rnd.uniform(0.3, 0.65);
      const double w = std::sqrt(area_m2 / (ratio * (1 - a * b))), l = ratio * w;
      if (w * (1 - a) < kMinArmM || l * (1 - b) < kMinArmM) return std::nullopt;
      return Skeleton({{0, 0}, {w, 0}, {w, l * (1 - b)}, {w * (1 - a), l * (1 - b)}, {w * (1 - a), l}, {0, l}});
    }
    case Kind::u_shape: {
      const double ratio = rnd.uniform(0.7, 2.0), gap_f = rnd.uniform(0.2, 0.45), t = rnd.uniform(0.35, 0.65),
                   depth_f = rnd.uniform(0.4, 0.8);
      const double w = std::sqrt(area_m2 / (ratio * (1 - gap_f * depth_f))), l = ratio * w;
      const double gap = gap_f * w, arm1 = t * (w - gap), arm2 = w - gap - arm1, depth = depth_f * l;
      if (gap < 3 * o.implement_width_m || std::min(arm1, arm2) < kMinArmM || l - depth < kMinArmM) return std::nullopt;
      return Skeleton({{0, 0}, {w, 0}, {w, l}, {arm1 + gap, l}, {arm1 + gap, l - depth}, {arm1, l - depth}, {arm1, l}, {0, l}});
    }
    case Kind::trapezoid:
    {
      // Each draw in a statement of its own, the last argument first: the order in which the
      // shipped parcels were drawn, whatever order a compiler evaluates arguments in.
      const double c = rnd.uniform(-1.0, 1.0), b = rnd.uniform(0.35, 0.85), a = rnd.uniform(1.0, 4.0);
      return Skeleton(scaled_to(trapezoid(a, b, c), area_m2));
    }
    case Kind::reflex_corner: {
      const double ratio = rnd.uniform(1.5, 4.0), t = rnd.uniform(0.3, 0.7), depth_f = rnd.uniform(0.15, 0.35);
      Polygon c = {{0, 0}, {1, 0}, {1 - depth_f, t * ratio}, {1, ratio}, {0, ratio}};
      c = scaled_to(c, area_m2);
      if (const double a = interior_deg(c, 2); a < 195.0 || a > 240.0) return std::nullopt;
      return Skeleton(c);
    }
    case Kind::rounded_corner: {
      Polygon c;
      if (rnd.chance(0.5)) {
        c = rectangle(1.0, rnd.uniform(1.0, 4.0));
      } else {
        const double sk = rnd.uniform(-1.0, 1.0), tp = rnd.uniform(0.5, 0.9), ra = rnd.uniform(1.0, 3.0);
        c = trapezoid(ra, tp, sk);
      }
      const auto k = static_cast<std::size_t>(rnd.integer(0, static_cast<int>(c.size()) - 1));
      const double r = rnd.uniform(5.0, 30.0);
      const double half = interior_deg(c, k) * kDeg / 2;
      // The corners grown by what the fillet takes off, so that the parcel has area_m2.
      c = scaled_to(c, area_m2 + fillet_loss_m2(r, half));
      const double cut = r / std::tan(half);
      const std::size_t n = c.size();
      if (cut > 0.4 * (c[k] - c[(k + n - 1) % n]).norm() || cut > 0.4 * (c[(k + 1) % n] - c[k]).norm()) return std::nullopt;
      Skeleton s(c);
      s.fillet_m[k] = r;
      return s;
    }
    case Kind::curved_side: {
      const int n = o.corners > 0 ? o.corners : 4;
      Polygon c;
      if (n == 4) {
        const double sk = rnd.uniform(-1.0, 1.0), tp = rnd.uniform(0.75, 1.0), ra = rnd.uniform(1.0, 3.0);
        c = trapezoid(ra, tp, sk);
      } else {
        c = irregular_corners(n, rnd);
      }
      if (n != 4 && !distinct_corners(scaled_to(c, area_m2))) return std::nullopt;
      // The curve on a long side: one at least half the longest.
      double longest = 0;
      for (std::size_t k = 0; k < c.size(); ++k) longest = std::max(longest, (c[(k + 1) % c.size()] - c[k]).norm());
      std::vector<std::size_t> long_sides;
      for (std::size_t k = 0; k < c.size(); ++k)
        if ((c[(k + 1) % c.size()] - c[k]).norm() >= 0.5 * longest) long_sides.push_back(k);
      const std::size_t k = long_sides[static_cast<std::size_t>(rnd.integer(0, static_cast<int>(long_sides.size()) - 1))];
      const double chord = (c[(k + 1) % c.size()] - c[k]).norm();
      Skeleton s(c);
      Curve& curve = s.curves[k];
      const bool outwards = rnd.chance(0.65);
      if (rnd.chance(0.5)) {
        curve.type = Curve::Type::arc;
        curve.h_m = (outwards ? 1.0 : -1.0) * chord * (outwards ? rnd.uniform(0.05, 0.2) : rnd.uniform(0.04, 0.12));
      } else {
        curve.type = Curve::Type::bulge;
        const double span = rnd.uniform(0.4, 1.0);
        curve.t0 = rnd.uniform(0.0, 1.0 - span), curve.t1 = curve.t0 + span;
        curve.h_m = (outwards ? 1.0 : -1.0) * chord * span * rnd.uniform(0.04, 0.12);
      }
      // Scaled to area_m2 with its curve (a uniform scale keeps the curve's shape).
      const double a = std::abs(field::signed_area_m2(fine_ring(pieces_of(s))));
      const double scale = std::sqrt(area_m2 / a);
      for (auto& p : s.corners) p *= scale;
      curve.h_m *= scale;
      return s;
    }
    case Kind::irregular: {
      const int n = o.corners > 0 ? o.corners : rnd.integer(5, 8);
      Polygon c = scaled_to(irregular_corners(n, rnd), area_m2);
      if (!distinct_corners(c)) return std::nullopt;
      return Skeleton(c);
    }
    case Kind::any: break;
  }
  throw std::logic_error("no skeleton for kind any");
}

void check_options(Kind kind, const Options& o) {
  const auto bad = [](const std::string& what) { throw std::invalid_argument("parcels::generate: " + what); };
  if (!(o.min_area_m2 >= 500.0 && o.max_area_m2 >= o.min_area_m2 && o.max_area_m2 <= 1e6))
    bad(fmt::format("the area range {}…{} m² is not within 500 m²…100 ha", o.min_area_m2, o.max_area_m2));
  if (!(o.min_spacing_m > 0.0 && o.max_spacing_m >= 2 * o.min_spacing_m && o.max_spacing_m <= 10.0))
    bad(fmt::format("the spacing range {}…{} m needs 0 < min, 2 min ≤ max ≤ 10 m", o.min_spacing_m, o.max_spacing_m));
  if (!(o.noise_m >= 0.0 && o.noise_m <= o.min_spacing_m / 4))
    bad(fmt::format("the noise ±{} m is not within 0…a quarter of the smallest spacing", o.noise_m));
  if (!(o.implement_width_m > 0.0 && o.implement_width_m <= 20.0)) bad(fmt::format("the implement width {} m", o.implement_width_m));
  if (!(o.obstacle_margin_m >= 0.0 && o.obstacle_margin_m <= 200.0)) bad(fmt::format("the obstacle margin {} m", o.obstacle_margin_m));
  if (o.obstacle_kinds.size() > 3) bad(fmt::format("{} obstacles; at most 3", o.obstacle_kinds.size()));
  if (o.corners != 0) {
    const int lo = kind == Kind::curved_side ? 4 : 5;
    if (kind != Kind::curved_side && kind != Kind::irregular) bad(fmt::format("corners is for irregular and curved_side, not {}", name(kind)));
    if (o.corners < lo || o.corners > 8) bad(fmt::format("{} corners for {}; {}–8", o.corners, name(kind), lo));
  }
}

/// The densified ring before the noise, in its own frame (counter-clockwise), and its corners.
struct Outline {
  std::vector<Vertex> vertices;
  int corners = 0;
  double lo = 0, hi = 0;
};

Outline draw_outline(Kind kind, const Options& o, Random& rnd) {
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const double area = rnd.log_uniform(o.min_area_m2, o.max_area_m2);
    auto s = draw_skeleton(kind, area, o, rnd);
    if (!s) continue;
    Outline out;
    out.lo = rnd.uniform(o.min_spacing_m, o.max_spacing_m / 2);
    out.hi = rnd.uniform(2 * out.lo, o.max_spacing_m);
    out.vertices = densify(pieces_of(*s), out.lo, out.hi, rnd);
    if (!well_formed(points_of(out.vertices))) continue;
    out.corners = static_cast<int>(s->corners.size());
    return out;
  }
  throw std::runtime_error(fmt::format("parcels::generate: no {} parcel of {}…{} m² in {} draws", name(kind), o.min_area_m2,
                                       o.max_area_m2, kAttempts));
}

double distance_to_ring(const Vector2d& p, const Polygon& ring) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < ring.size(); ++k) d = std::min(d, field::point_segment(p, ring[k], ring[(k + 1) % ring.size()]));
  return d;
}

Polygon noised(const Polygon& exact, double noise_m, Random& rnd) {
  Polygon out = exact;
  for (auto& p : out) {
    const double dy = rnd.uniform(-noise_m, noise_m), dx = rnd.uniform(-noise_m, noise_m);  // y first, as drawn
    p += Vector2d(dx, dy);
  }
  return out;
}

/// The obstacle's ring about the origin, before the noise.
Obstacle obstacle_shape(ObstacleKind kind, Random& rnd) {
  Obstacle ob;
  ob.kind = kind;
  const double turn = rnd.uniform(0, 2 * kPi);
  switch (kind) {
    case ObstacleKind::pond: {
      const int n = rnd.integer(16, 32);
      const double a = rnd.uniform(5.0, 15.0), b = rnd.chance(0.5) ? a : rnd.uniform(std::max(5.0, 0.5 * a), a);
      for (int k = 0; k < n; ++k) {
        const double t = 2 * kPi * k / n;
        ob.exact.push_back(rotated({a * std::cos(t), b * std::sin(t)}, turn));
      }
      break;
    }
    case ObstacleKind::pylon:
      for (const Vector2d& c : std::array<Vector2d, 4>{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}}) ob.exact.push_back(rotated(c, turn));
      break;
    case ObstacleKind::well:
      for (int k = 0; k < 8; ++k) ob.exact.push_back(rotated({0.75 * std::cos(kPi * k / 4), 0.75 * std::sin(kPi * k / 4)}, turn));
      break;
  }
  for (const auto& p : ob.exact) ob.radius_m = std::max(ob.radius_m, p.norm());
  if (rnd.chance(0.5)) std::reverse(ob.exact.begin(), ob.exact.end());
  return ob;
}

std::vector<Obstacle> draw_obstacles(const Parcel& parcel, const Options& o, Random& rnd) {
  std::vector<Obstacle> out;
  if (!o.obstacles) return out;
  std::vector<ObstacleKind> wanted = o.obstacle_kinds;
  if (wanted.empty()) {
    const int count = rnd.integer(0, 3);
    for (int i = 0; i < count; ++i) {
      const double u = rnd.uniform();
      wanted.push_back(u < 0.5 ? ObstacleKind::pond : u < 0.8 ? ObstacleKind::pylon : ObstacleKind::well);
    }
  }
  const field::Boundary outer(parcel.exact);
  Vector2d lo = parcel.exact.front(), hi = lo;
  for (const auto& p : parcel.exact) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  // The noise moves a vertex and the boundary near it by up to √2 noise each.
  const double slack_m = 3 * o.noise_m + 1e-6;
  for (const ObstacleKind kind : wanted) {
    Obstacle ob = obstacle_shape(kind, rnd);
    bool placed = false;
    for (int attempt = 0; attempt < 1000 && !placed; ++attempt) {
      const double cy = rnd.uniform(lo.y(), hi.y()), cx = rnd.uniform(lo.x(), hi.x());  // y first, as drawn
      const Vector2d c(cx, cy);
      if (!outer.contains(c) || distance_to_ring(c, parcel.exact) < o.obstacle_margin_m + ob.radius_m + slack_m) continue;
      placed = std::all_of(out.begin(), out.end(), [&](const Obstacle& other) {
        return (other.centre_m - c).norm() >= o.obstacle_margin_m + ob.radius_m + other.radius_m + slack_m;
      });
      if (placed) ob.centre_m = c;
    }
    if (!placed) {
      if (!o.obstacle_kinds.empty())
        throw std::runtime_error(fmt::format("parcels::generate: the {} {} parcel {} has no room for a {} {} m from the boundary and the "
                                             "other obstacles",
                                             name(parcel.kind), parcel.name, parcel.seed, name(kind), o.obstacle_margin_m));
      break;  // the parcel is full: fewer obstacles
    }
    for (auto& p : ob.exact) p += ob.centre_m;
    ob.ring = noised(ob.exact, o.noise_m, rnd);
    if (!field::check_boundary(ob.ring).empty()) throw std::logic_error("an obstacle's ring failed tillsim's boundary check");
    out.push_back(std::move(ob));
  }
  return out;
}

}  // namespace

const std::vector<Kind>& kinds() {
  static const std::vector<Kind> all = {Kind::rectangle,  Kind::l_shape,        Kind::u_shape,       Kind::trapezoid,
                                        Kind::curved_side, Kind::rounded_corner, Kind::reflex_corner, Kind::irregular};
  return all;
}

const char* name(Kind kind) {
  switch (kind) {
    case Kind::rectangle: return "rectangle";
    case Kind::l_shape: return "l_shape";
    case Kind::u_shape: return "u_shape";
    case Kind::trapezoid: return "trapezoid";
    case Kind::curved_side: return "curved_side";
    case Kind::rounded_corner: return "rounded_corner";
    case Kind::reflex_corner: return "reflex_corner";
    case Kind::irregular: return "irregular";
    case Kind::any: return "any";
  }
  return "?";
}

std::optional<Kind> kind_named(std::string_view n) {
  for (const Kind k : kinds())
    if (n == name(k)) return k;
  if (n == name(Kind::any)) return Kind::any;
  return std::nullopt;
}

const char* name(ObstacleKind kind) {
  switch (kind) {
    case ObstacleKind::pond: return "pond";
    case ObstacleKind::pylon: return "pylon";
    case ObstacleKind::well: return "well";
  }
  return "?";
}

std::optional<ObstacleKind> obstacle_kind_named(std::string_view n) {
  for (const ObstacleKind k : {ObstacleKind::pond, ObstacleKind::pylon, ObstacleKind::well})
    if (n == name(k)) return k;
  return std::nullopt;
}

Parcel generate(std::uint64_t seed, Kind kind, const Options& o) {
  if (kind == Kind::any) {
    Random pick(seed, kStreamAny);
    kind = kinds()[static_cast<std::size_t>(pick.integer(0, static_cast<int>(kinds().size()) - 1))];
  }
  check_options(kind, o);
  Parcel parcel;
  parcel.seed = seed;
  parcel.kind = kind;
  parcel.name = o.name.empty() ? fmt::format("{} parcel {}", name(kind), seed) : o.name;

  Random rnd(seed, kStreamOuter + static_cast<std::uint64_t>(kind));
  for (int attempt = 0; attempt < 100; ++attempt) {
    const Outline outline = draw_outline(kind, o, rnd);
    // As a GIS has it: any direction, mirrored or not, either orientation, from any vertex.
    const bool mirror = rnd.chance(0.5);
    const double turn = rnd.uniform(0, 2 * kPi);
    std::vector<Vertex> v = outline.vertices;
    for (auto& x : v) x.p = rotated(mirror ? Vector2d(-x.p.x(), x.p.y()) : x.p, turn);
    if (rnd.chance(0.5)) std::reverse(v.begin(), v.end());
    std::rotate(v.begin(), v.begin() + rnd.integer(0, static_cast<int>(v.size()) - 1), v.end());
    Vector2d lo = v.front().p;
    for (const auto& x : v) lo = lo.cwiseMin(x.p);
    parcel.exact.clear();
    for (const auto& x : v) parcel.exact.push_back(x.p - lo);
    // Some files keep a few vertices exactly on their side's line (snapped, or added by hand).
    const bool snapped = rnd.chance(0.3);
    parcel.outer = parcel.exact;
    for (std::size_t k = 0; k < v.size(); ++k) {
      const double dy = rnd.uniform(-o.noise_m, o.noise_m), dx = rnd.uniform(-o.noise_m, o.noise_m);  // y first, as drawn
      const Vector2d d(dx, dy);
      if (!(snapped && v[k].on_straight && rnd.chance(0.1))) parcel.outer[k] += d;
    }
    if (!field::check_boundary(parcel.outer).empty()) continue;
    parcel.corners = outline.corners;
    parcel.spacing_min_m = outline.lo, parcel.spacing_max_m = outline.hi;
    Random obstacles(seed, kStreamObstacles);
    parcel.obstacles = draw_obstacles(parcel, o, obstacles);
    return parcel;
  }
  throw std::logic_error(fmt::format("parcels::generate: the {} parcel {} failed tillsim's boundary check 100 times", name(kind), seed));
}

double area_m2(const Parcel& parcel) {
  double a = std::abs(field::signed_area_m2(parcel.outer));
  for (const auto& ob : parcel.obstacles) a -= std::abs(field::signed_area_m2(ob.ring));
  return a;
}

}  // namespace parcels
