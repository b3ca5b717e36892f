// `tillsim report`: a scenario run as `tillsim run` runs it, written as one self-contained HTML page.
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "commands.hpp"
#include "run_support.hpp"
#include "tillsim/core/io.hpp"
#include "tillsim/core/parallel.hpp"
#include "tillsim/report/html_report.hpp"
#include "tillsim/report/report.hpp"

namespace tillsim::cli {
namespace {

struct ReportOptions {
  std::string scenario_path;
  std::vector<std::string> sets;
  std::string out_path;
  unsigned jobs = 0;
};

int report_command(const ReportOptions& o) {
  check_outputs("report", o.scenario_path, {{"--out " + o.out_path, o.out_path}});
  const Prepared prepared = prepare("report", o.scenario_path, o.sets, o.jobs);
  const scenario::Scenario& s = prepared.scenario;
  const run::RunResult result = run::simulate(s, {.jobs = o.jobs});
  const std::string title = report::title(s, o.scenario_path);
  const std::string page = report::html_report(s, result, {o.scenario_path, prepared.hash}, title);
  core::write_file_atomically(o.out_path, page);
  fmt::print("{}wrote {}\n", report::summary_text(s, result, title), o.out_path);
  // Written either way, as run's outputs are: the page shows where the footprint leaves the field.
  return clearance_exit("report", s, result, o.scenario_path);
}

}  // namespace

Runner add_report(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* sub = app.add_subcommand("report", "Simulate a scenario and write one self-contained HTML report");
  sub->add_option("scenario", o->scenario_path, "Scenario file (YAML)")->required()->check(input_path())->type_name("SCENARIO");
  add_set_option(sub, o->sets);
  sub->add_option("--out", o->out_path, "The HTML file to write")->required()->check(output_path({"a report", {".html"}}))->type_name("FILE.html");
  sub->add_option("-j,--jobs", o->jobs, "Threads for the driving-angle search and the replications (default: every core); the page does not depend on it")
      ->type_name("N")
      ->check(CLI::Range(1u, core::kMaxJobs));
  return [o] { return report_command(*o); };
}

}  // namespace tillsim::cli
