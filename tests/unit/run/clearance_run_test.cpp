// Clearance inside a run: every manoeuvre of a plan swept with the footprint against the bunds.
// Expected values: hand calculation from the footprint's dimensions, and the headland bisection
// (check::min_headland_m) as an independent path to the same number.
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

TEST(RunClearance, OmegaTurnsOverrunTheHeadlandByWhatTheBisectionSays) {
  // The 7 m headland against the smallest one in which an Ω turn at x fits (bisection in the
  // turn's own frame): the run must report 7 − min_headland_m(x) for every inner Ω turn.
  const auto s = paper("semi_continuous");
  const auto r = run::simulate(s).result();
  ASSERT_TRUE(r.clearance.checked);
  const auto checker = check::make_box2d_checker(0.01);
  const auto fp = vehicle::make_footprint(s.tractor, s.implement);
  int omegas = 0;
  std::map<double, std::optional<double>> need_by_interval;
  for (std::size_t i = 0; i < r.plan.ops.size(); ++i) {
    const auto& op = r.plan.ops[i];
    if (op.kind != OpKind::turn || op.turn_type != turn::TurnType::omega) continue;
    auto [it, fresh] = need_by_interval.try_emplace(op.paper.turn_interval_m);
    if (fresh) it->second = check::min_headland_m(*checker, turn::TurnType::omega, 2.65, op.paper.turn_interval_m, fp, 1e-4);
    const auto& need = it->second;
    ASSERT_TRUE(need);
    const auto& c = *r.clearance.by_op[i];
    EXPECT_NEAR(c.min_clearance_m, 7.0 - *need, 2e-3) << "op " << i << " x=" << op.paper.turn_interval_m;
    EXPECT_EQ(c.crosses, *need > 7.0);
    EXPECT_EQ(r.clearance.bunds[c.edge], op.start.y() > 100 ? "north" : "south");
    ++omegas;
  }
  EXPECT_GT(omegas, 10);
}

TEST(RunClearance, CornersThatReverseTheAxleToTheBundPutTheImplementBeyondIt) {
  // corner_distance: headland reverses the reference point (the rear axle) to the bund, so the
  // implement's tail, hitch_offset + length = 0.75 + 1.5 m behind the axle, is 2.25 m over (hand).
  const auto r = run::simulate(paper("semi_continuous")).result();
  int corners = 0;
  for (std::size_t i = 0; i < r.plan.ops.size(); ++i)
    if (r.plan.ops[i].kind == OpKind::corner) {
      EXPECT_NEAR(r.clearance.by_op[i]->min_clearance_m, -2.25, 1e-4) << i;
      ++corners;
    }
  EXPECT_EQ(corners, 39);  // 10 laps × 4 corners, less the first: the transfer from the inner block ends there
}

TEST(RunClearance, CountsAndTheWorstAgreeWithThePerOperationResults) {
  for (std::string m : {"mixed", "back", "semi_continuous", "continuous"}) {
    const auto r = run::simulate(paper(m)).result();
    const auto& c = r.clearance;
    std::size_t checked = 0, leaving = 0;
    for (std::size_t i = 0; i < r.plan.ops.size(); ++i) {
      EXPECT_EQ(c.by_op[i].has_value(), r.plan.ops[i].kind != OpKind::work) << i;
      if (!c.by_op[i]) continue;
      ++checked;
      leaving += c.by_op[i]->crosses;
      EXPECT_LE(c.worst().min_clearance_m, c.by_op[i]->min_clearance_m);
    }
    EXPECT_EQ(c.manoeuvres, checked) << m;
    EXPECT_EQ(c.leaving, leaving) << m;
    std::size_t by_bund = 0;
    for (auto n : c.leaving_by_bund) by_bund += n;
    EXPECT_EQ(by_bund, leaving);
  }
}

TEST(RunClearance, AWideHeadlandHoldsEveryTurnAndReverseRunsOverhangByTheRearOverhang) {
  // A near-point tractor (2 cm, rear overhang 1 cm, no implement body) with a 12 m headland: U and
  // Ω turns at r = 2.65 reach at most 7.02 m beyond the pass end (docs/formulas.md §2.4), so nothing crosses
  // the end bunds. The headland corners' reverse runs back the axle exactly to the side bund, so
  // each overhangs it by the rear overhang, 0.01 m (hand).
  auto s = paper("mixed");
  s.field.headland_m = 12.0;
  s.tractor.length_m = 0.02, s.tractor.width_m = 0.02, s.tractor.rear_overhang_m = 0.01;
  s.implement.length_m = 0.0;
  const auto r = run::simulate(s).result();
  EXPECT_EQ(r.clearance.leaving_by_bund[0], 0u);  // south
  EXPECT_EQ(r.clearance.leaving_by_bund[2], 0u);  // north
  int runs = 0;
  for (std::size_t i = 0; i < r.plan.ops.size(); ++i)
    if (r.plan.ops[i].kind == OpKind::reverse) {
      EXPECT_NEAR(r.clearance.by_op[i]->min_clearance_m, -0.01, 1e-6) << i;
      ++runs;
    }
  EXPECT_GT(runs, 0);
}

TEST(RunClearance, ModeOffChecksNothingAndErrorModeMakesBestPreferAPlanThatStaysInside) {
  auto s = paper("best");
  s.clearance.mode = check::ClearanceMode::off;
  for (const auto& m : run::simulate(s).methods) EXPECT_FALSE(m.clearance.checked);
  // A near-point tractor without rear overhang, a 12 m headland and W = 49 m (lands of 7 m, so no
  // Ω turn near a side bund): mixed and back stay inside; the semi-continuous transfer and the
  // continuous corner runs of l√2 leave it, and both of those are faster.
  s.field = {.length_m = 200, .width_m = 49, .headland_m = 12};
  s.tractor.length_m = 0.02, s.tractor.width_m = 0.02, s.tractor.rear_overhang_m = 0.0;
  s.implement.length_m = 0.0;
  s.clearance.mode = check::ClearanceMode::report;
  const auto fastest = run::simulate(s);
  EXPECT_EQ(fastest.result().plan.method_name(), "continuous");
  EXPECT_GT(fastest.result().clearance.leaving, 0u);
  s.clearance.mode = check::ClearanceMode::error;
  const auto inside = run::simulate(s);
  EXPECT_EQ(inside.result().plan.method_name(), "mixed");
  EXPECT_EQ(inside.result().clearance.leaving, 0u);
}

}  // namespace
}  // namespace tillsim
