// A time model added from outside the library: one class here and one register_time_model call.
// The schema, the engine and the command line (called in-process) then use it, with no change to
// the library.
#include <memory>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "cli.hpp"
#include "tillsim/core/diagnostic.hpp"
#include "tillsim/run/run.hpp"
#include "tillsim/scenario/load.hpp"
#include "tillsim/timing/time_model.hpp"

namespace tillsim {
namespace {

/// Every operation and every turn type takes the same time: a model simple enough that a run's
/// total is a count.
class PerOperation final : public timing::TimeModel {
 public:
  explicit PerOperation(double seconds) : seconds_(seconds) {}
  std::string_view name() const override { return "per_operation"; }
  double duration_s(const route::Operation&) const override { return seconds_; }
  std::optional<double> turn_s(turn::TurnType, double) const override { return seconds_; }
  bool needs_paths() const override { return false; }
  bool reads_transfer_length() const override { return false; }

 private:
  double seconds_;
};

constexpr double kSeconds = 10.0;

const bool kRegistered = [] {
  timing::register_time_model("per_operation", [](const timing::TimeModelDef&, const vehicle::TractorDef&,
                                                  const vehicle::ImplementDef&) { return std::make_unique<PerOperation>(kSeconds); });
  return true;
}();

const std::string kScenario = std::string(TILLSIM_SOURCE_DIR) + "/scenarios/paper/default.yaml";

TEST(RegisteredTimeModel, IsListedAfterTheBuiltInsAndRefusedTwiceOrBadlyNamed) {
  ASSERT_TRUE(kRegistered);
  EXPECT_EQ(timing::time_model_kinds(), (std::vector<std::string>{"paper", "kinematic", "per_operation"}));
  const auto make = [](const timing::TimeModelDef&, const vehicle::TractorDef&, const vehicle::ImplementDef&) {
    return std::make_unique<PerOperation>(1.0);
  };
  EXPECT_THROW(timing::register_time_model("per_operation", make), std::invalid_argument);
  EXPECT_THROW(timing::register_time_model("Per Operation", make), std::invalid_argument);
  EXPECT_THROW(timing::register_time_model("empty_factory", nullptr), std::invalid_argument);
}

TEST(RegisteredTimeModel, TheEngineTimesEveryOperationByIt) {
  const auto s = scenario::load_file(kScenario, {scenario::parse_override("time_model.kind=per_operation")});
  const auto r = run::simulate(s);
  for (const auto& m : r.methods) {
    // Hand: every operation weighs 1 in a discrete plan, so the total is 10 s per operation.
    EXPECT_DOUBLE_EQ(m.total_s, kSeconds * static_cast<double>(m.records.size())) << m.plan.method_name();
  }
}

TEST(RegisteredTimeModel, TheSchemaListsItAndTheCommandLineRunsIt) {
  try {
    (void)scenario::load_file(kScenario, {scenario::parse_override("time_model.kind=stopwatch")});
    FAIL() << "no error";
  } catch (const core::UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("paper, kinematic, per_operation"), std::string::npos) << e.what();
  }
  ::testing::internal::CaptureStdout();
  const int rc = cli::main({"tillsim", "run", kScenario, "--set", "time_model.kind=per_operation"});
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(rc, 0);
  // The chosen method's total as the engine gives it: 10 s per operation.
  const auto r = run::simulate(scenario::load_file(kScenario, {scenario::parse_override("time_model.kind=per_operation")}));
  const std::string total = fmt::format("method {}: total {:.2f} s", r.result().plan.method_name(), r.result().total_s);
  EXPECT_NE(out.find(total), std::string::npos) << out;
}

}  // namespace
}  // namespace tillsim
