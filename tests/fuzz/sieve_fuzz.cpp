// Harness: sieve data as `tillsim sieve-fit` reads them, fitted with and without the origin point.
// Every number the command prints must be finite: a NaN or an infinity is a finding.
#include <cmath>

#include "fuzz_support.hpp"
#include "tillsim/soil/sieve_fit.hpp"

namespace {
void require_finite(double x, const char* what) { tillsim::fuzz::require(std::isfinite(x), what); }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tillsim;
  if (size > fuzz::kMaxInputBytes) return 0;
  fuzz::expect_documented_errors([&] {
    const soil::SieveData d = soil::parse_sieve_csv(fuzz::text_of(data, size), "fuzz.csv");
    for (const bool origin : {false, true}) {
      const soil::SieveFitResult r = soil::fit_sieve(d, {.include_origin = origin});
      fuzz::require(r.fraction.size() == d.opening_mm.size() && r.oversize.size() == d.opening_mm.size(),
                    "a fit without one fraction per sieve");
      require_finite(r.total_g, "total_g not finite");
      for (std::size_t i = 0; i < r.fraction.size(); ++i) {
        require_finite(r.fraction[i], "a fraction not finite");
        require_finite(r.oversize[i], "an oversize not finite");
      }
      for (const auto& f : r.laws) {
        require_finite(f.line.r, "a law's r not finite");
        require_finite(f.line.slope, "a law's slope not finite");
        require_finite(f.line.intercept, "a law's intercept not finite");
        for (const auto& [name, v] : f.params) require_finite(v, "a law's parameter not finite");
        for (const double x : {f.mean_mm, f.sd_mm, f.x50_mm, f.passing_10mm_pct, f.passing_20mm_pct})
          require_finite(x, "a law's mean, SD, x50 or passing share not finite");
        fuzz::require(f.fitted_pct.size() == d.opening_mm.size() && f.deviation_pct.size() == d.opening_mm.size(),
                      "a law without one fitted value per sieve");
        for (std::size_t i = 0; i < f.fitted_pct.size(); ++i) {
          require_finite(f.fitted_pct[i], "a fitted % not finite");
          if (f.deviation_pct[i]) require_finite(*f.deviation_pct[i], "a deviation % not finite");
        }
      }
      (void)r.law(r.best), (void)r.law(r.best_weibull);
    }
  });
  return 0;
}
