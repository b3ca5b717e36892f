// The checks made on every plan after it is built, whatever the planner: a plan that leaves more
// of a field of another shape unplowed than rounding can is incomplete, with its reason, so `best`
// passes it over and the summary says why; and no plan's operation lies absurdly far from the
// field (an internal error, never a total).
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tillsim/plan/method.hpp"
#include "tillsim/plan/plan.hpp"
#include "tillsim/report/report.hpp"
#include "tillsim/run/run.hpp"
#include "tillsim/scenario/load.hpp"
#include "tillsim/timing/time_model.hpp"

namespace tillsim {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// A circle of radius r digitised with n vertices, in the paper's scenario, the clearance off
/// (what is measured here is the plan's coverage).
std::string circle_scenario(int n, double r) {
  std::string b;
  for (int k = 0; k < n; ++k)
    b += fmt::format("{}[{:.9f}, {:.9f}]", k ? ", " : "", r + r * std::cos(2 * kPi * k / n), r + r * std::sin(2 * kPi * k / n));
  return "schema_version: 1\nfield: {headland_m: 7, boundary_m: [" + b +
         "]}\ntractor: {min_turn_radius_m: 2.65}\nimplement: {kind: moldboard_plow, width_m: 0.7, speed_m_s: 1.0}\n"
         "plan: {peripheral: best}\nclearance: {mode: off}\n";
}

TEST(PolygonPlanGuard, WhatPlacingTheMachineLeavesIsNotAGapWhatNoStripReachesBeyondOnePercentIs) {
  // The same 100 m circle digitised with 1000 vertices (edges of 0.31 m). The paper's tractor
  // reaches more than half the 0.7 m plow beside it, so a lap with the bund on its right keeps
  // the machine's room from it (as on a rectangle): that strip is unplowed by the placing rule,
  // named, and no gap of the plan. Every plan whose strips leave no more than 1 % of the field
  // uncovered beyond it is complete; one that does is incomplete and says so.
  const auto s = scenario::load_string(circle_scenario(1000, 50), "circle.yaml");
  const auto r = run::simulate(s);
  for (const auto& m : r.methods) {
    SCOPED_TRACE(std::string(m.plan.method_name()));
    const double gap = m.plan.coverage_gap_m2 / m.area.field_m2;
    EXPECT_LE(m.plan.coverage_gap_m2, m.area.unplowed_m2 + 1e-6);
    if (gap > 0.01) EXPECT_NE(m.plan.incomplete.find("where no strip reaches"), std::string::npos) << m.plan.incomplete;
    else EXPECT_TRUE(m.plan.incomplete.empty()) << m.plan.incomplete;
  }
  // The ring methods' plans: complete, their unplowed the strip the moved-in laps leave, named.
  const auto& chosen = r.result();
  EXPECT_TRUE(chosen.plan.incomplete.empty()) << chosen.plan.method_name();
  EXPECT_LE(chosen.plan.coverage_gap_m2, 0.01 * chosen.area.field_m2);
  const std::string text = report::summary_text(s, r, "circle");
  EXPECT_NE(text.find("passes beside a bund are moved in"), std::string::npos) << text;
}

TEST(PolygonPlanGuard, APlansOperationFarOutsideTheFieldIsAnInternalErrorNotATotal) {
  // The paper's field: its plan lies within the reach of its bunds (build_plan checked it).
  scenario::Scenario s;
  const auto in = run::plan_input(s);
  const auto model = timing::make_time_model(s.time_model, s.tractor, s.implement);
  auto out = plan::build_plan(in, *plan::find_method("semi_continuous"), *model);
  ASSERT_TRUE(out.ok());
  EXPECT_NO_THROW(plan::check_plan_extent(in, *out.plan));
  // A corner at x = 5.3·10⁹ m, as a planner once put one round a 0.2 µm slit: refused as a bug.
  out.plan->ops[10].end = {5.3e9, 100};
  try {
    plan::check_plan_extent(in, *out.plan);
    FAIL() << "accepted";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("internal error: the semi_continuous plan puts operation #10"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("at (5.3e+09, 100)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tillsim
