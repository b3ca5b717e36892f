// Clearance of swept footprints, Box2D against hand calculation and the Eigen brute force.
#include "tillsim/check/clearance.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "tillsim/check/boundary_index.hpp"
#include "random_turn.hpp"
#include "tillsim/turn/turn_path.hpp"

namespace tillsim::check {
namespace {

constexpr double pi = std::numbers::pi;
const Boundary square10{{0, 0}, {10, 0}, {10, 10}, {0, 10}};

vehicle::Footprint unit_square() { return {{{{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}}}; }

TEST(Clearance, FootprintAtAKnownDistanceFromAStraightBoundary) {
  // Hand: a 1 m square centred at (5, 2) is 1.5 m from the edge y = 0.
  const auto box2d = make_box2d_checker();
  const path::Path at(path::Pose{{5, 2}, 0.0});
  const auto c = box2d->check(at, unit_square(), square10);
  EXPECT_NEAR(c.min_clearance_m, 1.5, 1e-5);  // Box2D works in float
  EXPECT_FALSE(c.crosses);
  EXPECT_NEAR(brute_force_clearance(at, unit_square(), square10).min_clearance_m, 1.5, 1e-12);
}

TEST(Clearance, RotatedFootprintAtACorner) {
  // Hand: the square turned 45° at (1, 1) reaches √2/2 from its centre, so it clears both edges
  // by 1 − √2/2 = 0.2929 m.
  const auto box2d = make_box2d_checker();
  const path::Path at(path::Pose{{1, 1}, pi / 4});
  EXPECT_NEAR(box2d->check(at, unit_square(), square10).min_clearance_m, 1 - std::sqrt(0.5), 1e-5);
  EXPECT_NEAR(brute_force_clearance(at, unit_square(), square10).min_clearance_m, 1 - std::sqrt(0.5), 1e-12);
}

TEST(Clearance, ATurnThatMustCrossReportsWhereAndHowFar) {
  // A point footprint on a U turn reaches r beyond the pass end; with the bund at 0.8 r it crosses
  // by 0.2 r at the apex (hand).
  const double r = 2.65;
  const auto u = *turn::local_turn_path(turn::TurnType::u, r, 7.0);
  const Boundary field{{-50, -50}, {0.8 * r, -50}, {0.8 * r, 57}, {-50, 57}};
  const auto c = make_box2d_checker(0.01)->check(u, vehicle::point_footprint(), field);
  EXPECT_TRUE(c.crosses);
  EXPECT_NEAR(c.min_clearance_m, -0.2 * r, 1e-4);
  EXPECT_NEAR(c.worst.p.x(), r, 1e-4);
}

TEST(Clearance, Box2dAgreesWithTheBruteForceOnRandomTurns) {
  std::mt19937 rng(7);  // fixed seed: the same cases on every run
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const auto box2d = make_box2d_checker(0.1);
  const auto fp = vehicle::make_footprint({}, {});
  for (int i = 0; i < 40; ++i) {
    const auto type = turn::kTurnTypes[static_cast<std::size_t>(U(rng) * turn::kTurnTypes.size()) % turn::kTurnTypes.size()];
    const double r = 2 + 3 * U(rng);
    const auto d = turn::domain(type, r);
    const double x = d.min_m + (std::min(d.max_m, 4 * r) - d.min_m) * U(rng);
    const auto p = *turn::local_turn_path(type, r, x);
    const double l = 4 + 6 * U(rng);
    const Boundary field{{-30, -30}, {l, -30}, {l, x + 30}, {-30, x + 30}};
    const auto a = box2d->check(p, fp, field);
    // The oracle samples 50 times finer; the Box2D checker's samples are 0.1 m apart, searched to
    // 0.1 mm where a step reaches the bund, so the two agree to the sampling's sagitta (~1 mm).
    const auto b = brute_force_clearance(p, fp, field, 0.002);
    EXPECT_EQ(a.crosses, b.crosses) << turn::name(type) << " r=" << r << " x=" << x << " l=" << l;
    EXPECT_NEAR(a.min_clearance_m, b.min_clearance_m, 2e-3) << turn::name(type) << " r=" << r << " x=" << x;
  }
}

/// A random manoeuvre of the kinds plans drive: a 180° turn, a corner (quarter turn), a lane
/// change, a transfer (Dubins or a sideways shift) or a reverse run, placed anywhere in a
/// 40 m × 60 m field at any heading.
path::Path random_manoeuvre(std::mt19937& rng, double r) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const path::Pose from{{4 + 32 * U(rng), 4 + 52 * U(rng)}, 2 * pi * U(rng)};
  const Eigen::Vector2d ahead(std::cos(from.heading_rad), std::sin(from.heading_rad)), left(-ahead.y(), ahead.x());
  switch (static_cast<int>(U(rng) * 5)) {
    case 0: return test::random_turn(rng, r, from);
    case 1: {
      const path::Pose to{from.p + (r + 3 * U(rng)) * ahead + (U(rng) < 0.5 ? 1 : -1) * (r + 3 * U(rng)) * left,
                          from.heading_rad + (U(rng) < 0.5 ? pi / 2 : -pi / 2)};
      if (auto q = path::quarter_turn(from, to, r)) return *q;
      return path::transfer(from, to, r);
    }
    case 2: {
      const path::Pose to{from.p + (4 + 6 * U(rng)) * ahead + (2 * U(rng) - 1) * 1.4 * left, from.heading_rad};
      if (auto q = path::lane_change(from, to, r, 0.3)) return *q;
      return path::transfer(from, to, r);
    }
    case 3: {
      const path::Pose to{from.p + 10 * (2 * U(rng) - 1) * ahead + 10 * (2 * U(rng) - 1) * left, 2 * pi * U(rng)};
      return path::transfer(from, to, r);
    }
    default: {
      const double len = 1 + 10 * U(rng);
      return path::Path(from).straight(len, path::Drive::reverse).straight(len, path::Drive::forward, true);
    }
  }
}

TEST(Clearance, TheAnalyticCheckerAgreesWithTheSampledOnesOnRandomManoeuvres) {
  // Random machines and manoeuvres near and over the bunds: the closed form against the Box2D
  // checker and the brute force, both sampled finely (their samples' sagitta is far below 1 mm).
  std::mt19937 rng(11);  // fixed seed: the same cases on every run
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const auto analytic = make_checker();
  const auto box2d = make_box2d_checker(0.01);
  const Boundary field{{0, 0}, {40, 0}, {40, 60}, {0, 60}};
  int crossing = 0;
  for (int i = 0; i < 200; ++i) {
    vehicle::TractorDef t;
    vehicle::ImplementDef im;
    t.min_turn_radius_m = 2 + 3 * U(rng);
    t.length_m = 2.5 + 2 * U(rng), t.width_m = 1.2 + U(rng), t.rear_overhang_m = 0.3 + 0.5 * U(rng);
    im.width_m = 0.5 + 2 * U(rng), im.length_m = 0.5 + 2 * U(rng), im.hitch_offset_m = 0.5 + U(rng);
    im.lateral_offset_m = 0.6 * U(rng) - 0.3;
    const auto fp = vehicle::make_footprint(t, im);
    const auto p = random_manoeuvre(rng, t.min_turn_radius_m);
    const auto a = analytic->check(p, fp, field);
    const auto b = box2d->check(p, fp, field);
    const auto o = brute_force_clearance(p, fp, field, 0.005);
    EXPECT_NEAR(a.min_clearance_m, b.min_clearance_m, 1e-3) << i;
    EXPECT_NEAR(a.min_clearance_m, o.min_clearance_m, 1e-3) << i;
    if (std::abs(a.min_clearance_m) > 1e-3) EXPECT_EQ(a.crosses, b.crosses) << i;
    if (a.min_clearance_m < -1e-3) EXPECT_EQ(a.edge, b.edge) << i;
    // The worst pose is on the path and gives the reported clearance.
    const auto at = brute_force_clearance(path::Path(a.worst), fp, field);
    EXPECT_NEAR(at.min_clearance_m, a.min_clearance_m, 1e-9) << i;
    crossing += a.crosses;
  }
  EXPECT_GT(crossing, 20);  // the cases cover both sides of the bund
  EXPECT_LT(crossing, 180);
}

TEST(Clearance, TheAnalyticCheckerLeavesAFieldThatIsNotConvexToThePolygonChecker) {
  const Boundary l{{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}};
  for (const auto& p : {path::Path(path::Pose{{5, 5}, 0.3}).straight(12).arc(3, pi / 2),  // leaves over the east bund
                        path::Path(path::Pose{{3, 3}, 0.0}).straight(4).arc(3, pi / 2)}) {  // stays inside
    const auto fp = vehicle::make_footprint({}, {});
    const auto a = make_checker()->check(p, fp, l), b = make_polygon_checker()->check(p, fp, l);
    EXPECT_EQ(a.min_clearance_m, b.min_clearance_m);
    EXPECT_EQ(a.edge, b.edge);
    EXPECT_EQ(a.s_m, b.s_m);
    EXPECT_NEAR(a.min_clearance_m, make_box2d_checker(0.01)->check(p, fp, l).min_clearance_m, 1e-3);
  }
}

TEST(Clearance, TheContinuousSweepFindsACrossingBetweenSamples) {
  // The Ω turn's apex, r + √(4r² − (r + x/2)²) beyond the pass end (docs/formulas.md §2.4), lies inside its
  // big arc. With samples 100 m apart only the segments' ends are checked; a bund 0.1 m short of
  // the apex is crossed between them. Box2D's time of impact must see it, the sampler cannot.
  const double r = 2.65, x = 0.7;
  const double apex = r + std::sqrt(4 * r * r - std::pow(r + x / 2, 2));
  const auto omega = *turn::local_turn_path(turn::TurnType::omega, r, x);
  const double l = apex - 0.1;
  const Boundary field{{-50, -50}, {l, -50}, {l, 57}, {-50, 57}};
  const auto sampled = brute_force_clearance(omega, vehicle::point_footprint(), field, 100.0);
  EXPECT_FALSE(sampled.crosses);
  const auto swept = make_box2d_checker(100.0)->check(omega, vehicle::point_footprint(), field);
  EXPECT_TRUE(swept.crosses);
  EXPECT_GE(swept.swept_contacts, 1);
  EXPECT_NEAR(swept.min_clearance_m, -0.1, 0.01);  // re-sampled 32 times finer: 0.44 m apart on a 14 m arc
  EXPECT_EQ(swept.edge, 1u);                         // the edge from field[1] to field[2]: the bund x = l
  // The same with the whole footprint on a turn with reverse arcs (fishtail), the bund put 5 cm
  // inside the furthest reach that a 1 mm sampling finds.
  const auto fp = vehicle::make_footprint({}, {});
  const auto fish = *turn::local_turn_path(turn::TurnType::fishtail, r, x);
  const double l2 = l - brute_force_clearance(fish, fp, field, 0.001).min_clearance_m - 0.05;
  const Boundary tight{{-50, -50}, {l2, -50}, {l2, 57}, {-50, 57}};
  ASSERT_FALSE(brute_force_clearance(fish, fp, tight, 100.0).crosses);
  const auto coarse = make_box2d_checker(100.0)->check(fish, fp, tight);
  EXPECT_TRUE(coarse.crosses);
  EXPECT_NEAR(coarse.min_clearance_m, -0.05, 0.02);
}

TEST(Clearance, AnExcursionBetweenTwoSamplesOnTheBundIsFound) {
  // Hand, independent of the sampler: a point drives 1 m to the bund x = 1, then a left half
  // circle of r = 0.2 out to x = 1.2 and back onto the bund at (1, 0.4). Both samples of the arc
  // (its ends) lie on the bund; the true clearance is −0.2 m at (1.2, 0.2).
  path::Path p(path::Pose{{0, 0}, 0.0});
  p.straight(1.0).arc(0.2, pi);
  const Boundary field{{-10, -10}, {1, -10}, {1, 10}, {-10, 10}};
  for (double step : {1.0, 10.0}) {
    const auto c = make_box2d_checker(step)->check(p, vehicle::point_footprint(), field);
    EXPECT_TRUE(c.crosses) << step;
    EXPECT_NEAR(c.min_clearance_m, -0.2, 1e-6) << step;
    EXPECT_NEAR(c.worst.p.x(), 1.2, 1e-6) << step;
    EXPECT_NEAR(c.worst.p.y(), 0.2, 1e-3) << step;
  }
}

TEST(Headland, APointFootprintOnAUTurnNeedsExactlyR) {
  const auto box2d = make_box2d_checker(0.005);
  for (double r : {2.65, 4.0}) {
    const auto l = min_headland_m(*box2d, turn::TurnType::u, r, 2.5 * r, vehicle::point_footprint(), 0.0, 1e-4);
    ASSERT_TRUE(l);
    EXPECT_NEAR(*l, r, 2e-4) << r;  // the sampled apex lies within the step of the true one
  }
  // Ω reaches r + √(4r² − (r + x/2)²) (docs/formulas.md §2.4).
  const double r = 2.65, x = 0.7;
  const auto l = min_headland_m(*box2d, turn::TurnType::omega, r, x, vehicle::point_footprint(), 0.0, 1e-4);
  ASSERT_TRUE(l);
  EXPECT_NEAR(*l, r + std::sqrt(4 * r * r - std::pow(r + x / 2, 2)), 2e-4);
  EXPECT_FALSE(min_headland_m(*box2d, turn::TurnType::u, r, 1.0, vehicle::point_footprint()));  // outside U's domain
}

// Fields that are not convex: an L of 20 m with its inner (reflex) corner at (10, 10).
const Boundary kL{{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}};

TEST(NonConvexClearance, ABoundaryKnowsItsReflexCornerAndItsInside) {
  EXPECT_FALSE(kL.convex());
  EXPECT_TRUE(kL.reflex(3));
  EXPECT_FALSE(kL.reflex(0));
  EXPECT_TRUE(kL.contains({5, 15}));
  EXPECT_FALSE(kL.contains({15, 15}));  // the missing square
  EXPECT_DOUBLE_EQ(kL.area_m2(), 300.0);  // hand: 20 × 20 − 10 × 10
  // Given clockwise it is turned, keeping each edge's name with its edge.
  const Boundary cw({{0, 0}, {0, 10}, {10, 10}, {10, 0}}, {"west", "north", "east", "south"});
  EXPECT_DOUBLE_EQ(cw.area_m2(), 100.0);
  EXPECT_EQ(cw.edge_name(0), "south");  // from (0, 0) to (10, 0)
  EXPECT_EQ(cw[1], Eigen::Vector2d(10, 0));
}

TEST(NonConvexClearance, FarFromTheInnerCornerItIsTheConvexFieldsClearance) {
  // The same east edge and the same footprint: the L's answer equals the square's, by Box2D and
  // by the oracle, on poses along a turn near the east bund.
  const Boundary square{{0, 0}, {20, 0}, {20, 10}, {0, 10}};
  const auto box2d = make_box2d_checker(0.05);
  const auto turn = *turn::turn_path(turn::TurnType::u, 2.0, {{16, 3}, 0.0}, {{16, 7}, pi});
  const auto a = box2d->check(turn, unit_square(), square);
  const auto b = box2d->check(turn, unit_square(), kL);
  EXPECT_NEAR(a.min_clearance_m, b.min_clearance_m, 1e-6);
  EXPECT_EQ(a.crosses, b.crosses);
  EXPECT_NEAR(brute_force_clearance(turn, unit_square(), square, 0.01).min_clearance_m,
              brute_force_clearance(turn, unit_square(), kL, 0.01).min_clearance_m, 1e-9);
}

TEST(NonConvexClearance, AnInnerCornerInsideTheFootprintCrossesWithNoVertexOutside) {
  // Hand: a 2√2 m square turned 45° at (9.5, 9.5) has its vertices at (11.5, 9.5), (9.5, 11.5),
  // (7.5, 9.5) and (9.5, 7.5), all inside the L; the corner (10, 10) lies inside it, 1/√2 from
  // its side x + y = 21.
  const vehicle::Footprint sq{{{{-std::sqrt(2.0), -std::sqrt(2.0)}, {std::sqrt(2.0), -std::sqrt(2.0)},
                                {std::sqrt(2.0), std::sqrt(2.0)}, {-std::sqrt(2.0), std::sqrt(2.0)}}}};
  const path::Path at(path::Pose{{9.5, 9.5}, pi / 4});
  const auto c = brute_force_clearance(at, sq, kL);
  EXPECT_TRUE(c.crosses);
  EXPECT_NEAR(c.min_clearance_m, -1 / std::sqrt(2.0), 1e-9);
  EXPECT_TRUE(make_box2d_checker()->check(at, sq, kL).crosses);
  // Moved 2 m away along the diagonal it clears the corner by its distance to the nearest side.
  const path::Path away(path::Pose{{7.5, 7.5}, pi / 4});
  const auto d = brute_force_clearance(away, sq, kL);
  EXPECT_FALSE(d.crosses);
  EXPECT_NEAR(d.min_clearance_m, (20 - 17) / std::sqrt(2.0) - 0.0, 1e-9);  // x + y = 17 to the corner
}

TEST(NonConvexClearance, AStraightThroughTheMissingSquareIsCaughtBetweenSamples) {
  // A point driven from (7, 15) to (15, 7) in one step, both ends inside the L, cuts through the
  // missing square along x + y = 22. Hand: its deepest point is (11, 11), 1 m beyond both inner
  // edges. Only the bound between samples (20 m apart here) can find it.
  const path::Path p = path::Path({{7, 15}, -pi / 4}).straight(8 * std::sqrt(2.0));
  const auto c = make_box2d_checker(20.0)->check(p, vehicle::point_footprint(), kL);
  EXPECT_TRUE(c.crosses);
  EXPECT_NEAR(c.min_clearance_m, -1.0, 1e-3);
  EXPECT_NEAR(c.worst.p.x(), 11.0, 1e-2);
}

}  // namespace
}  // namespace tillsim::check

namespace tillsim::check {
namespace {

TEST(FootprintGap, IsTheDistanceApartOrMinusTheOverlap) {
  // Two 1 m squares (by hand): 1 m apart side by side; overlapping by 0.25 m; and one turned 90°
  // about its reference point, which leaves it where it was.
  vehicle::Footprint square;
  square.parts = {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  EXPECT_NEAR(footprint_gap(square, {{0, 0}, 0}, square, {{2, 0}, 0}), 1.0, 1e-12);
  EXPECT_NEAR(footprint_gap(square, {{0, 0}, 0}, square, {{0.75, 0}, 0}), -0.25, 1e-12);
  EXPECT_NEAR(footprint_gap(square, {{0, 0}, 0}, square, {{3, 1}, std::numbers::pi / 2}), 1.0, 1e-12);
}

}  // namespace
}  // namespace tillsim::check
