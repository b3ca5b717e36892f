// `tillsim run` and `tillsim validate`: scenarios through the discrete-event engine.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "commands.hpp"
#include "run_support.hpp"
#include "tillsim/core/io.hpp"
#include "tillsim/plan/method.hpp"
#include "tillsim/report/path_geojson.hpp"
#include "tillsim/report/report.hpp"
#include "tillsim/run/driving_angle.hpp"
#include "tillsim/run/headland.hpp"
#include "tillsim/run/run.hpp"
#include "tillsim/scenario/echo.hpp"
#include "tillsim/scenario/load.hpp"

namespace tillsim::cli {
namespace {

struct RunOptions {
  std::string scenario_path;
  std::vector<std::string> sets;
  std::string out_dir;
  std::string summary_json;  // a path, or "-" for standard output
  std::string svg_path;
  unsigned jobs = 0;
};

namespace fs = std::filesystem;

/// The files the options ask for, each with the option that asks.
std::vector<OutputPath> outputs(const RunOptions& o) {
  std::vector<OutputPath> outs;
  if (!o.out_dir.empty())
    for (const char* f : {"events.csv", "summary.json", "path.svg", "path.geojson", "replications.csv"}) outs.emplace_back("--out " + o.out_dir, fs::path(o.out_dir) / f);
  if (!o.svg_path.empty()) outs.emplace_back("--svg " + o.svg_path, o.svg_path);
  if (!o.summary_json.empty() && o.summary_json != "-") outs.emplace_back("--summary-json " + o.summary_json, o.summary_json);
  return outs;
}

/// With `best` and no plan that fits: the headland each method would need, when the search is
/// small enough to run here (it simulates every 1 cm of headland), else the command that finds it.
std::string needed_headlands(const scenario::Scenario& s, const std::string& path) {
  const double widths = (std::min(s.field.width_m, s.field.length_m) - s.implement.width_m) / 2 / 0.01;
  constexpr double kBudget = 3e7;  // widths × operations per plan × methods: a few seconds
  if (widths * plan::estimated_operations(run::plan_input(s)) * static_cast<double>(plan::methods().size()) > kBudget)
    return fmt::format("  no method's plan fits; `tillsim headland {}` finds the headland each would need\n", path);
  std::string out = "  no method's plan fits; the headland each would need (tillsim headland):\n";
  for (const auto& a : run::find_min_headland(s, std::nullopt).methods)
    out += a.min_headland_m ? fmt::format("    {:<16} {:.2f} m\n", a.method, *a.min_headland_m)
                            : fmt::format("    {:<16} none: {}\n", a.method, a.reason);
  return out;
}

int run(const RunOptions& o) {
  check_outputs("run", o.scenario_path, outputs(o));
  const Prepared prepared = prepare("run", o.scenario_path, o.sets, o.jobs);
  const scenario::Scenario& s = prepared.scenario;
  if (!o.out_dir.empty()) {
    std::error_code ec;
    fs::create_directories(o.out_dir, ec);
    if (ec) throw std::runtime_error(fmt::format("--out {}: cannot create the directory: {}", o.out_dir, ec.message()));
  }
  const run::RunResult result = run::simulate(s, {.jobs = o.jobs});
  const report::Provenance prov{o.scenario_path, prepared.hash};
  const std::string summary = report::summary_json(s, result, prov);
  const std::string title = report::title(s, o.scenario_path);
  // Every output file is written to a temporary first; none is replaced unless all could be written.
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  if (!o.out_dir.empty()) {
    files.emplace_back(std::filesystem::path(o.out_dir) / "events.csv", report::events_csv(result.result()));
    files.emplace_back(std::filesystem::path(o.out_dir) / "summary.json", summary);
    files.emplace_back(std::filesystem::path(o.out_dir) / "path.geojson", report::path_geojson(s.field, result.result()));
    if (result.result().replications) files.emplace_back(std::filesystem::path(o.out_dir) / "replications.csv", report::replications_csv(result));
  }
  if (!o.out_dir.empty() || !o.svg_path.empty()) {
    const std::string map = report::map_svg(s, result.result(), title);
    if (!o.out_dir.empty()) files.emplace_back(std::filesystem::path(o.out_dir) / "path.svg", map);
    if (!o.svg_path.empty()) files.emplace_back(o.svg_path, map);
  }
  const bool json_to_stdout = o.summary_json == "-";
  if (!o.summary_json.empty() && !json_to_stdout) files.emplace_back(o.summary_json, summary);
  core::write_files_atomically(files);
  if (json_to_stdout) {
    fmt::print("{}", summary);
    fmt::print(stderr, "{}", report::summary_text(s, result, title));
  } else {
    fmt::print("{}", report::summary_text(s, result, title));
    if (!o.out_dir.empty())
      fmt::print("wrote {0}/events.csv, {0}/summary.json, {0}/path.svg{1} and {0}/path.geojson\n", o.out_dir,
                 result.result().replications ? fmt::format(", {}/replications.csv", o.out_dir) : std::string());
  }
  // The outputs are written either way: they show where the footprint leaves the field.
  return clearance_exit("run", s, result, o.scenario_path);
}

struct ValidateOptions {
  std::vector<std::string> paths;
  std::vector<std::string> sets;
};

int validate(const ValidateOptions& o) {
  const auto ov = overrides(o.sets);
  int rc = kOk;
  for (const auto& p : o.paths) {
    try {
      const auto s = scenario::load_file(p, ov);
      fmt::print("{}: ok\n", p);
      if (const auto w = scenario::unread_keys_warning(s); !w.empty()) fmt::print(stderr, "{}: {}\n", p, w);
    } catch (const core::InputError& e) {
      for (const auto& d : e.diagnostics()) fmt::print(stderr, "{}\n", d.str());
      rc = kInputError;
    }
  }
  return rc;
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
  if (const auto w = scenario::unread_keys_warning(p.scenario); !w.empty()) fmt::print(stderr, "tillsim {}: {}\n", command, w);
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

Runner add_run(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand("run", "Simulate a scenario with the discrete-event engine");
  sub->add_option("scenario", o->scenario_path, "Scenario file (YAML)")->required()->type_name("SCENARIO");
  add_set_option(sub, o->sets);
  sub->add_option("--out", o->out_dir, "Write events.csv, summary.json, path.svg and path.geojson into DIR (created if missing)")
      ->type_name("DIR");
  sub->add_option("--summary-json", o->summary_json, "Write summary.json to PATH; '-' for standard output only")
      ->type_name("PATH");
  sub->add_option("--svg", o->svg_path, "Draw the field map of the chosen method to PATH (SVG)")->type_name("PATH");
  sub->add_option("-j,--jobs", o->jobs, "Threads for the driving-angle search and the replications (default: every core); the outputs do not depend on it")
      ->type_name("N")
      ->check(CLI::Range(1u, 1024u));
  return [o] { return run(*o); };
}

Runner add_validate(CLI::App& app) {
  auto o = std::make_shared<ValidateOptions>();
  CLI::App* sub = app.add_subcommand("validate", "Check scenario files without running them");
  sub->add_option("scenarios", o->paths, "Scenario files (YAML)")->required()->type_name("SCENARIO...");
  add_set_option(sub, o->sets);
  return [o] { return validate(*o); };
}

}  // namespace tillsim::cli
