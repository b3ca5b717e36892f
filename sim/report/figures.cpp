#include "tillsim/report/figures.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "tillsim/analytic/formulas.hpp"
#include "tillsim/plan/method.hpp"
#include "tillsim/run/run.hpp"
#include "tillsim/timing/calibrate.hpp"

namespace tillsim::report {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kHeadland = 7.0, kPlow = 0.7;
// Ten distinguishable colours (one per area or L/W), dark enough on white.
constexpr std::array<const char*, 10> kPalette{"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                               "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

/// Table 1's rule: the smaller of (13)' and (14)', s per 1000 m² (s/10 a); empty where the ring
/// methods do not fit (W − 2l < b).
std::optional<double> published_unit(double area_m2, double ratio) {
  const double w = std::sqrt(area_m2 / ratio), len = ratio * w;
  if (w - 2 * kHeadland < kPlow - 1e-9) return std::nullopt;
  const auto t = analytic::published_totals({}, {.width_m = w, .length_m = len, .headland_m = kHeadland, .section_m = 7.0});
  return t->best_s() / (area_m2 / 1000);
}

/// The engine on Table 1's grid (L/W 1…10 × A 1000…10000 m²): discrete accounting, both mixed
/// strips, `best`. Simulated once and shared by Figs. 16–19.
class EngineGrid {
 public:
  struct Cell {
    double unit_s = 0.0;  ///< s per 10 a
    std::string method;  ///< the method chosen
  };
  EngineGrid() {
    for (int k = 1; k <= 10; ++k)
      for (int a = 1; a <= 10; ++a) {
        scenario::Scenario s;
        s.field.width_m = std::sqrt(1000.0 * a / k);
        s.field.length_m = k * s.field.width_m;
        if (s.field.width_m - 2 * kHeadland < kPlow - 1e-9) continue;  // the ring methods do not fit
        s.plan.peripheral = plan::kBest;
        s.clearance.mode = check::ClearanceMode::off;
        const auto r = run::simulate(s, {.summary_only = true});
        cells_[k - 1][a - 1] = Cell{r.result().total_s / a, std::string(r.result().plan.method_name())};
      }
  }
  /// The cell at L/W = ratio and A = area (both on the grid); empty where the field is infeasible.
  [[nodiscard]] const std::optional<Cell>& at(double ratio, double area_m2) const {
    return cells_[static_cast<std::size_t>(std::lround(ratio) - 1)][static_cast<std::size_t>(std::lround(area_m2 / 1000) - 1)];
  }
  [[nodiscard]] std::optional<double> unit(double ratio, double area_m2) const {
    const auto& c = at(ratio, area_m2);
    return c ? std::optional(c->unit_s) : std::nullopt;
  }

 private:
  std::array<std::array<std::optional<Cell>, 10>, 10> cells_{};
};

using Range = std::optional<std::pair<double, double>>;

/// A figure with its file, title, axis labels and, when given, fixed axis ranges.
Figure figure(std::string file, std::string title, std::string x_label, std::string y_label, Range x = {}, Range y = {}) {
  Figure f{std::move(file), {}};
  f.plot.title = std::move(title);
  f.plot.x_label = std::move(x_label);
  f.plot.y_label = std::move(y_label);
  f.plot.x_range = x;
  f.plot.y_range = y;
  return f;
}

Figure fig06() {
  Figure f = figure("fig06.svg", "Fig. 6: turn time against turning interval (Appendix 1 and its four lines)",
                    "turning interval x (m)", "turn time y (s)");
  auto& p = f.plot;
  const analytic::Coefficients c;
  const std::map<std::string, std::pair<core::LinearFit, const char*>> lines{
      {"figure8", {c.turn_figure8, "#7570b3"}}, {"omega", {c.turn_omega, "#d95f02"}}, {"u", {c.turn_u, "#1b9e77"}}, {"v", {c.turn_v, "#e7298a"}}};
  std::map<std::string, std::vector<timing::Measurement>> by;
  for (const auto& m : timing::parse_measurements(timing::builtin_appendix_csv(), "appendix"))
    if (lines.count(m.series)) by[m.series].push_back(m);
  for (const auto& [name, lc] : lines) {
    const auto& [fit, colour] = lc;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& m : by[name]) lo = std::min(lo, m.x_m), hi = std::max(hi, m.x_m);
    // Solid over the measured intervals, dashed beyond them up to 16 m (where the crossings are).
    Series measured{fmt::format("y_{} = {:g}x + {:g} (measured range)", name, fit.slope, fit.intercept), colour,
                    Series::Style::solid, {}};
    Series beyond{fmt::format("{} extrapolated", name), colour, Series::Style::dashed, {}};
    for (int i = 0; i <= 1600; ++i) {
      const double x = i / 100.0;
      (x >= lo - 1e-9 && x <= hi + 1e-9 ? measured : beyond).points.emplace_back(x, fit(x));
      (x >= lo - 1e-9 && x <= hi + 1e-9 ? beyond : measured).points.emplace_back(x, kNaN);
    }
    Series pts{fmt::format("{} measured (Appendix 1)", name), colour, Series::Style::markers, {}};
    for (const auto& m : by[name]) pts.points.emplace_back(m.x_m, m.y);
    p.series.push_back(std::move(measured));
    p.series.push_back(std::move(beyond));
    p.series.push_back(std::move(pts));
  }
  p.notes = {"crossings: y8 = yΩ at 0.725 m, yΩ = yU at 5.294 m,", "y8 = yV at 8.70 m, yV = yU at 15.4 m"};
  return f;
}

Figure fig16(const EngineGrid& engine) {
  Figure f = figure("fig16.svg", "Fig. 16: which method is faster, over field width W and length L", "field length L (m)",
                    "field width W (m)", std::pair{0.0, 350.0}, std::pair{0.0, 110.0});
  auto& p = f.plot;
  Series published{"(15) published: W = 35.84 - 0.0345 L", "#000000", Series::Style::solid, {}};
  for (int i = 0; i <= 70; ++i) published.points.emplace_back(5.0 * i, analytic::crossover_width_published_m(5.0 * i));
  // The exact variant's crossover has no L term (docs/formulas.md §6.3): found numerically here.
  Series exact{"exact arithmetic: W = 35.76 (no L term)", "#555555", Series::Style::dashed, {}};
  for (int i = 0; i <= 70; ++i) {
    const double len = 5.0 * i;
    const auto w = analytic::crossover_width_m({}, {.width_m = 50, .length_m = std::max(len, 30.0), .headland_m = 7, .section_m = 7},
                                               analytic::Variant::exact);
    exact.points.emplace_back(len, w ? *w : kNaN);
  }
  Series mixed_pub{"mixed is faster (published, Table 1 cells)", "#1f77b4", Series::Style::markers, {}};
  Series semi_pub{"semi-continuous is faster (published)", "#d62728", Series::Style::markers, {}};
  Series mixed_sim{"mixed chosen by the engine", "#1f77b4", Series::Style::rings, {}};
  Series semi_sim{"semi-continuous chosen by the engine", "#d62728", Series::Style::rings, {}};
  // Every other registered method shares one series.
  std::vector<std::string> others;
  for (const auto* m : plan::methods())
    if (m->name() != "mixed" && m->name() != "semi_continuous") others.emplace_back(m->name());
  std::string other_names;
  for (std::size_t i = 0; i < others.size(); ++i)
    other_names += (i == 0 ? "" : i + 1 == others.size() ? " or " : ", ") + others[i];
  Series other_sim{other_names + " chosen by the engine", "#2ca02c", Series::Style::rings, {}};
  for (int k = 1; k <= 10; ++k)
    for (int a = 1000; a <= 10000; a += 1000) {
      const double w = std::sqrt(a / double(k)), len = k * w;
      if (w - 2 * kHeadland < kPlow) continue;
      const auto t = analytic::published_totals({}, {.width_m = w, .length_m = len, .headland_m = 7, .section_m = 7});
      (t->best == analytic::Method::mixed ? mixed_pub : semi_pub).points.emplace_back(len, w);
      const std::string& m = engine.at(k, a)->method;
      (m == "mixed" ? mixed_sim : m == "semi_continuous" ? semi_sim : other_sim)
          .points.emplace_back(len, w);
    }
  for (auto* ser : {&published, &exact, &mixed_pub, &semi_pub, &mixed_sim, &semi_sim, &other_sim})
    if (!ser->points.empty()) p.series.push_back(std::move(*ser));  // no legend entry for what never happens
  p.notes = {"repaired (both mixed strips counted, E9):", "semi-continuous everywhere, no line"};
  return f;
}

/// Figs. 17 and 18: unit time against one of (L/W, area), one curve per value of the other.
Figure unit_time_figure(bool against_ratio, const EngineGrid& engine) {
  Figure f = figure(against_ratio ? "fig17.svg" : "fig18.svg",
                    against_ratio ? "Fig. 17: time per 10 a against L/W, one curve per field area"
                                  : "Fig. 18: time per 10 a against field area, one curve per L/W",
                    against_ratio ? "L/W" : "field area A (m²)", "plowing time per 10 a (s / 1000 m²)");
  auto& p = f.plot;
  for (int i = 0; i < 10; ++i) {
    const double fixed = against_ratio ? 1000.0 * (i + 1) : i + 1.0;
    Series line{against_ratio ? fmt::format("A = {:g} m²", fixed) : fmt::format("L/W = {:g}", fixed), kPalette[i],
                Series::Style::solid, {}};
    Series sim{line.name + " simulated", kPalette[i], Series::Style::markers, {}, false};
    for (int j = 0; j <= 180; ++j) {
      const double x = against_ratio ? 1.0 + 9.0 * j / 180 : 1000.0 + 9000.0 * j / 180;
      const auto u = against_ratio ? published_unit(fixed, x) : published_unit(x, fixed);
      line.points.emplace_back(x, u ? *u : kNaN);
    }
    for (int j = 1; j <= 10; ++j) {
      const double x = against_ratio ? j : 1000.0 * j;
      if (const auto u = against_ratio ? engine.unit(x, fixed) : engine.unit(fixed, x)) sim.points.emplace_back(x, *u);
    }
    p.series.push_back(std::move(line));
    p.series.push_back(std::move(sim));
  }
  p.notes = {"lines: the published (13)', (14)' (Table 1's rule)", "dots: the engine, discrete, best method"};
  return f;
}

/// Marching squares on a grid: the segments where `value` crosses `level`, as a NaN-broken line.
template <class F>
std::vector<std::pair<double, double>> contour(F value, double level, double x0, double x1, double y0, double y1, int n) {
  std::vector<std::pair<double, double>> out;
  auto xs = [&](int i) { return x0 + (x1 - x0) * i / n; };
  auto ys = [&](int j) { return y0 + (y1 - y0) * j / n; };
  std::vector<double> g((n + 1) * (n + 1));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) g[i * (n + 1) + j] = value(xs(i), ys(j));
  auto at = [&](int i, int j) { return g[i * (n + 1) + j]; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const std::array<std::pair<double, double>, 4> corner{{{xs(i), ys(j)}, {xs(i + 1), ys(j)}, {xs(i + 1), ys(j + 1)}, {xs(i), ys(j + 1)}}};
      const std::array<double, 4> v{at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
      std::vector<std::pair<double, double>> cut;
      for (int e = 0; e < 4; ++e) {
        const double a = v[e], b = v[(e + 1) % 4];
        if (!std::isfinite(a) || !std::isfinite(b) || (a < level) == (b < level)) continue;
        const double t = (level - a) / (b - a);
        cut.emplace_back(corner[e].first + t * (corner[(e + 1) % 4].first - corner[e].first),
                         corner[e].second + t * (corner[(e + 1) % 4].second - corner[e].second));
      }
      for (std::size_t k = 0; k + 1 < cut.size(); k += 2) {
        out.push_back(cut[k]);
        out.push_back(cut[k + 1]);
        out.emplace_back(kNaN, kNaN);
      }
    }
  return out;
}

Figure fig19(const EngineGrid& engine) {
  Figure f = figure("fig19.svg", "Fig. 19: lines of equal plowing time per 10 a over L/W and field area", "L/W",
                    "field area A (m²)", std::pair{1.0, 10.0}, std::pair{1000.0, 10000.0});
  auto& p = f.plot;
  auto pub = [](double k, double a) {
    const auto u = published_unit(a, k);
    return u ? *u : kNaN;
  };
  // The engine on the Table 1 grid; its level crossings along the grid lines are the markers.
  std::array<std::array<double, 10>, 10> sim{};
  for (int k = 1; k <= 10; ++k)
    for (int a = 1; a <= 10; ++a) {
      const auto u = engine.unit(k, 1000.0 * a);
      sim[k - 1][a - 1] = u ? *u : kNaN;
    }
  int colour = 0;
  for (double level = 1500; level <= 2200; level += 100, ++colour) {
    Series line{fmt::format("{:g} s / 10 a", level), kPalette[colour % kPalette.size()], Series::Style::solid,
                contour(pub, level, 1, 10, 1000, 10000, 180)};
    Series marks{line.name + " simulated", line.colour, Series::Style::rings, {}, false};
    for (int k = 0; k < 10; ++k)
      for (int a = 0; a < 10; ++a)
        for (const auto& [dk, da] : {std::pair{1, 0}, std::pair{0, 1}}) {
          if (k + dk > 9 || a + da > 9) continue;
          const double u0 = sim[k][a], u1 = sim[k + dk][a + da];
          if (!std::isfinite(u0) || !std::isfinite(u1) || (u0 < level) == (u1 < level)) continue;
          const double t = (level - u0) / (u1 - u0);
          marks.points.emplace_back(1 + k + t * dk, 1000.0 * (1 + a + t * da));
        }
    p.series.push_back(std::move(line));
    p.series.push_back(std::move(marks));
  }
  p.notes = {"lines: the published formulas; rings: where", "the engine's grid crosses the same levels"};
  return f;
}

}  // namespace

std::vector<Figure> paper_figures() {
  const EngineGrid engine;
  return {fig06(), fig16(engine), unit_time_figure(true, engine), unit_time_figure(false, engine), fig19(engine)};
}

}  // namespace tillsim::report
