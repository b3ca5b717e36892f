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
  // Table 4-2-7's mean and its column sums by hand, 105.0 / 99.9 / 95.1 % (±0.3: sums of three ±0.1 values).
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
  // Plot Z's pre-tillage EC is the mean of X's and Y's, (300, 300, 200) = ((500, 100, 200) + (100,
  // 500, 200))/2 exactly: E is singular, (23) has no solution. Each plot's KCl layer differs from its
  // others, so the inequality method alone would run.
  const auto path = scratch() / "singular_movement.csv";
  {
    std::ofstream f(path);
    f << "case,plot,kcl_layer,stage,upper_uS_cm,middle_uS_cm,lower_uS_cm\n";
    for (const char* p : {"X,upper,pre,500,100,200", "Y,middle,pre,100,500,200", "Z,lower,pre,300,300,200"})
      f << "s," << p << "\n" << "s," << std::string(p).substr(0, std::string(p).find(",pre")) << ",post,300,250,200\n";
  }
  const auto r = tillsim("soil-movement " + path.string());
  EXPECT_EQ(r.rc, 3);
  EXPECT_NE(r.err.find(path.string() + ":2:1: case 's': linear method (23)"), std::string::npos) << r.err;
}

TEST(SoilMovementCli, AKclLayerEcEqualToAnotherIsAnErrorNotAnInfinity) {
  // Reproduced: pre-tillage EC 300 / 300 / 200 with KCl in the upper layer printed the upper row as
  // "-inf [-inf, 63.16]" and JSON nulls, exit 0: b = E1m − E12 = 0 divides the bound. Now exit 3 at
  // the upper EC of the pre row (line 2, column 15: "A,A,upper,pre," is 14 bytes).
  const auto path = scratch() / "equal_ec_movement.csv";
  std::ofstream(path) << "case,plot,kcl_layer,stage,upper_uS_cm,middle_uS_cm,lower_uS_cm\n"
                         "A,A,upper,pre,300,300,200\n"
                         "A,A,upper,post,250,260,250\n";
  for (const char* json : {"", " --json"}) {
    const auto r = tillsim("soil-movement " + path.string() + json);
    EXPECT_EQ(r.rc, 3);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, path.string() + ":2:15: upper_uS_cm: the KCl layer's pre-tillage EC 300 is within 0.1 % of the middle "
                                     "layer's 300 µS/cm: the inequality method (24)-(32) divides by their difference\n");
  }
  // Nearly equal (300.0000001) gave bounds of 10⁹ % and more; 300.4 is 0.13 % above 300 and allowed
  // (300.3 differs from 300 by 0.0999 % of 300.3, refused).
  std::ofstream(path) << "case,plot,kcl_layer,stage,upper_uS_cm,middle_uS_cm,lower_uS_cm\n"
                         "A,A,upper,pre,300.0000001,300,200\n"
                         "A,A,upper,post,250,260,250\n";
  EXPECT_EQ(tillsim("soil-movement " + path.string()).rc, 3);
  std::ofstream(path) << "case,plot,kcl_layer,stage,upper_uS_cm,middle_uS_cm,lower_uS_cm\n"
                         "A,A,upper,pre,300.4,300,200\n"
                         "A,A,upper,post,250,260,250\n";
  EXPECT_EQ(tillsim("soil-movement " + path.string()).rc, 0);
}

TEST(SoilMovementCli, APathThatIsNotUtf8IsAUsageErrorWithJson) {
  // Reproduced: "m\xE9.csv" made the JSON writer throw (exit 1); now exit 2 naming FILE.
  const fs::path latin1 = scratch() / "m\xE9.csv";
  fs::copy_file(scenario_path("soil/movement_upcut.csv"), latin1, fs::copy_options::overwrite_existing);
  const auto r = tillsim("soil-movement --json '" + latin1.string() + "'");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err, "tillsim soil-movement: FILE: byte 0xE9 of the path is not UTF-8, which --json cannot print\n");
  EXPECT_EQ(tillsim("soil-movement '" + latin1.string() + "'").rc, 0);
}

TEST(SoilMovementCli, EcValuesNearZeroAreRefused) {
  // Reproduced: EC 1e-300 µS/cm was accepted and gave bounds from differences of 1e-300. The floor is
  // 0.001 µS/cm (line 2, column 15 is the upper EC).
  const auto path = scratch() / "tiny_ec_movement.csv";
  std::ofstream(path) << "case,plot,kcl_layer,stage,upper_uS_cm,middle_uS_cm,lower_uS_cm\n"
                         "A,A,upper,pre,1e-300,2,3\n"
                         "A,A,upper,post,1,2,3\n";
  const auto r = tillsim("soil-movement " + path.string());
  EXPECT_EQ(r.rc, 3);
  EXPECT_EQ(r.err, path.string() + ":2:15: upper_uS_cm: must be a number from 0.001 to 1000000 (µS/cm)\n");
}

TEST(SoilMovementCli, PlotNamesThatAreNotUtf8AreRefusedBeforeAnyJson) {
  // A Latin-1 plot name (é = E9) would make the JSON writer throw; it is an input error at the byte:
  // line 2, "A," then "Caf" puts E9 at column 6.
  const auto path = scratch() / "latin1_movement.csv";
  std::ofstream(path) << "case,plot,kcl_layer,stage,upper_uS_cm,middle_uS_cm,lower_uS_cm\n"
                         "A,Caf\xE9,upper,pre,3000,200,250\n"
                         "A,Caf\xE9,upper,post,1000,1100,1000\n";
  const auto r = tillsim("soil-movement --json " + path.string());
  EXPECT_EQ(r.rc, 3);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(path.string() + ":2:6: plot: byte 0xE9 is not UTF-8"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(path.string() + ":3:6: plot: byte 0xE9 is not UTF-8"), std::string::npos) << r.err;
  // Quoted names with commas are names like any other.
  const auto quoted = scratch() / "quoted_movement.csv";
  std::ofstream(quoted) << "case,plot,kcl_layer,stage,upper_uS_cm,middle_uS_cm,lower_uS_cm\n"
                           "\"b2, 10 cm\",\"X \"\"north\"\"\",upper,pre,3000,200,250\r\n"
                           "\"b2, 10 cm\",\"X \"\"north\"\"\",upper,post,1000,1100,1000\r\n";
  const auto q = tillsim("soil-movement --json " + quoted.string());
  ASSERT_EQ(q.rc, 0) << q.err;
  const auto j = nlohmann::json::parse(q.out);
  EXPECT_EQ(j["cases"][0]["case"], "b2, 10 cm");
  EXPECT_EQ(j["cases"][0]["plots"][0]["plot"], "X \"north\"");
}

}  // namespace
