// A peripheral method added from outside the library, as a user would add one: one class here and
// one register_method call. `best`, the schema, the sweep's columns and the command line (called
// in-process) then offer it, with no change to the library.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "cli.hpp"
#include "tillsim/plan/method.hpp"
#include "tillsim/plan/planner.hpp"
#include "tillsim/run/run.hpp"
#include "tillsim/scenario/load.hpp"

namespace tillsim {
namespace {

/// Each end headland worked as one land of passes across the whole width W (corners included),
/// its turns in the side headlands' corners: the inner block lies between the end headlands.
class EndLands final : public plan::PeripheralMethod {
 public:
  std::string_view name() const override { return "end_lands"; }
  plan::InnerBlock inner_block() const override { return plan::InnerBlock::between_end_headlands; }
  void plan_periphery(plan::Planner& p) const override {
    for (std::size_t k = 0; k < p.end_bands(); ++k) p.band_strips(k, 0.0, static_cast<int>(k) + 1);
  }
};

/// Registered once for the whole test program, before any test runs.
const bool kRegistered = [] {
  plan::register_method(std::make_unique<EndLands>());
  return true;
}();

const std::string kScenario = std::string(TILLSIM_SOURCE_DIR) + "/scenarios/paper/default.yaml";

TEST(RegisteredMethod, IsListedAfterTheBuiltInsAndRefusedTwice) {
  ASSERT_TRUE(kRegistered);
  const auto all = plan::methods();
  ASSERT_EQ(all.size(), 5u);
  EXPECT_EQ(all[0]->name(), "mixed");
  EXPECT_EQ(all[4]->name(), "end_lands");
  EXPECT_THROW(plan::register_method(std::make_unique<EndLands>()), std::invalid_argument);
}

TEST(RegisteredMethod, BestSimulatesItAndItsPlanWorksTheWholeField) {
  scenario::Scenario s = scenario::load_file(kScenario);  // peripheral: best
  const auto r = run::simulate(s);
  ASSERT_EQ(r.methods.size(), 5u);
  const auto& m = r.methods[4];
  EXPECT_EQ(m.plan.method_name(), "end_lands");
  // Hand: inner 50 × 186 m plus two 50 × 7 m headlands, 10 strips of 0.7 m each: the whole 1 ha,
  // with the inner block's clipped last strip (0.3 m) plowed twice over 0.4 m × 186 m = 74.4 m²,
  // but for what placing the machine leaves: the strips beside the bunds (each such pass moved in
  // over its neighbour: as much plowed twice) and the ends of the headland passes, where the
  // tractor's front stops at the side bund.
  double beside_m2 = 0.0, placing_m2 = 0.0;
  for (const auto& n : m.area.unplowed) {
    EXPECT_NE(n.reason.find("passes"), std::string::npos) << n.reason;
    placing_m2 += n.area_m2;
    if (n.reason.find("passes beside a bund") != std::string::npos) beside_m2 += n.area_m2;
  }
  EXPECT_GT(placing_m2, beside_m2);  // the headland passes end short of the side bunds
  EXPECT_NEAR(m.area.unplowed_m2, placing_m2, 1e-9);
  EXPECT_NEAR(m.area.plowed_twice_m2, 74.4 + beside_m2, 1e-6);
  EXPECT_FALSE(m.closed_form.has_value());  // the paper has no formula for it
  EXPECT_GT(m.total_s, 0.0);
}

TEST(RegisteredMethod, TheSchemaAcceptsItsNameAndListsIt) {
  const auto s = scenario::load_file(kScenario, {scenario::parse_override("plan.peripheral=end_lands")});
  EXPECT_EQ(s.plan.peripheral, "end_lands");
  try {
    (void)scenario::load_file(kScenario, {scenario::parse_override("plan.peripheral=spiral")});
    FAIL() << "no error";
  } catch (const core::UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("continuous, end_lands, best"), std::string::npos) << e.what();
  }
}

TEST(RegisteredMethod, TheCommandLineRunsItInProcess) {
  ::testing::internal::CaptureStdout();
  const int rc = cli::main({"tillsim", "run", kScenario, "--set", "plan.peripheral=end_lands"});
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(rc, 0);
  EXPECT_NE(out.find("method end_lands: total"), std::string::npos) << out;
  EXPECT_NE(out.find("closed form (end_lands): none"), std::string::npos) << out;
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(cli::main({"tillsim", "run", kScenario}), 0);
  EXPECT_NE(::testing::internal::GetCapturedStdout().find("  end_lands "), std::string::npos);
}

TEST(RegisteredMethod, ASweepHasItsColumn) {
  const auto dir = std::filesystem::temp_directory_path() / ("tillsim_registered_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "w.yaml") << "schema_version: 1\nscenario: " << kScenario << "\naxes: {field.headland_m: [7, 8]}\n";
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  const int rc = cli::main({"tillsim", "sweep", (dir / "w.yaml").string(), "--out", (dir / "w.csv").string(), "-q"});
  (void)::testing::internal::GetCapturedStdout();
  (void)::testing::internal::GetCapturedStderr();
  ASSERT_EQ(rc, 0);
  std::ifstream csv(dir / "w.csv");
  std::string line, header;
  while (std::getline(csv, line))
    if (line.rfind("point,", 0) == 0) header = line;
  EXPECT_NE(header.find(",continuous_s,end_lands_s"), std::string::npos) << header;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tillsim
