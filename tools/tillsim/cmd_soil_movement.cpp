// `tillsim soil-movement FILE`: the layer-to-layer transfer matrix R from pre- and post-tillage EC
// (seed 002, Ch. 4): the linear method (23) and the inequality method (24)–(36), with the thesis'
// EC-sum correction and the consistency figures. docs/soil-movement.md.
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "commands.hpp"
#include "tillsim/core/diagnostic.hpp"
#include "tillsim/core/io.hpp"
#include "tillsim/core/tidy.hpp"
#include "tillsim/core/utf8.hpp"
#include "tillsim/soil/movement.hpp"

namespace tillsim::cli {
namespace {

using json = nlohmann::ordered_json;
using core::tidy;
using Rows = std::array<std::optional<std::array<double, 3>>, 3>;

struct Options {
  std::string path;
  bool mean = false, no_correction = false, json = false;
};

Rows rows_of(const Eigen::Matrix3d& R) {
  Rows r;
  for (std::size_t i = 0; i < 3; ++i) {
    const int ii = static_cast<int>(i);
    r[i] = std::array<double, 3>{R(ii, 0), R(ii, 1), R(ii, 2)};
  }
  return r;
}

/// The R to report: the linear method when there is one, else the inequality midpoints.
struct Reported {
  Rows R;
  const char* method;
};
Reported reported(const std::optional<Eigen::Matrix3d>& linear, const Rows& midpoint) {
  return linear ? Reported{rows_of(*linear), "linear"} : Reported{midpoint, "inequality_midpoints"};
}

json pct3(const std::array<double, 3>& v) { return json::array({tidy(100 * v[0]), tidy(100 * v[1]), tidy(100 * v[2])}); }
json vec3(const Eigen::RowVector3d& v) { return json::array({tidy(v(0)), tidy(v(1)), tidy(v(2))}); }
json rows_json(const Rows& r) {
  json a = json::array();
  for (const auto& row : r) a.push_back(row ? pct3(*row) : json(nullptr));
  return a;
}
std::optional<Eigen::Matrix3d> full(const Rows& r) {
  if (!r[0] || !r[1] || !r[2]) return std::nullopt;
  Eigen::Matrix3d R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = (*r[static_cast<std::size_t>(i)])[static_cast<std::size_t>(j)];
  return R;
}

/// R, its method, the linear and midpoint forms and the row and column sums (null when unknown).
json matrices_json(const std::optional<Eigen::Matrix3d>& linear, const Rows& midpoint) {
  const Reported rep = reported(linear, midpoint);
  json row_sums = json::array();
  for (const auto& row : rep.R) row_sums.push_back(row ? json(tidy(100 * ((*row)[0] + (*row)[1] + (*row)[2]))) : json(nullptr));
  json col_sums = nullptr;
  if (const auto R = full(rep.R)) {
    const auto s = soil::sums(*R);
    col_sums = pct3({s.columns_pct[0] / 100, s.columns_pct[1] / 100, s.columns_pct[2] / 100});
  }
  return json{{"R", rows_json(rep.R)},
              {"R_method", rep.method},
              {"R_linear", linear ? rows_json(rows_of(*linear)) : json(nullptr)},
              {"R_midpoint", rows_json(midpoint)},
              {"row_sums_pct", row_sums},
              {"column_sums_pct", col_sums}};
}

void print_matrix(const char* title, const Rows& R) {
  fmt::print("  {} (%; rows: pre-tillage layer, columns: post-tillage layer)\n", title);
  fmt::print("    {:<12}{:>9}{:>9}{:>9}{:>10}\n", "", "upper", "middle", "lower", "row sum");
  std::array<double, 3> col{};
  for (std::size_t i = 0; i < 3; ++i) {
    if (!R[i]) {
      fmt::print("    {:<12}{:>9}{:>9}{:>9}\n", soil::kLayerNames[i], "–", "–", "–");
      continue;
    }
    const auto& r = *R[i];
    for (std::size_t j = 0; j < 3; ++j) col[j] += r[j];
    fmt::print("    {:<12}{:>9.2f}{:>9.2f}{:>9.2f}{:>10.2f}\n", soil::kLayerNames[i], 100 * r[0], 100 * r[1], 100 * r[2],
               100 * (r[0] + r[1] + r[2]));
  }
  if (full(R)) {
    fmt::print("    {:<12}{:>9.2f}{:>9.2f}{:>9.2f}\n", "column sum", 100 * col[0], 100 * col[1], 100 * col[2]);
    return;
  }
  std::string missing;
  for (std::size_t i = 0; i < 3; ++i)
    if (!R[i]) missing += fmt::format("{}{}", missing.empty() ? "" : ", ", soil::kLayerNames[i]);
  fmt::print("    rows not estimated: {} (no plot had its KCl in that layer; the inequality method gives only the\n"
             "    KCl layer's row, and column sums need all three)\n",
             missing);
}

/// Linear against midpoints: the largest difference, where both exist.
std::optional<double> max_difference_pct(const std::optional<Eigen::Matrix3d>& linear, const Rows& midpoint) {
  if (!linear) return std::nullopt;
  double d = 0;
  for (std::size_t i = 0; i < 3; ++i)
    if (midpoint[i])
      for (std::size_t j = 0; j < 3; ++j)
        d = std::max(d, std::abs((*linear)(static_cast<int>(i), static_cast<int>(j)) - (*midpoint[i])[j]) * 100);
  return d;
}

int run(const Options& o) {
  // The JSON echoes the path, and a JSON writer takes UTF-8 only.
  if (const auto bad = core::first_invalid_utf8(o.path); bad && o.json) {
    usage_error("soil-movement", "FILE", fmt::format("byte 0x{:02X} of the path is not UTF-8, which --json cannot print",
                                                     static_cast<unsigned char>(o.path[*bad])));
    return kUsageError;
  }
  const auto cases = soil::parse_movement_csv(core::read_input_file(o.path), o.path);
  std::vector<soil::CaseResult> results;
  std::vector<core::Diagnostic> errors;
  for (const auto& c : cases) {
    try {
      results.push_back(soil::analyse(c, !o.no_correction));
    } catch (const std::invalid_argument& e) {
      errors.push_back({o.path, c.plots.front().line, 1, fmt::format("case '{}': {}", c.name, e.what())});
    }
  }
  if (!errors.empty()) throw core::InputError(std::move(errors));
  const std::optional<soil::MeanResult> m = o.mean ? std::optional(soil::mean(results)) : std::nullopt;

  if (o.json) {
    json js = json::array();
    for (const auto& r : results) {
      json plots = json::array();
      for (const auto& p : r.plots) {
        json failed = json::array();
        for (const auto& f : p.bounds.conditions_failed) failed.push_back(f);
        plots.push_back({{"plot", p.plot->name},
                         {"kcl_layer", soil::kLayerNames[static_cast<std::size_t>(p.plot->kcl_layer)]},
                         {"pre_uS_cm", vec3(p.plot->pre_uS_cm)},
                         {"post_uS_cm", vec3(p.plot->post_uS_cm)},
                         {"ec_sum_deviation_pct", tidy(p.ec_sum_deviation_pct)},
                         {"post_used_uS_cm", vec3(p.post_used_uS_cm)},
                         {"bounds",
                          {{"row", soil::kLayerNames[static_cast<std::size_t>(p.bounds.kcl_layer)]},
                           {"lower_pct", pct3(p.bounds.lower)},
                           {"upper_pct", pct3(p.bounds.upper)},
                           {"midpoint_pct", pct3(p.bounds.midpoint)},
                           {"width_pct", json::array({tidy(p.bounds.width_pct[0]), tidy(p.bounds.width_pct[1]),
                                                      tidy(p.bounds.width_pct[2])})},
                           {"flipped", p.bounds.flipped},
                           {"conditions_failed", failed}}}});
      }
      json jc{{"case", r.source->name}, {"plots", plots}};
      jc.update(matrices_json(r.R_linear, r.R_midpoint));
      const auto d = max_difference_pct(r.R_linear, r.R_midpoint);
      jc["linear_vs_midpoint_max_pct"] = d ? json(tidy(*d)) : json(nullptr);
      js.push_back(jc);
    }
    json out{{"file", o.path}, {"ec_sum_correction", !o.no_correction}, {"cases", js}, {"mean", nullptr}};
    if (m) {
      json jm{{"cases", results.size()}};
      jm.update(matrices_json(m->R_linear, m->R_midpoint));
      out["mean"] = jm;
    }
    fmt::print("{}\n", out.dump(2));
    return kOk;
  }

  fmt::print("soil movement from {} ({} case{}); EC-sum correction: {}\n", o.path, results.size(), results.size() == 1 ? "" : "s",
             o.no_correction ? "off" : "proportional (post-tillage EC scaled to the pre-tillage sum)");
  for (const auto& r : results) {
    fmt::print("\ncase {}\n", r.source->name);
    for (const auto& p : r.plots) {
      const auto& pl = *p.plot;
      const auto& b = p.bounds;
      fmt::print("  plot {} (KCl in the {} layer): EC before {:.1f} / {:.1f} / {:.1f}, after {:.1f} / {:.1f} / {:.1f} µS/cm; "
                 "EC-sum deviation {:+.1f} %\n",
                 pl.name, soil::kLayerNames[static_cast<std::size_t>(pl.kcl_layer)], pl.pre_uS_cm(0), pl.pre_uS_cm(1),
                 pl.pre_uS_cm(2), pl.post_uS_cm(0), pl.post_uS_cm(1), pl.post_uS_cm(2), p.ec_sum_deviation_pct);
      // Table 4-1-5: (24)–(26) for KCl in the upper layer, (27)–(29) middle, (30)–(32) lower.
      const int eq = 24 + 3 * b.kcl_layer;
      fmt::print("    {} row by ({})-({}){}:", soil::kLayerNames[static_cast<std::size_t>(b.kcl_layer)], eq, eq + 2,
                 b.flipped ? ", inequalities flipped" : "");
      for (std::size_t j = 0; j < 3; ++j)
        fmt::print(" → {} {:.2f} [{:.2f}, {:.2f}]", soil::kLayerNames[j], 100 * b.midpoint[j], 100 * b.lower[j], 100 * b.upper[j]);
      fmt::print("; widths (36) {:.2f} / {:.2f} / {:.2f} %\n", b.width_pct[0], b.width_pct[1], b.width_pct[2]);
      for (const auto& f : b.conditions_failed) fmt::print("    condition of Table 4-1-5 not met: {}\n", f);
    }
    if (r.R_linear) print_matrix("R by the linear method (23)", rows_of(*r.R_linear));
    print_matrix("R by the inequality midpoints (24)-(32)", r.R_midpoint);
    if (const auto d = max_difference_pct(r.R_linear, r.R_midpoint))
      fmt::print("  linear against midpoints: largest difference {:.2f} %\n", *d);
  }
  if (m) {
    fmt::print("\nmean over the {} cases\n", results.size());
    if (m->R_linear) print_matrix("R by the linear method (23)", rows_of(*m->R_linear));
    print_matrix("R by the inequality midpoints (24)-(32)", m->R_midpoint);
  }
  return kOk;
}

}  // namespace

Runner add_soil_movement(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("soil-movement",
                                     "Layer-to-layer soil transfer matrix R from pre- and post-tillage EC (seed 002, KCl tracer)");
  sub->add_option("FILE", o->path, "Movement CSV (docs/soil-movement.md; examples in scenarios/soil/movement_*.csv)")
      ->required()
      ->check(input_path())
      ->type_name("FILE");
  sub->add_flag("--mean", o->mean, "Also the mean R over all cases (the thesis' 'mean' rows of Tables 4-2-7 and 4-2-8)");
  sub->add_flag("--no-ec-sum-correction", o->no_correction, "Use the post-tillage EC as measured, without the proportional correction");
  sub->add_flag("--json", o->json, "Print one JSON object");
  return [o] { return run(*o); };
}

}  // namespace tillsim::cli
