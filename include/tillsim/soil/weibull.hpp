#pragma once
/// The Weibull clod-size distribution of Moriizumi (seed 002) on the cumulative mass oversize:
/// R₁(x) = exp(−(a·x + b)ᵐ), the line y = (−ln R₁)^{1/m} = a·x + b of eqs (9)–(11).
///
/// Clod sizes are in mm throughout the soil module: the thesis' sieve openings and its fitted
/// slopes (a in 1/mm) are given in mm, so the names carry `_mm` rather than converting to SI.

#include <vector>

namespace tillsim::soil {

struct Weibull {
  double m = 2.0;       ///< shape; the thesis uses 0.5, 1 and 2 (m = 2: Rayleigh)
  double a_per_mm = 0;  ///< slope a = 1/α^{1/m} = 1/η (eq. 11)
  double b = 0;         ///< intercept b = −γ/η (eq. 11); b > 0 puts the location γ below 0

  /// From a shape and the mass-weighted mean and SD (Table 3-1-14 inverted): a = √(Γ(1+2/m) − Γ²(1+1/m))/SD,
  /// b = Γ(1+1/m) − a·mean.
  [[nodiscard]] static Weibull from_mean_sd(double m, double mean_mm, double sd_mm);

  /// Cumulative mass fraction oversize R₁(x) (eq. 9); 1 where a·x + b ≤ 0 (below the location γ).
  [[nodiscard]] double oversize(double x_mm) const;
  /// Mass fraction passing a sieve of opening x, 1 − R₁(x): the 砕土率 as a fraction.
  [[nodiscard]] double passing(double x_mm) const { return 1.0 - oversize(x_mm); }
  /// Mass-weighted mean clod size (Γ(1+1/m) − b)/a (Table 3-1-14, general m).
  [[nodiscard]] double mean_mm() const;
  /// Mass-weighted SD √(Γ(1+2/m) − Γ²(1+1/m))/a (Table 3-1-14, general m).
  [[nodiscard]] double sd_mm() const;
  /// Size at oversize fraction p: ((−ln p)^{1/m} − b)/a (Table 3-1-14).
  [[nodiscard]] double x_at_oversize_mm(double p) const;
  /// 50 % size ((ln 2)^{1/m} − b)/a (Table 3-1-14).
  [[nodiscard]] double x50_mm() const { return x_at_oversize_mm(0.5); }
  /// Scale η = 1/a and location γ = −b/a of R₁ = exp(−((x − γ)/η)ᵐ).
  [[nodiscard]] double eta_mm() const { return 1.0 / a_per_mm; }
  [[nodiscard]] double gamma_mm() const { return -b / a_per_mm; }
  /// A virtual sieve analysis: the mass fraction retained on each of `openings_mm` (ascending, the
  /// first one 0 for the pan), the last one keeping everything above it (eq. 12).
  [[nodiscard]] std::vector<double> mass_fractions(const std::vector<double>& openings_mm) const;
};

}  // namespace tillsim::soil
