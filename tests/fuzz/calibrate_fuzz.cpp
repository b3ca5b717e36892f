// Harness: measurements as `tillsim calibrate --data` reads them, then every fit the command makes:
// each series' line, each turn type's kinematic fit and the joint one. A fit the data cannot
// support is skipped there (std::invalid_argument, reported as such), so it is here.
#include <map>
#include <stdexcept>
#include <vector>

#include "fuzz_support.hpp"
#include "tillsim/timing/calibrate.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tillsim;
  if (size > fuzz::kMaxInputBytes) return 0;
  fuzz::expect_documented_errors([&] {
    const auto all = timing::parse_measurements(fuzz::text_of(data, size), "fuzz.csv");
    std::map<std::string, std::vector<timing::Measurement>> by;
    for (const auto& m : all) by[m.series].push_back(m);
    std::vector<timing::Measurement> turns;
    for (const auto& s : timing::turn_series())
      for (const auto& m : by[s]) turns.push_back(m);
    auto skippable = [](auto&& fit) {
      try {
        fit();
      } catch (const std::invalid_argument&) {
      }
    };
    for (const auto& series : by)  // a lambda cannot capture a structured binding in clang 14
      if (series.second.size() >= 3) skippable([&] { (void)timing::fit_line(series.second); });
    for (const double radius_m : {2.65, 0.5}) {
      for (const auto& s : timing::turn_series())
        skippable([&] { (void)timing::fit_turn_kinematic(timing::turn_of_series(s), by[s], radius_m); });
      skippable([&] {
        vehicle::TractorDef base;
        base.min_turn_radius_m = radius_m;
        (void)timing::tractor_from(timing::fit_joint_kinematic(turns, radius_m), base);
      });
    }
  });
  return 0;
}
