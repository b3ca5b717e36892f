#pragma once
/// Shared pieces of the tillsim command line: exit codes, option validators, output helpers.

#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "tillsim/core/output_path.hpp"

namespace tillsim::scenario {
struct Override;
}

namespace tillsim::cli {

/// Exit codes of every subcommand (docs/cli.md).
enum ExitCode : int {
  kOk = 0,            ///< success
  kRuntimeError = 1,  ///< the run itself failed (e.g. an output file could not be written)
  kUsageError = 2,    ///< bad flag or value on the command line
  kInputError = 3,    ///< an input file (scenario, data) is invalid
  kCheckFailed = 4,   ///< the run completed but fails a check the scenario makes an error (clearance.mode: error)
};

/// Accepts a finite number > 0 (and ≥ min, ≤ max); names the allowed range otherwise.
[[nodiscard]] CLI::Validator positive_finite(double min = 0.0, double max = 1e4);

/// Accepts a finite number ≥ 0 and ≤ max.
[[nodiscard]] CLI::Validator non_negative_finite(double max = 1e4);

/// Prints "tillsim <sub>: <option>: <message>" to stderr.
void usage_error(std::string_view subcommand, std::string_view option, std::string_view message);

/// The `--set KEY=VALUE` overrides, parsed (a usage error names a malformed one).
[[nodiscard]] std::vector<scenario::Override> overrides(const std::vector<std::string>& sets);
/// The repeatable `--set KEY=VALUE`; one value per use, so `run --set k=v SCENARIO` leaves SCENARIO alone.
void add_set_option(CLI::App* sub, std::vector<std::string>& sets);

/// "--width-m" for the model member "width_m".
[[nodiscard]] std::string option_name(std::string_view member);

/// The PNG width a chart is written at unless --width says otherwise: the SVG's own 1080 px.
inline constexpr int kChartWidthPx = 1080;

/// A usage error naming `what` in a build without librsvg (no PNG).
void require_png(std::string_view what);

/// The check of every option that names an output (core::output_path_problem): a usage error when
/// the command line is parsed, so before any work.
[[nodiscard]] CLI::Validator output_path(core::OutputKind kind);

/// The check of every option that names an input file (core::input_path_problem).
[[nodiscard]] CLI::Validator input_path();

/// A chart's path: .svg, or .png unless this build has no librsvg (then that is refused too).
[[nodiscard]] CLI::Validator chart_path();

/// The file of a chart checked by chart_path: the SVG itself, or rendered `png_width_px` wide.
[[nodiscard]] std::string chart_file(const std::string& path, const std::string& svg, int png_width_px);

/// --width PX: a PNG chart's width (10…20000 px; the height in proportion).
void add_chart_width_option(CLI::App* sub, int& width_px);


}  // namespace tillsim::cli
