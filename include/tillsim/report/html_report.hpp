#pragma once
/// A run as one self-contained HTML page (`tillsim report`): the scenario, the methods' times,
/// breakdowns, closed forms, efficiency and clearance, a chart of the breakdowns, the field map,
/// and what a field shape, a fleet or replications add. Every style and picture is inline; the
/// page reads nothing from the network and holds nothing that varies between identical runs.

#include <string>
#include <string_view>

#include "tillsim/report/report.hpp"
#include "tillsim/run/run.hpp"
#include "tillsim/scenario/scenario.hpp"

namespace tillsim::report {

/// The page, headed by `title`, with the chosen method's field map (report::map_svg).
[[nodiscard]] std::string html_report(const scenario::Scenario& s, const run::RunResult& r, const Provenance& p,
                                      std::string_view title);

}  // namespace tillsim::report
