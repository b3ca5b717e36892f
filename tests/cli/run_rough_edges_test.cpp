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
  EXPECT_NE(r.out.find("  semi_continuous    15493.05 s  (4.30 h, 4.30 h/ha)  <- chosen"), std::string::npos) << r.out;
}

TEST(CliRunSummary, ARunWithoutANameIsTitledByItsFileName) {
  const fs::path f = scratch() / "my_field.yaml";
  std::ofstream(f) << "schema_version: 1\nfield: {width_m: 50, length_m: 200}\n";
  const auto r = tillsim("run " + f.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.out.rfind("tillsim run: my_field — field 50 m × 200 m", 0), 0u) << r.out;
}

}  // namespace
