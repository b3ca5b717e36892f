#pragma once
/// Outputs of a run: events.csv (one row per operation), summary.json, and a readable summary.
/// The engine never formats output; everything it produced is turned into text here.

#include <cstdint>
#include <optional>
#include <vector>
#include <string>
#include <string_view>

#include "tillsim/run/run.hpp"
#include "tillsim/scenario/scenario.hpp"

namespace tillsim::report {

/// What identifies the run in its outputs; nothing here varies between identical runs.
struct Provenance {
  std::string scenario_path;  ///< as given on the command line
  std::string scenario_hash;  ///< FNV-1a 64 of the resolved scenario, hex
};

/// One row of events.csv: an operation as it ran, or a fleet machine's wait before one.
struct EventRow {
  std::size_t seq = 0;  ///< the operation's index in the plan (a wait: the one it held)
  int agent = 0;
  std::string_view kind, part;
  double start_s = 0, end_s = 0, duration_s = 0, weight = 0, length_m = 0, interval_m = 0;
  std::string_view turn_type;
  int section = 0, lap = 0;
  double x0_m = 0, y0_m = 0, x1_m = 0, y1_m = 0, heading_rad = 0, worked_area_m2 = 0;
  std::optional<double> clearance_m;  ///< none for passes and when clearance is not checked
  std::string_view clearance_bund;
};

/// The column names of events.csv, in order.
[[nodiscard]] const std::vector<std::string_view>& event_columns();
/// The rows of events.csv, in its order: a fleet's in the order its operations started, each wait
/// before the operation it held. The views point into `r` and the program's tables.
[[nodiscard]] std::vector<EventRow> event_rows(const run::MethodResult& r);

/// events.csv of one method: seq,agent,kind,part,start_s,end_s,duration_s,weight,length_m,interval_m,
/// turn_type,section,lap,x0_m,y0_m,x1_m,y1_m,heading_rad,worked_area_m2,clearance_m,clearance_bund
/// (the last two empty for passes and when clearance is not checked).
[[nodiscard]] std::string events_csv(const run::MethodResult& r);

/// summary.json (2-space indented, keys in a fixed order).
[[nodiscard]] std::string summary_json(const scenario::Scenario& s, const run::RunResult& r, const Provenance& p);

/// The clearance lines of the readable summary: manoeuvres checked, how many leave the field over
/// which bund, and the worst.
[[nodiscard]] std::string clearance_text(const run::MethodResult& m);

/// What a run is called in its outputs: the scenario's name, else its file's name without the
/// extension ("scenario" when there is neither).
[[nodiscard]] std::string title(const scenario::Scenario& s, std::string_view scenario_path);

/// "4.30 h, 4.30 h/ha": a time in hours and in hours per hectare of the field.
[[nodiscard]] std::string hours_text(double total_s, double field_m2);

/// replications.csv of a stochastic run: replication,method,total_s and the breakdown (work_s,
/// turn_s, ...), a row per replication and method, in that order; the header only when the run
/// had no replications.
[[nodiscard]] std::string replications_csv(const run::RunResult& r);

/// The replications' lines of the readable summary: the spread of the chosen method's total and
/// breakdown, and, for best, how often each method would have been chosen.
[[nodiscard]] std::string replications_text(const scenario::Scenario& s, const run::RunResult& r);

/// A fleet's lines of the readable summary: the makespan, each machine's work and times, and how
/// close the machines came.
[[nodiscard]] std::string fleet_text(const run::MethodResult& m);

/// Why a method has no closed form beside it: the field's shape, or a method the paper has none for.
[[nodiscard]] std::string_view no_closed_form_reason(const scenario::Scenario& s);

/// The field map of `m` as `run --svg` draws it: the scenario's footprint and reach, headed by `title`.
[[nodiscard]] std::string map_svg(const scenario::Scenario& s, const run::MethodResult& m, const std::string& title);

/// The readable summary for the terminal, headed by `title`.
[[nodiscard]] std::string summary_text(const scenario::Scenario& s, const run::RunResult& r, std::string_view title);

}  // namespace tillsim::report
