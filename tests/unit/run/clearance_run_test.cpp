// Clearance inside a run: every operation of a plan swept with the footprint against the bunds.
// Expected values: hand calculation from the footprint's dimensions, and the headland bisection
// (check::min_headland_m) as an independent path to the same number.
#include <cmath>
#include <map>
#include <optional>

#include <gtest/gtest.h>

#include "tillsim/check/clearance.hpp"
#include "tillsim/run/run.hpp"

namespace tillsim {
namespace {

using route::OpKind;

scenario::Scenario paper(std::string m) {
  scenario::Scenario s;  // the paper's default field, 50 m × 200 m, headland 7 m
  s.plan.peripheral = m;
  return s;
}

TEST(RunClearance, ACutOffsetToTheLeftFitsAsItsMirrorImageDoes) {
  // The real machine with its cut 0.13 m left, swept along the mirrored plan, leaves the field
  // exactly where the machine with its cut right does along its own: the same count, the same
  // worst clearance (mirror images clear the mirrored bunds alike), the same times.
  for (const double headland_m : {7.0, 9.44}) {
    auto right = paper("best");
    right.field.headland_m = headland_m;
    auto left = right;
    left.implement.lateral_offset_m = -right.implement.lateral_offset_m;
    const auto a = run::simulate(right), b = run::simulate(left);
    ASSERT_EQ(a.methods.size(), b.methods.size());
    for (std::size_t i = 0; i < a.methods.size(); ++i) {
      const auto &x = a.methods[i], &y = b.methods[i];
      EXPECT_EQ(x.clearance.leaving, y.clearance.leaving) << x.plan.method_name() << " " << headland_m;
      EXPECT_NEAR(x.clearance.worst().min_clearance_m, y.clearance.worst().min_clearance_m, 1e-9) << x.plan.method_name();
      EXPECT_NEAR(x.total_s, y.total_s, 1e-6) << x.plan.method_name();
      EXPECT_NEAR(x.area.unplowed_m2, y.area.unplowed_m2, 1e-6) << x.plan.method_name();
    }
  }
}

TEST(RunClearance, OmegaTurnsOverrunTheHeadlandByWhatTheBisectionSays) {
  // The 7 m headland against the smallest one in which an Ω turn at the driven interval fits, the
  // turn starting where the implement lifts (0.75 m past the headland's edge; bisection in the
  // turn's own frame): the run must report 7 − min_headland_m for every inner Ω turn.
  const auto s = paper("semi_continuous");
  const auto r = run::simulate(s).result();
  ASSERT_TRUE(r.clearance.checked);
  const auto checker = check::make_box2d_checker(0.01);
  const auto fp = vehicle::make_footprint(s.tractor, s.implement);
  int omegas = 0;
  std::map<long, std::optional<double>> need_by_interval;
  for (std::size_t i = 0; i < r.plan.ops.size(); ++i) {
    const auto& op = r.plan.ops[i];
    if (op.kind != OpKind::turn || op.turn_type != turn::TurnType::omega) continue;
    const auto a = op.path.start();
    const Eigen::Vector2d left(-std::sin(a.heading_rad), std::cos(a.heading_rad));
    const double x = std::abs((op.path.end().p - a.p).dot(left));
    auto [it, fresh] = need_by_interval.try_emplace(std::lround(x * 1e6));
    if (fresh) it->second = check::min_headland_m(*checker, turn::TurnType::omega, 2.65, x, fp, 0.75, 1e-4);
    const auto& need = it->second;
    ASSERT_TRUE(need);
    const auto& c = *r.clearance.by_op[i];
    EXPECT_NEAR(c.min_clearance_m, 7.0 - *need, 2e-3) << "op " << i << " x=" << x;
    EXPECT_EQ(c.crosses, *need > 7.0 + 1e-3);
    EXPECT_EQ(r.clearance.bunds[c.edge], op.start.y() > 100 ? "north" : "south");
    ++omegas;
  }
  EXPECT_GT(omegas, 10);
}

TEST(RunClearance, CornersReverseTheImplementToTheMarginAndStayInside) {
  // A semi-continuous corner reverses until the implement's rear reaches the margin: its clearance
  // is exactly the margin (hand: the reverse ends there, and the outer laps are moved in so that
  // the quarter arc keeps it too).
  for (const double margin : {0.0, 0.3}) {
    auto s = paper("semi_continuous");
    s.field.headland_m = 15.0;
    s.clearance.margin_m = margin;
    const auto r = run::simulate(s).result();
    int corners = 0;
    for (std::size_t i = 0; i < r.plan.ops.size(); ++i)
      if (r.plan.ops[i].kind == OpKind::corner) {
        EXPECT_NEAR(r.clearance.by_op[i]->min_clearance_m, margin, 1e-4) << i;
        ++corners;
      }
    EXPECT_EQ(corners, 4 * 22 - 1);  // 22 laps × 4 corners, less the first: the transfer from the inner block ends there
    EXPECT_EQ(r.clearance.leaving, 0u) << margin;
  }
}

TEST(RunClearance, CountsAndTheWorstAgreeWithThePerOperationResults) {
  for (std::string m : {"mixed", "back", "semi_continuous", "continuous"}) {
    const auto r = run::simulate(paper(m)).result();
    const auto& c = r.clearance;
    std::size_t checked = 0, leaving = 0;
    for (std::size_t i = 0; i < r.plan.ops.size(); ++i) {
      EXPECT_TRUE(c.by_op[i].has_value()) << i;  // every operation, working passes included
      if (!c.by_op[i]) continue;
      ++checked;
      leaving += c.leaves(*c.by_op[i]);
      EXPECT_LE(c.worst().min_clearance_m, c.by_op[i]->min_clearance_m);
    }
    EXPECT_EQ(c.checked_ops, checked) << m;
    EXPECT_EQ(c.leaving, leaving) << m;
    std::size_t by_bund = 0;
    for (auto n : c.leaving_by_bund) by_bund += n;
    EXPECT_EQ(by_bund, leaving);
  }
}

TEST(RunClearance, ANearPointTractorReverseRunsStopWithTheImplementAtTheBund) {
  // A near-point tractor (2 cm, rear overhang 1 cm, no implement body, the cut centred) with a 12 m
  // headland: a headland corner's reverse run stops with the implement (a point 0.75 m behind the
  // axle) on the side bund, so the tractor's rear is 0.74 m from it; the run beside the south bund
  // has its cut's centre b/2 = 0.35 m from it, so the tractor's side is 0.34 m from it (hand).
  auto s = paper("mixed");
  s.field.headland_m = 12.0;
  s.tractor.length_m = 0.02, s.tractor.width_m = 0.02, s.tractor.rear_overhang_m = 0.01;
  s.implement.length_m = 0.0;
  s.implement.lateral_offset_m = 0.0;
  const auto r = run::simulate(s).result();
  int runs = 0;
  double least = 1e9;
  for (std::size_t i = 0; i < r.plan.ops.size(); ++i)
    if (r.plan.ops[i].kind == OpKind::reverse) {
      const double c = r.clearance.by_op[i]->min_clearance_m;
      EXPECT_GE(c, 0.34 - 1e-4) << i;
      least = std::min(least, c);
      if (r.plan.ops[i].start.y() > 1 && r.plan.ops[i].start.y() < 11) EXPECT_NEAR(c, 0.74, 1e-5) << i;
      ++runs;
    }
  EXPECT_NEAR(least, 0.34, 1e-4);  // Box2D measures in single precision
  EXPECT_GT(runs, 0);
}

TEST(RunClearance, ModeOffChecksNothingAndErrorModeMakesBestPreferTheFastestPlanThatFits) {
  auto s = paper("best");
  s.clearance.mode = check::ClearanceMode::off;
  for (const auto& m : run::simulate(s).methods) EXPECT_FALSE(m.clearance.checked);
  // At 9.30 m back, semi-continuous and continuous fit (each needs 9.26 m) and mixed does not (it
  // needs 9.44 m, for the turns of its headland strips): error mode picks the fastest that fits.
  s.field.headland_m = 9.30;
  s.clearance.mode = check::ClearanceMode::report;
  const auto all = run::simulate(s);
  std::optional<std::size_t> fastest_fitting;
  for (std::size_t i = 0; i < all.methods.size(); ++i) {
    const auto& m = all.methods[i];
    if (m.clearance.leaving == 0 && (!fastest_fitting || m.total_s < all.methods[*fastest_fitting].total_s)) fastest_fitting = i;
  }
  ASSERT_TRUE(fastest_fitting);
  s.clearance.mode = check::ClearanceMode::error;
  const auto inside = run::simulate(s);
  EXPECT_EQ(inside.result().plan.method_name(), all.methods[*fastest_fitting].plan.method_name());
  EXPECT_EQ(inside.result().clearance.leaving, 0u);
  EXPECT_GT(all.methods[0].clearance.leaving, 0u);  // mixed
}

}  // namespace
}  // namespace tillsim
