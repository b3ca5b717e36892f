// `tillsim sieve-fit FILE.csv`: sieve data fitted to every clod-size law of seed 002 (§3.1).
#include <memory>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "commands.hpp"
#include "tillsim/core/io.hpp"
#include "tillsim/core/tidy.hpp"
#include "tillsim/core/utf8.hpp"
#include "tillsim/soil/sieve_fit.hpp"

namespace tillsim::cli {
namespace {

using json = nlohmann::ordered_json;
using core::tidy;

struct Options {
  std::string file;
  bool include_origin = false;
  bool json = false;
};

/// `v` with `decimals` decimals, or in 3 significant digits when that would take more than a column
/// (a slope of 1e11, a deviation of 1e20 % where a law fits a class a trillionth of the mass).
std::string fixed(double v, int decimals) {
  return std::abs(v) < 1e7 ? fmt::format("{:.{}f}", v, decimals) : fmt::format("{:.3g}", v);
}

json law_json(const soil::LawFit& f) {
  json j{{"r", tidy(f.line.r)}, {"slope", tidy(f.line.slope)}, {"intercept", tidy(f.line.intercept)}, {"points", f.line.points}};
  json used = json::array();
  for (double x : f.openings_mm) used.push_back(tidy(x));
  j["openings_mm"] = used;
  for (const auto& [k, v] : f.params) j[k] = tidy(v);
  j["mean_mm"] = tidy(f.mean_mm);
  j["sd_mm"] = tidy(f.sd_mm);
  j["x50_mm"] = tidy(f.x50_mm);
  j["passing_10mm_pct"] = tidy(f.passing_10mm_pct);
  j["passing_20mm_pct"] = tidy(f.passing_20mm_pct);
  json fitted = json::array(), dev = json::array();
  for (std::size_t i = 0; i < f.fitted_pct.size(); ++i) {
    fitted.push_back(tidy(f.fitted_pct[i]));
    dev.push_back(f.deviation_pct[i] ? json(tidy(*f.deviation_pct[i])) : json(nullptr));
  }
  j["fitted_pct"] = fitted;
  j["deviation_pct"] = dev;
  return j;
}

int run(const Options& o) {
  // The JSON echoes the path, and a JSON writer takes UTF-8 only.
  if (const auto bad = core::first_invalid_utf8(o.file); bad && o.json) {
    usage_error("sieve-fit", "FILE", fmt::format("byte 0x{:02X} of the path is not UTF-8, which --json cannot print",
                                                 static_cast<unsigned char>(o.file[*bad])));
    return kUsageError;
  }
  const auto data = soil::parse_sieve_csv(core::read_input_file(o.file), o.file);
  const auto res = soil::fit_sieve(data, {.include_origin = o.include_origin});
  if (o.json) {
    json sieves = json::array();
    for (std::size_t i = 0; i < data.opening_mm.size(); ++i)
      sieves.push_back({{"opening_mm", tidy(data.opening_mm[i])},
                        {"retained_g", tidy(data.retained_g[i])},
                        {"fraction", tidy(res.fraction[i])},
                        {"oversize", tidy(res.oversize[i])}});
    json models = json::object();
    for (const auto& f : res.laws) models[std::string(soil::key(f.law))] = law_json(f);
    const json j{{"file", o.file},
                 {"include_origin", o.include_origin},
                 {"total_g", tidy(res.total_g)},
                 {"sieves", sieves},
                 {"models", models},
                 {"best", soil::key(res.best)},
                 {"best_weibull", soil::key(res.best_weibull)}};
    fmt::print("{}\n", j.dump(2));
    return kOk;
  }
  fmt::print("sieve fit of {}: {} rows, total {:g} g{}\n", o.file, data.opening_mm.size(), res.total_g,
             o.include_origin ? ", Weibull lines through the origin point (x = 0, R1 = 1)" : "");
  fmt::print("  {:>10} {:>11} {:>9} {:>8}\n", "opening mm", "retained g", "fraction", "R1");
  for (std::size_t i = 0; i < data.opening_mm.size(); ++i)
    fmt::print("  {:>10g} {:>11g} {:>9.4f} {:>8.4f}{}\n", data.opening_mm[i], data.retained_g[i], res.fraction[i],
               res.oversize[i], i == 0 ? "  (pan)" : "");
  fmt::print("\n  {:<17} {:>3} {:>7} {:>9} {:>9}  {:<34} {:>8} {:>7} {:>7} {:>7} {:>7}\n", "law", "pts", "r", "slope",
             "intercept", "parameters", "mean mm", "SD mm", "x50 mm", "<10 %", "<20 %");
  for (const auto& f : res.laws) {
    std::string params;
    for (const auto& [k, v] : f.params)
      if (k != "x50_mm" && k != "a" && k != "b" && k != "c") params += fmt::format("{}{} {:.4g}", params.empty() ? "" : ", ", k, v);
    fmt::print("  {:<17} {:>3} {:>7.4f} {:>9} {:>9}  {:<34} {:>8.2f} {:>7.2f} {:>7.2f} {:>7.1f} {:>7.1f}\n",
               soil::title(f.law), f.line.points, f.line.r, fixed(f.line.slope, 5), fixed(f.line.intercept, 5), params,
               f.mean_mm, f.sd_mm, f.x50_mm, f.passing_10mm_pct, f.passing_20mm_pct);
  }
  fmt::print("\n  relative deviation ε = (measured − fitted)/fitted (eqs 12–13), %, per sieve\n  {:>10}", "opening mm");
  for (const auto& f : res.laws) fmt::print(" {:>17}", soil::title(f.law));
  fmt::print("\n");
  for (std::size_t i = 0; i < data.opening_mm.size(); ++i) {
    fmt::print("  {:>10g}", data.opening_mm[i]);
    for (const auto& f : res.laws)
      fmt::print(" {:>17}", f.deviation_pct[i] ? fixed(*f.deviation_pct[i], 1) : std::string("—"));
    fmt::print("\n");
  }
  fmt::print("\n  points each line used (openings, mm; 0 with --include-origin is the origin point):\n");
  bool same = true;
  for (const auto& f : res.laws) {
    same = same && f.openings_mm == res.laws.front().openings_mm;
    std::string list;
    for (double x : f.openings_mm) list += fmt::format(" {:g}", x);
    fmt::print("    {:<17}{}\n", soil::title(f.law), list);
  }
  if (!same)
    fmt::print("  the laws were fitted on different points (RR and log-normal keep 0 < R1 < 1, GS 0 < U < 1, Weibull\n"
               "  R1 > 0 where R1 = 1 is y = 0), so their r compare different data\n");
  fmt::print("\n  best law by r: {}; best Weibull shape: {}\n", soil::title(res.best), soil::title(res.best_weibull));
  return kOk;
}

}  // namespace

Runner add_sieve_fit(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("sieve-fit", "Sieve data (opening_mm,retained_g) fitted to the clod-size laws of seed 002");
  sub->add_option("FILE", o->file, "CSV: opening_mm,retained_g, the pan as opening 0, finest first")->required()->check(input_path());
  sub->add_flag("--include-origin", o->include_origin, "Add the point (x = 0, R1 = 1) to the Weibull lines (Tables 3-3-8/3-3-9)");
  sub->add_flag("--json", o->json, "Print one JSON object");
  return [o] { return run(*o); };
}

}  // namespace tillsim::cli
