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
#include "tillsim/core/parallel.hpp"
#include "tillsim/report/path_geojson.hpp"
#include "tillsim/report/report.hpp"
#include "tillsim/run/run.hpp"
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
      for (const auto& w : scenario::warnings(s)) fmt::print(stderr, "{}: {}\n", p, w);
    } catch (const core::InputError& e) {
      for (const auto& d : e.diagnostics()) fmt::print(stderr, "{}\n", d.str());
      rc = kInputError;
    }
  }
  return rc;
}

}  // namespace

Runner add_run(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand("run", "Simulate a scenario with the discrete-event engine");
  sub->add_option("scenario", o->scenario_path, "Scenario file (YAML)")->required()->check(input_path())->type_name("SCENARIO");
  add_set_option(sub, o->sets);
  sub->add_option("--out", o->out_dir, "Write events.csv, summary.json, path.svg and path.geojson into DIR (created if missing)")
      ->check(output_path({"", {}}))
      ->type_name("DIR");
  sub->add_option("--summary-json", o->summary_json, "Write summary.json to PATH; '-' for standard output only")
      ->check(output_path({"a summary", {".json"}, true}))
      ->type_name("PATH");
  sub->add_option("--svg", o->svg_path, "Draw the field map of the chosen method to PATH (SVG)")
      ->check(output_path({"a field map", {".svg"}}))
      ->type_name("PATH");
  sub->add_option("-j,--jobs", o->jobs, "Threads for the driving-angle search and the replications (default: every core); the outputs do not depend on it")
      ->type_name("N")
      ->check(CLI::Range(1u, core::kMaxJobs));
  return [o] { return run(*o); };
}

Runner add_validate(CLI::App& app) {
  auto o = std::make_shared<ValidateOptions>();
  CLI::App* sub = app.add_subcommand("validate", "Check scenario files without running them");
  sub->add_option("scenarios", o->paths, "Scenario files (YAML)")->required()->check(input_path())->type_name("SCENARIO...");
  add_set_option(sub, o->sets);
  return [o] { return validate(*o); };
}

}  // namespace tillsim::cli
