#include "cli_support.hpp"

#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "tillsim/core/diagnostic.hpp"
#include "tillsim/core/parse.hpp"
#include "tillsim/report/png.hpp"
#include "tillsim/scenario/load.hpp"

namespace tillsim::cli {

CLI::Validator positive_finite(double min, double max) {
  return CLI::Validator(
      [min, max](std::string& s) -> std::string {
        const auto v = core::parse_number<double>(s);
        if (!v || !std::isfinite(*v) || *v <= 0.0) return fmt::format("must be a finite number > 0 (got '{}')", s);
        if (*v < min) return fmt::format("must be ≥ {:g} (got '{}')", min, s);
        if (*v > max) return fmt::format("must be ≤ {:g} (got '{}')", max, s);
        return {};
      },
      "NUMBER > 0");
}

CLI::Validator non_negative_finite(double max) {
  return CLI::Validator(
      [max](std::string& s) -> std::string {
        const auto v = core::parse_number<double>(s);
        if (!v || !std::isfinite(*v) || *v < 0.0) return fmt::format("must be a finite number ≥ 0 (got '{}')", s);
        if (*v > max) return fmt::format("must be ≤ {:g} (got '{}')", max, s);
        return {};
      },
      "NUMBER ≥ 0");
}

void require_png(std::string_view what) {
  if (!report::png_supported()) throw core::UsageError(fmt::format("{}: this tillsim was built without librsvg; write .svg", what));
}

CLI::Validator output_path(core::OutputKind kind) {
  std::string desc = kind.extensions.empty() ? "DIR" : "";
  for (const auto e : kind.extensions) desc += (desc.empty() ? "*" : "|*") + std::string(e);
  return CLI::Validator([kind = std::move(kind)](std::string& path) { return core::output_path_problem(path, kind); }, desc);
}

CLI::Validator input_path() {
  return CLI::Validator([](std::string& path) { return core::input_path_problem(path); }, "");
}

CLI::Validator chart_path() {
  return CLI::Validator(
      [](std::string& path) {
        std::string why = core::output_path_problem(path, {"a chart", {".svg", ".png"}});
        if (why.empty() && path.ends_with(".png") && !report::png_supported())
          why = fmt::format("this tillsim was built without librsvg; write .svg (got '{}')", path);
        return why;
      },
      "FILE.svg|FILE.png");
}

std::string chart_file(const std::string& path, const std::string& svg, int png_width_px) {
  return path.ends_with(".png") ? report::svg_to_png(svg, png_width_px) : svg;
}

void add_chart_width_option(CLI::App* sub, int& width_px) {
  sub->add_option("--width", width_px, fmt::format("A PNG's width in pixels (default {})", kChartWidthPx))
      ->check(CLI::Range(10, 20000))
      ->type_name("PX");
}

void usage_error(std::string_view subcommand, std::string_view option, std::string_view message) {
  fmt::print(stderr, "tillsim {}: {}: {}\n", subcommand, option, message);
}

std::string option_name(std::string_view member) {
  std::string s = "--";
  for (char ch : member) s += ch == '_' ? '-' : ch;
  return s;
}


std::vector<scenario::Override> overrides(const std::vector<std::string>& sets) {
  std::vector<scenario::Override> out;
  for (const auto& s : sets) out.push_back(scenario::parse_override(s));
  return out;
}

/// The repeatable `--set KEY=VALUE`; one value per use, so `run --set k=v SCENARIO` leaves SCENARIO alone.
void add_set_option(CLI::App* sub, std::vector<std::string>& sets) {
  sub->add_option("--set", sets, "Override one scenario key, e.g. --set field.width_m=28 (repeatable)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false)
      ->take_all();
}

}  // namespace tillsim::cli
