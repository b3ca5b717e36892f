// Harness: a sweep file, read as `tillsim sweep` reads it; then its header and the rows of its first
// and last points, each a scenario run.
#include "fuzz_support.hpp"
#include "tillsim/sweep/part_files.hpp"
#include "tillsim/sweep/sweep.hpp"

namespace {
using namespace tillsim;

/// The CSV's column line; the meta.json a run writes beside it is made for the whole sweep and for
/// shard `last`.
std::string columns_line(const scenario::SweepDef& d, const sweep::Shard& last) {
  (void)sweep::meta_json(sweep::meta_of(d, last));
  return sweep::header_line(sweep::meta_of(d, sweep::Shard{}));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tillsim;
  if (size > fuzz::kMaxInputBytes) return 0;
  fuzz::expect_documented_errors([&] {
    // A relative `scenario:` resolves beside the sweep file: the working directory here.
    const scenario::SweepDef d = scenario::load_sweep_string(fuzz::text_of(data, size), "fuzz-sweep.yaml");
    const std::uint64_t points = d.points();
    fuzz::require(points >= 1, "a loaded sweep without points");
    const std::size_t columns = fuzz::csv_fields(columns_line(d, sweep::Shard{points - 1, points}));
    for (const std::uint64_t p : {std::uint64_t{0}, points - 1}) {
      // A point with problems is a skipped row, cheap; one without is run if it is small enough.
      std::vector<core::KeyProblem> problems;
      const scenario::Scenario s = sweep::scenario_at(d, p, &problems);
      if (problems.empty() && !fuzz::within_budget(s, s.clearance.mode != check::ClearanceMode::off)) continue;
      const std::string row = sweep::row(d, p);
      fuzz::require(!row.empty() && row.back() == '\n', "a sweep row without its newline");
      fuzz::require(fuzz::csv_fields(row) == columns, "a sweep row with other columns than its header");
    }
  });
  return 0;
}
