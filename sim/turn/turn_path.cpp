#include "tillsim/turn/turn_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

namespace tillsim::turn {

namespace {
constexpr double kPi = std::numbers::pi;
using path::Drive;
using path::Path;
using path::Pose;
}  // namespace

std::optional<Path> local_turn_path(TurnType type, double r, double x, std::string* why) {
  const Domain d = domain(type, r);
  if (!(r > 0.0) || !(x >= 0.0) || !d.contains(x)) {
    if (why)
      *why = fmt::format("{} turns need an interval in [{:g}, {:g}] m at r = {:g} m (got {:g})", name(type), d.min_m,
                         d.max_m, r, x);
    return std::nullopt;
  }
  x = std::clamp(x, d.min_m, d.max_m);  // absorb the domain tolerance
  Path p;
  switch (type) {
    case TurnType::u:  // quarter arc, straight x − 2r, quarter arc (LSL)
      p.arc(r, kPi / 2).straight(x - 2 * r).arc(r, kPi / 2);
      break;
    case TurnType::omega: {  // away α, toward π + 2α, away α (RLR), cos α = (2r + x)/(4r)
      const double a = std::acos(std::clamp((2 * r + x) / (4 * r), -1.0, 1.0));
      p.arc(r, -a).arc(r, kPi + 2 * a).arc(r, -a);
      break;
    }
    case TurnType::figure8: {  // toward θ, away π + 2θ, toward θ (LRL), cos θ = (2r − x)/(4r)
      const double t = std::acos(std::clamp((2 * r - x) / (4 * r), -1.0, 1.0));
      p.arc(r, t).arc(r, -(kPi + 2 * t)).arc(r, t);
      break;
    }
    case TurnType::v:  // the paper's ▽, a T-turn away: forward ¼ arc away, reverse x + 2r, forward ¼ arc
      p.arc(r, -kPi / 2).straight(x + 2 * r, Drive::reverse).arc(r, -kPi / 2);
      break;
    case TurnType::fishtail:  // a K-turn: forward ¼ arc toward, reverse 2r − x, forward ¼ arc
      p.arc(r, kPi / 2).straight(2 * r - x, Drive::reverse).arc(r, kPi / 2);
      break;
    case TurnType::rs_ccc: {  // forward α toward, reverse π − 2α, forward α; cos α = (2r − x)/(4r)
      const double a = std::acos(std::clamp((2 * r - x) / (4 * r), -1.0, 1.0));
      p.arc(r, a).arc(r, kPi - 2 * a, Drive::reverse).arc(r, a);
      break;
    }
    case TurnType::hook_away:  // forward ¼ arc away, reverse x, reverse ¼ arc, forward 2r
      p.arc(r, -kPi / 2).straight(x, Drive::reverse).arc(r, -kPi / 2, Drive::reverse).straight(2 * r);
      break;
    case TurnType::hook_toward:  // forward ¼ arc toward, forward x, reverse ¼ arc, forward 2r
      p.arc(r, kPi / 2).straight(x).arc(r, kPi / 2, Drive::reverse).straight(2 * r);
      break;
  }
  return p;
}

std::optional<Path> turn_path(TurnType type, double r, const Pose& exit, const Pose& entry, std::string* why, double on_line) {
  const double h = exit.heading_rad;
  const Eigen::Vector2d left(-std::sin(h), std::cos(h));
  const Eigen::Vector2d d = entry.p - exit.p;
  const double lateral = d.dot(left);
  // The next pass on the left (+1) or right (−1).
  const double side = std::abs(lateral) <= 1e-9 ? (on_line < 0 ? -1.0 : 1.0) : lateral > 0 ? 1.0 : -1.0;
  const auto local = local_turn_path(type, r, std::abs(lateral), why);
  if (!local) return std::nullopt;
  // Rotate by the exit heading; mirror for a right turn (which flips every curvature).
  Path out(exit);
  for (const auto& s : local->segments()) {
    const double turn = s.curvature_1_m * s.length_m * side;
    if (s.is_arc())
      out.arc(1.0 / std::abs(s.curvature_1_m), turn, s.drive, s.working);
    else
      out.straight(s.length_m, s.drive, s.working);
  }
  return out;
}

std::string_view name(CornerTurn c) {
  switch (c) {
    case CornerTurn::round: return "corner_round";
    case CornerTurn::reverse: return "corner_reverse";
    case CornerTurn::loop: return "corner_loop";
  }
  return "?";
}

std::optional<CornerTurn> corner_turn_from_name(std::string_view s) {
  for (CornerTurn c : kCornerTurns)
    if (name(c) == s) return c;
  return std::nullopt;
}

Path corner_turn_path(CornerTurn c, double r) {
  switch (c) {
    case CornerTurn::round: return Path({{-r, 0.0}, 0.0}).arc(r, kPi / 2);
    case CornerTurn::reverse:
      return Path({{0.0, 0.0}, 0.0}).straight(r).arc(r, kPi / 2, Drive::reverse).straight(r);
    case CornerTurn::loop: return Path({{0.0, 0.0}, 0.0}).straight(r).arc(r, -3 * kPi / 2).straight(r);
  }
  return Path();
}

Extent extent(const Path& p) {
  const Eigen::Vector2d reference[1] = {Eigen::Vector2d::Zero()};
  return extent(p, reference);
}

Extent extent(const Path& p, std::span<const Eigen::Vector2d> body) {
  Extent e{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
           std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  auto take = [&](const Eigen::Vector2d& q) {
    e.min_x = std::min(e.min_x, q.x());
    e.max_x = std::max(e.max_x, q.x());
    e.min_y = std::min(e.min_y, q.y());
    e.max_y = std::max(e.max_y, q.y());
  };
  auto place = [](const Pose& at, const Eigen::Vector2d& v) {
    const double c = std::cos(at.heading_rad), s = std::sin(at.heading_rad);
    return Eigen::Vector2d(at.p.x() + c * v.x() - s * v.y(), at.p.y() + s * v.x() + c * v.y());
  };
  for (const auto& v : body) take(place(p.start(), v));
  for (const auto& g : p.segments()) {
    const Pose end = g.end();
    for (const auto& v : body) take(place(end, v));
    if (!g.is_arc()) continue;  // on a straight each point moves on a line: its ends bound it
    // On an arc the whole body turns rigidly about the arc's centre: each point on a circle, whose x
    // or y is extreme where the point's bearing from the centre is a multiple of π/2.
    const double dir = g.drive == Drive::forward ? 1.0 : -1.0, k = g.curvature_1_m, turn = k * g.length_m;
    const double h0 = g.start.heading_rad;
    const Eigen::Vector2d centre = g.start.p + dir / k * Eigen::Vector2d(-std::sin(h0), std::cos(h0));
    for (const auto& v : body) {
      const Eigen::Vector2d d = place(g.start, v) - centre;
      const double rho = d.norm(), a0 = std::atan2(d.y(), d.x());
      const double lo = std::min(a0, a0 + turn), hi = std::max(a0, a0 + turn);
      for (double q = std::ceil(lo / (kPi / 2)); q * (kPi / 2) <= hi; q += 1.0)
        take(centre + rho * Eigen::Vector2d(std::cos(q * kPi / 2), std::sin(q * kPi / 2)));
    }
  }
  return e;
}

TurnMeasures measure(const Path& local, double x) {
  TurnMeasures m;
  m.length_m = local.length_m();
  m.forward_m = local.forward_m();
  m.reverse_m = local.reverse_m();
  m.cusps = local.cusps();
  const Extent e = extent(local);
  m.depth_m = e.max_x;
  m.bulge_m = std::max({0.0, -e.min_y, e.max_y - x});
  return m;
}

}  // namespace tillsim::turn
