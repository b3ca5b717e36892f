// Harness: `tillsim report`'s options, one a line, on a small fixed scenario: `--out PATH` is
// checked by the rule every output option is (core::output_path_problem, as a report's .html),
// `-j N` sets the threads, any other line is a `--set KEY=VALUE` override. The scenario (the
// override harness's base) is loaded with the overrides as report loads it and, within the fuzz
// budget, simulated and written as the HTML page, with run's summary. The page must be whole UTF-8
// HTML, and with replications (the only work -j shares out once `best` angles are beyond the
// budget) the same for 1 thread as for 2 (docs/cli.md: the page does not depend on -j).
#include <charconv>
#include <vector>

#include "fuzz_support.hpp"
#include "tillsim/core/output_path.hpp"
#include "tillsim/core/utf8.hpp"
#include "tillsim/report/html_report.hpp"
#include "tillsim/run/driving_angle.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tillsim;
  if (size > fuzz::kMaxInputBytes) return 0;
  fuzz::expect_documented_errors([&] {
    std::vector<scenario::Override> overrides;
    unsigned jobs = 1;
    for (const auto line : fuzz::lines_of(fuzz::text_of(data, size))) {
      if (line.starts_with("--out ")) {
        const std::string why = core::output_path_problem(std::string(line.substr(6)), {"a report", {".html"}});
        fuzz::require(why.empty() || why.ends_with("')"), "an output path's refusal that does not end by quoting it");
        if (!why.empty()) return;  // a usage error: the command stops before any work
      } else if (line.starts_with("-j ")) {
        const std::string_view n = line.substr(3);
        if (std::from_chars(n.data(), n.data() + n.size(), jobs).ec != std::errc{} || jobs < 1 || jobs > 2) return;
      } else {
        overrides.push_back(scenario::parse_override(line));
      }
    }
    scenario::Scenario s = scenario::load_string(fuzz::kOverrideBase, "base.yaml", overrides);
    (void)scenario::warnings(s);
    const std::string hash = scenario::scenario_hash(s);
    if (!scenario::check(s).empty() || !fuzz::within_budget(s, s.clearance.mode != check::ClearanceMode::off)) return;
    run::settle_driving_angle(s, jobs);
    const std::string title = report::title(s, "base.yaml");
    std::string first;
    const std::vector<unsigned> threads = s.time_model.stochastic.replications > 0 ? std::vector<unsigned>{jobs, jobs == 1 ? 2u : 1u}
                                                                                   : std::vector<unsigned>{jobs};
    for (const unsigned j : threads) {
      const run::RunResult r = run::simulate(s, {.jobs = j});
      const std::string page = report::html_report(s, r, {"base.yaml", hash}, title);
      (void)report::summary_text(s, r, title);
      fuzz::require(page.starts_with("<!DOCTYPE html>\n") && page.ends_with("</html>\n"), "a page that is not whole");
      fuzz::require(!core::first_invalid_utf8(page), "a page that is not UTF-8");
      if (first.empty())
        first = page;
      else
        fuzz::require(page == first, "a page that depends on the threads");
    }
  });
  return 0;
}
