#pragma once
/// What every harness shares: the input as text, the documented errors taken as the normal answer
/// to bad input (anything else escapes and is a finding), and a scenario run as `tillsim run` does
/// it, within a work budget.

#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "tillsim/core/diagnostic.hpp"
#include "tillsim/field/field.hpp"
#include "tillsim/scenario/echo.hpp"
#include "tillsim/report/field_map.hpp"
#include "tillsim/report/report.hpp"
#include "tillsim/run/run.hpp"
#include "tillsim/scenario/load.hpp"
#include "tillsim/vehicle/footprint.hpp"

namespace tillsim::fuzz {

/// Inputs longer than this are skipped: the shipped files are a few KiB, and a longer input only
/// slows each run without reaching code a shorter one cannot.
inline constexpr std::size_t kMaxInputBytes = 64 * 1024;

inline std::string_view text_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// The paper's setting on a small field, every method: the base that the `--set` lines of the
/// override and report harnesses change.
inline constexpr std::string_view kOverrideBase = R"(schema_version: 1
name: override base
field: {length_m: 100, width_m: 50, headland_m: 7}
plan: {peripheral: best}
)";

/// The lines of `text`, without their newlines (a last line without one included).
inline std::vector<std::string_view> lines_of(std::string_view text) {
  std::vector<std::string_view> out;
  while (!text.empty()) {
    const auto end = text.find('\n');
    out.push_back(text.substr(0, end));
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
  }
  return out;
}

/// Fields of one CSV line (up to its newline); a quoted field's commas and newlines are its own.
inline std::size_t csv_fields(std::string_view line) {
  std::size_t n = 1;
  bool quoted = false;
  for (const char c : line) {
    if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted)
      ++n;
    else if (c == '\n' && !quoted)
      break;
  }
  return n;
}

/// A file `name` in a directory of this process's own (removed at exit), rewritten with `text` for
/// every input: for the readers that take a path.
inline std::string scratch_file(const char* harness, const char* name, std::string_view text) {
  struct ScratchDir {
    std::filesystem::path path;
    explicit ScratchDir(const char* harness)
        : path(std::filesystem::temp_directory_path() / (std::string("tillsim_fuzz_") + harness + "_" + std::to_string(::getpid()))) {
      std::filesystem::create_directories(path);
    }
    ~ScratchDir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const ScratchDir dir(harness);
  const auto path = dir.path / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  return path.string();
}

/// A broken promise of the library. Thrown past the harness, as any undocumented exception is: the
/// replay names it and goes on to the next input, libFuzzer stops on it (an uncaught exception).
class Broken : public std::logic_error {
 public:
  explicit Broken(const char* what) : std::logic_error(std::string("broken promise: ") + what) {}
};

inline void require(bool ok, const char* what) {
  if (!ok) throw Broken(what);
}

/// An input error must say where and what: at least one diagnostic, none with an empty message.
inline void check_diagnostics(const core::InputError& e) {
  require(!e.diagnostics().empty(), "InputError without a diagnostic");
  for (const auto& d : e.diagnostics()) {
    require(!d.message.empty(), "a diagnostic without a message");
    require(d.line >= 0 && d.col >= 0, "a diagnostic at a negative position");
  }
}

/// Runs `f`; core::InputError (exit 3) and core::UsageError (exit 2) are the documented answers to
/// bad input. Any other exception leaves the harness: libFuzzer and the replay report it.
template <class F>
void expect_documented_errors(F&& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    check_diagnostics(e);
  } catch (const core::UsageError& e) {
    require(*e.what() != '\0', "UsageError without a message");
  }
}

/// Whether a scenario is small enough to simulate inside a fuzz run (milliseconds, not minutes).
/// The loader's ranges admit a 10 km square worked 1 cm at a time; such inputs test the planner's
/// speed, not its correctness, and are left to the loader's own limits.
inline bool within_budget(const scenario::Scenario& s, bool clearance) {
  const tillsim::field::Rect box = tillsim::field::extent(s.field);  // a shape's bounding box, not its mean sides
  const double passes = (box.width() + box.height()) / s.implement.width_m;
  // A polygon is cut by GEOS line by line, and its clearance samples every manoeuvre against each
  // of its edges (no closed form): it costs some hundred times a rectangle of its size.
  const bool polygon = tillsim::field::is_polygon(s.field);
  if (!(passes <= (polygon ? 300 : 2000))) return false;
  // And its planner cuts every line of passes against every vertex: a 1000-vertex circle of 285
  // passes takes 3.6 s in Release, ten times that under the sanitizers.
  if (polygon && passes * static_cast<double>(s.field.framed_m.size()) > 3e4) return false;
  // `best` runs the field at some 190 angles: the load and its check are fuzzed, the search not.
  if (s.plan.driving_angle_best) return false;
  // Every replication drives every operation again: a few hundred fuzz the same code as many.
  if (s.time_model.stochastic.replications > 300) return false;
  // A fleet's separation compares every pair of machines along their paths.
  int machines = 0;
  for (const auto& e : s.fleet) machines += e.count;
  if (machines > 3) return false;
  if (!clearance) return true;
  // Every manoeuvre is swept at step_m: about a turn's length per pass, the turn's size set by the
  // radius, the vehicle and the headland.
  const double turn_m = 8 * (s.tractor.min_turn_radius_m + s.tractor.length_m + s.implement.length_m +
                             s.implement.hitch_offset_m + s.field.headland_m);
  const double edges = polygon ? static_cast<double>(s.field.framed_m.size()) : 1.0;
  return passes * turn_m / s.clearance.step_m * edges <= (polygon ? 5e4 : 1e6);  // the 1 ha default: 4·10⁵, 0.05 s in Release
}

/// Simulates `s` as `tillsim run` does and renders every output it writes: with the clearance off,
/// then with it on (report: every manoeuvre measured, none failing the run).
inline void run_scenario(scenario::Scenario s, const std::string& file) {
  for (const auto mode : {check::ClearanceMode::off, check::ClearanceMode::report}) {
    s.clearance.mode = mode;
    if (!scenario::check(s).empty() || !within_budget(s, mode != check::ClearanceMode::off)) continue;
    const run::RunResult r = run::simulate(s);
    require(!r.methods.empty() && r.chosen < r.methods.size(), "a run without a chosen method");
    const report::Provenance prov{file, scenario::scenario_hash(s)};
    const std::string title = report::title(s, file);
    (void)report::summary_json(s, r, prov);
    (void)report::summary_text(s, r, title);
    (void)report::events_csv(r.result());
    (void)report::replications_csv(r);
    if (mode != check::ClearanceMode::off)
      (void)report::field_map_svg(s.field, r.result(), vehicle::make_footprint(s.tractor, s.implement),
                                  vehicle::reach(s.tractor, s.implement), title);
  }
}

}  // namespace tillsim::fuzz
