// plan.driving_angle_deg: best — the search keeps an angle no slower than any it scanned, gives the
// same answer on any number of threads, says so in the outputs, and is refused where the direction
// is not free.
#include <cmath>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tillsim/core/diagnostic.hpp"
#include "tillsim/report/report.hpp"
#include "tillsim/run/driving_angle.hpp"
#include "tillsim/run/run.hpp"
#include "tillsim/scenario/load.hpp"

namespace tillsim::run {
namespace {

// A 30 m × 60 m rectangle turned 30° from the axes (its long edges at 120°), the paper's machine.
const char* const kTurned =
    "schema_version: 1\n"
    "field: {headland_m: 7, boundary_m: [[0, 0], [25.980762, 15], [-4.019238, 66.961524], [-30, 51.961524]]}\n"
    "tractor: {min_turn_radius_m: 2.65}\n"
    "implement: {kind: moldboard_plow, width_m: 0.7, speed_m_s: 1.0}\n"
    "plan: {peripheral: semi_continuous, driving_angle_deg: best}\n";

double total_at(const std::string& angle) {
  auto s = scenario::load_string(kTurned, "turned.yaml", {scenario::parse_override("plan.driving_angle_deg=" + angle)});
  return simulate(s, {.summary_only = true}).result().total_s;
}

TEST(DrivingAngle, BestIsNoSlowerThanTheAnglesItScannedTheSameOnAnyNumberOfThreadsAndSaidSo) {
  auto s = scenario::load_string(kTurned, "turned.yaml");
  const auto given = s;
  settle_driving_angle(s, 1);
  // 180 whole degrees and the golden sections after them.
  EXPECT_GT(s.field.frame.angles_tried, 180);
  EXPECT_FALSE(s.plan.driving_angle_best);
  const auto r = simulate(s);
  const double best_s = r.result().total_s;
  // The world settles a scenario given to it unsettled, on every core: the same answer.
  EXPECT_EQ(simulate(given, {.summary_only = true}).result().total_s, best_s);
  // Against the default (the long edges, 120°) and a few whole degrees the scan tried.
  for (const char* a : {"120", "30", "0", "75", "150"}) EXPECT_LE(best_s, total_at(a)) << a << "°";
  // On the 0.01° grid, in [0, 180).
  const double a = s.field.frame.driving_angle_deg;
  EXPECT_GE(a, 0.0);
  EXPECT_LT(a, 180.0);
  EXPECT_NEAR(a * 100, std::round(a * 100), 1e-6);
  // The outputs say the angle was searched, and how.
  const std::string json = report::summary_json(s, r, {"turned.yaml", "0"});
  EXPECT_NE(json.find("\"driving_angle_search\""), std::string::npos);
  EXPECT_NE(json.find(fmt::format("\"angles_tried\": {}", s.field.frame.angles_tried)), std::string::npos);
  const std::string text = report::summary_text(s, r, "turned");
  EXPECT_NE(text.find(fmt::format("passes at {:.2f}° from east: the fastest of {} driving angles tried", a,
                                  s.field.frame.angles_tried)),
            std::string::npos)
      << text;
}

TEST(DrivingAngle, BestIsRefusedForAFieldGivenByItsSides) {
  const std::string yaml =
      "schema_version: 1\nfield: {headland_m: 7, length_m: 100, width_m: 50}\ntractor: {min_turn_radius_m: 2.65}\n"
      "implement: {width_m: 0.7}\nplan: {driving_angle_deg: best}\n";
  try {
    (void)scenario::load_string(yaml, "sides.yaml");
    FAIL() << "loaded";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("plan.driving_angle_deg: is best, which tries the directions of a field given as"),
              std::string::npos)
        << e.what();
  }
  // Neither a number nor best.
  try {
    (void)scenario::load_string(kTurned, "turned.yaml", {scenario::parse_override("plan.driving_angle_deg=bestest")});
    FAIL() << "loaded";
  } catch (const core::UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("must be a finite number of degrees or best (got bestest)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tillsim::run
