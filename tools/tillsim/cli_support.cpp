#include "cli_support.hpp"

#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "tillsim/core/parse.hpp"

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


}  // namespace tillsim::cli
