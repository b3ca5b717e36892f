// Inputs a fuzzer or a new user found that the loader once hung on, accepted or mislocated. Each
// expected line and column is counted by hand in the text of the test (1-based); each limit is the
// one the loader documents (docs/reliability.md).
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "diagnostics_of.hpp"
#include "tillsim/core/io.hpp"
#include "tillsim/scenario/echo.hpp"
#include "tillsim/plan/plan.hpp"
#include "tillsim/report/report.hpp"
#include "tillsim/scenario/load.hpp"

namespace tillsim::scenario {
namespace {

using testing::diagnostics;
using testing::sweep_diagnostics;
using testing::usage_error;

const std::string kField = "schema_version: 1\nfield: {width_m: 50, length_m: 200}\n";

// yaml-cpp 0.7's LoadAll hands out the same empty document for ever on a stray comma (it never
// consumes the token); the loader must stop at once with a located error.
TEST(HostileInput, AStrayCommaIsASyntaxErrorNotAHang) {
  const std::string why = "syntax error: unexpected ',' (a comma separates items only inside [ ] or { })";
  EXPECT_EQ(diagnostics(","), std::vector<std::string>{"s.yaml:1:1: " + why});
  EXPECT_EQ(diagnostics(" ,"), std::vector<std::string>{"s.yaml:1:2: " + why});
  EXPECT_EQ(diagnostics("---\n,"), std::vector<std::string>{"s.yaml:2:1: " + why});
  EXPECT_EQ(diagnostics(kField + "---\n,\n"), std::vector<std::string>{"s.yaml:4:1: " + why});
  EXPECT_EQ(sweep_diagnostics(","), std::vector<std::string>{"w.yaml:1:1: " + why});
}

TEST(HostileInput, ASweepsBaseScenarioThatIsAStrayCommaIsReportedInItsFile) {
  const auto dir = std::filesystem::temp_directory_path() / ("tillsim_hostile_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "comma.yaml") << ",";
  const auto ds = sweep_diagnostics("schema_version: 1\nscenario: comma.yaml\naxes: {ratio: [1]}\n", (dir / "w.yaml").string());
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0], (dir / "comma.yaml").string() + ":1:1: syntax error: unexpected ',' (a comma separates items only inside [ ] or { })");
  std::filesystem::remove_all(dir);
}

TEST(HostileInput, BytesThatAreNotUtf8AreRefusedWhereTheyStand) {
  // Raw bytes: the first bad byte is the 8th of line 2 (after `name: "`).
  EXPECT_EQ(diagnostics("schema_version: 1\nname: \"\xff\xfe\x80\"\nfield: {width_m: 50, length_m: 200}\n"),
            std::vector<std::string>{"s.yaml:2:8: byte 0xff is not UTF-8: scenario and sweep files are UTF-8 text"});
  // A surrogate written as an escape is refused by the parser at the scalar.
  const auto ds = diagnostics("schema_version: 1\nname: \"\\ud800\"\nfield: {width_m: 50, length_m: 200}\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].rfind("s.yaml:2:", 0), 0u) << ds[0];
  // Through --set, the bytes are shown escaped and refused by the key's rule.
  EXPECT_EQ(usage_error(kField, {"tractor.name=\xff"}),
            "--set tractor.name=\\xff: must be UTF-8 text of at most 1000 bytes (got \\xff)");
}

TEST(HostileInput, ARepeatedKeyWrittenAsAnAliasIsReportedWhereTheAliasIs) {
  const std::string yaml = "schema_version: 1\nfield:\n  &k width_m: 30\n  length_m: 100\n  *k : 30\n";
  EXPECT_EQ(diagnostics(yaml), std::vector<std::string>{"s.yaml:5:3: field.width_m: duplicate key 'width_m' (first at line 3)"});
}

TEST(HostileInput, ATabIndentIsExplained) {
  const auto ds = diagnostics("schema_version: 1\nfield:\n\twidth_m: 30\n\tlength_m: 100\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_NE(ds[0].find("YAML indents with spaces, not tabs: line 3 starts with a tab"), std::string::npos) << ds[0];
}

TEST(HostileInput, AliasesCannotExpandWithoutBound) {
  // Ten aliases of ten aliases ...: 10^12 nodes if expanded; refused once the count passes the limit.
  std::string yaml = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 12; ++i) {
    yaml += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int j = 0; j < 10; ++j) yaml += (j ? ", *a" : "*a") + std::to_string(i - 1);
    yaml += "]\n";
  }
  const auto ds = diagnostics(yaml);
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_NE(ds[0].find("the document holds more than 200000 nodes (aliases included): refused"), std::string::npos) << ds[0];
  EXPECT_EQ(diagnostics("a: &a [*a]\n"), std::vector<std::string>{"s.yaml:1:8: an alias cannot stand inside the node its anchor names"});
}

TEST(HostileInput, InputFilesHaveASizeLimitAndAreNotReadPastIt) {
  // /dev/zero never ends; it is no regular file, so it is refused before anything is read.
  try {
    (void)load_file("/dev/zero");
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "/dev/zero: cannot open: is a character device, not a regular file");
  }
  // A regular file one byte over the scenario's 4 MiB is refused by its size.
  const std::string big = (std::filesystem::temp_directory_path() / ("tillsim_big_" + std::to_string(::getpid()) + ".yaml")).string();
  std::ofstream(big) << std::string((std::size_t{4} << 20) + 1, '#');
  try {
    (void)load_file(big);
    ADD_FAILURE() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.what(), big + ": larger than 4 MiB, the limit for this kind of input file: refused");
  }
  std::filesystem::remove(big);
  EXPECT_EQ(core::bytes_shown(std::size_t{64} << 20), "64 MiB");
}

TEST(HostileInput, LongTextIsRefusedAndQuotedShort) {
  const std::string name(1001, 'n');
  const auto ds = diagnostics("schema_version: 1\nname: " + name + "\nfield: {width_m: 50, length_m: 200}\n");
  ASSERT_EQ(ds.size(), 1u);
  // The message quotes 80 bytes of the value and its length, not the whole value.
  EXPECT_EQ(ds[0], "s.yaml:2:1: name: must be UTF-8 text of at most 1000 bytes (got " + std::string(80, 'n') + "… (1001 bytes))");
  EXPECT_EQ(load_string("schema_version: 1\nname: " + std::string(1000, 'n') + "\nfield: {width_m: 50, length_m: 200}\n", "s.yaml")
                .name.size(),
            1000u);
}

TEST(HostileInput, TheOtherKindOfFileSaysWhichCommandReadsIt) {
  EXPECT_EQ(diagnostics("schema_version: 1\nscenario: x.yaml\naxes: {ratio: [1, 2]}\n"),
            std::vector<std::string>{"s.yaml:1:1: this is a sweep file (it has 'axes'), not a scenario: run it with "
                                     "'tillsim sweep FILE --out RESULT.csv'"});
  EXPECT_EQ(sweep_diagnostics(kField),
            std::vector<std::string>{"w.yaml:1:1: this is a scenario file (it has 'field'), not a sweep: run it with "
                                     "'tillsim run FILE'; a sweep names it with 'scenario: FILE' and varies keys under 'axes'"});
}

TEST(HostileInput, AFieldThatNeedsTooManyOperationsIsRefusedBeforePlanning) {
  // 2·⌈2000/0.01⌉ + 16·⌈7/0.01⌉ + 16 = 411 216 operations estimated, over the 250 000 of a plan.
  const auto ds = diagnostics("schema_version: 1\nfield: {width_m: 2000, length_m: 2000, headland_m: 7}\n"
                              "implement: {width_m: 0.01}\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_NE(ds[0].find("s.yaml:3:13: implement.width_m: gives about 4.11e+05 operations per plan"), std::string::npos) << ds[0];
  static_assert(plan::kMaxOperations == 250'000);
}

// Speeds in km/h: the same scenario as in m/s (3.6 km/h per m/s), judged by the m/s key's rule.
TEST(Units, ASpeedInKmHIsTheSameScenarioAsInMS) {
  const Scenario in_m_s = load_string(kField + "implement: {speed_m_s: 0.7}\ntractor: {turn_speed_m_s: 1.5}\n", "s.yaml");
  const Scenario in_km_h = load_string(kField + "implement: {speed_km_h: 2.52}\ntractor: {turn_speed_km_h: 5.4}\n", "s.yaml");
  EXPECT_DOUBLE_EQ(in_km_h.implement.speed_m_s, 0.7);
  EXPECT_DOUBLE_EQ(in_km_h.tractor.turn_speed_m_s, 1.5);
  EXPECT_TRUE(was_given(in_km_h, &vehicle::ImplementDef::speed_m_s));
  EXPECT_EQ(scenario::scenario_hash(in_km_h), scenario::scenario_hash(in_m_s));
  // A list of gears too: 1.08 km/h = 0.3 m/s, 1.62 km/h = 0.45 m/s.
  const Scenario gears = load_string(kField + "implement: {kind: rotary_tiller, width_m: 1.6, body_width_m: 1.6, "
                                              "gears_km_h: [1.08, 1.62]}\n",
                                     "s.yaml");
  ASSERT_EQ(gears.implement.gears_m_s.size(), 2u);
  EXPECT_DOUBLE_EQ(gears.implement.gears_m_s[1], 0.45);
}

TEST(Units, OneSpeedGivenTwiceIsAnErrorAtTheSecond) {
  EXPECT_EQ(diagnostics(kField + "implement:\n  speed_m_s: 0.7\n  speed_km_h: 2.52\n"),
            std::vector<std::string>{"s.yaml:5:3: implement.speed_km_h: gives the same value as implement.speed_m_s (line 4): "
                                     "give only one of them"});
  // The m/s rule's bound, shown in km/h: 50 m/s = 180 km/h.
  EXPECT_EQ(diagnostics(kField + "tractor: {turn_speed_km_h: 900}\n"),
            std::vector<std::string>{"s.yaml:3:11: tractor.turn_speed_km_h: must be ≤ 180 (got 900)"});
  // An override in km/h replaces the file's m/s value.
  std::vector<Override> ov{parse_override("implement.speed_km_h=3.6")};
  EXPECT_DOUBLE_EQ(load_string(kField + "implement: {speed_m_s: 0.7}\n", "s.yaml", ov).implement.speed_m_s, 1.0);
}

}  // namespace
}  // namespace tillsim::scenario
