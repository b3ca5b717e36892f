// The tillsim command line end to end: exit codes (docs/cli.md), messages, JSON and CSV shapes.
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"

namespace {

using namespace tillsim_test;

TEST(Cli, HelpAndVersionExitZero) {
  for (const char* a : {"--help", "closed-form --help", "table1 --help"}) {
    const auto r = tillsim(a);
    EXPECT_EQ(r.rc, 0) << a;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << a;
  }
  const auto v = tillsim("--version");
  EXPECT_EQ(v.rc, 0);
  EXPECT_EQ(v.out, "0.1.0\n");
  EXPECT_NE(tillsim("--help").out.find("3 invalid input file"), std::string::npos);
}

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(tillsim("").rc, 2);                       // no subcommand
  EXPECT_EQ(tillsim("bogus").rc, 2);                  // unknown subcommand
  EXPECT_EQ(tillsim("closed-form --frobnicate").rc, 2);
  EXPECT_EQ(tillsim("table1 --variant wrong").rc, 2);
}

TEST(Cli, ClosedFormJsonHasItsKeysAndValues) {
  // Values: docs/formulas.md §10, computed from (13), (14) and their exact and repaired forms.
  const auto r = tillsim("closed-form --width-m 35 --length-m 100 --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);  // exactly one object: parse rejects trailing text
  for (const char* k : {"width_m", "length_m", "headland_m", "section_m", "published", "exact", "repaired"})
    EXPECT_TRUE(j.contains(k)) << k;
  // To 0.01 s, the digits docs/formulas.md gives.
  EXPECT_NEAR(j["published"]["mixed_s"].get<double>(), 5796.42, 0.01);
  EXPECT_NEAR(j["published"]["semi_continuous_s"].get<double>(), 5822.88, 0.01);
  EXPECT_EQ(j["published"]["best"], "mixed");
  EXPECT_NEAR(j["exact"]["semi_continuous_s"].get<double>(), 5881.60, 0.01);
  EXPECT_NEAR(j["repaired"]["mixed_s"].get<double>(), 6211.74, 0.01);
  for (const char* v : {"exact", "repaired"})
    for (const char* k : {"mixed_s", "semi_continuous_s", "back_s", "continuous_s", "best"})
      EXPECT_TRUE(j[v].contains(k)) << v << "." << k;
  EXPECT_EQ(j["repaired"]["best"], "semi_continuous");
}

TEST(Cli, ClosedFormPublishedIsNullWhenTheSectionIsNotSevenMetres) {
  const auto r = tillsim("closed-form --width-m 35 --length-m 100 --section-m 6.3 --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["published"].is_null());
  EXPECT_NE(j["published_note"].get<std::string>().find("w = 7 m"), std::string::npos);
  // Any headland is fine for the published forms while w = 7 m.
  EXPECT_FALSE(nlohmann::json::parse(tillsim("closed-form --headland-m 5 --json").out)["published"].is_null());
}

TEST(Cli, ClosedFormBadValuesAreOneLineNamingTheArgument) {
  struct Case {
    const char* args;
    const char* message;
  };
  const Case cases[] = {
      {"--width-m 0", "--width-m: must be a finite number > 0 (got '0')"},
      {"--width-m -3", "--width-m: must be a finite number > 0 (got '-3')"},
      {"--length-m abc", "--length-m: must be a finite number > 0 (got 'abc')"},
      {"--length-m nan", "--length-m: must be a finite number > 0 (got 'nan')"},
      {"--headland-m inf", "--headland-m: must be a finite number > 0 (got 'inf')"},
      {"--width-m 14", "--width-m: must be ≥ 2·headland + plow width = 14.7 m (got 14)"},
      {"--length-m 10", "--length-m: must be ≥ 2·headland + plow width = 14.7 m (got 10)"},
      {"--headland-m 0.5", "--headland-m: must be ≥ the plow width 0.7 m (got 0.5)"},
  };
  for (const auto& c : cases) {
    const auto r = tillsim(std::string("closed-form ") + c.args);
    EXPECT_EQ(r.rc, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(r.out.find("nan"), std::string::npos) << c.args;
    EXPECT_TRUE(r.out.empty()) << c.args;
  }
}

TEST(Cli, ClosedFormDefaultIsThePapersOneHectareField) {
  const auto r = tillsim("closed-form");
  ASSERT_EQ(r.rc, 0);
  EXPECT_NE(r.out.find("W 50 m × L 200 m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("14990.77"), std::string::npos);  // (13)' = 1.4·10000 + 6.29·50 + 676.27
}

TEST(Cli, Table1ShowsAllCellsAndTheClosingCount) {
  const auto r = tillsim("table1");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("totals: 83 matching, 5 flagged; units: 83 matching, 5 flagged; 12 blank cells (7 infeasible"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("digits transposed"), std::string::npos);
  const auto e = tillsim("table1 --variant exact");
  ASSERT_EQ(e.rc, 0);
  EXPECT_NE(e.out.find("exact vs printed totals over 88 printed cells"), std::string::npos) << e.out;
}

TEST(Cli, Table1CsvBeginsWithTheFixedHeaderAndHasOneRowPerCell) {
  const fs::path csv = scratch() / "table1.csv";
  const auto r = tillsim("table1 --csv " + csv.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  std::istringstream in(slurp(csv));
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("l_over_w,area_m2,width_m,length_m,printed_unit_s_per_1000m2,printed_total_s,formula_method,"
                         "formula_unit_s_per_1000m2,formula_total_s",
                         0),
            0u)
      << header;
  int rows = 0, blank_printed = 0;
  while (std::getline(in, line)) {
    ++rows;
    if (line.find(",,,") != std::string::npos && rows <= 100) ++blank_printed;
  }
  EXPECT_EQ(rows, 100);
  EXPECT_GE(blank_printed, 12);
  // Deterministic: a second run writes the same bytes.
  const fs::path again = scratch() / "table1_again.csv";
  ASSERT_EQ(tillsim("table1 --csv " + again.string()).rc, 0);
  EXPECT_EQ(slurp(csv), slurp(again));
}

TEST(Cli, Table1BadTranscriptionExitsThreeWithEveryError) {
  const fs::path bad = scratch() / "bad_table.csv";
  std::ofstream(bad) << "l_over_w,area_m2,unit_s_per_1000m2,total_s\n0,1000,1,1\n1,-1,1,1\n";
  const auto r = tillsim("table1 --printed " + bad.string());
  EXPECT_EQ(r.rc, 3);
  EXPECT_NE(r.err.find(bad.string() + ":2:1: l_over_w"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(bad.string() + ":3:3: area_m2"), std::string::npos) << r.err;
  const auto missing = tillsim("table1 --printed /nonexistent/t.csv");
  EXPECT_EQ(missing.rc, 3);
  EXPECT_EQ(missing.err, "/nonexistent/t.csv: cannot open: No such file or directory\n");
}

TEST(Cli, Table1UnwritableCsvIsARuntimeErrorAndLeavesNoFile) {
  const auto r = tillsim("table1 --csv /nonexistent/dir/t.csv");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("/nonexistent/dir/t.csv"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

// ---- run and validate ----


TEST(CliRun, DefaultScenarioPrintsTotalsAndBreakdown) {
  const auto r = tillsim("run " + scenario_path("paper/default.yaml"));
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("method semi_continuous: total"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("closed form (semi_continuous): published 15204.48 s"), std::string::npos) << r.out;
}

TEST(CliRun, SemiContinuousGoldenVectorThroughOverridesAndJsonOnStdout) {
  // The first golden vector (semi, 28 × 100; docs/validation.md §2) = 4741.96 s.
  const auto r = tillsim("run " + scenario_path("paper/semi_continuous.yaml") +
                         " --set field.width_m=28 --set field.length_m=100 --summary-json -");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);  // nothing else on standard output
  EXPECT_NEAR(j["total_s"].get<double>(), 4741.96, 1e-6);
  for (const char* k : {"work", "turn", "reverse", "corner", "arc", "transfer"})
    EXPECT_TRUE(j["breakdown_s"].contains(k)) << k;
  EXPECT_NEAR(j["breakdown_s"]["corner"].get<double>(), 39 * 13.6, 1e-9);
  EXPECT_EQ(j["counts"]["turn"].get<double>(), 19);
  EXPECT_NEAR(j["closed_form"]["published_s"].get<double>(), 4727.80, 0.005);
  EXPECT_NEAR(j["closed_form"]["exact_s"].get<double>(), 4769.07, 0.005);
  EXPECT_TRUE(j["closed_form"].contains("rel_diff_exact"));
  // The theoretical time is that of the area plowed: 2800 m² less the strips beside the bunds that
  // the tractor's width and swing keep it from (hand: A/(b·V1)).
  const double unplowed_m2 = j["area"]["unplowed_m2"].get<double>();
  EXPECT_GT(unplowed_m2, 0.0);
  EXPECT_NEAR(j["field_efficiency"].get<double>(), (2800 - unplowed_m2) / 0.7 / 4741.96, 1e-9);
  EXPECT_TRUE(j.contains("effective_field_capacity_ha_h"));
  EXPECT_EQ(j["scenario"]["field"]["width_m"].get<double>(), 28.0);  // the scenario as run
  EXPECT_EQ(j["provenance"]["tillsim_version"], "0.1.0");
  EXPECT_EQ(j["provenance"]["scenario_hash"].get<std::string>().size(), 16u);
  EXPECT_TRUE(j["checks"]["durations_add_up"].get<bool>());
  EXPECT_TRUE(j["checks"]["time_monotonic"].get<bool>());
}

TEST(CliRun, BackAndContinuousHaveNoPublishedTotal) {
  for (const char* m : {"back", "continuous"}) {
    const auto r = tillsim("run " + scenario_path(std::string("paper/") + m + ".yaml") + " --summary-json -");
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_TRUE(nlohmann::json::parse(r.out)["closed_form"]["published_s"].is_null()) << m;
  }
}

TEST(CliRun, AStochasticScenarioPrintsItsPercentilesAndWritesEachReplication) {
  // scenarios/examples/stochastic.yaml: 1000 replications of the four methods.
  const auto dir1 = scratch() / "stochastic1", dir2 = scratch() / "stochastic2";
  const auto r = tillsim("run " + scenario_path("examples/stochastic.yaml") + " --out " + dir1.string() + " -j 1");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("replications: 1000 (residuals, seed 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("5 % "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("chosen in the replications (as best chooses): mixed"), std::string::npos) << r.out;
  const std::string csv = slurp(dir1 / "replications.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 1000 * 4);
  EXPECT_EQ(csv.rfind("replication,method,total_s,work_s,turn_s,reverse_s,corner_s,arc_s,transfer_s\n0,mixed,", 0), 0u) << csv.substr(0, 200);
  const auto j = nlohmann::json::parse(slurp(dir1 / "summary.json"));
  EXPECT_EQ(j["replications"]["count"], 1000);
  for (const char* k : {"mean_s", "sd_s", "sem_s", "p05_s", "p50_s", "p95_s"}) EXPECT_TRUE(j["replications"].contains(k)) << k;
  EXPECT_TRUE(j["replications"]["breakdown_s"]["turn"].contains("p95_s"));
  EXPECT_EQ(j["stochastic"]["p_fastest"].size(), 4u);
  EXPECT_EQ(j["total_s"], j["methods"]["semi_continuous"]["total_s"]);  // the deterministic total stays
  // The same seed on two threads: byte for byte the same files.
  const auto r2 = tillsim("run " + scenario_path("examples/stochastic.yaml") + " --out " + dir2.string() + " -j 2");
  ASSERT_EQ(r2.rc, 0) << r2.err;
  for (const char* f : {"replications.csv", "summary.json", "events.csv"}) EXPECT_EQ(slurp(dir1 / f), slurp(dir2 / f)) << f;
}

TEST(CliRun, BestReportsEveryMethod) {
  const auto r = tillsim("run " + scenario_path("paper/default.yaml") + " --summary-json -");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* m : {"mixed", "back", "semi_continuous", "continuous"})
    EXPECT_TRUE(j["methods"][m].contains("total_s")) << m;
  EXPECT_EQ(j["method"], "semi_continuous");
}

TEST(CliRun, OneMixedStripReportsTheStripLeftUnplowed) {
  const auto r = tillsim("run " + scenario_path("paper/mixed.yaml") + " --set plan.mixed_headland_strips=1 --summary-json -");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // l × (W − 2l) at W = 50, besides what placing the machine leaves beside the bunds.
  double e9 = 0.0;
  for (const auto& n : j["area"]["unplowed"])
    if (n["reason"].get<std::string>().find("E9") != std::string::npos) e9 += n["area_m2"].get<double>();
  EXPECT_NEAR(e9, 7 * 36, 1e-9);
}

TEST(CliRun, OutWritesEventsAndSummaryByteIdenticallyTwice) {
  const fs::path a = scratch() / "run_a", b = scratch() / "run_b";
  fs::remove_all(a);
  fs::remove_all(b);
  const std::string args = "run " + scenario_path("examples/casting_nearest.yaml") + " --out ";
  ASSERT_EQ(tillsim(args + a.string()).rc, 0);
  ASSERT_EQ(tillsim(args + b.string()).rc, 0);
  for (const char* f : {"events.csv", "summary.json"}) {
    ASSERT_TRUE(fs::exists(a / f)) << f;
    EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
  }
  const std::string events = slurp(a / "events.csv");
  EXPECT_EQ(events.rfind("seq,agent,kind,part,start_s,end_s,duration_s,weight,length_m,interval_m,turn_type,section,lap,", 0), 0u);
  const auto j = nlohmann::json::parse(slurp(a / "summary.json"));
  EXPECT_GT(j["area"]["unplowed_m2"].get<double>(), 0.0);  // nearest rounding leaves a strip
}

TEST(CliRun, BadScenarioExitsThreeWithEveryErrorAndWritesNothing) {
  const fs::path out = scratch() / "never";
  fs::remove_all(out);
  const std::string bad = std::string(TILLSIM_SOURCE_DIR) + "/tests/data/bad/many_errors.yaml";
  const auto r = tillsim("run " + bad + " --out " + out.string());
  EXPECT_EQ(r.rc, 3);
  EXPECT_NE(r.err.find(bad + ":3:1: field.width_m: required key is missing"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(bad + ":11:3: plan.inner_pattern: must be one of gathering, casting (got spiral)"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(r.out.empty());
}

TEST(CliRun, MissingScenarioIsOneLine) {
  const auto r = tillsim("run /nonexistent/s.yaml");
  EXPECT_EQ(r.rc, 3);
  EXPECT_EQ(r.err, "/nonexistent/s.yaml: cannot open: No such file or directory\n");
}

TEST(CliRun, BadOverridesExitTwoNamingTheKey) {
  const std::string base = "run " + scenario_path("paper/default.yaml");
  auto r = tillsim(base + " --set field.widht_m=3");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err, "--set field.widht_m=3: unknown key 'widht_m' (did you mean 'width_m'?)\n");
  r = tillsim(base + " --set field.width_m=abc");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err, "--set field.width_m=abc: must be a finite number > 0 (got abc)\n");
  r = tillsim(base + " --set field.width_m=10");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err, "--set field.width_m=10: must be ≥ 2·field.headland_m + implement.width_m = 14.7 m (got 10)\n");
  r = tillsim(base + " --set plan.turn_policy=u");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("--set plan.turn_policy=u: "), std::string::npos) << r.err;
  r = tillsim(base + " --set nokey");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err, "--set nokey: expected key.path=value\n");
}

TEST(CliValidate, EveryShippedScenarioIsValid) {
  int n = 0;
  for (const char* dir : {"paper", "examples"})
    for (const auto& e : fs::directory_iterator(scenario_path(dir))) {
      if (e.path().extension() != ".yaml") continue;
      ++n;
      const auto r = tillsim("validate " + e.path().string());
      EXPECT_EQ(r.rc, 0) << e.path() << "\n" << r.err;
      EXPECT_EQ(r.out, e.path().string() + ": ok\n");
      // Samples 0.5 m apart keep this quick under the sanitizers; the clearance tests use 0.1 m.
      EXPECT_EQ(tillsim("run " + e.path().string() + " --set clearance.step_m=0.5").rc, 0) << e.path();
    }
  EXPECT_GE(n, 10);
}

TEST(CliValidate, InvalidFilesExitThree) {
  const std::string dir = std::string(TILLSIM_SOURCE_DIR) + "/tests/data/bad/";
  const auto r = tillsim("validate " + scenario_path("paper/default.yaml") + " " + dir + "bad_enum.yaml");
  EXPECT_EQ(r.rc, 3);
  EXPECT_NE(r.out.find("default.yaml: ok"), std::string::npos);
  EXPECT_NE(r.err.find("bad_enum.yaml:"), std::string::npos);
}

TEST(CliRun, OutputsAreAllWrittenOrNoneIsReplaced) {
  const fs::path out = scratch() / "pair";
  fs::remove_all(out);
  fs::create_directories(out / "summary.json");  // a directory where a file should go
  const auto r = tillsim("run " + scenario_path("paper/default.yaml") + " --out " + out.string());
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("summary.json: is a directory"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "events.csv"));
  const fs::path out2 = scratch() / "pair2";
  fs::remove_all(out2);
  EXPECT_EQ(tillsim("run " + scenario_path("paper/default.yaml") + " --out " + out2.string() +
                    " --summary-json /nonexistent/s.json")
                .rc,
            1);
  EXPECT_FALSE(fs::exists(out2 / "events.csv"));
}

TEST(CliRun, SetMayComeBeforeTheScenario) {
  const auto r = tillsim("run --set field.width_m=28 --set field.length_m=100 " + scenario_path("paper/semi_continuous.yaml") +
                         " --summary-json -");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NEAR(nlohmann::json::parse(r.out)["total_s"].get<double>(), 4741.96, 1e-6);
}

TEST(CliRun, SizesAndTimesAreBounded) {
  const std::string base = "run " + scenario_path("paper/default.yaml");
  auto r = tillsim(base + " --set field.width_m=1e12");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err, "--set field.width_m=1e12: must be ≤ 10000 (got 1e12)\n");
  r = tillsim(base + " --set implement.speed_m_s=1e-300");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err, "--set implement.speed_m_s=1e-300: must be ≥ 0.01 (got 1e-300)\n");
  // A fitted line that goes negative is refused, even for `best` (which skips only infeasible methods).
  r = tillsim(base + " --set time_model.corner.intercept_s=-1000");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("--set time_model.corner.intercept_s=-1000: gives -994.4 s for a corner at x = 7 m"),
            std::string::npos)
      << r.err;
}

TEST(Cli, UnknownSubcommandIsNamed) {
  const auto r = tillsim("bogus");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err.rfind("tillsim: unknown subcommand 'bogus' (subcommands: run, ", 0), 0u) << r.err;
}

// ---- turn and calibrate ----

TEST(CliTurn, JsonHasItsKeys) {
  // docs/formulas.md §2.4: Ω at r = 2.8, x = 0.7 is 19.6984 m long and reaches 7.43 m into the headland.
  const auto r = tillsim("turn --type omega --radius-m 2.8 --interval-m 0.7 --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"type", "length_m", "forward_m", "reverse_m", "cusps", "depth_m"}) EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_NEAR(j["length_m"].get<double>(), 19.6984, 1e-4);
  EXPECT_NEAR(j["depth_m"].get<double>(), 7.43, 0.005);
  EXPECT_EQ(j["cusps"], 0);
  const auto v = nlohmann::json::parse(tillsim("turn --type v --radius-m 2.8 --interval-m 0.7 --json").out);
  EXPECT_NEAR(v["reverse_m"].get<double>(), 5.6 + 0.7, 1e-9);  // the T-turn away: reverse 2r + x
  EXPECT_EQ(v["cusps"], 2);
  EXPECT_EQ(tillsim("turn --type corner_loop --radius-m 2.8").rc, 0);
}

TEST(CliTurn, IntervalOutsideTheDomainExitsTwo) {
  const auto r = tillsim("turn --type u --radius-m 2.8 --interval-m 1");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err, "tillsim turn: --interval-m: u turns need an interval in [5.6, inf] m at r = 2.8 m (got 1)\n");
  EXPECT_EQ(tillsim("turn --type spiral").rc, 2);
  EXPECT_EQ(tillsim("turn --type omega --interval-m -1").rc, 2);
}

TEST(CliCalibrate, ReportsTheRefitsAndTheJointFit) {
  const auto r = tillsim("calibrate --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // The refit U line (docs/validation.md §4).
  EXPECT_NEAR(j["straight_lines"]["u"]["parameters"]["slope"]["value"].get<double>(), 1.0758, 5e-5);
  for (const char* t : {"u", "omega", "figure8", "v"}) EXPECT_TRUE(j["per_type"].contains(t)) << t;
  EXPECT_TRUE(j["joint"]["tractor"].contains("travel_speed_m_s"));
}

TEST(CliCalibrate, TheFigureInTheDocsIsCurrent) {
  // docs/figures/calibration.svg is `tillsim calibrate --svg` output; regenerate it when this fails.
  const fs::path svg = scratch() / "calibration.svg";
  ASSERT_EQ(tillsim("calibrate --svg " + svg.string()).rc, 0);
  const std::string fresh = slurp(svg);
  EXPECT_EQ(fresh.rfind("<svg xmlns=", 0), 0u);
  EXPECT_EQ(fresh, slurp(std::string(TILLSIM_SOURCE_DIR) + "/docs/figures/calibration.svg"));
}

TEST(CliRun, SvgMapHasOneGroupPerOperation) {
  const fs::path out = scratch() / "map";
  fs::remove_all(out);
  ASSERT_EQ(tillsim("run " + scenario_path("paper/semi_continuous.yaml") + " --out " + out.string()).rc, 0);
  const std::string svg = slurp(out / "path.svg");
  const auto events = slurp(out / "events.csv");
  const auto rows = std::count(events.begin(), events.end(), '\n') - 1;  // less the header
  std::size_t groups = 0;
  for (std::size_t at = 0; (at = svg.find("<g class=\"op\"", at)) != std::string::npos; ++at) ++groups;
  EXPECT_EQ(static_cast<long>(groups), rows);
  EXPECT_EQ(svg.rfind("<svg xmlns=", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST(CliHeadland, JsonHasItsKeysAndThePointAnswerIsTheDepth) {
  auto r = tillsim("headland --type omega --radius-m 2.65 --interval-m 0.7 --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"type", "min_headland_m", "footprint"}) EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_GT(j["min_headland_m"].get<double>(), 7.02);  // the footprint reaches beyond the path
  // A point footprint needs the Ω depth r + √(4r² − (r + x/2)²) = 7.019 m (docs/formulas.md §2.4).
  r = tillsim("headland --type omega --radius-m 2.65 --interval-m 0.7 --point --json");
  j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["min_headland_m"].get<double>(), 2.65 + std::sqrt(4 * 2.65 * 2.65 - std::pow(2.65 + 0.35, 2)), 2e-3);
  EXPECT_EQ(j["footprint"]["kind"], "point");
  r = tillsim("headland --type u --interval-m 1");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("u turns cannot make an interval of 1 m"), std::string::npos) << r.err;
}

TEST(CliRun, ClearanceIsReportedAndErrorModeExitsFourWithTheOutputsWritten) {
  // The paper's field with its 7 m headland: the Ω turns at small intervals need 8.6 m with the
  // default footprint (docs/validation.md §5), so some manoeuvres must leave the field.
  auto r = tillsim("run " + scenario_path("paper/default.yaml") + " --summary-json -");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& c = j["clearance"];
  EXPECT_GT(c["operations_checked"].get<int>(), 50);
  EXPECT_GT(c["leaving_field"].get<int>(), 0);
  EXPECT_LT(c["worst"]["min_clearance_m"].get<double>(), 0.0);
  EXPECT_TRUE(c["worst"]["leaves_field"].get<bool>());
  EXPECT_NE(r.err.find("leave the field"), std::string::npos) << r.err;  // the readable summary went to stderr
  const fs::path out = scratch() / "clearance_error";
  fs::remove_all(out);
  r = tillsim("run " + scenario_path("paper/default.yaml") + " --set clearance.mode=error --out " + out.string());
  EXPECT_EQ(r.rc, 4);
  EXPECT_NE(r.err.find("operations of the semi_continuous plan leave the field or its margin (clearance.mode: error)"), std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::exists(out / "events.csv") && fs::exists(out / "summary.json") && fs::exists(out / "path.svg"));
  r = tillsim("run " + scenario_path("paper/default.yaml") + " --set clearance.mode=off");
  EXPECT_EQ(r.rc, 0);
  EXPECT_NE(r.out.find("clearance: not checked"), std::string::npos) << r.out;
}

TEST(CliRun, ARearOverhangLongerThanTheTractorIsNamed) {
  const auto r = tillsim("run " + scenario_path("paper/default.yaml") + " --set tractor.rear_overhang_m=3.5");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err, "--set tractor.rear_overhang_m=3.5: must be less than tractor.length_m (3.02 m), got 3.5 m\n");
}

TEST(CliHeadland, AUTurnNeedsTheReachOfTheTractorsFrontCornerAndBadFootprintsExitTwo) {
  auto need = [](const std::string& extra) {
    const auto r = tillsim("headland --type u --interval-m 5.6 --json" + extra);
    EXPECT_EQ(r.rc, 0) << r.err;
    return nlohmann::json::parse(r.out)["min_headland_m"].get<double>();
  };
  // Hand: the turn starts where the implement lifts with its front on the headland's edge, the
  // hitch offset (0.75 m) past it. The U turn's first quarter arc turns about (0, r) in the vehicle
  // frame; the tractor's outer front corner, (length − rear overhang, −width/2), is
  // √((3.02 − 0.6)² + (2.65 + 0.82)²) = 4.231 m from that centre and swings straight out towards
  // the bund on the way; nothing else of the footprint reaches as far (the plow trails inside).
  EXPECT_NEAR(need(""), 0.75 + std::hypot(3.02 - 0.6, 2.65 + 0.82), 2e-3);
  EXPECT_NEAR(need(" --tractor-length-m 4 --tractor-width-m 2"), 0.75 + std::hypot(4 - 0.6, 2.65 + 1), 2e-3);
  EXPECT_NEAR(need(" --point"), 2.65, 2e-3);  // a point on a U turn needs r (docs/formulas.md §2.4)
  const auto r = tillsim("headland --rear-overhang-m 3.1");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("--rear-overhang-m: must be less than --tractor-length-m"), std::string::npos) << r.err;
}

TEST(CliFigures, WritesTheFiveFiguresAndTheDocsHoldTheCurrentOnes) {
  const fs::path out = scratch() / "figs";
  const auto r = tillsim("figures --out " + out.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  for (const char* f : {"fig06.svg", "fig16.svg", "fig17.svg", "fig18.svg", "fig19.svg"}) {
    const std::string svg = slurp(out / f);
    EXPECT_EQ(svg.rfind("<svg xmlns=", 0), 0u) << f;
    EXPECT_EQ(svg, slurp(fs::path(TILLSIM_SOURCE_DIR) / "docs/figures" / f)) << f << ": rerun tillsim figures --out docs/figures";
  }
  // Ticked from the data, each label its own value (by hand): Fig. 17's L/W 1…10 from 1; Fig. 19's
  // L/W 1…10 × A 1000…10000 m² from 1 and 1000.
  auto first_tick = [&](const char* file, const char* axis) {
    const std::string svg = slurp(out / file), mark = std::string("class=\"") + axis + "\"";
    const auto at = svg.find('>', svg.find(mark));
    return svg.substr(at + 1, svg.find('<', at) - at - 1);
  };
  EXPECT_EQ(first_tick("fig17.svg", "x-tick"), "1");
  EXPECT_EQ(first_tick("fig19.svg", "x-tick"), "1");
  EXPECT_EQ(first_tick("fig19.svg", "y-tick"), "1000");
}

TEST(CliRotary, JsonHasItsKeysAndTheReferenceValues) {
  // docs/validation.md §8, the book's standard case: r = 25 cm, z = 1, v = 0.5 m/s, p = 8 cm, h = 12 cm.
  const auto r = tillsim("rotary --radius-m 0.25 --blades-per-plane 1 --speed-m-s 0.5 --pitch-m 0.08 --depth-m 0.12 --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"pitch_m", "rpm", "lambda", "circumferential_speed_m_s", "theta7_deg", "theta7_approx_deg",
                        "ridge_area_m2", "bite_area_m2", "bite_area_approx_m2", "bite_area_as_printed_m2", "untilled_share",
                        "tip_speed_m_s", "tip_accel_m_s2", "theta_alpha_deg", "theta_beta_deg", "theta_gamma_deg",
                        "theta_delta_deg", "feasible", "reasons"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_NEAR(j["rpm"].get<double>(), 375.0, 1e-9);
  EXPECT_NEAR(j["theta7_deg"].get<double>(), 9.70814, 5e-6);
  EXPECT_NEAR(j["bite_area_m2"].get<double>() * 1e4, 95.0482, 5e-5);
  EXPECT_NEAR(j["bite_area_as_printed_m2"].get<double>() * 1e4, -303.05, 5e-3);
  EXPECT_NEAR(j["tip_speed_m_s"].get<double>(), 9.5670, 5e-5);  // at y = h
  EXPECT_TRUE(j["feasible"].get<bool>());
  // --rpm in place of the speed; all three is a usage error.
  EXPECT_NEAR(nlohmann::json::parse(tillsim("rotary --rpm 375 --pitch-m 0.08 --json").out)["speed_m_s"].get<double>(), 0.5, 1e-12);
  const auto bad = tillsim("rotary --rpm 375 --pitch-m 0.08 --speed-m-s 0.5");
  EXPECT_EQ(bad.rc, 2);
  EXPECT_NE(bad.err.find("--pitch-m: over-determined"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("give two of them"), std::string::npos) << bad.err;
  // A setting built to fail: a depth above the rolling line is reported, not thrown.
  const auto deep = nlohmann::json::parse(tillsim("rotary --depth-m 0.245 --json").out);
  EXPECT_FALSE(deep["feasible"].get<bool>());
  EXPECT_EQ(deep["reasons"][0]["code"], "depth_above_rolling_line");
}

TEST(CliRotary, GridAndDrawing) {
  const fs::path grid = scratch() / "grid.csv", svg = scratch() / "bite.svg";
  ASSERT_EQ(tillsim("rotary --grid " + grid.string() + " --svg " + svg.string()).rc, 0);
  const std::string g = slurp(grid);
  EXPECT_EQ(std::count(g.begin(), g.end(), '\n'), 2101);  // header + 5 r × 6 p × 10 y × 7 v (the book's §2.3)
  const std::string d = slurp(svg);
  EXPECT_EQ(d.rfind("<svg xmlns=", 0), 0u);
  EXPECT_NE(d.find("bite, A = 95.05 cm²"), std::string::npos);
  EXPECT_NE(d.find("uncut ridge, R = 0.952 cm²"), std::string::npos);
}

// ---- output paths: one rule for every option that names an output ----

/// `tillsim args` run in `dir` (so that a file named "-" would land there).
Result tillsim_in(const fs::path& dir, const std::string& args) {
  const fs::path err = scratch() / "stderr_in.txt";
  Result r = shell("cd " + dir.string() + " && " + std::string(TILLSIM_EXE) + " " + args + " 2>" + err.string());
  r.err = slurp(err);
  return r;
}

TEST(CliOutputs, AnEmptyPathDashOrAWrongExtensionIsAUsageErrorBeforeAnyWork) {
  const fs::path dir = scratch() / "outputs_rule";
  fs::remove_all(dir);
  fs::create_directories(dir / "a_dir.html");
  const std::string s = scenario_path("paper/default.yaml");
  const std::string sweep = std::string(TILLSIM_SOURCE_DIR) + "/scenarios/sweeps/ratio-methods.yaml";
  std::ofstream(dir / "t.csv") << "x,y\n1,2\n2,3\n";
  struct Case {
    std::string args, message;
  };
  // Each message as the rule words it (core::output_path_problem), after CLI11's "--option: ".
  const std::vector<Case> cases{
      {"run " + s + " --out ''", "--out: must name a directory, not an empty path (got '')"},
      {"run " + s + " --svg ''", "--svg: must name a file, not an empty path (got '')"},
      {"run " + s + " --summary-json ''", "--summary-json: must name a file, not an empty path (got '')"},
      {"run " + s + " --svg -", "--svg: must name a file: '-' (standard output) is not one here (got '-')"},
      {"run " + s + " --svg map.png", "--svg: a field map is .svg, not .png (got 'map.png')"},
      {"run " + s + " --summary-json summary.txt", "--summary-json: a summary is .json, not .txt (got 'summary.txt')"},
      {"run " + s + " --out t.csv", "--out: must name a directory, and this is a file (got 't.csv')"},
      {"report " + s + " --out ''", "--out: must name a file, not an empty path (got '')"},
      {"report " + s + " --out -", "--out: must name a file: '-' (standard output) is not one here (got '-')"},
      {"report " + s + " --out x.pdf", "--out: a report is .html, not .pdf (got 'x.pdf')"},
      {"report " + s + " --out report", "--out: a report is .html: the path has no extension (got 'report')"},
      {"report " + s + " --out a_dir.html", "--out: must name a file, and this is a directory (got 'a_dir.html')"},
      {"plot t.csv --x x --y y --out ''", "--out: must name a file, not an empty path (got '')"},
      {"plot t.csv --x x --y y --out -", "--out: must name a file: '-' (standard output) is not one here (got '-')"},
      {"figures --out ''", "--out: must name a directory, not an empty path (got '')"},
      {"figures --out -", "--out: must name a directory: '-' (standard output) is not one here (got '-')"},
      {"sweep " + sweep + " --out ''", "--out: must name a file, not an empty path (got '')"},
      {"sweep " + sweep + " --out ratio.txt", "--out: a sweep's result is .csv, not .txt (got 'ratio.txt')"},
      {"merge t.csv --out -", "--out: must name a file: '-' (standard output) is not one here (got '-')"},
      {"table1 --csv ''", "--csv: must name a file, not an empty path (got '')"},
      {"table1 --csv table1.json", "--csv: a table is .csv, not .json (got 'table1.json')"},
      {"calibrate --svg ''", "--svg: must name a file, not an empty path (got '')"},
      {"calibrate --svg fit.png", "--svg: a chart is .svg, not .png (got 'fit.png')"},
      {"rotary --grid ''", "--grid: must name a file, not an empty path (got '')"},
      {"rotary --svg -", "--svg: must name a file: '-' (standard output) is not one here (got '-')"},
  };
  for (const auto& c : cases) {
    const auto r = tillsim_in(dir, c.args);
    EXPECT_EQ(r.rc, 2) << c.args;
    EXPECT_EQ(r.err, "tillsim: " + c.message + "\n") << c.args;
    EXPECT_EQ(r.out, "") << c.args;  // nothing run: run and report print their summary after the simulation
  }
  // Nothing was written: the folder holds what it held.
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"a_dir.html", "t.csv"}));
  // An input named by an empty path: refused alike, not read as "not given" (calibrate --data,
  // table1 --printed and headland's scenario fell back to the built-in data or the turn alone).
  for (const std::string& args : std::vector<std::string>{"calibrate --data ''", "table1 --printed ''", "headland ''", "run ''", "validate " + s + " ''",
                                 "report '' --out r.html", "sweep '' --out r.csv", "merge t.csv '' --out m.csv",
                                 "plot '' --x x --y y --out p.svg", "sieve-fit ''", "soil-movement ''"}) {
    const auto r = tillsim_in(dir, args);
    EXPECT_EQ(r.rc, 2) << args;
    EXPECT_NE(r.err.find(": must name a file, not an empty path (got '')\n"), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(r.out, "") << args;
  }
  // '-' stays standard output where it is one.
  const auto json = tillsim_in(dir, "run " + s + " --set plan.peripheral=mixed --summary-json -");
  EXPECT_EQ(json.rc, 0) << json.err;
  EXPECT_EQ(json.out.rfind("{", 0), 0u);
}

}  // namespace
