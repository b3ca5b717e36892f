#include "tillsim/path/path.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace tillsim::path {

namespace {
constexpr double kPi = std::numbers::pi;
double mod2pi(double a) {
  a = std::fmod(a, 2 * kPi);
  return a < 0 ? a + 2 * kPi : a;
}
}  // namespace

Path replayed(const Path& p, const Pose& start, bool mirrored) {
  Path out(start);
  for (const auto& g : p.segments()) {
    if (g.is_arc())
      out.arc(1.0 / std::abs(g.curvature_1_m), (mirrored ? -1.0 : 1.0) * g.curvature_1_m * g.length_m, g.drive, g.working);
    else
      out.straight(g.length_m, g.drive, g.working);
  }
  return out;
}

Path retraced(const Path& p) {
  Path out(p.end());
  const auto& segs = p.segments();
  for (auto g = segs.rbegin(); g != segs.rend(); ++g) {
    const Drive back = g->drive == Drive::forward ? Drive::reverse : Drive::forward;
    // The same circle, its heading unwound: backing with the same steering retraces the arc.
    if (g->is_arc()) out.arc(1.0 / std::abs(g->curvature_1_m), -g->curvature_1_m * g->length_m, back);
    else out.straight(g->length_m, back);
  }
  return out;
}

Pose Segment::at(double s) const {
  const double dir = drive == Drive::forward ? 1.0 : -1.0;
  const double h0 = start.heading_rad, k = curvature_1_m;
  Pose out;
  out.heading_rad = h0 + k * s;
  if (k == 0.0) {
    out.p = start.p + dir * s * Eigen::Vector2d(std::cos(h0), std::sin(h0));
  } else {
    // dp/ds = dir·(cos h, sin h), h = h0 + k s, integrated in closed form.
    out.p = start.p + dir / k *
                          Eigen::Vector2d(std::sin(out.heading_rad) - std::sin(h0), std::cos(h0) - std::cos(out.heading_rad));
  }
  return out;
}

Path& Path::straight(double length_m, Drive drive, bool working) {
  if (!(length_m >= 0.0)) throw std::invalid_argument("Path::straight: negative length");
  if (length_m == 0.0) return *this;
  segments_.push_back({end_, length_m, 0.0, drive, working});
  end_ = segments_.back().end();
  return *this;
}

Path& Path::arc(double radius_m, double turn_rad, Drive drive, bool working) {
  if (!(radius_m > 0.0)) throw std::invalid_argument("Path::arc: radius must be > 0");
  if (turn_rad == 0.0) return *this;
  const double length = radius_m * std::abs(turn_rad);
  segments_.push_back({end_, length, turn_rad / length, drive, working});
  end_ = segments_.back().end();
  return *this;
}

Path& Path::append(const Path& other) {
  for (const Segment& s : other.segments_) {
    segments_.push_back(s);
    segments_.back().start = end_;  // exact chaining; the caller guarantees the poses agree
    end_ = segments_.back().end();
  }
  if (other.segments_.empty()) end_ = other.end_;
  return *this;
}

double Path::length_m() const {
  double s = 0.0;
  for (const auto& g : segments_) s += g.length_m;
  return s;
}

double Path::forward_m() const {
  double s = 0.0;
  for (const auto& g : segments_)
    if (g.drive == Drive::forward) s += g.length_m;
  return s;
}

double Path::reverse_m() const { return length_m() - forward_m(); }

int Path::cusps() const {
  int n = 0;
  for (std::size_t i = 1; i < segments_.size(); ++i) n += segments_[i].drive != segments_[i - 1].drive;
  return n;
}

Breakdown breakdown(const Path& p) {
  Breakdown b;
  for (const auto& g : p.segments()) {
    if (g.drive == Drive::reverse)
      (g.is_arc() ? b.reverse_arc_m : b.reverse_straight_m) += g.length_m;
    else if (g.working)
      (g.is_arc() ? b.working_arc_m : b.working_straight_m) += g.length_m;
    else
      (g.is_arc() ? b.forward_arc_m : b.forward_straight_m) += g.length_m;
  }
  b.cusps = p.cusps();
  return b;
}

Pose Path::at(double s) const {
  for (const auto& g : segments_) {
    if (s <= g.length_m) return g.at(std::max(0.0, s));
    s -= g.length_m;
  }
  return end_;
}

Path dubins(const Pose& from, const Pose& to, double r) {
  // Normalised frame: start at the origin heading 0, distance in units of r (Shkel & Lumelsky).
  const Eigen::Vector2d d = to.p - from.p;
  const double D = d.norm() / r;
  const double theta = std::atan2(d.y(), d.x());
  const double a = mod2pi(from.heading_rad - theta), b = mod2pi(to.heading_rad - theta);
  const double sa = std::sin(a), sb = std::sin(b), ca = std::cos(a), cb = std::cos(b), cab = std::cos(a - b);
  struct Word {
    std::array<int, 3> turn;  // +1 left, −1 right, 0 straight
    std::array<double, 3> len;
    bool ok = false;
  };
  std::array<Word, 6> w{};
  {  // LSL
    const double p2 = 2 + D * D - 2 * cab + 2 * D * (sa - sb);
    if (p2 >= 0) {
      const double t = std::atan2(cb - ca, D + sa - sb);
      w[0] = {{1, 0, 1}, {mod2pi(t - a), std::sqrt(p2), mod2pi(b - t)}, true};
    }
  }
  {  // RSR
    const double p2 = 2 + D * D - 2 * cab + 2 * D * (sb - sa);
    if (p2 >= 0) {
      const double t = mod2pi(std::atan2(ca - cb, D - sa + sb));
      w[1] = {{-1, 0, -1}, {mod2pi(a - std::atan2(ca - cb, D - sa + sb)), std::sqrt(p2), mod2pi(t - b)}, true};
    }
  }
  {  // LSR
    const double p2 = -2 + D * D + 2 * cab + 2 * D * (sa + sb);
    if (p2 >= 0) {
      const double p = std::sqrt(p2);
      const double t = mod2pi(std::atan2(-ca - cb, D + sa + sb) - std::atan2(-2.0, p));
      w[2] = {{1, 0, -1}, {mod2pi(t - a), p, mod2pi(t - b)}, true};
    }
  }
  {  // RSL
    const double p2 = D * D - 2 + 2 * cab - 2 * D * (sa + sb);
    if (p2 >= 0) {
      const double p = std::sqrt(p2);
      const double t = mod2pi(std::atan2(ca + cb, D - sa - sb) - std::atan2(2.0, p));
      w[3] = {{-1, 0, 1}, {mod2pi(a - t), p, mod2pi(b - t)}, true};
    }
  }
  {  // RLR
    const double c = (6 - D * D + 2 * cab + 2 * D * (sa - sb)) / 8;
    if (std::abs(c) <= 1) {
      const double p = mod2pi(2 * kPi - std::acos(c));
      const double t = mod2pi(a - std::atan2(ca - cb, D - sa + sb) + p / 2);
      w[4] = {{-1, 1, -1}, {t, p, mod2pi(a - b - t + p)}, true};
    }
  }
  {  // LRL
    const double c = (6 - D * D + 2 * cab + 2 * D * (sb - sa)) / 8;
    if (std::abs(c) <= 1) {
      const double p = mod2pi(2 * kPi - std::acos(c));
      const double t = mod2pi(-a + std::atan2(-ca + cb, D + sa - sb) + p / 2);
      w[5] = {{1, -1, 1}, {t, p, mod2pi(b - a - t + p)}, true};
    }
  }
  const Word* best = nullptr;
  double best_len = std::numeric_limits<double>::infinity();
  for (const Word& x : w) {
    if (!x.ok) continue;
    const double len = x.len[0] + x.len[1] + x.len[2];
    if (len < best_len - 1e-12) best_len = len, best = &x;
  }
  Path out(from);
  if (!best) return out;  // unreachable: LSL or RSR always exists
  for (int i = 0; i < 3; ++i) {
    if (best->turn[i] == 0)
      out.straight(best->len[i] * r);
    else
      out.arc(r, best->turn[i] * best->len[i]);
  }
  return out;
}

std::optional<Path> sideways_shift(const Pose& from, const Pose& to, double r) {
  if (std::abs(angle_diff(from.heading_rad, to.heading_rad)) > 1e-9) return std::nullopt;
  const Eigen::Vector2d u(std::cos(from.heading_rad), std::sin(from.heading_rad)), v(-u.y(), u.x());
  const Eigen::Vector2d d = to.p - from.p;
  const double along = d.dot(u), side = d.dot(v);
  if (std::abs(along) > 1e-9 || std::abs(side) < 1e-12 || std::abs(side) > 4 * r) return std::nullopt;
  // Two reverse arcs of angle θ shift sideways by 2r(1 − cos θ) and back by 2r·sin θ.
  const double theta = std::acos(1.0 - std::abs(side) / (2 * r));
  const double s = side > 0 ? 1.0 : -1.0;
  // Reversing with the heading turning clockwise moves the reference point to the left.
  Path p(from);
  p.arc(r, -s * theta, Drive::reverse).arc(r, s * theta, Drive::reverse).straight(2 * r * std::sin(theta));
  return p;
}

std::optional<Path> shift(const Pose& from, const Pose& to, double r, Drive drive) {
  // Headings that differ a little (at most 0.15 rad: the rounding of the lines they lie on, the
  // noise of a traced side the two lines follow, a bend between them) are taken up by the second
  // arc, which turns that much more; its angles are solved for the lateral offset exactly.
  const double dh = angle_diff(to.heading_rad, from.heading_rad);
  if (std::abs(dh) > 0.15) return std::nullopt;
  const Eigen::Vector2d u(std::cos(from.heading_rad), std::sin(from.heading_rad)), v(-u.y(), u.x());
  const Eigen::Vector2d d = to.p - from.p;
  const double side = d.dot(v);
  if (std::abs(side) < 1e-9 || std::abs(side) > 4 * r - 1e-9) return std::nullopt;
  const double s = side > 0 ? 1.0 : -1.0;
  // Backing, the heading turns away from the side moved to first; driving forward, towards it.
  const double first = drive == Drive::reverse ? -s : s;
  auto arcs = [&](double theta) {
    Path p(from);
    p.arc(r, first * theta, drive).arc(r, -first * theta + dh, drive);
    return p;
  };
  auto lateral = [&](double theta) {  // where the arcs end, across `to`'s line (0 on it)
    const Pose e = arcs(theta).end();
    const Eigen::Vector2d n(-std::sin(to.heading_rad), std::cos(to.heading_rad));
    return (to.p - e.p).dot(n);
  };
  // The offset grows with the angle over (0, π): bisection to the last bit.
  double lo = 0.0, hi = std::numbers::pi;
  const double at_lo = lateral(lo);
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const double mid = (lo + hi) / 2;
    ((lateral(mid) > 0) == (at_lo > 0) ? lo : hi) = mid;
  }
  Path p = arcs((lo + hi) / 2);
  if (std::abs(lateral((lo + hi) / 2)) > 1e-6) return std::nullopt;  // no angle lands on `to`'s line
  const double on = (to.p - p.end().p).dot(Eigen::Vector2d(std::cos(to.heading_rad), std::sin(to.heading_rad)));
  p.straight(std::abs(on), on >= 0 ? Drive::forward : Drive::reverse);
  if ((p.end().p - to.p).norm() > 1e-6) return std::nullopt;
  return p;
}

std::optional<Path> quarter_turn(const Pose& from, const Pose& to, double r) {
  const double turn = angle_diff(to.heading_rad, from.heading_rad);
  if (std::abs(std::abs(turn) - kPi / 2) > 1e-9) return std::nullopt;
  const double s = turn > 0 ? 1.0 : -1.0;  // left, right
  const Eigen::Vector2d u(std::cos(from.heading_rad), std::sin(from.heading_rad)), v(-u.y(), u.x());
  const Eigen::Vector2d d = to.p - from.p;
  const double ahead = d.dot(u) - r, along = s * d.dot(v) - r;  // before the arc; after it, along the new heading
  Path p(from);
  p.straight(std::abs(ahead), ahead >= 0 ? Drive::forward : Drive::reverse)
      .arc(r, s * kPi / 2)
      .straight(std::abs(along), along >= 0 ? Drive::forward : Drive::reverse);
  return p;
}

std::optional<Path> corner_turn(const Pose& from, const Pose& to, double r) {
  const double turn = angle_diff(to.heading_rad, from.heading_rad);
  if (std::abs(std::sin(turn)) < 1e-6) return std::nullopt;
  const double s = turn > 0 ? 1.0 : -1.0;  // left, right
  const Eigen::Vector2d u0(std::cos(from.heading_rad), std::sin(from.heading_rad)), n0(-u0.y(), u0.x());
  const Eigen::Vector2d u1(std::cos(to.heading_rad), std::sin(to.heading_rad)), n1(-u1.y(), u1.x());
  // The arc starts `ahead` along the heading; its centre is r to the side it turns, and it ends r
  // from the centre on the other side of the new heading, on `to`'s line: u0·n1 = −sin(turn).
  const double ahead = -((to.p - from.p - s * r * n0).dot(n1) + s * r) / std::sin(turn);
  const Eigen::Vector2d end = from.p + ahead * u0 + s * r * n0 - s * r * n1;
  const double along = (to.p - end).dot(u1);
  Path p(from);
  p.straight(std::abs(ahead), ahead >= 0 ? Drive::forward : Drive::reverse)
      .arc(r, turn)
      .straight(std::abs(along), along >= 0 ? Drive::forward : Drive::reverse);
  return p;
}

std::optional<Path> lane_change(const Pose& from, const Pose& to, double r, double max_angle) {
  if (std::abs(angle_diff(from.heading_rad, to.heading_rad)) > 1e-9) return std::nullopt;
  const Eigen::Vector2d u(std::cos(from.heading_rad), std::sin(from.heading_rad)), v(-u.y(), u.x());
  const Eigen::Vector2d d = to.p - from.p;
  const double side = d.dot(v);
  Path p(from);
  if (std::abs(side) > 1e-12) {
    // Two arcs of θ and radius R shift sideways by 2R(1 − cos θ): the widest θ allowed, unless R
    // would then be tighter than r.
    double theta = std::max(1e-6, max_angle), R = std::abs(side) / (2 * (1 - std::cos(theta)));
    if (R < r) R = r, theta = std::acos(std::clamp(1.0 - std::abs(side) / (2 * r), -1.0, 1.0));
    const double s = side > 0 ? 1.0 : -1.0;
    p.arc(R, s * theta).arc(R, -s * theta);
  }
  const double rest = (to.p - p.end().p).dot(u);
  p.straight(std::abs(rest), rest >= 0 ? Drive::forward : Drive::reverse);
  return p;
}

Path transfer(const Pose& from, const Pose& to, double r) {
  if (auto p = sideways_shift(from, to, r)) return *std::move(p);
  return dubins(from, to, r);
}

Path along(const std::vector<Eigen::Vector2d>& points, double r, Drive drive, bool working) {
  using Eigen::Vector2d;
  std::vector<Vector2d> v;
  for (const auto& p : points)
    if (v.empty() || (p - v.back()).norm() > 1e-9) v.push_back(p);
  if (v.size() < 2) return {};
  auto turn_at = [&](std::size_t i) {  // the bend at interior point i, rad (+ left)
    const Vector2d a = v[i] - v[i - 1], b = v[i + 1] - v[i];
    return std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
  };
  auto tangent = [&](std::size_t i) { return r * std::tan(std::abs(turn_at(i)) / 2); };
  // Merge bends whose arcs do not fit between them into one (a bend of nearly 180° cannot be
  // followed: it is kept and its arc overlaps).
  for (bool merged = true; merged && v.size() > 2;) {
    merged = false;
    for (std::size_t i = 1; i + 2 < v.size(); ++i) {
      const double room = (v[i + 1] - v[i]).norm();
      if (tangent(i) + tangent(i + 1) <= room + 1e-12) continue;
      // Bends the same way about are one, at the meeting point of the straights before and after.
      // Bends the other way about (a jog, as a traced side's noise makes) meet nowhere between:
      // the jog is taken as one bend at its middle.
      if (turn_at(i) * turn_at(i + 1) > 0) {
        const Vector2d u = v[i] - v[i - 1], w = v[i + 2] - v[i + 1];
        const double den = u.x() * w.y() - u.y() * w.x();
        if (std::abs(den) < 1e-12) continue;
        const double t = ((v[i + 1] - v[i - 1]).x() * w.y() - (v[i + 1] - v[i - 1]).y() * w.x()) / den;
        const Vector2d x = v[i - 1] + t * u;
        if (!(t > 0) || (x - v[i]).norm() > 4 * room + r) continue;
        v[i] = x;
      } else {
        v[i] = (v[i] + v[i + 1]) / 2;
      }
      v.erase(v.begin() + static_cast<std::ptrdiff_t>(i) + 1);
      merged = true;
      break;
    }
  }
  const double sign = drive == Drive::forward ? 1.0 : -1.0;
  const Vector2d d0 = (v[1] - v[0]).normalized();
  Pose start{v[0], std::atan2(sign * d0.y(), sign * d0.x())};
  Path out(start);
  double carried = 0.0;  // of the segment ahead, already driven by the arc before
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    const double seg = (v[i + 1] - v[i]).norm();
    const double next = i + 2 < v.size() ? tangent(i + 1) : 0.0;
    const double straight = seg - carried - next;
    if (straight > 1e-12) out.straight(straight, drive, working);
    if (i + 2 < v.size()) {
      const double th = turn_at(i + 1);
      // Driven backwards, the vehicle's heading is opposite the way it moves: a bend to the left
      // of the motion turns the heading the same way, its arc driven in reverse.
      if (std::abs(th) > 1e-12) out.arc(r, th, drive, working);
    }
    carried = next;
  }
  return out;
}

}  // namespace tillsim::path
