// A rotary tiller end to end: scenarios/paper/rotary.yaml through `tillsim run`.
// Expected values: the reference values of the book's standard case (docs/validation.md §8: θ7
// 9.70814°, ridge 0.95175 cm², bite 95.0482 cm² at h = 12 cm) and hand calculations noted at each check.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"

namespace {

using namespace tillsim_test;

TEST(CliRotaryRun, ThePapersFieldTilledWithTheBooksStandardCase) {
  const fs::path dir = scratch() / "rotary_run";
  fs::remove_all(dir);
  const auto r = tillsim("run " + scenario_path("paper/rotary.yaml") + " --out " + dir.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("checks: 6 of 6 pass"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("rotor lifted for every manoeuvre"), std::string::npos);

  const auto j = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_EQ(j["method"], "semi_continuous");
  for (const char* m : {"mixed", "back", "continuous"})
    EXPECT_NE(j["skipped"][m].get<std::string>().find("reverse-plowing runs"), std::string::npos) << m;
  EXPECT_EQ(j["scenario"]["time_model"]["kind"], "kinematic");  // a rotary's default
  const auto& t = j["rotary_tiller"];
  EXPECT_DOUBLE_EQ(t["rotor_rpm"].get<double>(), 375.0);
  EXPECT_NEAR(t["speed_m_s"].get<double>(), 0.5, 1e-12);  // 0.08 m · 375 / 60
  EXPECT_NEAR(t["theta7_deg"].get<double>(), 9.70814, 5e-6);
  EXPECT_NEAR(t["ridge_area_m2"].get<double>() * 1e4, 0.95175, 5e-6);
  EXPECT_NEAR(t["bite_area_m2"].get<double>() * 1e4, 95.0482, 5e-5);
  // v_r − v = 0.25 · 375π/30 − 0.5 = 9.31748 m/s at the bottom of the path, (2.11) at y = 0.
  EXPECT_NEAR(t["tip_speed_bottom_m_s"].get<double>(), 0.25 * 375 * M_PI / 30 - 0.5, 1e-9);
  // The field loosened once, but for the strips beside the bunds that placing the machine leaves:
  // (10 000 m² − unplowed) · 0.12 m · (1 − 0.95175 / (8 · 12)).
  const double unplowed_m2 = j["area"]["unplowed_m2"].get<double>();
  EXPECT_GT(unplowed_m2, 0.0);
  EXPECT_NEAR(t["loosened_soil_m3"].get<double>(), (1e4 - unplowed_m2) * 0.12 * (1 - 0.95175 / 96), 0.01);
  for (const auto& c : t["checks"]) EXPECT_TRUE(c["passed"].get<bool>()) << c["code"];
  EXPECT_EQ(t["checks"].size(), 6u);

  // The soil outcomes: seed 002's defaults, flagged.
  const auto& o = t["soil_outcomes"];
  EXPECT_TRUE(o["empirical_default"].get<bool>());
  EXPECT_EQ(o["rotor_type"], "down_cut");
  EXPECT_EQ(o["soil"], "alluvial_paddy");
  // 80 mm is beyond the down-cut pitch series (20.8-72.8 mm): clamped to 72.8 mm, whose upper row
  // is (55.9, 27.6, 16.5) % (docs/validation.md §10, recomputed from the printed means); rows 2 and 3
  // completed, and flagged.
  EXPECT_TRUE(o["transfer"]["pitch_clamped"].get<bool>());
  EXPECT_DOUBLE_EQ(o["transfer"]["pitch_used_mm"].get<double>(), 72.8);
  const std::vector<double> upper{55.9, 27.6, 16.5};
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(o["transfer"]["R_pct"][0][j].get<double>(), upper[j], 0.1) << j;
  for (int i = 0; i < 3; ++i) {
    double row = 0;
    for (int j = 0; j < 3; ++j) row += o["transfer"]["R_pct"][i][j].get<double>();
    EXPECT_NEAR(row, 100.0, 1e-9) << i;
  }
  EXPECT_EQ(o["transfer"]["rows_completed"], nlohmann::json::parse("[false, true, true]"));
  // The movement data are the upland Andosol's, so a paddy is flagged.
  EXPECT_TRUE(std::any_of(o["transfer"]["flags"].begin(), o["transfer"]["flags"].end(),
                          [](const auto& f) { return f.template get<std::string>().rfind("soil_not_in_data", 0) == 0; }));
  // The clipped last inner strip is worked twice: 0.8 m × (200 − 2·7) m = 148.8 m², R applied
  // twice; and each ring pass moved in from a bund overlaps its neighbour by what it leaves.
  EXPECT_NEAR(o["worked_twice"]["area_m2"].get<double>(), 148.8 + unplowed_m2, 1e-6);
  EXPECT_TRUE(o["worked_twice"]["extrapolated"].get<bool>());
  // Clods: the paddy row nearest 80 mm is Table 3-3-9's base (46-50 mm): a 0.0237, b 0.0861, so
  // the mean is (Γ(1.5) − 0.0861)/0.0237 = 33.76 mm; an up-cut row for a down-cut rotor, flagged.
  ASSERT_EQ(o["clods"].size(), 3u);
  for (const auto& c : o["clods"]) {
    EXPECT_EQ(c["row"], "uc_alluvial_p46_50");
    EXPECT_NEAR(c["mean_mm"].get<double>(), (0.886227 - 0.0861) / 0.0237, 0.01);
    EXPECT_NE(std::find(c["flags"].begin(), c["flags"].end(), "rotor_not_in_data"), c["flags"].end());
  }
  EXPECT_NE(r.out.find("soil outcomes (seed 002, EMPIRICAL DEFAULTS, not a model)"), std::string::npos);

  // Every working pass runs at the tilling speed: an inner pass's tiller is lowered with its rear on
  // the headland's edge and lifted with its front on the other, so the tractor drives the length
  // less the tiller's 1.0 m: duration = (length − 1.0) / 0.5 m/s; a ring pass no more than that.
  std::istringstream events(slurp(dir / "events.csv"));
  std::string line;
  std::getline(events, line);
  int passes = 0;
  double work_s = 0.0;
  while (std::getline(events, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (f[2] != "work") continue;  // seq, agent, kind, part, start_s, end_s, duration_s, weight, length_m
    ++passes;
    work_s += std::stod(f[6]);
    if (f[3] == "inner") EXPECT_NEAR(std::stod(f[6]), (std::stod(f[8]) - 1.0) / 0.5, 1e-6) << line;
    else EXPECT_LE(std::stod(f[6]), (std::stod(f[8]) - 1.0) / 0.5 + 1e-6) << line;
  }
  // 23 inner passes across 50 − 2·7 = 36 m at 1.6 m (⌈22.5⌉) and 5 laps of 4 sides in the 7 m ring (⌈4.375⌉).
  EXPECT_EQ(passes, 23 + 20);
  EXPECT_NEAR(j["breakdown_s"]["work"].get<double>(), work_s, 1e-6);
}

TEST(CliRotaryRun, AnUpCutRotorOnTheUplandUsesTable427AndSaysWhatEachLayerIsMadeOf) {
  const auto r = tillsim("run " + scenario_path("paper/rotary.yaml") +
                         " --set implement.rotor_type=up_cut --set field.soil=diluvial_upland --summary-json -");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto o = nlohmann::json::parse(r.out)["rotary_tiller"]["soil_outcomes"];
  // Table 4-2-7's mean as printed: pre-upper row 40.9 / 36.8 / 22.3 % and pre-lower to upper 28.8 %.
  const auto& R = o["transfer"]["R_pct"];
  EXPECT_NEAR(R[0][0].get<double>(), 40.9, 0.1);
  EXPECT_NEAR(R[0][1].get<double>(), 36.8, 0.1);
  EXPECT_NEAR(R[0][2].get<double>(), 22.3, 0.1);
  EXPECT_NEAR(R[2][0].get<double>(), 28.8, 0.1);
  // The upper layer after the pass: R's first column over its sum (105.0 %, erratum M2), e.g.
  // 40.9 / 1.05 = 38.95 % of it was upper soil and 28.8 / 1.05 = 27.43 % lower soil.
  double col = 0;
  for (int i = 0; i < 3; ++i) col += R[i][0].get<double>();
  EXPECT_NEAR(col, 105.0, 0.1);
  const auto& made = o["after_one_pass"]["made_of_pct"][0];
  EXPECT_NEAR(made[0].get<double>(), 100 * R[0][0].get<double>() / col, 1e-9);
  EXPECT_NEAR(made[2].get<double>(), 100 * R[2][0].get<double>() / col, 1e-9);
  EXPECT_NEAR(made[0].get<double>() + made[1].get<double>() + made[2].get<double>(), 100.0, 1e-9);
  // The upland's Andosol is the soil the movement data come from: no soil_not_in_data flag.
  for (const auto& f : o["transfer"]["flags"]) EXPECT_EQ(f.get<std::string>().rfind("soil_not_in_data", 0), std::string::npos);
  // Upland clods: Table 3-3-10's m = 1 examples, finer than the paddy's (mean 8.9 mm).
  EXPECT_NEAR(o["clods"][0]["mean_mm"].get<double>(), 8.9, 0.05);
}

TEST(CliRotaryRun, AnInfeasibleOverrideExitsTwoNamingTheCheck) {
  const auto r = tillsim("run " + scenario_path("paper/rotary.yaml") + " --set implement.depth_m=0.24");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("--set implement.depth_m=0.24: the rotary setting"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("fails the check depth_above_rolling_line"), std::string::npos) << r.err;
  const auto m = tillsim("run " + scenario_path("paper/rotary.yaml") + " --set plan.peripheral=mixed");
  EXPECT_EQ(m.rc, 2);
  EXPECT_NE(m.err.find("--set plan.peripheral=mixed: the mixed method works the headland corners with reverse-plowing runs"),
            std::string::npos)
      << m.err;
}

}  // namespace
