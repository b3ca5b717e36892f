#include "tillsim/soil/sieve_fit.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "tillsim/core/csv.hpp"
#include "tillsim/core/diagnostic.hpp"
#include "tillsim/core/parse.hpp"

namespace tillsim::soil {

namespace {

constexpr double kLn10 = std::numbers::ln10;

/// The measured shares of a stack, each from its own sum so that neither loses digits to 1 − x:
/// R₁ = mass on and above sieve i / total (from the top: empty lower sieves give exactly 1) and
/// U = mass below it / total.
struct Shares {
  double total = 0;
  std::vector<double> R, U;
  /// A point of the laws on log x (0 < R₁ < 1): mass both above and below the sieve.
  [[nodiscard]] bool inner(std::size_t i) const { return R[i] > 0 && U[i] > 0; }
};
Shares shares_of(const std::vector<double>& w) {
  Shares s;
  std::vector<double> tail(w.size() + 1, 0.0), head(w.size() + 1, 0.0);
  for (std::size_t i = w.size(); i-- > 0;) tail[i] = tail[i + 1] + w[i];
  for (std::size_t i = 0; i < w.size(); ++i) head[i + 1] = head[i] + w[i];
  s.total = tail[0];
  for (std::size_t i = 0; i < w.size(); ++i) {
    s.R.push_back(s.total > 0 ? tail[i] / s.total : 0.0);
    s.U.push_back(s.total > 0 ? head[i] / s.total : 0.0);
  }
  return s;
}

/// −ln R₁, from U where R₁ is near 1 (there −ln R₁ = −ln(1 − U) and R₁ itself has lost the digits).
double minus_ln_R(const Shares& s, std::size_t i) { return s.U[i] < 0.5 ? -std::log1p(-s.U[i]) : -std::log(s.R[i]); }

core::Diagnostic at(const SieveData& d, SourcePos p, std::string message) { return {d.file, p.line, p.col, std::move(message)}; }
SourcePos pos_of(const SieveData& d, std::size_t row, int field) {
  return row < d.at.size() ? d.at[row][static_cast<std::size_t>(field)] : SourcePos{};
}
SourcePos whole(const SieveData& d) { return {d.header_line, d.header_line > 0 ? 1 : 0}; }

/// The checks that need the whole stack: a total that is finite (blamed on the row where the sum,
/// taken in file order, overflows) and positive, and 3 sieves with 0 < R₁ < 1 so that every law has
/// at least 3 points (a line through 2 points always has |r| = 1).
void check_whole(const SieveData& d, std::vector<core::Diagnostic>& errors) {
  const Shares s = shares_of(d.retained_g);
  if (!std::isfinite(s.total)) {
    double sum = 0;
    std::size_t i = 0;
    while (i + 1 < d.retained_g.size() && std::isfinite(sum + d.retained_g[i])) sum += d.retained_g[i++];
    errors.push_back(at(d, pos_of(d, i, 1),
                        "retained_g: the masses up to this row sum to more than the largest representable number: scale "
                        "them down"));
    return;
  }
  if (!(s.total > 0)) {
    errors.push_back(at(d, whole(d), "the retained masses sum to 0: nothing to fit"));
    return;
  }
  int inner = 0;
  for (std::size_t i = 1; i < s.R.size(); ++i) inner += s.inner(i);
  if (inner < 3)
    errors.push_back(at(d, whole(d),
                        fmt::format("too few points for a fit: {} sieve(s) have mass both above and below them, at least 3 "
                                    "are needed",
                                    inner)));
}

/// Per-row checks: the pan first, the others within the opening range and strictly increasing,
/// masses ≥ 0. `first_row`: row i is the file's first data row; `after_previous`: the file's
/// previous row is d's row i − 1 (false when that row was not read, so there is nothing to compare
/// the order with).
void check_row(const SieveData& d, std::size_t i, bool first_row, bool after_previous, std::vector<core::Diagnostic>& errors) {
  const double x = d.opening_mm[i], w = d.retained_g[i];
  const SourcePos xp = pos_of(d, i, 0), wp = pos_of(d, i, 1);
  if (!std::isfinite(x) || x < 0)
    errors.push_back(at(d, xp, "opening_mm: must be a finite number ≥ 0"));
  else if (first_row && x != 0)
    errors.push_back(at(d, xp, fmt::format("opening_mm: the first row must be the pan, opening 0 (got {})", x)));
  else if (x != 0 && (x < kMinOpeningMm || x > kMaxOpeningMm))
    errors.push_back(at(d, xp, fmt::format("opening_mm: a sieve opening must be from {:g} to {:g} mm (got {})", kMinOpeningMm,
                                           kMaxOpeningMm, x)));
  else if (after_previous && i > 0 && x == d.opening_mm[i - 1])
    errors.push_back(at(d, xp, fmt::format("opening_mm: duplicate opening {}", x)));
  else if (after_previous && i > 0 && x < d.opening_mm[i - 1])
    errors.push_back(
        at(d, xp, fmt::format("opening_mm: openings must increase, finest first (got {} after {})", x, d.opening_mm[i - 1])));
  else if (after_previous && i > 1 && x < d.opening_mm[i - 1] * kMinOpeningRatio)
    errors.push_back(at(d, xp, fmt::format("opening_mm: must be at least {:g} % above the previous opening {} (got {}): sieves "
                                           "closer than that cannot be told apart",
                                           (kMinOpeningRatio - 1) * 100, d.opening_mm[i - 1], x)));
  if (!std::isfinite(w) || w < 0) errors.push_back(at(d, wp, "retained_g: must be a finite number ≥ 0"));
}

[[noreturn]] void fail(std::vector<core::Diagnostic> errors) {
  core::sort_by_position(errors);
  throw core::InputError(std::move(errors));
}

}  // namespace

SieveData parse_sieve_csv(std::string_view text, const std::string& file_name) {
  std::vector<core::Diagnostic> errors;
  SieveData d;
  d.file = file_name;
  const core::CsvTable table =
      core::read_csv(text, "opening_mm,retained_g", 2, file_name, errors, {kMaxSieves, "a sieve stack has a few dozen sieves"});
  d.header_line = table.header_line;
  bool previous_read = true;
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    const core::CsvRow& row = table.rows[k];
    const auto x = core::parse_number<double>(row.fields[0].text);
    const auto w = core::parse_number<double>(row.fields[1].text);
    if (!x) errors.push_back(core::at(file_name, row.fields[0], "opening_mm: must be a number"));
    if (!w) errors.push_back(core::at(file_name, row.fields[1], "retained_g: must be a number"));
    if (!x || !w) {
      previous_read = false;
      continue;
    }
    d.opening_mm.push_back(*x);
    d.retained_g.push_back(*w);
    d.at.push_back({SourcePos{row.fields[0].line, row.fields[0].col}, SourcePos{row.fields[1].line, row.fields[1].col}});
    check_row(d, d.opening_mm.size() - 1, k == 0 && !row.follows_rejected, previous_read && !row.follows_rejected, errors);
    previous_read = true;
  }
  if (errors.empty()) check_whole(d, errors);
  if (!errors.empty()) fail(std::move(errors));
  return d;
}

void check_sieve_data(const SieveData& d) {
  std::vector<core::Diagnostic> errors;
  if (d.opening_mm.size() != d.retained_g.size())
    throw std::invalid_argument("sieve data: opening_mm and retained_g differ in length");
  for (std::size_t i = 0; i < d.opening_mm.size(); ++i) check_row(d, i, i == 0, true, errors);
  if (d.opening_mm.empty()) errors.push_back(at(d, whole(d), "no data rows"));
  if (errors.empty()) check_whole(d, errors);
  if (!errors.empty()) fail(std::move(errors));
}

std::string_view key(Law law) {
  switch (law) {
    case Law::log_normal: return "log_normal";
    case Law::rosin_rammler: return "rosin_rammler";
    case Law::gaudin_schuhmann: return "gaudin_schuhmann";
    case Law::weibull_m0_5: return "weibull_m0_5";
    case Law::weibull_m1: return "weibull_m1";
    case Law::weibull_m2: return "weibull_m2";
  }
  return "?";
}

std::string_view title(Law law) {
  switch (law) {
    case Law::log_normal: return "log-normal";
    case Law::rosin_rammler: return "Rosin–Rammler";
    case Law::gaudin_schuhmann: return "Gaudin–Schuhmann";
    case Law::weibull_m0_5: return "Weibull m = 0.5";
    case Law::weibull_m1: return "Weibull m = 1";
    case Law::weibull_m2: return "Weibull m = 2";
  }
  return "?";
}

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  const auto n = static_cast<double>(x.size());
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i], my += y[i];
  mx /= n, my /= n;
  // The deviations scaled by powers of two (exactly, so ordinary data give the same bits) keep their
  // squares from underflowing: heights of 1e-199 apart once gave syy = 0 and "all points equal".
  double ax = 0, ay = 0;
  for (std::size_t i = 0; i < x.size(); ++i) ax = std::max(ax, std::abs(x[i] - mx)), ay = std::max(ay, std::abs(y[i] - my));
  const int ex = ax > 0 ? std::ilogb(ax) : 0, ey = ay > 0 ? std::ilogb(ay) : 0;
  double sxx = 0, syy = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double dx = std::ldexp(x[i] - mx, -ex), dy = std::ldexp(y[i] - my, -ey);
    sxx += dx * dx;
    syy += dy * dy;
    sxy += dx * dy;
  }
  LineFit f;
  f.points = static_cast<int>(x.size());
  f.slope = std::ldexp(sxy / sxx, ey - ex);
  f.intercept = my - f.slope * mx;
  f.r = syy > 0 ? sxy / std::sqrt(sxx * syy) : std::nan("");
  return f;
}

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

double normal_quantile(double p) {
  if (!(p > 0 && p < 1)) return p == 0 ? -INFINITY : p == 1 ? INFINITY : std::nan("");
  // P. J. Acklam's rational approximation (relative error 1.15e-9), then Halley steps to full precision.
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                                 1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                 6.680131188771972e+01,  -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                 -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                 3.754408661907416e+00};
  constexpr double lo = 0.02425;
  auto tail = [&](double q) {
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  };
  double x;
  if (p < lo) {
    x = tail(std::sqrt(-2 * std::log(p)));
  } else if (p > 1 - lo) {
    x = -tail(std::sqrt(-2 * std::log1p(-p)));
  } else {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  }
  for (int k = 0; k < 2; ++k) {
    // Beyond |x| ≈ 37.6 (p below about 1e-308) exp(x²/2) overflows: the start is kept there.
    if (x * x / 2 > 700) break;
    const double e = normal_cdf(x) - p;
    const double u = e * std::sqrt(2 * std::numbers::pi) * std::exp(x * x / 2);
    x -= u / (1 + x * u / 2);
  }
  return x;
}

namespace {
/// The log-normal heights are measured from the 99.9 % oversize line (the thesis' §3.1.3; docs/soil-clods.md).
double ln_baseline() { return normal_quantile(0.001); }
/// Why `f` cannot be reported, if it cannot: a number that is not finite, or a size (a parameter
/// or moment in mm) beyond ±kMaxFittedSizeMm. `openings_mm` name the rows.
std::optional<std::string> unreportable(const LawFit& f, const std::vector<double>& openings_mm) {
  const auto judge = [](std::string_view name, double v) -> std::optional<std::string> {
    if (!std::isfinite(v)) return fmt::format("{} is not a finite number", name);
    if (name.ends_with("_mm") && std::abs(v) > kMaxFittedSizeMm)
      return fmt::format("{} is {:.3g} mm, beyond ±{:g} mm", name, v, kMaxFittedSizeMm);
    return std::nullopt;
  };
  std::vector<std::pair<std::string, double>> named = f.params;
  named.insert(named.end(), {{"mean_mm", f.mean_mm}, {"sd_mm", f.sd_mm}, {"x50_mm", f.x50_mm},
                             {"passing_10mm_pct", f.passing_10mm_pct}, {"passing_20mm_pct", f.passing_20mm_pct}});
  for (std::size_t i = 0; i < f.fitted_pct.size(); ++i) {
    named.emplace_back(fmt::format("fitted_pct at {} mm", openings_mm[i]), f.fitted_pct[i]);
    if (f.deviation_pct[i]) named.emplace_back(fmt::format("deviation_pct at {} mm", openings_mm[i]), *f.deviation_pct[i]);
  }
  for (const auto& [name, v] : named)
    if (auto why = judge(name, v)) return why;
  return std::nullopt;
}
double weibull_shape(Law l) { return l == Law::weibull_m0_5 ? 0.5 : l == Law::weibull_m1 ? 1.0 : 2.0; }
bool is_weibull(Law l) { return l == Law::weibull_m0_5 || l == Law::weibull_m1 || l == Law::weibull_m2; }
}  // namespace

double LawFit::param(std::string_view name) const {
  for (const auto& [k, v] : params)
    if (k == name) return v;
  throw std::out_of_range(fmt::format("{} has no parameter '{}'", key(law), name));
}

double LawFit::oversize(double x_mm) const {
  if (x_mm <= 0) return 1.0;
  const double s = line.slope, c = line.intercept, lx = std::log10(x_mm);
  switch (law) {
    case Law::log_normal: return 1.0 - normal_cdf(s * lx + c + ln_baseline());
    case Law::rosin_rammler: return std::pow(10.0, -std::pow(10.0, s * lx + c));          // eq. (3)
    case Law::gaudin_schuhmann: return 1.0 - std::min(1.0, std::pow(10.0, s * lx + c) / 100);  // eq. (5)–(6)
    default: return Weibull{weibull_shape(law), s, c}.oversize(x_mm);                   // eq. (9)
  }
}

const LawFit& SieveFitResult::law(Law l) const { return laws.at(static_cast<std::size_t>(l)); }

SieveFitResult fit_sieve(const SieveData& data, const FitOptions& options) {
  check_sieve_data(data);
  SieveFitResult res;
  const Shares sh = shares_of(data.retained_g);
  res.total_g = sh.total;
  res.oversize = sh.R;
  for (double w : data.retained_g) res.fraction.push_back(w / res.total_g);
  const auto& xs = data.opening_mm;

  for (Law law : kLaws) {
    LawFit f;
    f.law = law;
    std::vector<double> X, Y;
    std::vector<std::size_t> rows;  // the data row of each point, for messages
    if (is_weibull(law) && options.include_origin) X.push_back(0), Y.push_back(0), f.openings_mm.push_back(0);
    for (std::size_t i = 1; i < xs.size(); ++i) {
      const std::size_t before = X.size();
      const double R = sh.R[i], U = sh.U[i];
      switch (law) {
        case Law::log_normal: {  // probit height of U on log x (eq. 1); −Φ⁻¹(R₁) keeps the digits of a small R₁
          const double probit = U < 0.5 ? normal_quantile(U) : -normal_quantile(R);
          if (sh.inner(i)) X.push_back(std::log10(xs[i])), Y.push_back(probit - ln_baseline());
          break;
        }
        case Law::rosin_rammler:  // eq. (3)–(4): log log(100/R) = log₁₀(−ln R₁ / ln 10)
          if (sh.inner(i)) X.push_back(std::log10(xs[i])), Y.push_back(std::log10(minus_ln_R(sh, i) / kLn10));
          break;
        case Law::gaudin_schuhmann:  // eq. (6)–(7): log U, U in %; law (5) holds only for x ≤ k, so a sieve
                                     // that passes everything (U = 100 %) is not a point (as the empty 125 mm
                                     // sieve of the thesis' worked example, "not listed")
          if (sh.inner(i)) X.push_back(std::log10(xs[i])), Y.push_back(std::log10(100 * U));
          break;
        default:  // eq. (10)–(11): (−ln R₁)^{1/m}; R₁ = 1 gives y = 0
          if (R > 0) X.push_back(xs[i]), Y.push_back(std::pow(minus_ln_R(sh, i), 1 / weibull_shape(law)));
      }
      if (X.size() > before) f.openings_mm.push_back(xs[i]), rows.push_back(i);
    }
    f.line = fit_line(X, Y);
    if (!std::isfinite(f.line.r) || !std::isfinite(f.line.slope)) {
      // Openings strictly increase, so x is constant only when they are too close to tell apart on a log scale.
      const bool same_x = std::adjacent_find(X.begin(), X.end(), std::not_equal_to<>()) == X.end();
      std::string list;
      for (double x : f.openings_mm) list += fmt::format("{}{}", list.empty() ? "" : ", ", x);
      const std::size_t first = rows.empty() ? 0 : rows.front();
      double r_lo = 1, r_hi = 0;
      for (std::size_t i : rows) r_lo = std::min(r_lo, sh.R[i]), r_hi = std::max(r_hi, sh.R[i]);
      fail({at(data, pos_of(data, first, same_x ? 0 : 1),
               same_x ? fmt::format("{}: the openings of its points ({} mm) are too close together to tell apart on a log "
                                    "scale: no line can be fitted",
                                    title(law), list)
               : r_lo == r_hi
                   ? fmt::format("{}: its points (openings {} mm) all have the same R1 = {:.6g}: no line can be fitted",
                                 title(law), list, r_lo)
                   : fmt::format("{}: its points (openings {} mm, R1 from {:.17g} to {:.17g}) are all equal on this law's "
                                 "scale: no line can be fitted",
                                 title(law), list, r_lo, r_hi))});
    }
    const double s = f.line.slope, c = f.line.intercept;
    switch (law) {
      case Law::log_normal: {
        // log₁₀ x₅₀ = (y₅₀ − b)/a with y₅₀ the height at U = 50 %; one σ of log₁₀ x is 1/a height units.
        // Mass-weighted mean and SD of the log-normal (Table 3-1-13, natural logs; errata S2).
        const double log_x50 = (-ln_baseline() - c) / s, log_sigma = 1 / s;
        const double mu = kLn10 * log_x50, sg = kLn10 * log_sigma;
        f.x50_mm = std::pow(10.0, log_x50);
        f.mean_mm = std::exp(mu + sg * sg / 2);
        f.sd_mm = f.mean_mm * std::sqrt(std::expm1(sg * sg));
        f.params = {{"log_sigma", log_sigma}, {"sigma_g", std::pow(10.0, log_sigma)}, {"x50_mm", f.x50_mm}};
        break;
      }
      case Law::rosin_rammler: {
        // eq. (4): c = log(log e) − n·log d; mean d·Γ(1+1/n), SD d·√(Γ(1+2/n) − Γ²(1+1/n)) (Table 3-1-13 with
        // b^{−2/n} in the variance, errata S1); x₅₀ = 10^{−(0.521 + c)/n} (Table 3-1-14, sign as corrected).
        const double n = s, d = std::pow(10.0, (std::log10(std::log10(std::numbers::e)) - c) / n);
        const double g1 = std::tgamma(1 + 1 / n);
        f.mean_mm = d * g1;
        f.sd_mm = d * std::sqrt(std::max(0.0, std::tgamma(1 + 2 / n) - g1 * g1));  // ≥ 0 but for rounding at large n
        f.x50_mm = std::pow(10.0, (std::log10(std::log10(2.0)) - c) / n);
        f.params = {{"n", n}, {"c", c}, {"d_mm", d}};
        break;
      }
      case Law::gaudin_schuhmann: {
        // eq. (7): c = log(100/kᵐ); Table 3-1-14: mean m·k/(m+1), SD k·√(m/(m+2) − (m/(m+1))²), x₅₀ 10^{(log 50 − c)/m}.
        // The SD's root is m/((m+2)(m+1)²), written so that it cannot round below 0.
        const double m = s, k = std::pow(10.0, (2 - c) / m);
        f.mean_mm = m * k / (m + 1);
        f.sd_mm = k / (m + 1) * std::sqrt(m / (m + 2));
        f.x50_mm = std::pow(10.0, (std::log10(50.0) - c) / m);
        f.params = {{"m", m}, {"c", c}, {"k_mm", k}};
        break;
      }
      default: {
        const Weibull w{weibull_shape(law), s, c};
        f.mean_mm = w.mean_mm();
        f.sd_mm = w.sd_mm();
        f.x50_mm = w.x50_mm();
        f.params = {{"m", w.m}, {"a", s}, {"b", c}, {"eta_mm", w.eta_mm()}, {"gamma_mm", w.gamma_mm()}};
      }
    }
    f.passing_10mm_pct = 100 * (1 - f.oversize(10));
    f.passing_20mm_pct = 100 * (1 - f.oversize(20));
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const double hi = i + 1 < xs.size() ? f.oversize(xs[i + 1]) : 0.0;
      const double W = f.oversize(xs[i]) - hi;  // eq. (12); the pan holds everything below the finest sieve
      f.fitted_pct.push_back(100 * W);
      f.deviation_pct.push_back(W > 0 ? std::optional(100 * (res.fraction[i] - W) / W) : std::nullopt);  // eq. (13)
    }
    if (const auto why = unreportable(f, xs))
      fail({at(data, whole(data),
               fmt::format("{}: the fit's {} (slope {:.6g}, intercept {:.6g}): the data are too far from this law to "
                           "report it, and sieve-fit reports every law or none",
                           title(law), *why, s, c))});
    res.laws.push_back(std::move(f));
  }
  auto best_of = [&](auto pick) {
    const LawFit* best = nullptr;
    for (const auto& f : res.laws)
      if (pick(f.law) && (!best || f.line.r > best->line.r)) best = &f;
    return best->law;
  };
  res.best = best_of([](Law) { return true; });
  res.best_weibull = best_of(is_weibull);
  return res;
}

}  // namespace tillsim::soil
