#include "tillsim/turn/turn_path.hpp"

#include <algorithm>
#include <array>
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
  // Moved to the exit pose; mirrored for a right turn (which flips every curvature).
  return path::replayed(*local, exit, side < 0);
}

std::optional<Path> offset_turn_path(TurnType type, double r, const Pose& exit, const Pose& entry, double on_line) {
  const Eigen::Vector2d u(std::cos(exit.heading_rad), std::sin(exit.heading_rad));
  const double k = (exit.p - entry.p).dot(u);  // how far the next pass starts short of this one's end
  if (k >= 0) {
    auto p = turn_path(type, r, exit, {entry.p + k * u, entry.heading_rad}, nullptr, on_line);
    if (p) p->straight(k, path::Drive::forward);
    return p;
  }
  auto t = turn_path(type, r, {exit.p - k * u, exit.heading_rad}, entry, nullptr, on_line);
  if (!t) return std::nullopt;
  Path p = Path(exit).straight(-k, path::Drive::forward);
  p.append(*t);
  return p;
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

void furthest(const Path& p, std::span<const Eigen::Vector2d> body, std::span<const Eigen::Vector2d> directions,
              std::span<Furthest> out) {
  for (auto& f : out) f = {-std::numeric_limits<double>::infinity(), p.start(), 0.0};
  auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
  // Of equal reaches the first pose along the path is kept: the start, then each segment's inside,
  // then its end.
  auto at_pose = [&](const Pose& pose, double s_m) {
    const double c = std::cos(pose.heading_rad), sn = std::sin(pose.heading_rad);
    for (const auto& v : body) {
      const Eigen::Vector2d q(pose.p.x() + c * v.x() - sn * v.y(), pose.p.y() + sn * v.x() + c * v.y());
      for (std::size_t i = 0; i < directions.size(); ++i)
        if (const double a = directions[i].dot(q); a > out[i].along_m) out[i] = {a, pose, s_m};
    }
  };
  at_pose(p.start(), 0.0);
  double s0_m = 0.0;
  for (const auto& g : p.segments()) {
    // On a straight each point moves on a line: its ends bound it. On an arc the whole body turns
    // rigidly about the arc's centre, each point on a circle, which reaches furthest along n where
    // the point's bearing from the centre is n's, if the arc sweeps that bearing.
    if (g.is_arc()) {
      const double dir = g.drive == Drive::forward ? 1.0 : -1.0, k = g.curvature_1_m, turn = k * g.length_m;
      const double c0 = std::cos(g.start.heading_rad), s0 = std::sin(g.start.heading_rad);
      const double ct = std::cos(turn), st = std::sin(turn);
      const Eigen::Vector2d centre = g.start.p + dir / k * Eigen::Vector2d(-s0, c0);
      const double sweep = std::abs(turn);
      for (const auto& v : body) {
        const Eigen::Vector2d d0 = Eigen::Vector2d(g.start.p.x() + c0 * v.x() - s0 * v.y(),
                                                   g.start.p.y() + s0 * v.x() + c0 * v.y()) - centre;
        const double rho = d0.norm();
        // The bearings swept run from d0 to d1, counter-clockwise when the arc turns left; seen
        // the same way round (a right turn mirrored), n is swept when it lies between them.
        const Eigen::Vector2d d1(ct * d0.x() - st * d0.y(), st * d0.x() + ct * d0.y());
        const double sense = turn > 0 ? 1.0 : -1.0;
        for (std::size_t i = 0; i < directions.size(); ++i) {
          const Eigen::Vector2d& n = directions[i];
          const double a = n.dot(centre) + rho;
          if (!(a > out[i].along_m)) continue;
          const double from = sense * cross(d0, n), to = sense * cross(n, d1);
          const bool swept = sweep >= 2 * kPi || (sweep <= kPi ? from >= 0 && to >= 0 : !(from < 0 && to < 0));
          if (!swept) continue;
          // How far round from d0 the bearing is n's, in the arc's sense.
          double angle = std::atan2(from, d0.dot(n));
          if (angle < 0) angle += 2 * kPi;
          const double s = std::clamp(angle / std::abs(k), 0.0, g.length_m);
          out[i] = {a, g.at(s), s0_m + s};
        }
      }
    }
    at_pose(g.end(), s0_m + g.length_m);
    s0_m += g.length_m;
  }
}

Extent extent(const Path& p, std::span<const Eigen::Vector2d> body) {
  const std::array<Eigen::Vector2d, 4> axes{Eigen::Vector2d(-1, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(0, -1),
                                            Eigen::Vector2d(0, 1)};
  std::array<Furthest, 4> f;
  furthest(p, body, axes, f);
  return {-f[0].along_m, f[1].along_m, -f[2].along_m, f[3].along_m};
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
