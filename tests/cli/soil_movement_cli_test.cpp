// `tillsim soil-movement` end to end on the thesis' shipped EC tables (scenarios/soil/movement_*.csv):
// exit codes, the JSON shape, the reproduced numbers and the errors of a bad file.
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"

namespace {

using namespace tillsim_test;

double at(const nlohmann::json& R, int i, int j) { return R.at(static_cast<std::size_t>(i)).at(static_cast<std::size_t>(j)).get<double>(); }

TEST(SoilMovementCli, UpCutReproducesTable427AndItsMean) {
  const auto r = tillsim("soil-movement " + scenario_path("soil/movement_upcut.csv") + " --mean --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["ec_sum_correction"], true);
  ASSERT_EQ(j["cases"].size(), 3u);
  // Table 4-2-7, b2 (per cent): rows = pre-tillage layers.
  const double b2[3][3] = {{38.6, 37.3, 24.1}, {34.6, 31.3, 34.1}, {23.9, 33.8, 42.3}};
  const auto& c = j["cases"][0];
  EXPECT_EQ(c["case"], "b2");
  EXPECT_EQ(c["R_method"], "linear");
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(at(c["R"], i, k), b2[i][k], 0.1) << i << k;
  // Table 4-2-9, b2: EC-sum deviations X −4.0, Y 8.4, Z −14.5 %.
  EXPECT_NEAR(c["plots"][0]["ec_sum_deviation_pct"].get<double>(), -4.0, 0.05);
  EXPECT_NEAR(c["plots"][2]["ec_sum_deviation_pct"].get<double>(), -14.5, 0.05);
  // Table 4-2-7 mean and spec §5.3's column sums 105.0 / 99.9 / 95.1 % (±0.3: sums of three ±0.1 values).
  const double mean[3][3] = {{40.9, 36.8, 22.3}, {35.3, 33.4, 31.3}, {28.8, 29.7, 41.5}};
  const auto& m = j["mean"];
  ASSERT_TRUE(m.is_object());
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(at(m["R"], i, k), mean[i][k], 0.1) << i << k;
  EXPECT_NEAR(m["column_sums_pct"][0].get<double>(), 105.0, 0.3);
  EXPECT_NEAR(m["column_sums_pct"][1].get<double>(), 99.9, 0.3);
  EXPECT_NEAR(m["column_sums_pct"][2].get<double>(), 95.1, 0.3);
  for (const auto& s : m["row_sums_pct"]) EXPECT_NEAR(s.get<double>(), 100.0, 1e-9);
  // Plot X has E12 = E13 (Table 4-2-6): the failed condition is reported, not an error.
  EXPECT_EQ(c["plots"][0]["bounds"]["conditions_failed"].size(), 1u);
}

TEST(SoilMovementCli, PitchSeriesGivesTheUpperRowOfFig433) {
  const auto r = tillsim("soil-movement " + scenario_path("soil/movement_pitch_series.csv") + " --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["cases"].size(), 5u);
  EXPECT_TRUE(j["mean"].is_null());
  for (const auto& c : j["cases"]) {
    EXPECT_EQ(c["R_method"], "inequality_midpoints");
    EXPECT_TRUE(c["R"][1].is_null());
    EXPECT_TRUE(c["column_sums_pct"].is_null());
  }
  // The text names the rows a one-plot case cannot estimate (the pitch series' KCl is in the upper layer).
  const auto t = tillsim("soil-movement " + scenario_path("soil/movement_pitch_series.csv"));
  ASSERT_EQ(t.rc, 0) << t.err;
  EXPECT_NE(t.out.find("rows not estimated: middle, lower"), std::string::npos) << t.out;
  // The thesis' text on Fig. 4-3-3 (±0.5 %, erratum M4): B → upper 33.0, E → upper 55.5, A → lower 31.0, E → lower 16.2.
  EXPECT_NEAR(at(j["cases"][1]["R"], 0, 0), 33.0, 0.5);
  EXPECT_NEAR(at(j["cases"][4]["R"], 0, 0), 55.5, 0.5);
  EXPECT_NEAR(at(j["cases"][0]["R"], 0, 2), 31.0, 0.5);
  EXPECT_NEAR(at(j["cases"][4]["R"], 0, 2), 16.2, 0.5);
}

TEST(SoilMovementCli, TextOutputIsReadableAndDeterministic) {
  const std::string args = "soil-movement " + scenario_path("soil/movement_upcut.csv") + " --mean";
  const auto a = tillsim(args), b = tillsim(args);
  ASSERT_EQ(a.rc, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out.find("R by the linear method (23)"), std::string::npos);
  EXPECT_NE(a.out.find("column sum"), std::string::npos);
  EXPECT_NE(a.out.find("mean over the 3 cases"), std::string::npos);
  EXPECT_NE(a.out.find("EC-sum deviation -4.0 %"), std::string::npos);
  // Without the correction the rows of R do not sum to 100.
  const auto raw = tillsim("soil-movement " + scenario_path("soil/movement_upcut.csv") + " --no-ec-sum-correction --json");
  ASSERT_EQ(raw.rc, 0) << raw.err;
  EXPECT_LT(nlohmann::json::parse(raw.out)["cases"][0]["row_sums_pct"][0].get<double>(), 97.0);
}

TEST(SoilMovementCli, BadFilesExitThreeWithEveryPosition) {
  const auto path = scratch() / "bad_movement.csv";
  {
    std::ofstream f(path);
    f << "case,plot,kcl_layer,stage,upper_uS_cm,middle_uS_cm,lower_uS_cm\n"
         "p,X,upper,pre,1000,100,nan\n"
         "p,X,side,post,1,2,3\n";
  }
  const auto r = tillsim("soil-movement " + path.string());
  EXPECT_EQ(r.rc, 3);
  EXPECT_NE(r.err.find(path.string() + ":2:24: lower_uS_cm"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(path.string() + ":3:5: kcl_layer"), std::string::npos) << r.err;
  EXPECT_EQ(tillsim("soil-movement /nonexistent/movement.csv").rc, 3);
  EXPECT_EQ(tillsim("soil-movement").rc, 2);  // FILE is required
  EXPECT_EQ(tillsim("soil-movement x.csv --bogus").rc, 2);
}

TEST(SoilMovementCli, SingularPreTillageEcIsAnInputError) {
  // Three plots with the same pre-tillage EC in every layer: E is singular, (23) has no solution.
  const auto path = scratch() / "singular_movement.csv";
  {
    std::ofstream f(path);
    f << "case,plot,kcl_layer,stage,upper_uS_cm,middle_uS_cm,lower_uS_cm\n";
    for (const char* p : {"X,upper", "Y,middle", "Z,lower"})
      f << "s," << p << ",pre,100,100,100\n"
        << "s," << p << ",post,100,100,100\n";
  }
  const auto r = tillsim("soil-movement " + path.string());
  EXPECT_EQ(r.rc, 3);
  EXPECT_NE(r.err.find(path.string() + ":2:1: case 's': linear method (23)"), std::string::npos) << r.err;
}

}  // namespace
