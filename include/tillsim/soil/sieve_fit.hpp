#pragma once
/// Fitting sieve data to the clod-size laws of Moriizumi §3.1 (docs/soil-clods.md) by their
/// linearisations: log-normal, Rosin–Rammler, Gaudin–Schuhmann and Weibull with m = 0.5, 1, 2.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tillsim/soil/weibull.hpp"

namespace tillsim::soil {

/// Where a value stands in its input file (1-based; 0 when built in code).
struct SourcePos {
  int line = 0, col = 0;
};

/// The smallest and largest sieve opening accepted, mm: a sieve is a physical mesh, and openings
/// far outside this range make the laws' parameters overflow.
inline constexpr double kMinOpeningMm = 0.001, kMaxOpeningMm = 10000;
/// Each sieve's opening is at least this times the one below it (0.1 % more; real series step by
/// 2 % or more): closer openings make the lines' slopes arbitrary.
inline constexpr double kMinOpeningRatio = 1.001;
/// The largest size (parameter, mean, SD, x₅₀, in mm) a fitted law may report: 100 times the
/// largest opening; beyond, the data are too far from the law for its numbers to mean anything.
inline constexpr double kMaxFittedSizeMm = 1e6;
/// The most rows a sieve file may have (the output grows as rows × laws).
inline constexpr std::size_t kMaxSieves = 1000;

/// Masses retained on a sieve stack, finest first: opening 0 is the pan (everything passing the
/// finest sieve); the last sieve keeps everything above it.
struct SieveData {
  std::vector<double> opening_mm;
  std::vector<double> retained_g;
  /// Where each row's opening and mass stand (empty when built in code), for diagnostics.
  std::vector<std::array<SourcePos, 2>> at;
  std::string file;     ///< input name, for diagnostics
  int header_line = 0;  ///< where a problem of the data as a whole is reported (0: no file)
};

/// Parses `opening_mm,retained_g` CSV (core::read_csv) and checks it: numbers, openings strictly
/// increasing from the pan (0), each other one from kMinOpeningMm to kMaxOpeningMm and at least
/// kMinOpeningRatio times the one before (the pan aside), at most
/// kMaxSieves rows, masses finite
/// and ≥ 0 with a positive total that does not overflow, at least 3 sieves with mass both above
/// and below them. Throws core::InputError with every problem (FILE:LINE:COL) at once.
[[nodiscard]] SieveData parse_sieve_csv(std::string_view text, const std::string& file_name);

/// The same checks on data built in code; throws core::InputError.
void check_sieve_data(const SieveData& data);

enum class Law { log_normal, rosin_rammler, gaudin_schuhmann, weibull_m0_5, weibull_m1, weibull_m2 };
inline constexpr std::array<Law, 6> kLaws{Law::log_normal,   Law::rosin_rammler, Law::gaudin_schuhmann,
                                          Law::weibull_m0_5, Law::weibull_m1,    Law::weibull_m2};
/// "log_normal", "rosin_rammler", "gaudin_schuhmann", "weibull_m0_5", "weibull_m1", "weibull_m2".
[[nodiscard]] std::string_view key(Law law);
/// "log-normal", "Rosin–Rammler", ... for text output.
[[nodiscard]] std::string_view title(Law law);

/// Ordinary least squares of y on x and Pearson r (the thesis' §3.1.3: slope, intercept and r from one
/// computation).
struct LineFit {
  double r = 0, slope = 0, intercept = 0;
  int points = 0;
};
/// Needs ≥ 2 points with distinct x; r is NaN when y is constant. Points far below or above 1 lose
/// nothing to underflow or overflow (the sums are taken on deviations scaled by powers of two).
[[nodiscard]] LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

/// One law fitted. The line's variables (docs/soil-clods.md):
///   log-normal      height Φ⁻¹(U) − Φ⁻¹(0.001) (from the 99.9 % oversize line) on log₁₀ x
///   Rosin–Rammler   log₁₀ log₁₀(100/R) on log₁₀ x, eq. (3)–(4)
///   Gaudin–Schuhmann log₁₀ U on log₁₀ x, U in %, eq. (6)–(7)
///   Weibull m        (−ln R₁)^{1/m} on x, eq. (10)–(11)
struct LawFit {
  Law law{};
  LineFit line;
  /// The openings (mm) whose points entered the line, in order; 0 is the origin point of
  /// `include_origin` (Weibull only). The laws keep different points (docs/soil-clods.md): RR and
  /// log-normal 0 < R₁ < 1, GS 0 < U < 1, Weibull R₁ > 0 (R₁ = 1 is y = 0).
  std::vector<double> openings_mm;
  /// Named parameters in output order: Weibull m, a, b, eta_mm, gamma_mm; Rosin–Rammler n, c, d_mm;
  /// Gaudin–Schuhmann m, c, k_mm; log-normal log_sigma, sigma_g, x50_mm.
  std::vector<std::pair<std::string, double>> params;
  double mean_mm = 0, sd_mm = 0, x50_mm = 0;  ///< mass-weighted, Table 3-1-14 / 3-1-13
  double passing_10mm_pct = 0, passing_20mm_pct = 0;  ///< 砕土率 from the fitted law
  /// Per input row (the pan first): fitted % retained W_i (eq. 12) and ε = (w_i − W_i)/W_i·100 (eq. 13),
  /// empty where W_i = 0.
  std::vector<double> fitted_pct;
  std::vector<std::optional<double>> deviation_pct;
  /// The fitted cumulative oversize R₁(x) of this law.
  [[nodiscard]] double oversize(double x_mm) const;
  [[nodiscard]] double param(std::string_view name) const;
};

struct FitOptions {
  /// Adds the point (x = 0, R₁ = 1) to the Weibull lines (Tables 3-3-8/3-3-9 need it; erratum S4). The
  /// other laws are on log x, where x = 0 has no place.
  bool include_origin = false;
};

struct SieveFitResult {
  double total_g = 0;
  std::vector<double> fraction;  ///< measured mass fraction retained, per row
  std::vector<double> oversize;  ///< measured R₁ at each opening (1 at the pan)
  std::vector<LawFit> laws;      ///< in kLaws order
  Law best{};                    ///< highest r (the first in kLaws order on a tie)
  Law best_weibull{};            ///< the m ∈ {0.5, 1, 2} with the highest r (the thesis' §5.3.1)
  [[nodiscard]] const LawFit& law(Law l) const;
};

/// Fits every law; throws core::InputError for data check_sieve_data rejects, for a law whose
/// points give no line (all of one R₁, or openings too close to tell apart), and for a law whose
/// parameters, moments or deviations are not finite numbers or whose sizes exceed
/// kMaxFittedSizeMm (every law is reported, or none).
[[nodiscard]] SieveFitResult fit_sieve(const SieveData& data, const FitOptions& options = {});

/// The standard normal CDF Φ and its inverse (Acklam's rational start, refined by Halley steps).
[[nodiscard]] double normal_cdf(double z);
[[nodiscard]] double normal_quantile(double p);

}  // namespace tillsim::soil
