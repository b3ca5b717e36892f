#include "tillsim/analytic/table1.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <utility>

#include <fmt/format.h>

#include "tillsim/core/csv.hpp"
#include "tillsim/core/diagnostic.hpp"
#include "tillsim/core/parse.hpp"

namespace tillsim::analytic {

std::string_view name(Flag flag) {
  switch (flag) {
    case Flag::none: return "none";
    case Flag::rounding_slip: return "rounding_slip";
    case Flag::other_method: return "other_method";
    case Flag::digits_transposed: return "digits_transposed";
    case Flag::unit_disagrees_with_total: return "unit_disagrees_with_total";
    case Flag::unexplained: return "unexplained";
  }
  return "?";
}

// ---- Parsing ----------------------------------------------------------------------------------

namespace {
constexpr std::string_view kHeader = "l_over_w,area_m2,unit_s_per_1000m2,total_s";

std::optional<double> to_number(std::string_view s) {
  const auto v = core::parse_number<double>(s);
  if (!v || !std::isfinite(*v)) return std::nullopt;
  return v;
}
}  // namespace

std::vector<PrintedCell> parse_table1_csv(std::string_view text, const std::string& file_name) {
  std::vector<core::Diagnostic> errors;
  std::vector<PrintedCell> cells;
  std::set<std::pair<int, double>> seen;
  const core::CsvRowLimit limit{kMaxTable1Cells, "every cell is simulated three times"};
  for (const core::CsvRow& row : core::read_csv(text, kHeader, 4, file_name, errors, limit).rows) {
    const auto& fields = row.fields;
    auto error = [&](int i, std::string msg) { errors.push_back(core::at(file_name, fields[i], std::move(msg))); };
    PrintedCell cell;
    const auto k = to_number(fields[0].text);
    if (!k || *k < 1 || *k > 1000 || *k != std::floor(*k))
      error(0, fmt::format("l_over_w: must be a whole number from 1 to 1000 (got '{}')", fields[0].text));
    else
      cell.l_over_w = static_cast<int>(*k);
    const auto a = to_number(fields[1].text);
    if (!a || *a < kMinTable1AreaM2 || *a > kMaxTable1AreaM2)
      error(1, fmt::format("area_m2: must be a number from {:g} to {:g} (got '{}')", kMinTable1AreaM2, kMaxTable1AreaM2,
                           fields[1].text));
    else
      cell.area_m2 = *a;
    for (int i = 2; i < 4; ++i) {
      if (fields[i].text.empty()) continue;  // a blank cell of the paper
      const auto v = to_number(fields[i].text);
      const char* key = i == 2 ? "unit_s_per_1000m2" : "total_s";
      if (!v || *v < kMinPrintedS || *v > kMaxPrintedS) {
        error(i, fmt::format("{}: must be empty or a number from {:g} to {:g} (got '{}')", key, kMinPrintedS, kMaxPrintedS,
                             fields[i].text));
        continue;
      }
      (i == 2 ? cell.unit_s_per_1000m2 : cell.total_s) = *v;
    }
    if (k && a && !seen.insert({cell.l_over_w, cell.area_m2}).second)
      error(0, fmt::format("duplicate cell (L/W = {}, A = {:g} m²)", cell.l_over_w, cell.area_m2));
    cells.push_back(cell);
  }
  core::sort_by_position(errors);
  if (!errors.empty()) throw core::InputError(std::move(errors));
  return cells;
}

// ---- Regeneration -----------------------------------------------------------------------------

namespace {
double round_half_up(double x) { return std::floor(x + 0.5); }

std::string digits(double v) {
  std::string s = fmt::format("{:.0f}", v);
  std::sort(s.begin(), s.end());
  return s;
}

std::string_view equation(Method m) { return m == Method::mixed ? "(13)'" : "(14)'"; }
}  // namespace

Check judge(const Table1Row& row, bool is_unit) {
  const double per_1000 = row.printed.area_m2 / 1000.0;
  const auto& printed = is_unit ? row.printed.unit_s_per_1000m2 : row.printed.total_s;
  if (!printed) return {};
  const double p = *printed;
  const double f = is_unit ? row.published_unit_s_per_1000m2 : row.published.best_s();
  const double d = p - f;
  if (std::abs(d) <= 0.5) return {};

  const Method best = row.published.best;
  const Method other = best == Method::mixed ? Method::semi_continuous : Method::mixed;
  const double other_total = other == Method::mixed ? row.published.mixed_s : row.published.semi_continuous_s;
  const double other_value = is_unit ? other_total / per_1000 : other_total;
  if (std::abs(p - other_value) <= 0.5)
    return {Flag::other_method,
            fmt::format("printed {:.0f} is the {} {} value {:.1f}, not the minimum {} {} {:.1f} (E23)", p,
                        name(other), equation(other), other_value, name(best), equation(best), f)};
  const double rounded = round_half_up(f);
  if (rounded != p && digits(rounded) == digits(p))
    return {Flag::digits_transposed,
            fmt::format("digits transposed: the formula gives {:.1f}, printed {:.0f} for {:.0f} (E23)", f, p, rounded)};
  if (std::abs(d) < 1.0)
    return {Flag::rounding_slip,
            fmt::format("rounding slip: printed {:.0f}, formula {:.2f} (|Δ| = {:.2f} < 1)", p, f, std::abs(d))};
  if (is_unit && row.printed.total_s) {
    const double from_total = *row.printed.total_s / per_1000;
    if (std::abs(from_total - p) > 0.5 && std::abs(from_total - f) <= 0.5)
      return {Flag::unit_disagrees_with_total,
              fmt::format("printed {:.0f} but its own printed total gives {:.0f}/{:g} = {:.1f}, as does the "
                          "formula {:.1f} (E23)",
                          p, *row.printed.total_s, per_1000, from_total, f)};
  }
  return {Flag::unexplained, fmt::format("printed {:.0f}, formula {:.2f}: no known cause", p, f)};
}

std::vector<Table1Row> regenerate_table1(const std::vector<PrintedCell>& printed) {
  const Coefficients c{};
  std::vector<Table1Row> rows;
  rows.reserve(printed.size());
  for (const PrintedCell& cell : printed) {
    Table1Row r;
    r.printed = cell;
    // The author used exact W = √(A/K), L = A/W: they reproduce 83 of the 88 printed totals
    // (docs/validation.md §1).
    r.width_m = std::sqrt(cell.area_m2 / cell.l_over_w);
    r.length_m = cell.area_m2 / r.width_m;
    const Layout f{.width_m = r.width_m, .length_m = r.length_m, .headland_m = 7.0, .section_m = 7.0};
    r.feasible = layout_problems(c, f).empty();
    r.published = *published_totals(c, f);
    r.published_unit_s_per_1000m2 = r.published.best_s() / (cell.area_m2 / 1000.0);
    if (r.feasible) {
      r.exact = method_totals(c, f, Variant::exact);
      r.repaired = method_totals(c, f, Variant::repaired);
    }
    r.total_check = judge(r, false);
    r.unit_check = judge(r, true);
    rows.push_back(std::move(r));
  }
  return rows;
}

Table1Counts count(const std::vector<Table1Row>& rows) {
  Table1Counts n;
  for (const auto& r : rows) {
    if (!r.printed.total_s && !r.printed.unit_s_per_1000m2) {
      ++n.blank;
      if (!r.feasible) ++n.blank_infeasible;
    }
    if (r.printed.total_s) ++(r.total_check.flag == Flag::none ? n.totals_matching : n.totals_flagged);
    if (r.printed.unit_s_per_1000m2) ++(r.unit_check.flag == Flag::none ? n.units_matching : n.units_flagged);
  }
  return n;
}

}  // namespace tillsim::analytic
