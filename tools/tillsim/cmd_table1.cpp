// `tillsim table1`: Table 1 of Ong & Lee as printed, side by side with the formulas, every slip flagged.
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "commands.hpp"
#include "tillsim/analytic/table1.hpp"
#include "tillsim/core/io.hpp"
#include "tillsim/run/run.hpp"

namespace tillsim::cli {
namespace {

using analytic::Method;
using analytic::Table1Row;
using analytic::Variant;

struct Options {
  Variant variant = Variant::published;
  std::string csv_path;
  std::string printed_path;  // empty: the built-in transcription
};

std::string opt(const std::optional<double>& v, int decimals) {
  return v ? fmt::format("{:.{}f}", *v, decimals) : std::string();
}

/// A CSV field, quoted when it holds a comma or a quote.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

/// The engine's results for one cell: the paper's setting with `peripheral: best`. Only the totals
/// are kept, so memory stays a few numbers a cell however large the fields.
struct Simulated {
  std::string discrete_method;  ///< both mixed strips, whole passes
  double discrete_s = 0;
  double fractional_s = 0;    ///< the closed form's accounting, both strips: equals repaired
  double fractional_1_s = 0;  ///< the same with the paper's single mixed strip: equals exact
};

std::optional<Simulated> simulate(const Table1Row& r) {
  if (!r.feasible) return std::nullopt;
  scenario::Scenario s;  // every default is the paper's setting
  s.field = field::rectangle(r.length_m, r.width_m, 7.0);
  s.plan.peripheral = plan::kBest;
  s.clearance.mode = check::ClearanceMode::off;  // a bulk comparison of times: no footprint sweeps
  const run::Options totals_only{.summary_only = true};  // the same numbers, without paths
  const run::RunResult discrete = run::simulate(s, totals_only);
  Simulated out{std::string(discrete.result().plan.method_name()), discrete.result().total_s, 0, 0};
  s.accounting = plan::Accounting::fractional;
  out.fractional_s = run::simulate(s, totals_only).result().total_s;
  s.plan.mixed_headland_strips = 1;
  out.fractional_1_s = run::simulate(s, totals_only).result().total_s;
  return out;
}

/// The chosen variant's best method and total; empty for an infeasible cell outside `published`.
std::optional<std::pair<Method, double>> variant_best(const Table1Row& r, Variant v) {
  if (v == Variant::published) return std::pair{r.published.best, r.published.best_s()};
  const auto& t = v == Variant::exact ? r.exact : r.repaired;
  if (!t) return std::nullopt;
  return std::pair{t->best, (*t)[t->best]};
}

std::string csv(const std::vector<Table1Row>& rows, const std::vector<std::optional<Simulated>>& sims) {
  // The first nine columns are fixed (scripts read them by position); later columns are appended,
  // never inserted.
  std::string out =
      "l_over_w,area_m2,width_m,length_m,printed_unit_s_per_1000m2,printed_total_s,formula_method,"
      "formula_unit_s_per_1000m2,formula_total_s,feasible,published_mixed_s,published_semi_continuous_s,"
      "total_flag,total_reason,unit_flag,unit_reason";
  for (Variant v : {Variant::exact, Variant::repaired}) {
    out += fmt::format(",{0}_method,{0}_total_s", analytic::name(v));
    for (Method m : analytic::kAllMethods) out += fmt::format(",{}_{}_s", analytic::name(v), analytic::name(m));
  }
  out += ",discrete_method,discrete_total_s,discrete_minus_formula_s,discrete_vs_printed_pct,fractional_total_s,"
         "fractional_minus_repaired_s,fractional_one_strip_total_s,fractional_one_strip_minus_exact_s";
  out += '\n';
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    out += fmt::format("{},{:.0f},{:.6f},{:.6f},{},{},{},{:.6f},{:.6f},{},{:.6f},{:.6f},{},{},{},{}", r.printed.l_over_w,
                       r.printed.area_m2, r.width_m, r.length_m, opt(r.printed.unit_s_per_1000m2, 0),
                       opt(r.printed.total_s, 0), analytic::name(r.published.best), r.published_unit_s_per_1000m2,
                       r.published.best_s(), r.feasible ? "true" : "false", r.published.mixed_s,
                       r.published.semi_continuous_s, analytic::name(r.total_check.flag),
                       csv_field(r.total_check.reason), analytic::name(r.unit_check.flag),
                       csv_field(r.unit_check.reason));
    for (const auto* t : {&r.exact, &r.repaired}) {
      if (!*t) {
        out += ",,,,,,";
        continue;
      }
      const auto& mt = **t;
      out += fmt::format(",{},{:.6f}", analytic::name(mt.best), mt[mt.best]);
      for (Method m : analytic::kAllMethods) out += fmt::format(",{:.6f}", mt[m]);
    }
    if (const auto& sim = sims[i]) {
      const double frac = sim->fractional_s, frac1 = sim->fractional_1_s;
      out += fmt::format(",{},{:.6f},{:.6f},{},{:.6f},{:.6f},{:.6f},{:.6f}", sim->discrete_method, sim->discrete_s,
                         sim->discrete_s - r.published.best_s(),
                         r.printed.total_s ? fmt::format("{:.4f}", (sim->discrete_s / *r.printed.total_s - 1) * 100) : "",
                         frac, frac - (*r.repaired)[r.repaired->best], frac1, frac1 - (*r.exact)[r.exact->best]);
    } else {
      out += ",,,,,,,,";
    }
    out += '\n';
  }
  return out;
}

/// "mixed", "back", "semi", "cont": short names for the table (analytic and plan name methods alike).
std::string_view short_name(std::string_view method) {
  if (method == "semi_continuous") return "semi";
  if (method == "continuous") return "cont";
  return method;
}

void print_table(const std::vector<Table1Row>& rows, const std::vector<std::optional<Simulated>>& sims, Variant v) {
  fmt::print("Table 1 of Ong & Lee (s per 10 a and total s), printed against the {} formulas{}\n",
             analytic::name(v),
             v == Variant::published ? " (the smaller of (13)' and (14)')" : " (the fastest of all four methods)");
  fmt::print("W = sqrt(A/K), L = A/W; flags judge the printed values against the published formulas (|Δ| > 0.5)\n\n");
  fmt::print("{:>4} {:>6} {:>7} {:>7} | {:>6} {:>6} | {:<6} {:>8} {:>9} | {:>7} {:>7} | {:<5} {:>9} {:>7} {:>9} {:>7} | {}\n",
             "L/W", "A m2", "W m", "L m", "unit", "total", "method", "unit", "total", "d unit", "d total", "sim", "discrete",
             "d-f", "fraction", "f-rep", "flag");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const auto best = variant_best(r, v);
    const double per_1000 = r.printed.area_m2 / 1000.0;
    std::string method, unit, total, du, dt;
    if (best) {
      method = short_name(analytic::name(best->first));
      unit = fmt::format("{:.1f}", best->second / per_1000);
      total = fmt::format("{:.1f}", best->second);
      if (r.printed.unit_s_per_1000m2) du = fmt::format("{:+.1f}", *r.printed.unit_s_per_1000m2 - best->second / per_1000);
      if (r.printed.total_s) dt = fmt::format("{:+.1f}", *r.printed.total_s - best->second);
    }
    std::string flag;
    if (!r.printed.total_s && !r.printed.unit_s_per_1000m2)
      flag = r.feasible ? "blank in the paper (W < 18 m)" : "blank; infeasible: W - 2l < b";
    if (r.total_check.flag != analytic::Flag::none) flag += fmt::format("total: {} ", analytic::name(r.total_check.flag));
    if (r.unit_check.flag != analytic::Flag::none) flag += fmt::format("unit: {}", analytic::name(r.unit_check.flag));
    // The engine: discrete total and its difference from the published formula; fractional total
    // and its difference from the repaired closed form (0 up to rounding).
    std::string sim_method, sim_total, sim_diff, sim_frac, frac_diff;
    if (const auto& sim = sims[i]) {
      const double frac = sim->fractional_s;
      sim_method = short_name(sim->discrete_method);
      sim_total = fmt::format("{:.1f}", sim->discrete_s);
      sim_diff = fmt::format("{:+.1f}", sim->discrete_s - r.published.best_s());
      sim_frac = fmt::format("{:.1f}", frac);
      frac_diff = fmt::format("{:+.1f}", frac - (*r.repaired)[r.repaired->best]);
    }
    fmt::print("{:>4} {:>6.0f} {:>7.2f} {:>7.2f} | {:>6} {:>6} | {:<6} {:>8} {:>9} | {:>7} {:>7} | {:<5} {:>9} {:>7} {:>9} {:>7} | {}\n",
               r.printed.l_over_w, r.printed.area_m2, r.width_m, r.length_m, opt(r.printed.unit_s_per_1000m2, 0),
               opt(r.printed.total_s, 0), method, unit, total, du, dt, sim_method, sim_total, sim_diff, sim_frac, frac_diff,
               flag);
  }

  fmt::print("\nFlagged printed values (against the published formulas):\n");
  for (const auto& r : rows) {
    for (const auto* c : {&r.total_check, &r.unit_check}) {
      if (c->flag == analytic::Flag::none) continue;
      fmt::print("  {} (L/W {}, A {:.0f}): {}\n", c == &r.total_check ? "total" : "unit ", r.printed.l_over_w,
                 r.printed.area_m2, c->reason);
    }
  }
  if (v != Variant::published) {
    double lo = 1e300, hi = -1e300;
    int changed = 0, cells = 0;
    for (const auto& r : rows) {
      const auto best = variant_best(r, v);
      if (!r.printed.total_s || !best) continue;
      const double rel = (best->second - *r.printed.total_s) / *r.printed.total_s * 100.0;
      lo = std::min(lo, rel);
      hi = std::max(hi, rel);
      ++cells;
      if (best->first != r.published.best) ++changed;
    }
    if (cells > 0)
      fmt::print("\n{} vs printed totals over {} printed cells: {:+.2f} % ... {:+.2f} %; method differs from the "
                 "published choice in {} cells\n",
                 analytic::name(v), cells, lo, hi, changed);
  }
  double lo = 1e300, hi = -1e300, frac_dev = 0.0;
  int simulated = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (!sims[i] || !rows[i].printed.total_s) continue;
    ++simulated;
    const double rel = (sims[i]->discrete_s / *rows[i].printed.total_s - 1) * 100;
    lo = std::min(lo, rel);
    hi = std::max(hi, rel);
    const auto& rep = *rows[i].repaired;
    frac_dev = std::max(frac_dev, std::abs(sims[i]->fractional_s - rep[rep.best]));
  }
  if (simulated > 0)
    fmt::print("\nsimulated (paper's setting, peripheral: best, both mixed strips), {} printed cells: discrete {:+.2f} % "
               "... {:+.2f} % of the printed totals; fractional accounting = the repaired closed form to {:.1e} s\n",
               simulated, lo, hi, frac_dev);
  const auto n = analytic::count(rows);
  fmt::print("\ntotals: {} matching, {} flagged; units: {} matching, {} flagged; {} blank cells ({} infeasible: W - 2l < b)\n",
             n.totals_matching, n.totals_flagged, n.units_matching, n.units_flagged, n.blank, n.blank_infeasible);
}

int run(const Options& o) {
  const std::string file = o.printed_path.empty() ? "<built-in table1_printed.csv>" : o.printed_path;
  const std::string text = o.printed_path.empty() ? std::string(analytic::builtin_table1_csv())
                                                  : core::read_input_file(o.printed_path);
  const auto rows = analytic::regenerate_table1(analytic::parse_table1_csv(text, file));
  std::vector<std::optional<Simulated>> sims;
  for (const auto& r : rows) sims.push_back(simulate(r));
  if (!o.csv_path.empty()) core::write_file_atomically(o.csv_path, csv(rows, sims));
  print_table(rows, sims, o.variant);
  return kOk;
}

}  // namespace

Runner add_table1(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("table1", "Table 1 of the paper: printed values against the closed-form model");
  sub->add_option_function<std::string>(
         "--variant",
         [o](const std::string& v) {
           o->variant = v == "exact" ? Variant::exact : v == "repaired" ? Variant::repaired : Variant::published;
         },
         "Formula variant shown against the printed values")
      ->check(CLI::IsMember({"published", "exact", "repaired"}))
      ->default_str("published");
  sub->add_option("--csv", o->csv_path, "Also write one CSV row per cell to PATH")
      ->check(output_path({"a table", {".csv"}}))
      ->type_name("PATH");
  sub->add_option("--printed", o->printed_path, "Use this transcription of the printed table instead of the built-in one")
      ->check(input_path())
      ->type_name("FILE");
  return [o] { return run(*o); };
}

}  // namespace tillsim::cli
