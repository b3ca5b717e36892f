// `tillsim run` as a new user meets it: outputs that would collide, directories that cannot be
// made, what a killed run leaves behind, and the summary's words and numbers.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"

namespace {

using namespace tillsim_test;

const std::string kDefault = scenario_path("paper/default.yaml");

TEST(CliRunOutputs, TwoOutputsOnOneFileAreRefusedBeforeAnyWork) {
  const fs::path d = scratch() / "clash";
  fs::create_directories(d);
  std::ofstream(d / "path.svg") << "old";
  const auto r = tillsim("run " + kDefault + " --out " + d.string() + " --svg " + (d / "path.svg").string());
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_EQ(r.err, "tillsim run: --out " + d.string() + " and --svg " + (d / "path.svg").string() + " both write " +
                       (d / "path.svg").string() + ": give each output a file of its own\n");
  EXPECT_EQ(slurp(d / "path.svg"), "old");  // nothing replaced
  EXPECT_FALSE(fs::exists(d / "events.csv"));
  const auto same = tillsim("run " + kDefault + " --svg " + (d / "x").string() + " --summary-json " + (d / "./x").string());
  EXPECT_EQ(same.rc, 2) << same.err;
  EXPECT_FALSE(fs::exists(d / "x"));
  // An output over the scenario itself.
  const fs::path copy = d / "s.yaml";
  fs::copy_file(kDefault, copy, fs::copy_options::overwrite_existing);
  const auto over = tillsim("run " + copy.string() + " --svg " + copy.string());
  EXPECT_EQ(over.rc, 2);
  EXPECT_EQ(slurp(copy), slurp(kDefault));
}

TEST(CliRunOutputs, AnOutDirectoryThatCannotBeMadeIsOneLine) {
  const auto r = tillsim("run " + kDefault + " --out /proc/nope");
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.err, "tillsim run: error: --out /proc/nope: cannot create the directory: No such file or directory\n");
}

TEST(CliRunOutputs, TemporariesOfAKilledRunAreCleanedUpByTheNext) {
  const fs::path d = scratch() / "stale";
  fs::create_directories(d);
  // A process id no process has (above the kernel's pid_max) stands for a writer that was killed.
  std::ofstream(d / "events.csv.tmp.999999999") << "torn";
  std::ofstream(d / "unrelated.tmp.999999999") << "kept";
  ASSERT_EQ(tillsim("run " + kDefault + " --out " + d.string()).rc, 0);
  EXPECT_FALSE(fs::exists(d / "events.csv.tmp.999999999"));
  EXPECT_TRUE(fs::exists(d / "unrelated.tmp.999999999"));
  for (const auto& e : fs::directory_iterator(d))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), e.path().filename() == "unrelated.tmp.999999999" ? 9u : std::string::npos)
        << e.path();
}

TEST(CliRunSummary, CountsAreIntegersAndOperationsMatchTheEventsRows) {
  const fs::path d = scratch() / "counts";
  ASSERT_EQ(tillsim("run " + kDefault + " --out " + d.string()).rc, 0);
  const std::string text = slurp(d / "summary.json");
  EXPECT_NE(text.find("\"work\": 92,"), std::string::npos);  // the chosen semi-continuous plan: 92 passes
  const auto j = nlohmann::json::parse(text);
  EXPECT_TRUE(j["counts"]["work"].is_number_integer());
  // events.csv: a header and one row per operation.
  const std::string csv = slurp(d / "events.csv");
  const auto rows = static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')) - 1;
  EXPECT_EQ(j["checks"]["operations"].get<std::size_t>(), rows);
  EXPECT_EQ(j["checks"]["events"].get<std::size_t>(), 2 * rows);  // a start and an end per operation
  // 15493.05 s = 4.30 h on 1 ha.
  EXPECT_DOUBLE_EQ(j["total_h"].get<double>(), 4.30362500000);
  EXPECT_DOUBLE_EQ(j["h_per_ha"].get<double>(), 4.30362500000);
}

TEST(CliRunSummary, HoursAndHoursPerHectareBesideSeconds) {
  const auto r = tillsim("run " + kDefault);
  ASSERT_EQ(r.rc, 0);
  EXPECT_NE(r.out.find("method semi_continuous: total 15493.05 s (4.30 h, 4.30 h/ha)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  semi_continuous    15493.05 s  (4.30 h, 4.30 h/ha)  36 of 183 operations"), std::string::npos) << r.out;
}

TEST(CliRunSummary, TheMethodTableSaysPerMethodHowManyOperationsLeaveTheFieldAndByHowMuch) {
  // Measured on the paper's field with its tractor and plow: at the paper's 7 m headland the inner
  // block's Ω turns, which start where the plow lifts, swing the tractor over the end bunds.
  const auto r = tillsim("run " + kDefault);
  ASSERT_EQ(r.rc, 0);
  EXPECT_NE(r.out.find("  mixed              15809.77 s  (4.39 h, 4.39 h/ha)  48 of 263 operations leave the field, the worst by 2.26 m\n"),
            std::string::npos) << r.out;
  EXPECT_NE(r.out.find("36 of 183 operations leave the field, the worst by 2.44 m  <- chosen\n"), std::string::npos) << r.out;
  // Off, nothing is said per method.
  const auto off = tillsim("run " + kDefault + " --set clearance.mode=off");
  EXPECT_NE(off.out.find("  semi_continuous    15493.05 s  (4.30 h, 4.30 h/ha)  <- chosen\n"), std::string::npos) << off.out;
}

TEST(CliRunSummary, BestWithNoPlanThatFitsExitsFourNamingTheHeadlandEachMethodNeeds) {
  // A 24 m × 40 m field with a 5 m headland: no plan fits the paper's machine. The headland each
  // method needs is the search's (HeadlandSearch.* hold it to the bisection of each turn): the
  // semi-continuous plan's inner Ω turns need 9.26 m, and the mixed plan's headland strips 9.44 m,
  // as on the paper's field (the same turns); the continuous plan has no ring above 8.60 m here and
  // leaves below it.
  const fs::path dir = scratch() / "none_fits";
  fs::create_directories(dir);
  std::ofstream(dir / "s.yaml") << "schema_version: 1\nfield: {length_m: 40, width_m: 24, headland_m: 5}\n"
                                   "plan: {peripheral: best}\nclearance: {mode: error}\n";
  const auto r = tillsim("run " + (dir / "s.yaml").string());
  EXPECT_EQ(r.rc, 4) << r.err;
  EXPECT_NE(r.err.find("no method's plan fits; the headland each would need (tillsim headland):"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("    semi_continuous  9.26 m\n"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("    mixed            9.44 m\n"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("    continuous       none: "), std::string::npos) << r.err;
}

TEST(CliRunSummary, KeysTheTimeModelDoesNotReadAreNamedInOneWarningOnStandardError) {
  const fs::path dir = scratch() / "unread";
  fs::create_directories(dir);
  std::ofstream(dir / "w.yaml") << "schema_version: 1\nfield: {length_m: 100, width_m: 30}\n"
                                   "tractor: {travel_speed_m_s: 1.2, cusp_s: 3}\n";
  const auto r = tillsim("run " + (dir / "w.yaml").string() + " --summary-json -");
  ASSERT_EQ(r.rc, 0);
  EXPECT_NE(r.err.find("tillsim run: warning: tractor.cusp_s, tractor.travel_speed_m_s are read only by the kinematic time "
                       "model; this scenario's is paper (time_model.kind), so they change nothing\n"),
            std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("warning"), std::string::npos);  // stdout holds the JSON only
  EXPECT_EQ(r.out.front(), '{');
  // Under the model that reads them, nothing is said; the paper model's transfer speed under
  // kinematic is. The regressions are not: the closed form beside a kinematic run reads them.
  const auto k = tillsim("run " + (dir / "w.yaml").string() +
                         " --set time_model.kind=kinematic --set time_model.arc_speed_m_s=0.9 --set plan.peripheral=continuous");
  EXPECT_EQ(k.err.find("warning"), std::string::npos) << k.err;
  const auto p = tillsim("run " + (dir / "w.yaml").string() + " --set time_model.kind=kinematic --set time_model.transfer_speed_m_s=1");
  EXPECT_NE(p.err.find("warning: time_model.transfer_speed_m_s is read only by the paper time model"), std::string::npos) << p.err;
}

TEST(CliRunSummary, EveryReasonAKeyChangesNothingIsOneWarningLineOfItsOwn) {
  const fs::path dir = scratch() / "unread_more";
  fs::create_directories(dir);
  std::ofstream(dir / "w.yaml") << "schema_version: 1\nfield: {length_m: 100, width_m: 30, crs: EPSG:32652}\n"
                                   "plan: {fleet_entry_interval_s: 30}\n";
  const auto r = tillsim("validate " + (dir / "w.yaml").string());
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::string p = (dir / "w.yaml").string();
  EXPECT_EQ(r.err, p + ": warning: field.crs is read only with field.boundary_file (they choose a GIS file's feature and its "
                       "projection); this scenario's field is given by length_m and width_m, so it changes nothing\n" +
                       p + ": warning: plan.fleet_entry_interval_s is read only for a fleet of two machines or more (fleet:); "
                       "this scenario has one machine, so it changes nothing\n");
  EXPECT_EQ(r.out, p + ": ok\n");
}

TEST(CliRunSummary, AFleetThatRunWouldRefuseIsAnErrorOfTheFileForValidateAndRunAlike) {
  const fs::path dir = scratch() / "fleet_refused";
  fs::create_directories(dir);
  // `fleet:` on line 4, `  - {count: 1}` on 5, the tiller's entry at 6:5.
  std::ofstream(dir / "f.yaml") << "schema_version: 1\nfield: {length_m: 200, width_m: 50}\nplan: {peripheral: mixed}\n"
                                   "fleet:\n  - {count: 1}\n  - {implement: {kind: rotary_tiller}}\n";
  const std::string f = (dir / "f.yaml").string();
  const std::string why = f + ":6:5: fleet[1]: plan.peripheral: the mixed method works the headland corners with reverse-plowing "
                              "runs, which tillsim refuses for a rotary tiller (a rotary works forward only); semi_continuous has none\n";
  for (const char* command : {"validate ", "run "}) {
    const auto r = tillsim(command + f);
    EXPECT_EQ(r.rc, 3) << command << r.err;
    EXPECT_EQ(r.err, why) << command;
  }
  // With semi_continuous the tiller runs (an invalid file takes no override), and its outcome is
  // its own (the plow's is none).
  std::ofstream(dir / "ok.yaml") << "schema_version: 1\nfield: {length_m: 200, width_m: 50}\n"
                                    "fleet:\n  - {count: 1}\n  - {implement: {kind: rotary_tiller}}\n";
  const auto ok = tillsim("run " + (dir / "ok.yaml").string() + " --summary-json -");
  ASSERT_EQ(ok.rc, 0) << ok.err;
  const auto j = nlohmann::json::parse(ok.out);
  EXPECT_TRUE(j["rotary_tiller"].is_null());
  EXPECT_TRUE(j["agents"][0]["rotary_tiller"].is_null());
  EXPECT_EQ(j["agents"][1]["rotary_tiller"]["pitch_m"], 0.08);
}

TEST(CliRunSummary, ThePhysicalCornerDistanceIsRefusedWhereNoModelReadsIt) {
  const fs::path dir = scratch() / "corner";
  fs::create_directories(dir);
  const std::string plan = "plan: {peripheral: semi_continuous, corner_distance: physical}\n";
  std::ofstream(dir / "c.yaml") << "schema_version: 1\nfield: {length_m: 100, width_m: 30}\n" << plan << "time_model: {kind: kinematic}\n";
  const auto r = tillsim("validate " + (dir / "c.yaml").string());
  EXPECT_EQ(r.rc, 3);
  // Line 3, column 37: where the key corner_distance stands in the flow map.
  EXPECT_NE(r.err.find("c.yaml:3:37: plan.corner_distance: physical sets the corner distance the paper's regressions read"),
            std::string::npos) << r.err;
  // Under the paper model it acts (yc = d_k + r), so it is accepted; an override to kinematic is refused.
  std::ofstream(dir / "p.yaml") << "schema_version: 1\nfield: {length_m: 100, width_m: 30}\n" << plan;
  EXPECT_EQ(tillsim("validate " + (dir / "p.yaml").string()).rc, 0);
  const auto k = tillsim("validate " + (dir / "p.yaml").string() + " --set time_model.kind=kinematic");
  EXPECT_EQ(k.rc, 2);
  EXPECT_NE(k.err.find("--set time_model.kind=kinematic: plan.corner_distance: physical sets the corner distance"), std::string::npos) << k.err;
}

TEST(CliRunSummary, ARunWithoutANameIsTitledByItsFileName) {
  const fs::path f = scratch() / "my_field.yaml";
  std::ofstream(f) << "schema_version: 1\nfield: {width_m: 50, length_m: 200}\n";
  const auto r = tillsim("run " + f.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.out.rfind("tillsim run: my_field — field 50 m × 200 m", 0), 0u) << r.out;
}

}  // namespace

TEST(CliRunSummary, AnArcTighterThanTheTractorCanTurnIsFlaggedUnderPaperAndAnErrorUnderKinematic) {
  // r1 = 2 m < r = 2.65 m (the paper's Ford NAA): the continuous method's arcs cannot be driven.
  const std::string tight = " --set plan.arc_radius_m=2 --set clearance.mode=off";
  const auto r = tillsim("run " + kDefault + tight);
  ASSERT_EQ(r.rc, 0);
  const std::string why = "arc tighter than the tractor can turn: plan.arc_radius_m = 2 m < tractor.min_turn_radius_m = 2.65 m";
  EXPECT_NE(r.out.find("  continuous         15416.11 s  (4.28 h, 4.28 h/ha)  [does not fit: " + why + "]"), std::string::npos)
      << r.out;
  const auto j = nlohmann::json::parse(tillsim("run " + kDefault + tight + " --summary-json -").out);
  bool found = false;
  for (const auto& m : j.at("methods"))
    if (m.at("method") == "continuous") {
      found = true;
      EXPECT_EQ(m.at("flags"), nlohmann::json::array({why}));
    } else {
      EXPECT_TRUE(m.at("flags").empty());
    }
  EXPECT_TRUE(found);
  // Under kinematic the arcs are priced as driven, so the method cannot work the field: a located
  // error when it is asked for (the override's), and skipped with the reason under best.
  const auto k = tillsim("run " + kDefault + tight + " --set time_model.kind=kinematic --set plan.peripheral=continuous");
  EXPECT_EQ(k.rc, 2);
  EXPECT_NE(k.err.find("--set plan.arc_radius_m=2: " + why + "; the kinematic time model prices the arcs as driven"),
            std::string::npos) << k.err;
  const auto b = tillsim("run " + kDefault + tight + " --set time_model.kind=kinematic");
  EXPECT_EQ(b.rc, 0);
  EXPECT_NE(b.out.find("  continuous       skipped: " + why), std::string::npos) << b.out;
}
