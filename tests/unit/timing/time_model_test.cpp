// The time models and the calibration. Expected values: an independent least-squares refit of the
// appendix tables (docs/validation.md §4), the paper's regressions (docs/formulas.md §2.1, §5), the
// path lengths of docs/formulas.md §2.4, hand calculation.
#include <cmath>
#include <map>
#include <numbers>

#include <gtest/gtest.h>

#include "tillsim/core/diagnostic.hpp"
#include "tillsim/path/path.hpp"
#include "tillsim/plan/method.hpp"
#include "tillsim/plan/plan.hpp"
#include "tillsim/run/run.hpp"
#include "tillsim/timing/calibrate.hpp"
#include "tillsim/timing/time_model.hpp"
#include "tillsim/turn/turn_path.hpp"

namespace tillsim::timing {
namespace {

/// The kinematic model's section (every coefficient at its default).
TimeModelDef kinematic_def() {
  TimeModelDef d;
  d.kind = "kinematic";
  return d;
}

/// The plan of the named built-in method (the test fails when there is none).
plan::Plan build_method(const plan::PlanInput& in, std::string_view method, const TimeModel& model) {
  auto o = plan::build_plan(in, *plan::find_method(method), model);
  EXPECT_TRUE(o.ok()) << o.why.reason;
  return o.ok() ? std::move(*o.plan) : plan::Plan{};
}

constexpr double pi = std::numbers::pi;

std::map<std::string, std::vector<Measurement>> appendix() {
  std::map<std::string, std::vector<Measurement>> by;
  for (const auto& m : parse_measurements(builtin_appendix_csv(), "appendix")) by[m.series].push_back(m);
  return by;
}

TEST(Calibrate, StraightLineFitsReproduceTheIndependentRefit) {
  struct Row {
    const char* series;
    int n;
    double a, se_a, c, se_c, r2;
  };
  // docs/validation.md §4: OLS y = a·x + c on the appendix tables, fitted independently of tillsim.
  const Row rows[] = {{"figure8", 13, 0.7805, 0.0042, 11.958, 0.021, 0.9997}, {"omega", 7, -0.6122, 0.0129, 12.986, 0.040, 0.9978},
                      {"v", 6, 0.3179, 0.0080, 15.968, 0.030, 0.9975},         {"u", 10, 1.0758, 0.0041, 4.156, 0.040, 0.9999},
                      {"reverse_run", 7, 1.7940, 0.0154, 5.023, 0.049, 0.9996}, {"corner", 12, 0.8055, 0.0063, 7.939, 0.034, 0.9994},
                      {"arc_speed", 6, 0.0571, 0.0034, 0.590, 0.018, 0.986}};
  auto by = appendix();
  for (const auto& r : rows) {
    const Fit f = fit_line(by[r.series]);
    EXPECT_EQ(f.n, r.n) << r.series;
    EXPECT_NEAR(f.value[0], r.a, 5e-5) << r.series;
    EXPECT_NEAR(f.se[0], r.se_a, 5e-5) << r.series;
    EXPECT_NEAR(f.value[1], r.c, 5e-4) << r.series;
    EXPECT_NEAR(f.se[1], r.se_c, 5e-4) << r.series;
    EXPECT_NEAR(f.r2, r.r2, r.series == std::string("arc_speed") ? 5e-4 : 5e-5) << r.series;
  }
}

TEST(Calibrate, JointFitRecoversKnownParametersFromSyntheticTimes) {
  // Times made by the kinematic model itself at the appendix intervals must give back its parameters.
  vehicle::TractorDef truth;
  truth.travel_speed_m_s = 1.1, truth.turn_speed_m_s = 0.9, truth.reverse_speed_m_s = 0.7;
  truth.cusp_s = 2.5, truth.lift_lower_s = 1.8;
  const auto model = make_time_model(kinematic_def(), truth, {});
  std::vector<Measurement> synthetic;
  auto by = appendix();
  for (const auto& s : turn_series())
    for (const auto& m : by[s]) synthetic.push_back({s, m.x_m, *model->turn_s(turn_of_series(s), m.x_m)});
  const Fit f = fit_joint_kinematic(synthetic, truth.min_turn_radius_m);
  const auto got = tractor_from(f, {});
  EXPECT_NEAR(got.travel_speed_m_s, 1.1, 1e-9);
  EXPECT_NEAR(got.turn_speed_m_s, 0.9, 1e-9);
  EXPECT_NEAR(got.reverse_speed_m_s, 0.7, 1e-9);
  EXPECT_NEAR(got.cusp_s, 2.5, 1e-9);
  EXPECT_NEAR(got.lift_lower_s, 1.8, 1e-9);
  EXPECT_NEAR(f.r2, 1.0, 1e-12);
  // Per type: t = t0 + L/v recovers the U turn's 1/v where only its straight varies… not quite:
  // its arcs are at the turn speed, so the per-type fit of U gives v = travel speed exactly.
  const Fit u = fit_turn_kinematic(turn::TurnType::u, [&] {
    std::vector<Measurement> v;
    for (const auto& m : synthetic)
      if (m.series == "u") v.push_back(m);
    return v;
  }(), truth.min_turn_radius_m);
  EXPECT_NEAR(1.0 / u.value[1], 1.1, 1e-9);
}

TEST(Calibrate, DefaultsAreTheJointFitOfTheAppendix) {
  // vehicle.hpp documents its kinematic defaults as the rounded joint fit on Appendix 1 at r = 2.65.
  std::vector<Measurement> turns;
  auto by = appendix();
  for (const auto& s : turn_series())
    for (const auto& m : by[s]) turns.push_back(m);
  const auto fit = tractor_from(fit_joint_kinematic(turns, 2.65), {});
  const vehicle::TractorDef d;
  EXPECT_NEAR(d.travel_speed_m_s, fit.travel_speed_m_s, 0.005);
  EXPECT_NEAR(d.turn_speed_m_s, fit.turn_speed_m_s, 0.005);
  EXPECT_NEAR(d.reverse_speed_m_s, fit.reverse_speed_m_s, 0.005);
  EXPECT_NEAR(d.cusp_s, fit.cusp_s, 0.005);
  EXPECT_NEAR(d.lift_lower_s, fit.lift_lower_s, 0.005);
}

TEST(Calibrate, BadMeasurementFilesReportEveryRow) {
  try {
    (void)parse_measurements("series,x_m,y\nomega,1,2\nzeta,1,2\nu,-1,0\n", "m.csv");
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 3u);
    EXPECT_EQ(e.diagnostics()[0].str().rfind("m.csv:3:1: series: must be one of", 0), 0u);
    EXPECT_EQ(e.diagnostics()[1].str(), "m.csv:4:3: x_m: must be a number from 0 to 1000");
    EXPECT_EQ(e.diagnostics()[2].str(), "m.csv:4:6: y: must be a number > 0 and ≤ 10000");
  }
}

TEST(KinematicModel, PricesEveryTurnFromItsPath) {
  vehicle::TractorDef t;  // defaults
  const auto model = make_time_model(kinematic_def(), t, {});
  // Hand: a U turn at 5.6 m, r = 2.65: two quarter arcs (πr at the turn speed), a straight of
  // 5.6 − 5.3 = 0.3 m at the travel speed, lift and lower.
  EXPECT_NEAR(*model->turn_s(turn::TurnType::u, 5.6), pi * 2.65 / t.turn_speed_m_s + 0.3 / t.travel_speed_m_s + t.lift_lower_s,
              1e-9);
  // A fishtail at 0.7 m: arcs πr forward, 2r − x reverse, two cusps.
  EXPECT_NEAR(*model->turn_s(turn::TurnType::fishtail, 0.7),
              pi * 2.65 / t.turn_speed_m_s + (5.3 - 0.7) / t.reverse_speed_m_s + 2 * t.cusp_s + t.lift_lower_s, 1e-9);
  EXPECT_FALSE(model->turn_s(turn::TurnType::u, 1.0));  // outside the U domain
  EXPECT_TRUE(model->turn_s(turn::TurnType::rs_ccc, 1.0));  // every type is priced
}

TEST(KinematicModel, CountsTheChangesOfDirectionWhereOperationsMeet) {
  // Operations meet driving forward. A reverse run changes direction twice: into reverse at its
  // start and back; its reference point reverses and plows l less the implement's 1.5 m (the
  // implement is lowered with its rear on the bund and lifted with its front on the run's end). A
  // semi-continuous corner ends reversing to the bund, so the next pass starts with a change of
  // direction too (hand count).
  vehicle::TractorDef t;
  const auto model = make_time_model(kinematic_def(), t, {});
  plan::PlanInput in;
  in.field = field::rectangle(100, 35, 7);
  const auto mixed = build_method(in, "mixed", *model);
  for (const auto& op : mixed.ops)
    if (op.kind == route::OpKind::reverse) {
      EXPECT_NEAR(model->duration_s(op), 5.5 / t.reverse_speed_m_s + 5.5 / 1.0 + 2 * t.cusp_s + t.lift_lower_s, 1e-9);
      break;
    }
  const auto semi = build_method(in, "semi_continuous", *model);
  for (const auto& op : semi.ops)
    if (op.kind == route::OpKind::corner) {
      const auto b = path::breakdown(op.path);
      EXPECT_EQ(b.cusps, 1);  // forward → reverse inside the corner
      EXPECT_NEAR(model->duration_s(op),
                  b.forward_straight_m / t.travel_speed_m_s + b.forward_arc_m / t.turn_speed_m_s +
                      b.reverse_m() / t.reverse_speed_m_s + 2 * t.cusp_s + t.lift_lower_s,
                  1e-9);
      break;
    }
}

TEST(KinematicModel, RunsAPaperScenarioEndToEnd) {
  scenario::Scenario s;
  s.field = field::rectangle(100, 28, 7);
  s.time_model.kind = "kinematic";
  s.plan.turn_policy = "fastest";  // may now pick fishtail or rs_ccc, which the paper never timed
  const auto r = run::simulate(s).result();
  const auto model = make_time_model(s.time_model, s.tractor, s.implement);
  double sum = 0.0;
  for (std::size_t i = 0; i < r.plan.ops.size(); ++i) {
    EXPECT_NEAR(r.records[i].duration_s, model->duration_s(r.plan.ops[i]), 1e-12);
    sum += r.records[i].duration_s;
  }
  EXPECT_NEAR(r.total_s, sum, 1e-9);
  // Working passes take the reference point's working length / V1: 2800 m² / 0.7 m of work at 1 m/s
  // (ring and block), less the implement's 1.5 m per pass, which it covers standing (hand).
  EXPECT_NEAR(r.time_by_kind_s[static_cast<int>(route::OpKind::work)],
              4000.0 - 1.5 * r.count_by_kind[static_cast<int>(route::OpKind::work)], 1e-6);
  EXPECT_FALSE(r.closed_form->note.empty());  // the closed form assumes the paper's model
}

}  // namespace
}  // namespace tillsim::timing
