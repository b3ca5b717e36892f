#include "tillsim/soil/weibull.hpp"

#include <cmath>

namespace tillsim::soil {

namespace {
// Γ(1 + 1/m) and √(Γ(1 + 2/m) − Γ²(1 + 1/m)): the constants of Table 3-1-14 (0.886 and 0.463 at m = 2,
// 1 and 1 at m = 1, 2 and 4.472 at m = 0.5).
double g1(double m) { return std::tgamma(1.0 + 1.0 / m); }
double sd_factor(double m) { return std::sqrt(std::tgamma(1.0 + 2.0 / m) - g1(m) * g1(m)); }
}  // namespace

Weibull Weibull::from_mean_sd(double m, double mean_mm, double sd_mm) {
  const double a = sd_factor(m) / sd_mm;
  return {m, a, g1(m) - a * mean_mm};
}

double Weibull::oversize(double x_mm) const {
  const double y = a_per_mm * x_mm + b;
  return y <= 0 ? 1.0 : std::exp(-std::pow(y, m));
}

double Weibull::mean_mm() const { return (g1(m) - b) / a_per_mm; }
double Weibull::sd_mm() const { return sd_factor(m) / a_per_mm; }
double Weibull::x_at_oversize_mm(double p) const { return (std::pow(-std::log(p), 1.0 / m) - b) / a_per_mm; }

std::vector<double> Weibull::mass_fractions(const std::vector<double>& openings_mm) const {
  std::vector<double> out;
  for (std::size_t i = 0; i < openings_mm.size(); ++i) {
    const double lo = openings_mm[i] <= 0 ? 1.0 : oversize(openings_mm[i]);  // the pan holds all below the finest sieve
    const double hi = i + 1 < openings_mm.size() ? oversize(openings_mm[i + 1]) : 0.0;
    out.push_back(lo - hi);
  }
  return out;
}

}  // namespace tillsim::soil
