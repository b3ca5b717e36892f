#include "tillsim/soil/movement.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>
#include <utility>

#include <Eigen/LU>
#include <fmt/format.h>

#include "tillsim/core/csv.hpp"
#include "tillsim/core/diagnostic.hpp"
#include "tillsim/core/parse.hpp"

namespace tillsim::soil {

double ec_mix(std::span<const double> ec_uS_cm, std::span<const double> mass) {
  if (ec_uS_cm.size() != mass.size() || mass.empty()) throw std::invalid_argument("ec_mix: one mass per EC value");
  double total = 0, weighted = 0;
  for (std::size_t i = 0; i < mass.size(); ++i) {
    if (!(mass[i] >= 0)) throw std::invalid_argument("ec_mix: masses must be ≥ 0");
    total += mass[i];
    weighted += ec_uS_cm[i] * mass[i];
  }
  if (!(total > 0)) throw std::invalid_argument("ec_mix: the masses sum to 0");
  return weighted / total;  // (19): Ms = E1 (W1/T) + E2 (W2/T) + …
}

Eigen::Matrix3d forward(const Eigen::Matrix3d& E_uS_cm, const Eigen::Matrix3d& R) { return E_uS_cm * R; }
Eigen::RowVector3d forward(const Eigen::RowVector3d& E_uS_cm, const Eigen::Matrix3d& R) { return E_uS_cm * R; }

Eigen::RowVector3d correct_ec_sum(const Eigen::RowVector3d& post_uS_cm, const Eigen::RowVector3d& pre_uS_cm) {
  return post_uS_cm * (pre_uS_cm.sum() / post_uS_cm.sum());
}

double ec_sum_deviation_pct(const Eigen::RowVector3d& post_uS_cm, const Eigen::RowVector3d& pre_uS_cm) {
  return (post_uS_cm.sum() - pre_uS_cm.sum()) / pre_uS_cm.sum() * 100;
}

Eigen::Matrix3d estimate_linear(const Eigen::Matrix3d& E_uS_cm, const Eigen::Matrix3d& M_uS_cm) {
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(E_uS_cm);
  if (!lu.isInvertible() || lu.rcond() < 1e-12) throw std::invalid_argument("linear method (23): the pre-tillage EC matrix E is singular");
  return lu.solve(M_uS_cm);  // (20)–(22) for each post-layer j at once
}

namespace {
/// The two non-KCl layers of a plot in Table 4-1-5's order: `a_layer` enters a = E_km − E_ka and
/// the lower bound, `b_layer` enters b = E_km − E_kb and the upper bound, with E_ka > E_kb assumed
/// (k = 0: a = 2, b = 1 (24)–(26); k = 1: a = 2, b = 0 (27)–(29); k = 2: a = 1, b = 0 (30)–(32)).
constexpr std::array<std::pair<int, int>, 3> kTable415Order{{{2, 1}, {2, 0}, {1, 0}}};
}  // namespace

RowBounds estimate_bounds(const Eigen::RowVector3d& pre_uS_cm, const Eigen::RowVector3d& post_uS_cm, int kcl_layer) {
  if (kcl_layer < 0 || kcl_layer > 2) throw std::invalid_argument("estimate_bounds: kcl_layer must be 0, 1 or 2");
  RowBounds rb;
  rb.kcl_layer = kcl_layer;
  const auto [la, lb] = kTable415Order[static_cast<std::size_t>(kcl_layer)];
  const double Em = pre_uS_cm(kcl_layer), Ea = pre_uS_cm(la), Eb = pre_uS_cm(lb);
  const double a = Em - Ea, b = Em - Eb;
  const int k1 = kcl_layer + 1;
  if (a == 0 || b == 0)
    throw std::invalid_argument(fmt::format("inequality method (24)-(32): E{0}m equals E{0}{1}, so a bound divides by 0", k1,
                                            (a == 0 ? la : lb) + 1));
  auto fail = [&](std::string s) { rb.conditions_failed.push_back(std::move(s)); };
  if (!(a > 0)) fail(fmt::format("a = E{0}m − E{0}{1} = {2:g} is not > 0", k1, la + 1, a));
  if (!(b > 0)) fail(fmt::format("b = E{0}m − E{0}{1} = {2:g} is not > 0", k1, lb + 1, b));
  rb.flipped = Ea < Eb;
  if (Ea == Eb) fail(fmt::format("E{0}{1} = E{0}{2} = {3:g}: the bounds coincide (width 0)", k1, la + 1, lb + 1, Ea));
  const double larger = std::max(Ea, Eb);
  for (int j = 0; j < 3; ++j) {
    const double M = post_uS_cm(j);
    // (24)–(32): (M − E_ka)/a < R_kj < (M − E_kb)/b; the extreme cases (34) and (35).
    const double via_a = (M - Ea) / a, via_b = (M - Eb) / b;
    const auto ju = static_cast<std::size_t>(j);
    // With E_ka < E_kb the inequalities flip (§4.1.3.2): the smaller value is always the lower bound
    // while M < E_km, since (M − e)/(E_km − e) falls as e rises.
    rb.lower[ju] = std::min(via_a, via_b);
    rb.upper[ju] = std::max(via_a, via_b);
    rb.midpoint[ju] = (rb.lower[ju] + rb.upper[ju]) / 2;
    rb.width_pct[ju] = (rb.upper[ju] - rb.lower[ju]) * 100;  // (36)
    if (!(M < Em)) fail(fmt::format("M{0}{1} = {2:g} is not < E{0}m = {3:g}", k1, j + 1, M, Em));
    if (!(M > larger)) fail(fmt::format("M{0}{1} = {2:g} is not > the larger non-KCl EC {3:g}", k1, j + 1, M, larger));
  }
  return rb;
}

double bounds_width_pct(double M11_uS_cm, double E1m_uS_cm, double E12_uS_cm, double E13_uS_cm) {
  const double a = E1m_uS_cm - E13_uS_cm, b = E1m_uS_cm - E12_uS_cm;
  return ((M11_uS_cm - E12_uS_cm) / b - (M11_uS_cm - E13_uS_cm) / a) * 100;  // (36)
}

Sums sums(const Eigen::Matrix3d& R) {
  Sums s;
  for (int i = 0; i < 3; ++i) {
    s.rows_pct[static_cast<std::size_t>(i)] = R.row(i).sum() * 100;
    s.columns_pct[static_cast<std::size_t>(i)] = R.col(i).sum() * 100;
  }
  return s;
}

// ---- the movement CSV ----------------------------------------------------------------------------

namespace {
std::optional<int> layer_index(std::string_view s) {
  for (std::size_t i = 0; i < kLayerNames.size(); ++i)
    if (s == kLayerNames[i]) return static_cast<int>(i);
  return std::nullopt;
}
}  // namespace

std::vector<Case> parse_movement_csv(std::string_view text, const std::string& file_name) {
  std::vector<core::Diagnostic> errors;
  std::vector<Case> cases;
  // Look-ups by name, so that the work stays O(n log n) in the rows however many cases and plots.
  struct CaseIndex {
    std::size_t at = 0;
    std::array<std::optional<std::size_t>, 3> plot_with_kcl;  // the plot with KCl in each layer
  };
  struct Seen {
    std::size_t plot = 0;
    int pre_line = 0, post_line = 0, kcl_line = 0;  // kcl_line: the row that gave the plot its KCl layer
  };
  std::map<std::string, CaseIndex> case_index;
  std::map<std::pair<std::string, std::string>, Seen> seen;  // (case, plot)
  const std::string why = fmt::format("a movement file holds at most {} plots, two rows each", kMaxMovementRows / 2);
  for (const core::CsvRow& row : core::read_csv(text, kMovementCsvHeader, 7, file_name, errors, {kMaxMovementRows, why}).rows) {
    const auto& f = row.fields;
    auto err = [&](std::size_t i, std::string msg) { errors.push_back(core::at(file_name, f[i], std::move(msg))); };
    const std::string& case_name = f[0].text;
    const std::string& plot_name = f[1].text;
    if (case_name.empty()) err(0, "case: must not be empty");
    if (plot_name.empty()) err(1, "plot: must not be empty");
    const auto kcl = layer_index(f[2].text);
    if (!kcl) err(2, fmt::format("kcl_layer: must be upper, middle or lower (got '{}')", f[2].text));
    const bool pre = f[3].text == "pre", post = f[3].text == "post";
    if (!pre && !post) err(3, fmt::format("stage: must be pre or post (got '{}')", f[3].text));
    Eigen::RowVector3d ec = Eigen::RowVector3d::Zero();
    bool ec_ok = true;
    for (std::size_t i = 4; i < 7; ++i) {
      const auto v = core::parse_number<double>(f[i].text);
      if (!v || !std::isfinite(*v) || *v < kMinEc_uS_cm || *v > kMaxEc_uS_cm) {
        err(i, fmt::format("{}_uS_cm: must be a number from {:g} to {:.0f} (µS/cm)", kLayerNames[i - 4], kMinEc_uS_cm,
                           kMaxEc_uS_cm));
        ec_ok = false;
      } else {
        ec(static_cast<int>(i - 4)) = *v;
      }
    }
    if (case_name.empty() || plot_name.empty() || !kcl || (!pre && !post)) continue;
    const auto k = static_cast<std::size_t>(*kcl);
    // The inequality method divides by the KCl layer's pre-tillage EC less each other layer's: equal
    // ones gave ±inf, nearly equal ones bounds of 1e27 %.
    if (pre && ec_ok)
      for (std::size_t other = 0; other < 3; ++other) {
        const double ek = ec(static_cast<int>(k)), eo = ec(static_cast<int>(other));
        if (other != k && std::abs(ek - eo) < kMinKclContrast * std::max(ek, eo))
          err(4 + k, fmt::format("{}_uS_cm: the KCl layer's pre-tillage EC {:g} is within {:g} % of the {} layer's {:g} µS/cm: "
                                 "the inequality method (24)-(32) divides by their difference",
                                 kLayerNames[k], ek, 100 * kMinKclContrast, kLayerNames[other], eo));
      }
    auto [ci, new_case] = case_index.try_emplace(case_name, CaseIndex{cases.size(), {}});
    if (new_case) cases.push_back(Case{case_name, {}});
    Case& c = cases[ci->second.at];
    auto [si, new_plot] = seen.try_emplace({case_name, plot_name}, Seen{c.plots.size(), 0, 0, row.line});
    Seen& s = si->second;
    if (new_plot) {
      if (const auto& other = ci->second.plot_with_kcl[k]) {
        const Plot& o = c.plots[*other];
        err(2, fmt::format("kcl_layer: plot '{}' of case '{}' (line {}) already has KCl in the {} layer", o.name, case_name,
                           o.line, kLayerNames[k]));
      } else {
        ci->second.plot_with_kcl[k] = c.plots.size();
      }
      c.plots.push_back(Plot{plot_name, *kcl, {}, {}, row.line});
    } else if (c.plots[s.plot].kcl_layer != *kcl) {
      err(2, fmt::format("kcl_layer: plot '{}' of case '{}' has KCl in the {} layer on line {}", plot_name, case_name,
                         kLayerNames[static_cast<std::size_t>(c.plots[s.plot].kcl_layer)], s.kcl_line));
    }
    Plot& p = c.plots[s.plot];
    int& line = pre ? s.pre_line : s.post_line;
    if (line != 0) {
      err(3, fmt::format("stage: plot '{}' of case '{}' already has a {} row on line {}", plot_name, case_name, f[3].text, line));
      continue;
    }
    line = row.line;
    if (pre) p.line = row.line;
    if (ec_ok) (pre ? p.pre_uS_cm : p.post_uS_cm) = ec;
  }
  for (const auto& [key, s] : seen)
    if (s.pre_line == 0 || s.post_line == 0)
      errors.push_back({file_name, s.pre_line ? s.pre_line : s.post_line, 1,
                        fmt::format("plot '{}' of case '{}' has no {} row", key.second, key.first, s.pre_line ? "post" : "pre")});
  core::sort_by_position(errors);
  if (!errors.empty()) throw core::InputError(std::move(errors));
  return cases;
}

CaseResult analyse(const Case& c, bool correct) {
  CaseResult r;
  r.source = &c;
  r.ec_sum_corrected = correct;
  std::array<const PlotResult*, 3> by_layer{};
  r.plots.reserve(c.plots.size());
  for (const Plot& p : c.plots) {
    PlotResult pr;
    pr.plot = &p;
    pr.ec_sum_deviation_pct = ec_sum_deviation_pct(p.post_uS_cm, p.pre_uS_cm);
    pr.post_used_uS_cm = correct ? correct_ec_sum(p.post_uS_cm, p.pre_uS_cm) : p.post_uS_cm;
    pr.bounds = estimate_bounds(p.pre_uS_cm, pr.post_used_uS_cm, p.kcl_layer);
    r.R_midpoint[static_cast<std::size_t>(p.kcl_layer)] = pr.bounds.midpoint;
    r.plots.push_back(std::move(pr));
  }
  for (const PlotResult& pr : r.plots) by_layer[static_cast<std::size_t>(pr.plot->kcl_layer)] = &pr;
  if (by_layer[0] && by_layer[1] && by_layer[2]) {
    Eigen::Matrix3d E, M;
    for (int k = 0; k < 3; ++k) {
      E.row(k) = by_layer[static_cast<std::size_t>(k)]->plot->pre_uS_cm;
      M.row(k) = by_layer[static_cast<std::size_t>(k)]->post_used_uS_cm;
    }
    r.R_linear = estimate_linear(E, M);
  }
  return r;
}

MeanResult mean(std::span<const CaseResult> results) {
  MeanResult m;
  if (results.empty()) return m;
  bool all_linear = true;
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (const CaseResult& r : results) {
    all_linear &= r.R_linear.has_value();
    if (r.R_linear) sum += *r.R_linear;
  }
  const auto n = static_cast<double>(results.size());
  if (all_linear) m.R_linear = sum / n;
  for (std::size_t k = 0; k < 3; ++k) {
    std::array<double, 3> row{};
    bool all = true;
    for (const CaseResult& r : results) {
      if (!r.R_midpoint[k]) { all = false; break; }
      for (std::size_t j = 0; j < 3; ++j) row[j] += (*r.R_midpoint[k])[j] / n;
    }
    if (all) m.R_midpoint[k] = row;
  }
  return m;
}

}  // namespace tillsim::soil
