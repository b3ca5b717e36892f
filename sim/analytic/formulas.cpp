#include "tillsim/analytic/formulas.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <tuple>

#include <fmt/format.h>

#include "tillsim/analytic/turn_time.hpp"

namespace tillsim::analytic {

std::string_view name(Method method) {
  switch (method) {
    case Method::mixed: return "mixed";
    case Method::back: return "back";
    case Method::semi_continuous: return "semi_continuous";
    case Method::continuous: return "continuous";
  }
  return "?";
}

std::optional<Method> method_from_name(std::string_view n) {
  for (Method m : kAllMethods)
    if (name(m) == n) return m;
  return std::nullopt;
}

std::string_view name(Variant variant) {
  switch (variant) {
    case Variant::published: return "published";
    case Variant::exact: return "exact";
    case Variant::repaired: return "repaired";
  }
  return "?";
}

// ---- Inner field (1)-(4) ----------------------------------------------------------------------

double section_time_s(const Coefficients& c, const Layout& f) {
  const double pass_m = f.length_m - 2.0 * f.headland_m;
  return f.section_m / (c.work_speed_m_s * c.plow_width_m) * pass_m + section_turn_time_s(c, f.section_m);
}

double section_unit_time_s_m2(const Coefficients& c, const Layout& f) {
  return section_time_s(c, f) / (f.section_m * (f.length_m - 2.0 * f.headland_m));
}

double inner_block_time_s(const Coefficients& c, const Layout& f, double block_width_m) {
  return block_width_m / f.section_m * section_time_s(c, f);  // sections as a real number
}

double inner_unit_time_s_m2(const Coefficients& c, const Layout& f) {
  const double block_w = f.width_m - 2.0 * f.headland_m;
  return inner_block_time_s(c, f, block_w) / ((f.length_m - 2.0 * f.headland_m) * block_w);
}

// ---- Peripheral methods (5)-(12) ----------------------------------------------------------------

namespace {
double ring_area_m2(const Layout& f) {
  const double l = f.headland_m;
  return 2.0 * f.width_m * l + 2.0 * f.length_m * l - 4.0 * l * l;
}
}  // namespace

double mixed_headlands_time_s(const Coefficients& c, const Layout& f, int strips) {
  const double l = f.headland_m;
  const double b = c.plow_width_m;
  const double corners_s = 4.0 * (l / b) * c.reverse_run(l);
  const double strip_s = l / (b * c.work_speed_m_s) * (f.width_m - 2.0 * l) + section_turn_time_s(c, l);
  return corners_s + strips * strip_s;
}

double mixed_headlands_unit_time_s_m2(const Coefficients& c, const Layout& f) {
  return mixed_headlands_time_s(c, f, 1) / (f.width_m * f.headland_m);
}

double back_headlands_time_s(const Coefficients& c, const Layout& f) {
  return 4.0 * (f.headland_m / c.plow_width_m) * c.reverse_run(f.width_m / 2.0);
}

double back_headlands_unit_time_s_m2(const Coefficients& c, const Layout& f) {
  return back_headlands_time_s(c, f) / (f.width_m * f.headland_m);
}

double semi_continuous_ring_time_s(const Coefficients& c, const Layout& f) {
  const double l = f.headland_m;
  const double laps = l / c.plow_width_m;
  return 2.0 * laps / c.work_speed_m_s * (f.width_m + f.length_m - 2.0 * l) + 4.0 * laps * c.corner(l);
}

double semi_continuous_ring_unit_time_s_m2(const Coefficients& c, const Layout& f) {
  return semi_continuous_ring_time_s(c, f) / ring_area_m2(f);
}

double continuous_ring_time_s(const Coefficients& c, const Layout& f) {
  const double l = f.headland_m;
  const double b = c.plow_width_m;
  const double r1 = c.arc_radius_m;
  const double laps = l / b;
  const double straight_s = 2.0 * laps / c.work_speed_m_s * (f.width_m + f.length_m - 2.0 * l - 4.0 * r1);
  const double arcs_s = laps / c.arc_speed_m_s * 2.0 * std::numbers::pi * r1;
  const double corner_runs = r1 * std::numbers::sqrt2 / b;  // 7.07 per corner at the paper's values
  const double residue_s = 4.0 * corner_runs * c.reverse_run(l * std::numbers::sqrt2);
  return straight_s + arcs_s + residue_s;
}

double continuous_ring_unit_time_s_m2(const Coefficients& c, const Layout& f) {
  return continuous_ring_time_s(c, f) / ring_area_m2(f);
}

// ---- Totals (13)-(15), exact and repaired -------------------------------------------------------

double total_time_s(const Coefficients& c, const Layout& f, Method method, Variant variant) {
  if (variant == Variant::published)
    throw std::invalid_argument("total_time_s: the published variant has its own functions (published_totals)");
  const double ring_block_w = f.width_m - 2.0 * f.headland_m;
  switch (method) {
    case Method::mixed:
      return inner_block_time_s(c, f, f.width_m) +
             mixed_headlands_time_s(c, f, variant == Variant::repaired ? 2 : 1);
    case Method::back: return inner_block_time_s(c, f, f.width_m) + back_headlands_time_s(c, f);
    case Method::semi_continuous:
      return inner_block_time_s(c, f, ring_block_w) + semi_continuous_ring_time_s(c, f);
    case Method::continuous: return inner_block_time_s(c, f, ring_block_w) + continuous_ring_time_s(c, f);
  }
  return 0.0;
}

MethodTotals method_totals(const Coefficients& c, const Layout& f, Variant variant) {
  MethodTotals t;
  for (Method m : kAllMethods) t.total_s[static_cast<int>(m)] = total_time_s(c, f, m, variant);
  t.best = *std::min_element(kAllMethods.begin(), kAllMethods.end(), [&](Method a, Method b) { return t[a] < t[b]; });
  return t;
}

std::optional<double> crossover_width_m(const Coefficients& c, const Layout& f, Variant variant) {
  // mixed − semi is linear in W (the W·L terms cancel): solve it from two widths.
  auto gap = [&](double w) {
    Layout g = f;
    g.width_m = w;
    return total_time_s(c, g, Method::mixed, variant) - total_time_s(c, g, Method::semi_continuous, variant);
  };
  const double g0 = gap(0.0);
  const double slope = gap(1.0) - g0;
  if (std::abs(slope) < 1e-9 * (1.0 + std::abs(g0))) return std::nullopt;
  return -g0 / slope;
}

// ---- Published forms ----------------------------------------------------------------------------

double section_time_published_s(double L, double l) { return 10.0 * (L - 2.0 * l) + 112.64; }

double inner_block_time_published_s(double W, double L, double l) {
  return 1.4 * (W - 2.0 * l) * (L - 2.0 * l) + 16.09 * (W - 2.0 * l);
}

double inner_block_full_width_published_s(double W, double L, double l) {
  return 1.4 * W * (L - 2.0 * l) + 16.09 * W;
}

double inner_unit_time_published_s_m2(double L, double l) { return 1.4 + 16.09 / (L - 2.0 * l); }

double mixed_headlands_factored_published_s(double W, double l) {
  return 5.71 * l * (1.8 * l + 5.0) + 1.4 * l * (W - 2.0 * l) + 1.4 * (0.55 * l * l + 4.0 * l + 23.9);
}

double mixed_headlands_published_s(double W, double l) { return 8.24 * l * l + 34.15 * l + 1.4 * W * l + 33.46; }

double mixed_headlands_unit_time_published_s_m2(double W, double l) {
  return 8.24 * l / W + 34.15 / W + 1.4 + 33.46 / (W * l);
}

double back_headlands_published_s(double W, double l) { return 5.139 * W * l + 28.55 * l; }

double back_headlands_unit_time_published_s_m2(double W) { return 5.139 + 28.55 / W; }

double semi_continuous_ring_published_s(double W, double L, double l) {
  return 2.85 * l * (W + L - 2.0 * l) + 5.7 * l * (0.8 * l + 8.0);
}

double semi_continuous_ring_unit_time_published_s_m2(double W, double L, double l) {
  const double p = W + L - 2.0 * l;
  return 1.42 + 2.28 * l / p + 22.8 / p;
}

double continuous_ring_published_s(double W, double L, double l) {
  return 2.85 * l * (W + L - 2.0 * l) + 69.86 * l + 140.0;
}

double continuous_ring_unit_time_published_s_m2(double W, double L, double l) {
  return 1.42 + (35.0 * l + 70.0) / (l * (W + L - 2.0 * l));
}

double mixed_total_published_s(double W, double L, double l) {
  return 1.4 * W * L - 1.4 * W * l + 16.09 * W + 8.24 * l * l + 34.15 * l + 33.46;
}

double semi_continuous_total_published_s(double W, double L, double l) {
  return 1.4 * W * L + 0.05 * W * l + 0.05 * L * l + 16.09 * W + 4.46 * l * l + 13.42 * l;
}

double mixed_total_unit_time_published_s_m2(double W, double L, double constant) {
  return 1.4 + 6.29 / L + constant / (W * L);
}

double semi_continuous_total_unit_time_published_s_m2(double W, double L) {
  return 1.4 + 16.44 / L + 0.35 / W + 312.48 / (W * L);
}

double crossover_width_published_m(double L) { return -0.0345 * L + 35.84; }

double crossover_width_published_unrounded_m(double L) { return (363.79 - 0.35 * L) / 10.15; }

std::optional<PublishedTotals> published_totals(const Coefficients& c, const Layout& f, std::string* why) {
  const char* reason = nullptr;
  if (f.section_m != 7.0)
    reason = "the printed coefficients of (13) and (14) build in w = 7 m";
  else if (!c.matches_published_totals())
    reason = "the printed coefficients of (13) and (14) build in the paper's b, V1, r and its Ω, U, "
             "reverse-run and corner regressions";
  if (reason) {
    if (why) *why = reason;
    return std::nullopt;
  }
  PublishedTotals t;
  t.mixed_s = mixed_total_published_s(f.width_m, f.length_m, f.headland_m);
  t.semi_continuous_s = semi_continuous_total_published_s(f.width_m, f.length_m, f.headland_m);
  t.best = t.semi_continuous_s < t.mixed_s ? Method::semi_continuous : Method::mixed;
  return t;
}

// ---- Validity -----------------------------------------------------------------------------------

std::vector<LayoutProblem> layout_problems(const Coefficients& c, const Layout& f) {
  std::vector<LayoutProblem> out;
  const double b = c.plow_width_m;
  auto positive = [&](std::string_view member, double v) {
    if (std::isfinite(v) && v > 0.0) return true;
    out.push_back({member, fmt::format("must be a finite number > 0 (got {:g})", v)});
    return false;
  };
  const bool w_ok = positive("width_m", f.width_m);
  const bool len_ok = positive("length_m", f.length_m);
  const bool l_ok = positive("headland_m", f.headland_m);
  if (positive("section_m", f.section_m) && f.section_m < b)
    out.push_back({"section_m", fmt::format("must be ≥ the plow width {:g} m (got {:g})", b, f.section_m)});
  if (!l_ok) return out;
  if (f.headland_m < b) {
    out.push_back({"headland_m", fmt::format("must be ≥ the plow width {:g} m (got {:g})", b, f.headland_m)});
    return out;
  }
  // The turn integrals run over intervals 0…w (lands) and 0…l (mixed strips): every turn time
  // there must be ≥ 0, or the model integrates negative times (a large r keeps Ω turns far out).
  for (const auto& [member, end] : {std::pair{std::string_view("section_m"), f.section_m},
                                    std::pair{std::string_view("headland_m"), f.headland_m}}) {
    if (!(end > 0.0)) continue;
    const double s = 2.0 * c.min_turn_radius_m;
    for (const auto& [x, y, line] : {std::tuple{std::min(end, s), c.turn_omega(std::min(end, s)), "Ω"},
                                     std::tuple{end, end > s ? c.turn_u(end) : 0.0, "U"}, std::tuple{0.0, c.turn_omega(0.0), "Ω"}})
      if (y < 0.0) {
        out.push_back({member, fmt::format("gives a negative turn time: the {} line is {:.3g} s at x = {:g} m (r = {:g} m)",
                                           line, y, x, c.min_turn_radius_m)});
        break;
      }
  }
  const double min_side = 2.0 * f.headland_m + b;
  if (w_ok && f.width_m < min_side)
    out.push_back({"width_m", fmt::format("must be ≥ 2·headland + plow width = {:g} m (got {:g})", min_side, f.width_m)});
  if (len_ok && f.length_m < min_side)
    out.push_back({"length_m", fmt::format("must be ≥ 2·headland + plow width = {:g} m (got {:g})", min_side, f.length_m)});
  return out;
}

}  // namespace tillsim::analytic
