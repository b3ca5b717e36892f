// What `tillsim run` and `tillsim report` share (run_support.hpp).
#include "run_support.hpp"

#include <algorithm>
#include <optional>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "tillsim/plan/method.hpp"
#include "tillsim/report/report.hpp"
#include "tillsim/run/driving_angle.hpp"
#include "tillsim/run/headland.hpp"
#include "tillsim/scenario/echo.hpp"
#include "tillsim/scenario/load.hpp"

namespace tillsim::cli {
namespace {

namespace fs = std::filesystem;

/// With `best` and no plan that fits: the headland each method would need, when the search is
/// small enough to run here (it simulates every 1 cm of headland), else the command that finds it.
std::string needed_headlands(const scenario::Scenario& s, const std::string& path) {
  // The search's own bound on its work (widths × methods × each plan's): a few seconds here.
  constexpr double kBudget = 3e7;
  const auto range = run::headland_range(s, plan::methods().size());
  if (!range.problems.empty() || range.work > kBudget)
    return fmt::format("  no method's plan fits; `tillsim headland {}` finds the headland each would need\n", path);
  std::string out = "  no method's plan fits; the headland each would need (tillsim headland):\n";
  for (const auto& a : run::find_min_headland(s, std::nullopt).methods)
    out += a.min_headland_m ? fmt::format("    {:<16} {:.2f} m\n", a.method, *a.min_headland_m)
                            : fmt::format("    {:<16} none: {}\n", a.method, a.reason);
  return out;
}

}  // namespace

void check_outputs(std::string_view command, const std::string& scenario_path, const std::vector<OutputPath>& outs) {
  // The same file however it is spelled (d1/./path.svg, a symbolic link to it).
  auto same_file = [](const fs::path& p) {
    std::error_code ec;
    const fs::path c = fs::weakly_canonical(p, ec);
    return ec ? fs::absolute(p).lexically_normal() : c;
  };
  const fs::path input = same_file(scenario_path);
  for (std::size_t i = 0; i < outs.size(); ++i) {
    if (same_file(outs[i].second) == input)
      throw core::UsageError(fmt::format("tillsim {}: {}: would overwrite the scenario file {}", command, outs[i].first, scenario_path));
    for (std::size_t j = i + 1; j < outs.size(); ++j)
      if (same_file(outs[i].second) == same_file(outs[j].second))
        throw core::UsageError(fmt::format("tillsim {}: {} and {} both write {}: give each output a file of its own", command,
                                           outs[i].first, outs[j].first, outs[j].second.string()));
  }
}

Prepared prepare(std::string_view command, const std::string& scenario_path, const std::vector<std::string>& sets, unsigned jobs) {
  Prepared p{scenario::load_file(scenario_path, overrides(sets)), {}};
  for (const auto& w : scenario::warnings(p.scenario)) fmt::print(stderr, "tillsim {}: {}\n", command, w);
  p.hash = scenario::scenario_hash(p.scenario);
  run::settle_driving_angle(p.scenario, jobs);
  return p;
}

int clearance_exit(std::string_view command, const scenario::Scenario& s, const run::RunResult& result, const std::string& scenario_path) {
  const auto& c = result.result().clearance;
  if (s.clearance.mode == check::ClearanceMode::error && c.leaving > 0) {
    fmt::print(stderr, "tillsim {}: {} of {} operations of the {} plan leave the field or its margin (clearance.mode: error); {}", command,
               c.leaving, c.checked_ops, result.result().plan.method_name(), report::clearance_text(result.result()));
    if (s.plan.peripheral == plan::kBest) fmt::print(stderr, "{}", needed_headlands(s, scenario_path));
    return kCheckFailed;
  }
  if (const auto& flags = result.result().plan.flags; s.clearance.mode == check::ClearanceMode::error && !flags.empty()) {
    fmt::print(stderr, "tillsim {}: the {} plan does not fit (clearance.mode: error): {}\n", command, result.result().plan.method_name(),
               flags.front());
    return kCheckFailed;
  }
  return kOk;
}

}  // namespace tillsim::cli
