// Harness: a transcription of Table 1 as `tillsim table1 --printed` reads it, regenerated and
// judged cell by cell, and the first feasible cell simulated as the command simulates every cell.
#include "fuzz_support.hpp"
#include "tillsim/analytic/table1.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tillsim;
  if (size > fuzz::kMaxInputBytes) return 0;
  fuzz::expect_documented_errors([&] {
    const auto printed = analytic::parse_table1_csv(fuzz::text_of(data, size), "fuzz.csv");
    const auto rows = analytic::regenerate_table1(printed);
    fuzz::require(rows.size() == printed.size(), "regenerated rows are not one per printed cell");
    for (const auto& r : rows) (void)analytic::judge(r, false), (void)analytic::judge(r, true);
    (void)analytic::count(rows);
    for (const auto& r : rows) {
      if (!r.feasible) continue;
      scenario::Scenario s;  // the paper's setting, as tillsim table1 runs it
      s.field = field::rectangle(r.length_m, r.width_m, 7.0);
      s.plan.peripheral = plan::kBest;
      s.clearance.mode = check::ClearanceMode::off;
      if (fuzz::within_budget(s, false)) (void)run::simulate(s);
      break;
    }
  });
  return 0;
}
