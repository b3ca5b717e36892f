// Turn paths against the closed forms of docs/formulas.md §2.4-§2.5 (lengths, reverse shares, cusps,
// depths), and the shortest types against OMPL's exact Dubins and Reeds-Shepp distances.
#include "tillsim/turn/turn_path.hpp"

#include <algorithm>
#include <cmath>
#include <vector>
#include <numbers>
#include <string>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>

namespace tillsim::turn {
namespace {

constexpr double pi = std::numbers::pi;
namespace ob = ompl::base;

struct Closed {
  double length, reverse, depth;
  int cusps;
};

double clamp1(double v) { return std::clamp(v, -1.0, 1.0); }
double root(double v) { return std::sqrt(std::max(0.0, v)); }

/// The closed forms of docs/formulas.md §2.4 for interval x and radius r (cusps: 2 wherever a reverse
/// leg exists).
Closed closed_form(TurnType t, double r, double x) {
  switch (t) {
    case TurnType::u: return {pi * r + x - 2 * r, 0, r, 0};
    case TurnType::omega:
      return {r * (pi + 4 * std::acos(clamp1((2 * r + x) / (4 * r)))), 0, r + root(4 * r * r - std::pow(r + x / 2, 2)), 0};
    case TurnType::figure8:
      return {r * (3 * pi - 4 * std::asin(clamp1((2 * r - x) / (4 * r)))), 0, r + root(4 * r * r - std::pow(r - x / 2, 2)), 0};
    case TurnType::v: return {pi * r + 2 * r + x, 2 * r + x, r, 2};
    case TurnType::fishtail: return {pi * r + 2 * r - x, 2 * r - x, r, x < 2 * r ? 2 : 0};
    case TurnType::rs_ccc: {
      const double a = std::acos(clamp1((2 * r - x) / (4 * r)));
      return {pi * r, r * (pi - 2 * a), r * std::sin(a), x < 2 * r ? 2 : 0};
    }
    // Two quarter arcs and x + 2r of straights; the reverse: x and the second arc (away), the
    // second arc (toward); the reference point reaches 2r into the headland, where it backs round.
    case TurnType::hook_away: return {pi * r + x + 2 * r, x + pi * r / 2, 2 * r, 2};
    case TurnType::hook_toward: return {pi * r + x + 2 * r, pi * r / 2, 2 * r, 2};
  }
  return {};
}

TEST(TurnPath, LengthsReverseCuspsAndDepthsEqualTheClosedFormsAcrossEachDomain) {
  for (double r : {1.0, 2.65, 2.8, 4.5})
    for (TurnType t : kTurnTypes) {
      const Domain d = domain(t, r);
      const double hi = std::isinf(d.max_m) ? 5 * r : d.max_m;
      for (int i = 0; i <= 20; ++i) {
        const double x = d.min_m + (hi - d.min_m) * i / 20.0;
        // At a domain edge acos is singular (infinite slope), so rounding in x shows up ~1e-7 there.
        const double tol = (i == 0 || i == 20) ? 1e-6 : 1e-9;
        const auto p = local_turn_path(t, r, x);
        ASSERT_TRUE(p) << name(t) << " " << x;
        const auto m = measure(*p, x);
        const Closed c = closed_form(t, r, x);
        EXPECT_NEAR(m.length_m, c.length, tol) << name(t) << " r=" << r << " x=" << x;
        EXPECT_NEAR(m.reverse_m, c.reverse, tol) << name(t) << " r=" << r << " x=" << x;
        EXPECT_EQ(m.cusps, c.cusps) << name(t);
        EXPECT_NEAR(m.depth_m, c.depth, tol) << name(t) << " r=" << r << " x=" << x;
        // Every path ends exactly at the next pass's start pose (0, x, heading π).
        const auto end = p->end();
        EXPECT_NEAR(end.p.x(), 0.0, 1e-9) << name(t) << " " << x;
        EXPECT_NEAR(end.p.y(), x, 1e-9) << name(t) << " " << x;
        EXPECT_NEAR(std::abs(path::angle_diff(end.heading_rad, pi)), 0.0, 1e-9) << name(t) << " " << x;
      }
    }
}

TEST(TurnPath, OmegaBulgesSidewaysByRMinusHalfTheInterval) {
  // docs/formulas.md §2.4: lateral bulge r − x/2 beyond the outer pass; depth 7.43 m at r = 2.8, x = 0.7.
  const auto m = measure(*local_turn_path(TurnType::omega, 2.8, 0.7), 0.7);
  EXPECT_NEAR(m.bulge_m, 2.8 - 0.35, 1e-9);
  EXPECT_NEAR(m.depth_m, 7.43, 0.005);
  EXPECT_NEAR(measure(*local_turn_path(TurnType::u, 2.8, 7.0), 7.0).bulge_m, 0.0, 1e-12);
}

TEST(TurnPath, EachHookKeepsOneSideClear) {
  // hook_away bulges r on the side away from the next pass and not at all beyond it: the reference
  // point's lateral extent is [−r, x] (hand: the away arc ends at (r, −r), the reverse arc at
  // (2r, x)); hook_toward reaches nothing beyond the finished pass: [0, x + r] (the toward arc ends
  // at (r, r), the straight at (r, r + x), the reverse arc at (2r, x)).
  for (const double x : {0.0, 0.7, 1.4, 6.0}) {
    const auto away = extent(*local_turn_path(TurnType::hook_away, 2.65, x));
    EXPECT_NEAR(away.min_y, -2.65, 1e-9) << x;
    EXPECT_NEAR(away.max_y, x, 1e-9) << x;
    const auto toward = extent(*local_turn_path(TurnType::hook_toward, 2.65, x));
    EXPECT_NEAR(toward.min_y, 0.0, 1e-9) << x;
    EXPECT_NEAR(toward.max_y, x + 2.65, 1e-9) << x;
  }
}

TEST(TurnPath, TheExtentOfBodyPointsIsTheBoxOfEveryPoseTheyPass) {
  // Points fixed to the vehicle, on every type turning either way (forward and reverse arcs of
  // both signs), against dense sampling of the path: the exact box holds every sample and is
  // reached by them to the sampling's sagitta.
  const std::vector<Eigen::Vector2d> body{{2.4, 0.8}, {2.4, -0.8}, {-2.9, 0.5}, {-2.9, -0.9}, {0.0, 0.0}};
  const path::Pose exit{{10.0, 100.0}, 0.4};
  for (const TurnType t : kTurnTypes)
    for (const double side : {1.0, -1.0}) {
      const double r = 2.65, x = std::min(domain(t, r).max_m, std::max(domain(t, r).min_m, 1.3));
      const Eigen::Vector2d left(-std::sin(exit.heading_rad), std::cos(exit.heading_rad));
      const auto p = turn_path(t, r, exit, {exit.p + side * x * left, exit.heading_rad + pi});
      ASSERT_TRUE(p) << name(t);
      const Extent e = extent(*p, body);
      Extent s{1e9, -1e9, 1e9, -1e9};
      for (const auto& g : p->segments())
        for (int i = 0; i <= 2000; ++i) {
          const auto at = g.at(g.length_m * i / 2000.0);
          for (const auto& v : body) {
            const Eigen::Vector2d q = at.p + Eigen::Rotation2Dd(at.heading_rad) * v;
            s.min_x = std::min(s.min_x, q.x()), s.max_x = std::max(s.max_x, q.x());
            s.min_y = std::min(s.min_y, q.y()), s.max_y = std::max(s.max_y, q.y());
          }
        }
      EXPECT_LE(e.min_x, s.min_x + 1e-12) << name(t) << side;
      EXPECT_GE(e.max_x, s.max_x - 1e-12) << name(t) << side;
      EXPECT_LE(e.min_y, s.min_y + 1e-12) << name(t) << side;
      EXPECT_GE(e.max_y, s.max_y - 1e-12) << name(t) << side;
      EXPECT_NEAR(e.min_x, s.min_x, 1e-5) << name(t) << side;
      EXPECT_NEAR(e.max_x, s.max_x, 1e-5) << name(t) << side;
      EXPECT_NEAR(e.min_y, s.min_y, 1e-5) << name(t) << side;
      EXPECT_NEAR(e.max_y, s.max_y, 1e-5) << name(t) << side;
    }
}

TEST(TurnPath, ANextPassOnTheSameLineTurnsToTheSideAsked) {
  // The interval is 0: the side comes from the caller (a pass moved in beside a bund can land on
  // the line of the pass before it).
  const path::Pose exit{{10.0, 100.0}, pi / 2}, entry{{10.0, 100.0}, -pi / 2};
  for (const double side : {1.0, -1.0}) {
    const auto p = turn_path(TurnType::hook_away, 2.65, exit, entry, nullptr, side);
    ASSERT_TRUE(p);
    // hook_away's first arc turns away from the side asked: heading +y, left is −x.
    const Extent e = extent(*p);
    if (side > 0) EXPECT_NEAR(e.max_x, 10.0 + 2.65, 1e-9);
    else EXPECT_NEAR(e.min_x, 10.0 - 2.65, 1e-9);
  }
}

TEST(TurnPath, RefusesIntervalsOutsideTheDomain) {
  std::string why;
  EXPECT_FALSE(local_turn_path(TurnType::u, 2.8, 5.0, &why));
  EXPECT_EQ(why, "u turns need an interval in [5.6, inf] m at r = 2.8 m (got 5)");
  EXPECT_FALSE(local_turn_path(TurnType::omega, 2.8, 5.7));
  EXPECT_FALSE(local_turn_path(TurnType::fishtail, 2.8, 5.7));
  EXPECT_FALSE(local_turn_path(TurnType::figure8, 2.8, 16.9));
  EXPECT_TRUE(local_turn_path(TurnType::v, 2.8, 30.0));
}

TEST(TurnPath, FieldFramePathsJoinTheTwoPasses) {
  // A pass heading +y ends at (10, 100); the next starts 2.1 m to its right, heading −y.
  const path::Pose exit{{10.0, 100.0}, pi / 2}, entry{{12.1, 100.0}, -pi / 2};
  for (TurnType t : {TurnType::omega, TurnType::figure8, TurnType::v, TurnType::fishtail, TurnType::rs_ccc, TurnType::hook_away,
                     TurnType::hook_toward}) {
    const auto p = turn_path(t, 2.65, exit, entry);
    ASSERT_TRUE(p) << name(t);
    EXPECT_LT((p->end().p - entry.p).norm(), 1e-9) << name(t);
    EXPECT_NEAR(std::abs(path::angle_diff(p->end().heading_rad, entry.heading_rad)), 0.0, 1e-9) << name(t);
    EXPECT_GE(extent(*p).max_y, 100.0);  // into the headland, beyond the pass end
  }
}

double ompl_distance(ob::SE2StateSpace& space, double x0, double y0, double h0, double x1, double y1, double h1) {
  ob::State* a = space.allocState();
  ob::State* b = space.allocState();
  a->as<ob::SE2StateSpace::StateType>()->setXY(x0, y0);
  a->as<ob::SE2StateSpace::StateType>()->setYaw(h0);
  b->as<ob::SE2StateSpace::StateType>()->setXY(x1, y1);
  b->as<ob::SE2StateSpace::StateType>()->setYaw(h1);
  const double d = space.distance(a, b);
  space.freeState(a);
  space.freeState(b);
  return d;
}

TEST(TurnPath, ShortestForwardTypeEqualsOmplDubinsAndRsCccEqualsReedsShepp) {
  // docs/formulas.md §2.4: Dubins shortest = Ω for x ≤ 2r, U above; Reeds-Shepp shortest = πr (rs_ccc)
  // for x ≤ 2r.
  for (double r : {1.0, 2.8}) {
    ob::DubinsStateSpace dubins(r);
    ob::ReedsSheppStateSpace rs(r);
    for (int i = 0; i <= 28; ++i) {
      const double x = 0.25 * r * i;
      const double forward_min = x <= 2 * r ? local_turn_path(TurnType::omega, r, x)->length_m()
                                            : local_turn_path(TurnType::u, r, x)->length_m();
      EXPECT_NEAR(forward_min, ompl_distance(dubins, 0, 0, 0, 0, x, pi), 1e-6) << "r=" << r << " x=" << x;
      if (x <= 2 * r) {
        EXPECT_NEAR(local_turn_path(TurnType::rs_ccc, r, x)->length_m(), ompl_distance(rs, 0, 0, 0, 0, x, pi), 1e-6)
            << "r=" << r << " x=" << x;
      }
    }
  }
}

TEST(TurnPath, TurnsBetweenOffsetEndsAreTheTypeAndTheStraightAndNoShorterThanOmpl) {
  // docs/formulas.md §2.6: between pass ends k apart along the passes (a headland line at an angle
  // to them), each type at the interval x across plus a straight |k| driven forward: its length is
  // the type's own plus |k| (hand), from the one pass end to the other's start, and no path of
  // curvature ≤ 1/r between the same poses is shorter: at least OMPL's Reeds–Shepp distance, and a
  // forward-only type at least its Dubins distance. Passes at 20° from the axes, either side.
  for (const double r : {2.65, 4.5}) {
    ob::DubinsStateSpace dubins(r);
    ob::ReedsSheppStateSpace rs(r);
    for (const double x : {0.7, 3.0, 7.0, 12.0})
      for (const double k : {-9.0, -2.5, 0.0, 1.2, 6.0})
        for (const double side : {1.0, -1.0}) {
          const double h = 20.0 * pi / 180.0;
          const Eigen::Vector2d u(std::cos(h), std::sin(h)), left(-u.y(), u.x());
          const path::Pose exit{{3.0, -2.0}, h}, entry{exit.p + side * x * left - k * u, h + pi};
          for (const TurnType t : kTurnTypes) {
            const auto p = offset_turn_path(t, r, exit, entry, side);
            const auto level = local_turn_path(t, r, x);
            ASSERT_EQ(p.has_value(), level.has_value()) << name(t);
            if (!p) continue;
            const std::string what = fmt::format("{} r={} x={} k={} side={}", name(t), r, x, k, side);
            EXPECT_NEAR(p->length_m(), level->length_m() + std::abs(k), 1e-9) << what;
            EXPECT_LT((p->start().p - exit.p).norm(), 1e-9) << what;
            EXPECT_LT((p->end().p - entry.p).norm(), 1e-9) << what;
            EXPECT_NEAR(std::abs(path::angle_diff(p->end().heading_rad, entry.heading_rad)), 0.0, 1e-9) << what;
            const double to_rs = ompl_distance(rs, exit.p.x(), exit.p.y(), exit.heading_rad, entry.p.x(), entry.p.y(), entry.heading_rad);
            EXPECT_GE(p->length_m(), to_rs - 1e-6) << what;
            if (p->reverse_m() == 0.0) {
              const double to_dubins =
                  ompl_distance(dubins, exit.p.x(), exit.p.y(), exit.heading_rad, entry.p.x(), entry.p.y(), entry.heading_rad);
              EXPECT_GE(p->length_m(), to_dubins - 1e-6) << what;
            }
          }
        }
  }
}

TEST(Dubins, TransfersEqualOmplAndEndAtTheTargetPose) {
  const double r = 2.65;
  ob::DubinsStateSpace space(r);
  const double cases[][6] = {{0, 0, 0, 0, 0.7, pi},     {0, 0, 0, 0, 0, pi / 2},   {0, 0, 0, 30, 5, 0},
                             {5, 5, 1, -3, 8, -2},      {0, 0, 0, 0.7, 0, 0},      {10, 0, pi, 0, 0, pi},
                             {0, 0, pi / 2, 20, 40, 0}, {3, 4, -1.2, 3.5, 4.2, 2.9}};
  for (const auto& c : cases) {
    const path::Pose a{{c[0], c[1]}, c[2]}, b{{c[3], c[4]}, c[5]};
    const auto p = path::dubins(a, b, r);
    EXPECT_NEAR(p.length_m(), ompl_distance(space, c[0], c[1], c[2], c[3], c[4], c[5]), 1e-6);
    EXPECT_LT((p.end().p - b.p).norm(), 1e-9);
    EXPECT_NEAR(std::abs(path::angle_diff(p.end().heading_rad, b.heading_rad)), 0.0, 1e-9);
  }
  // docs/formulas.md §2.5: to the same point turned 90°, Dubins r(5π/2 − 4·asin(√2/4)) = 17.9438 m at
  // r = 2.8 (LRL).
  EXPECT_NEAR(path::dubins({{0, 0}, 0}, {{0, 0}, pi / 2}, 2.8).length_m(), 17.9438, 1e-4);
}

}  // namespace
}  // namespace tillsim::turn

namespace tillsim::turn {
namespace {

TEST(CornerTurn, LengthsAndEndPoses) {
  // docs/formulas.md §2.5 at r = 2.8, by hand: round πr/2 = 4.3982, reverse 2r + πr/2 = 9.9982,
  // loop 3πr/2 + 2r = 18.7947.
  const double r = 2.8;
  const double want[] = {4.3982, 9.9982, 18.7947};
  for (CornerTurn c : kCornerTurns) {
    const auto p = corner_turn_path(c, r);
    EXPECT_NEAR(p.length_m(), want[static_cast<int>(c)], 1e-4) << name(c);
    EXPECT_LT(std::abs(path::angle_diff(p.end().heading_rad, pi / 2)), 1e-9) << name(c);  // the next side's heading
  }
  // The reverse corner drives forward, back and forward again: a three-point turn, whose path has
  // two changes of direction (into reverse and out of it).
  EXPECT_EQ(corner_turn_path(CornerTurn::reverse, r).cusps(), 2);
  EXPECT_NEAR(corner_turn_path(CornerTurn::reverse, r).reverse_m(), pi * r / 2, 1e-12);
  EXPECT_EQ(corner_turn_path(CornerTurn::loop, r).cusps(), 0);
  // All but the round corner end at the corner point, heading +y.
  EXPECT_LT(corner_turn_path(CornerTurn::reverse, r).end().p.norm(), 1e-9);
  EXPECT_LT(corner_turn_path(CornerTurn::loop, r).end().p.norm(), 1e-9);
  EXPECT_LT((corner_turn_path(CornerTurn::round, r).end().p - Eigen::Vector2d(0, r)).norm(), 1e-9);
}

}  // namespace
}  // namespace tillsim::turn

namespace tillsim::path {
namespace {

TEST(SidewaysShift, EndsBesideTheStartWithTheSameHeading) {
  for (double side : {0.7, -0.7, 3.0, -10.0}) {
    const Pose a{{10, 5}, 0.3};
    const Eigen::Vector2d v(-std::sin(0.3), std::cos(0.3));
    const Pose b{a.p + side * v, 0.3};
    const auto p = sideways_shift(a, b, 2.65);
    ASSERT_TRUE(p) << side;
    EXPECT_LT((p->end().p - b.p).norm(), 1e-9) << side;
    EXPECT_LT(std::abs(angle_diff(p->end().heading_rad, 0.3)), 1e-9) << side;
    EXPECT_EQ(p->cusps(), 1);
  }
  EXPECT_FALSE(sideways_shift({{0, 0}, 0}, {{1, 0.7}, 0}, 2.65));  // offset along the heading
  EXPECT_FALSE(sideways_shift({{0, 0}, 0}, {{0, 0.7}, 1}, 2.65));  // another heading
}

TEST(Along, AJogTooShortForItsArcsIsOneBendAtItsMiddleAndTheRunEndsAtItsLastPoint) {
  // A strip along a traced side (a run of the back method on a generated parcel): two bends of
  // +0.108 and −0.139 rad 0.54 m apart, whose arcs of 4.5 m need 0.56 m. The straights before and
  // after them meet 2.4 m beyond the line's end: taken as one bend there, the path doubled back
  // and ended 9 m off the line. As one bend at the jog's middle it ends where the line does.
  const std::vector<Eigen::Vector2d> line{{74.5484, 2.3581}, {50.0847, 2.3483}, {39.9071, 2.3056},
                                          {39.3687, 2.2451}, {38.8006, 2.2606}, {37.9009, 2.2853}};
  const Path p = along(line, 4.5);
  // The arcs cut the bends by at most r·(1/cos(θ/2) − 1), a few millimetres here.
  EXPECT_LT((p.end().p - line.back()).norm(), 0.05);
  EXPECT_LT(std::abs(angle_diff(p.end().heading_rad, std::atan2(0.0247, -0.8997))), 0.02);
  EXPECT_LT(p.length_m(), 36.7);  // the line is 36.65 m
  // A jog of parallel straights (a sideways step of 5 cm over 0.2 m): one bend, no loop.
  const Path q = along({{0, 0}, {10, 0}, {10.2, 0.05}, {20, 0.05}}, 4.5);
  EXPECT_LT((q.end().p - Eigen::Vector2d(20, 0.05)).norm(), 0.05);
  EXPECT_LT(q.length_m(), 20.1);
  // Bends the same way about, too close for their arcs, stay one bend at the straights' meeting point.
  const Path c = along({{0, 0}, {10, 0}, {10.3, 0.3}, {10.3, 10}}, 4.5);
  EXPECT_LT((c.end().p - Eigen::Vector2d(10.3, 10)).norm(), 1e-6);
  EXPECT_NEAR(c.length_m(), 10.3 - 4.5 + 10 - 4.5 + 4.5 * std::numbers::pi / 2, 1e-6);
}

TEST(Shift, DrivenForwardTheArcsTurnTowardsTheSideAndTheStraightBacksOntoTo) {
  // Hand calculation: 3 m to the left on arcs of 4.5 m, 2r(1 − cos θ) = 3 gives cos θ = 2/3, the
  // arcs 2rθ = 7.570 m long and 2r·sin θ = 6.708 m ahead; `to` lies 2 m behind, so 8.708 m back.
  const Pose from{{0, 0}, 0.0}, to{{-2, 3}, 0.0};
  const auto p = shift(from, to, 4.5, Drive::forward);
  ASSERT_TRUE(p);
  EXPECT_LT((p->end().p - to.p).norm(), 1e-6);
  EXPECT_LT(std::abs(angle_diff(p->end().heading_rad, 0.0)), 1e-9);
  const double theta = std::acos(2.0 / 3.0);
  EXPECT_NEAR(p->length_m(), 2 * 4.5 * theta + 2 * 4.5 * std::sin(theta) + 2, 1e-6);
  ASSERT_EQ(p->segments().size(), 3u);
  EXPECT_EQ(p->segments()[0].drive, Drive::forward);
  EXPECT_GT(p->segments()[0].curvature_1_m, 0.0);  // towards the left, where `to` lies
  EXPECT_EQ(p->segments()[2].drive, Drive::reverse);
  // Backed (the default), the first arc turns away from the side.
  const auto q = shift(from, to, 4.5);
  ASSERT_TRUE(q);
  EXPECT_LT((q->end().p - to.p).norm(), 1e-6);
  EXPECT_LT(q->segments()[0].curvature_1_m, 0.0);
}

}  // namespace
}  // namespace tillsim::path
