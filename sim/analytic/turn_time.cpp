#include "tillsim/analytic/turn_time.hpp"

#include <cmath>
#include <numbers>

namespace tillsim::analytic {

double crossing_m(const LinearFit& a, const LinearFit& b) {
  return (b.intercept - a.intercept) / (a.slope - b.slope);
}

bool Coefficients::matches_published_totals() const {
  const Coefficients d{};
  return plow_width_m == d.plow_width_m && work_speed_m_s == d.work_speed_m_s &&
         min_turn_radius_m == d.min_turn_radius_m && turn_omega == d.turn_omega && turn_u == d.turn_u && reverse_run == d.reverse_run &&
         corner == d.corner;
}

std::string_view name(PaperTurn turn) {
  switch (turn) {
    case PaperTurn::figure8: return "figure8";
    case PaperTurn::omega: return "omega";
    case PaperTurn::v: return "v";
    case PaperTurn::u: return "u";
  }
  return "?";
}

double turn_time_s(const Coefficients& c, PaperTurn turn, double interval_m) {
  switch (turn) {
    case PaperTurn::figure8: return c.turn_figure8(interval_m);
    case PaperTurn::omega: return c.turn_omega(interval_m);
    case PaperTurn::v: return c.turn_v(interval_m);
    case PaperTurn::u: return c.turn_u(interval_m);
  }
  return 0.0;
}

PaperTurn paper_turn_choice(const Coefficients& c, double interval_m) {
  return interval_m < 2.0 * c.min_turn_radius_m ? PaperTurn::omega : PaperTurn::u;
}

double paper_turn_time_s(const Coefficients& c, double interval_m) {
  return turn_time_s(c, paper_turn_choice(c, interval_m), interval_m);
}

std::optional<double> turn_distance_m(PaperTurn turn, double r, double x) {
  constexpr double pi = std::numbers::pi;
  if (!(r > 0.0) || !(x >= 0.0)) return std::nullopt;
  switch (turn) {
    case PaperTurn::omega: {  // arcs φ, π + 2φ, φ with cos φ = (x/2 + r)/(2r)
      if (x > 2.0 * r) return std::nullopt;
      return pi * r + 4.0 * r * std::acos((x / 2.0 + r) / (2.0 * r));
    }
    case PaperTurn::figure8: {  // arcs θ, π + 2θ, θ with cos θ = (r − x/2)/(2r)
      if (x > 6.0 * r) return std::nullopt;
      return pi * r + 4.0 * r * std::acos((r - x / 2.0) / (2.0 * r));
    }
    case PaperTurn::v: return pi * r + 2.0 * r + x;  // quarter arc, reverse x + 2r, quarter arc
    case PaperTurn::u: {                              // quarter arc, straight x − 2r, quarter arc
      if (x < 2.0 * r) return std::nullopt;
      return pi * r + x - 2.0 * r;
    }
  }
  return std::nullopt;
}

std::optional<double> paper_average_distance_m(PaperTurn turn, double radius_m) {
  constexpr double pi = std::numbers::pi;
  if (turn == PaperTurn::figure8) return 8.0 / 3.0 * pi * radius_m;
  if (turn == PaperTurn::omega) return 5.0 / 3.0 * pi * radius_m;
  return std::nullopt;
}

namespace {
/// ∫ from x0 to x1 of the line, s·m.
double integral(const LinearFit& y, double x0, double x1) {
  return y.slope / 2.0 * (x1 * x1 - x0 * x0) + y.intercept * (x1 - x0);
}
}  // namespace

double turn_time_integral_s_m(const Coefficients& c, double w) {
  const double switch_m = 2.0 * c.min_turn_radius_m;
  if (w <= switch_m) return integral(c.turn_omega, 0.0, w);
  return integral(c.turn_omega, 0.0, switch_m) + integral(c.turn_u, switch_m, w);  // A1 + A2
}

double section_turn_time_s(const Coefficients& c, double section_m) {
  return turn_time_integral_s_m(c, section_m) / c.plow_width_m;
}

double optimum_section_integral_m(const Coefficients& c) {
  // On the U branch C(x)/x = (aU/2)x + cU + K/x with K = C(2r) − (aU/2)(2r)² − cU·2r,
  // so x* = √(2K/aU). Where that falls below 2r the mean still falls up to the switch.
  const double s = 2.0 * c.min_turn_radius_m;
  const double k = turn_time_integral_s_m(c, s) - c.turn_u.slope / 2.0 * s * s - c.turn_u.intercept * s;
  if (c.turn_u.slope > 0.0 && k > 0.0) {
    const double x = std::sqrt(2.0 * k / c.turn_u.slope);
    if (x >= s) return x;
  }
  return s;
}

double discrete_turn_time_s_per_m(const Coefficients& c, int n) {
  const double b = c.plow_width_m;
  double sum = 0.0;
  for (int k = 1; k < n; ++k) sum += paper_turn_time_s(c, k * b);
  sum += paper_turn_time_s(c, ((n + 1) / 2) * b);  // transition into the next section
  return sum / (n * b);
}

int optimum_section_discrete_passes(const Coefficients& c, int max_passes) {
  int best = 2;
  for (int n = 3; n <= max_passes; ++n)
    if (discrete_turn_time_s_per_m(c, n) < discrete_turn_time_s_per_m(c, best)) best = n;
  return best;
}

}  // namespace tillsim::analytic
