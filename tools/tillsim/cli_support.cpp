#include "cli_support.hpp"

#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "tillsim/core/parse.hpp"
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
