// Sieve-data fitting against the thesis' worked example (Tables 3-1-4/3-1-5) and the sieve-removal
// cases (Tables 3-3-8/3-3-9) of seed 002; expected values from the thesis or from an independent
// recomputation of its fits (docs/validation.md §9).
#include "tillsim/soil/sieve_fit.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tillsim/core/diagnostic.hpp"
#include "tillsim/core/io.hpp"

namespace tillsim::soil {
namespace {

SieveData load(const std::string& name) {
  const std::string path = std::string(TILLSIM_SOURCE_DIR) + "/scenarios/soil/" + name;
  return parse_sieve_csv(core::read_input_file(path), path);
}

TEST(SieveFit, NormalQuantileInvertsTheCdf) {
  // Tabulated: Φ⁻¹(0.001) = −3.090232306167814, Φ⁻¹(0.975) = 1.959963984540054.
  EXPECT_NEAR(normal_quantile(0.001), -3.090232306167814, 1e-13);
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-13);
  for (double p : {1e-9, 0.01, 0.3, 0.5, 0.77, 0.99, 1 - 1e-9}) EXPECT_NEAR(normal_cdf(normal_quantile(p)), p, 1e-14 + 1e-12 * p);
}

TEST(SieveFit, WorkedExampleTable315Rayleigh) {
  const auto res = fit_sieve(load("table_3_1_4.csv"));
  // The cumulative oversize column of Table 3-1-4 (printed to 4 decimals).
  const double r1[] = {1.0000, 0.9965, 0.9892, 0.9721, 0.9355, 0.8339, 0.5792, 0.1275};
  // ±1e-4: the thesis forms R₁(63) as 1 − Σ of the rounded fractions below it, 0.1275, where
  // 267.8/2101.4 = 0.12744.
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(res.oversize[i], r1[i], 1e-4) << i;
  const auto& w = res.law(Law::weibull_m2);
  // The independent recomputation of Table 3-1-5 (7 points, no origin; docs/validation.md §9): r 0.9994,
  // a 0.02173, b 0.06619, mean 37.7, SD 21.3, x50 35.3, 22.2 % passing 20 mm. The thesis rounds to 0.999,
  // 0.0217, 0.0660, 37.8, 21.4 (errata S3).
  EXPECT_EQ(w.line.points, 7);
  EXPECT_NEAR(w.line.r, 0.9994, 5e-5);
  EXPECT_NEAR(w.param("a"), 0.02173, 5e-6);
  EXPECT_NEAR(w.param("b"), 0.06619, 5e-6);
  EXPECT_NEAR(w.mean_mm, 37.7, 0.05);
  EXPECT_NEAR(w.sd_mm, 21.3, 0.05);
  EXPECT_NEAR(w.x50_mm, 35.3, 0.05);
  EXPECT_NEAR(w.passing_20mm_pct, 22.2, 0.05);
  // The thesis' printed 0.999 / 0.0217 / 0.0660 are these, rounded.
  EXPECT_NEAR(w.line.r, 0.999, 5e-4);
  EXPECT_NEAR(w.param("a"), 0.0217, 5e-5);
  EXPECT_NEAR(w.param("b"), 0.0660, 5e-4);
  EXPECT_EQ(res.best_weibull, Law::weibull_m2);
}

TEST(SieveFit, WorkedExampleOtherLaws) {
  const auto res = fit_sieve(load("table_3_1_4.csv"));
  // The same recomputation for the other laws (not in the thesis): RR r 0.998, n 1.490, c −2.824, d 44.9 mm;
  // GS r 0.9989, m 1.327, c −0.393, k 63.6 mm, mean 36.3, SD 17.3; W0.5 r 0.909; W1 r 0.971; LN r 0.967.
  const auto& rr = res.law(Law::rosin_rammler);
  EXPECT_NEAR(rr.line.r, 0.998, 5e-4);
  EXPECT_NEAR(rr.param("n"), 1.490, 5e-4);
  EXPECT_NEAR(rr.param("c"), -2.824, 5e-4);
  EXPECT_NEAR(rr.param("d_mm"), 44.9, 0.05);
  const auto& gs = res.law(Law::gaudin_schuhmann);
  EXPECT_NEAR(gs.line.r, 0.9989, 5e-5);
  EXPECT_NEAR(gs.param("m"), 1.327, 5e-4);
  EXPECT_NEAR(gs.param("c"), -0.393, 5e-4);
  EXPECT_NEAR(gs.param("k_mm"), 63.6, 0.05);
  EXPECT_NEAR(gs.mean_mm, 36.3, 0.05);
  EXPECT_NEAR(gs.sd_mm, 17.3, 0.05);
  EXPECT_NEAR(res.law(Law::weibull_m0_5).line.r, 0.909, 5e-4);
  EXPECT_NEAR(res.law(Law::weibull_m1).line.r, 0.971, 5e-4);
  EXPECT_NEAR(res.law(Law::log_normal).line.r, 0.967, 5e-4);
  EXPECT_EQ(res.best, Law::weibull_m2);  // 0.9994 beats GS 0.9989
  // Hand calculation: GS x50 = k·0.5^{1/m}; RR x50 = d·(ln 2)^{1/n}; RR mean d·Γ(1 + 1/n).
  EXPECT_NEAR(gs.x50_mm, gs.param("k_mm") * std::pow(0.5, 1 / gs.param("m")), 1e-9);
  EXPECT_NEAR(rr.x50_mm, rr.param("d_mm") * std::pow(std::log(2.0), 1 / rr.param("n")), 1e-9);
  EXPECT_NEAR(rr.mean_mm, rr.param("d_mm") * std::tgamma(1 + 1 / rr.param("n")), 1e-9);
}

TEST(SieveFit, RelativeDeviationFollowsEquations12And13) {
  const auto res = fit_sieve(load("table_3_1_4.csv"));
  for (const auto& f : res.laws) {
    double sum = 0;
    for (std::size_t i = 0; i < f.fitted_pct.size(); ++i) {
      sum += f.fitted_pct[i];
      // Weibull m = 0.5 has b < 0 here: its location γ = 7.7 mm puts nothing in the pan, W = 0, no ε.
      ASSERT_EQ(f.deviation_pct[i].has_value(), f.fitted_pct[i] > 0) << key(f.law) << i;
      if (f.fitted_pct[i] > 0) {
        EXPECT_NEAR(*f.deviation_pct[i], 100 * (100 * res.fraction[i] - f.fitted_pct[i]) / f.fitted_pct[i], 1e-9);
      }
    }
    EXPECT_NEAR(sum, 100.0, 1e-9) << key(f.law);  // the fitted classes cover all the mass
  }
  // Hand calculation for the Rayleigh fit on the 63 mm sieve: W = R₁(63) = exp(−(63a + b)²).
  const auto& w = res.law(Law::weibull_m2);
  const double a = w.param("a"), b = w.param("b"), W = std::exp(-std::pow(63 * a + b, 2));
  EXPECT_NEAR(w.fitted_pct.back(), 100 * W, 1e-9);
}

struct Case {
  const char* file;
  double r, mean, sd, a, b;
};
// Table 3-3-9 as printed, one row per Table 3-3-8 case.
const Case kTable339[] = {
    {"table_3_3_8_base.csv", 0.991, 33.8, 19.5, 0.0237, 0.0861},
    {"table_3_3_8_no63.csv", 0.996, 28.8, 15.8, 0.0293, 0.0412},
    {"table_3_3_8_no31_5.csv", 0.994, 34.9, 20.0, 0.0231, 0.0778},
    {"table_3_3_8_no8.csv", 0.990, 33.7, 19.5, 0.0238, 0.0828},
    {"table_3_3_8_no2_8.csv", 0.989, 33.7, 19.7, 0.0235, 0.0951},
    {"table_3_3_8_no2_8_31_5.csv", 0.993, 34.9, 20.0, 0.0231, 0.0787},
    {"table_3_3_8_no2_8_63.csv", 0.996, 28.9, 15.7, 0.0294, 0.0369},
};

TEST(SieveFit, SieveRemovalCasesOfTable339WithTheOrigin) {
  for (const auto& c : kTable339) {
    const auto res = fit_sieve(load(c.file), {.include_origin = true});
    const auto& w = res.law(Law::weibull_m2);
    // a, b printed to 4 decimals: ±1e-4. r printed to 3 decimals: half a unit, ±5e-4 (the exact r
    // of the base case is 0.99056, of the −2,−8 case 0.98923).
    EXPECT_NEAR(w.param("a"), c.a, 1e-4) << c.file;
    EXPECT_NEAR(w.param("b"), c.b, 1e-4) << c.file;
    EXPECT_NEAR(w.line.r, c.r, 5e-4) << c.file;
    // Mean and SD: ±0.1 mm, except two means the thesis prints 0.12 and 0.10 mm low (errata S4):
    // −8 mm 33.82 against 33.7, −2,−8,−31.5 mm 35.00 against 34.9.
    const bool low = std::string(c.file) == "table_3_3_8_no8.csv" || std::string(c.file) == "table_3_3_8_no2_8_31_5.csv";
    EXPECT_NEAR(w.mean_mm, c.mean, low ? 0.125 : 0.1) << c.file;
    EXPECT_NEAR(w.sd_mm, c.sd, 0.1) << c.file;
    EXPECT_EQ(w.line.points, static_cast<int>(res.oversize.size()));  // the sieves and the origin
  }
}

TEST(SieveFit, WithoutTheOriginTable339IsNotReproduced) {
  // docs/validation.md §9: the base case without the origin gives a 0.0230, b 0.1142, not 0.0237, 0.0861.
  const auto w = fit_sieve(load("table_3_3_8_base.csv")).law(Law::weibull_m2);
  EXPECT_NEAR(w.param("b"), 0.1142, 1e-4);
  EXPECT_GT(std::abs(w.param("b") - 0.0861), 0.02);
}

TEST(SieveFit, EmptyTopAndBottomClassesAreDroppedPerLaw) {
  // Hand-made: the pan and the 125 mm sieve empty. R₁ = 1 at the 1 mm sieve is y = 0 for Weibull but
  // U = 0 for GS (log 0); R₁ = 0 at 125 mm is −ln 0 for Weibull and RR, and U = 100 % for GS, where
  // law (5) no longer holds (x > k): dropped by every law.
  SieveData d{{0, 1, 2, 4, 8, 125}, {0, 10, 20, 40, 30, 0}, {}, "hand"};
  const auto res = fit_sieve(d);
  EXPECT_EQ(res.law(Law::weibull_m2).line.points, 4);        // 1, 2, 4, 8
  EXPECT_EQ(res.law(Law::gaudin_schuhmann).line.points, 3);  // 2, 4, 8
  EXPECT_EQ(res.law(Law::rosin_rammler).line.points, 3);     // 2, 4, 8
  EXPECT_EQ(res.law(Law::log_normal).line.points, 3);
  // Which points, by the same hand reasoning.
  EXPECT_EQ(res.law(Law::weibull_m2).openings_mm, (std::vector<double>{1, 2, 4, 8}));
  EXPECT_EQ(res.law(Law::gaudin_schuhmann).openings_mm, (std::vector<double>{2, 4, 8}));
  EXPECT_EQ(res.law(Law::rosin_rammler).openings_mm, (std::vector<double>{2, 4, 8}));
  // Nothing measured on 125 mm, something fitted: ε = −100 % (eq. 13).
  EXPECT_NEAR(*res.law(Law::weibull_m2).deviation_pct.back(), -100.0, 1e-9);
}

TEST(SieveFit, AnEmptyTopSieveLeavesEveryFitUnchanged) {
  // The thesis' worked example (Table 3-1-4): its 125 mm sieve "retained nothing and is not
  // listed". Listing it (mass 0) must not change any law's line: the same points, slope, intercept and r.
  SieveData a = load("table_3_1_4.csv"), b = a;
  b.opening_mm.push_back(125), b.retained_g.push_back(0), b.at.push_back({});
  const auto fa = fit_sieve(a), fb = fit_sieve(b);
  for (const Law law : kLaws) {
    const auto &la = fa.law(law).line, &lb = fb.law(law).line;
    EXPECT_EQ(la.points, lb.points) << title(law);
    EXPECT_EQ(la.slope, lb.slope) << title(law);
    EXPECT_EQ(la.intercept, lb.intercept) << title(law);
    EXPECT_EQ(la.r, lb.r) << title(law);
  }
}

/// Every diagnostic of reading `text` and fitting it, one a line ("" when both succeed).
std::string errors_of(const std::string& text) {
  try {
    (void)fit_sieve(parse_sieve_csv(text, "in.csv"));
  } catch (const core::InputError& e) {
    std::string s;
    for (const auto& d : e.diagnostics()) s += d.str() + "\n";
    return s;
  }
  return "";
}

TEST(SieveFit, BadDataIsReportedWithPositionsAllAtOnce) {
  const std::string h = "opening_mm,retained_g\n";
  EXPECT_EQ(errors_of(h + "0,1\n2,-3\n1,4\n4,x\n"),
            "in.csv:3:3: retained_g: must be a finite number ≥ 0\n"
            "in.csv:4:1: opening_mm: openings must increase, finest first (got 1 after 2)\n"
            "in.csv:5:3: retained_g: must be a number\n");
  EXPECT_EQ(errors_of(h + "0,1\n2,3\n2,4\n8,1\n16,1\n"), "in.csv:4:1: opening_mm: duplicate opening 2\n");
  EXPECT_EQ(errors_of(h + "1,1\n2,3\n4,4\n8,1\n"), "in.csv:2:1: opening_mm: the first row must be the pan, opening 0 (got 1)\n");
  // Problems of the data as a whole are at the header's line, column 1.
  EXPECT_EQ(errors_of(h + "0,0\n2,0\n4,0\n8,0\n"), "in.csv:1:1: the retained masses sum to 0: nothing to fit\n");
  EXPECT_EQ(errors_of(h + "0,1\n2,3\n4,4\n"),
            "in.csv:1:1: too few points for a fit: 2 sieve(s) have mass both above and below them, at least 3 are needed\n");
  EXPECT_EQ(errors_of("# Table 9\n" + h + "0,1\n2,3\n4,4\n"),
            "in.csv:2:1: too few points for a fit: 2 sieve(s) have mass both above and below them, at least 3 are needed\n");
  EXPECT_EQ(errors_of("opening,mass\n0,1\n"), "in.csv:1:1: header must be 'opening_mm,retained_g'\n");
  EXPECT_EQ(errors_of(h), "in.csv:1:1: no data rows after the header\n");
  EXPECT_EQ(errors_of(""), "in.csv:1:1: no header 'opening_mm,retained_g' found: the file has no data\n");
}

TEST(SieveFit, OpeningsOutsideTheSieveRangeAreRefusedAtTheirRows) {
  // Reproduced: 0, 1e-308, 2e-308, 1e308 once printed sigma_g inf, -nan and gamma_mm -inf and exited
  // 0. Each opening outside 0.001 … 10000 mm is now an error at its own row (lines 3-5, column 1).
  const std::string h = "opening_mm,retained_g\n";
  EXPECT_EQ(errors_of(h + "0,1\n1e-308,1\n2e-308,1\n1e308,1\n"),
            "in.csv:3:1: opening_mm: a sieve opening must be from 0.001 to 10000 mm (got 1e-308)\n"
            "in.csv:4:1: opening_mm: a sieve opening must be from 0.001 to 10000 mm (got 2e-308)\n"
            "in.csv:5:1: opening_mm: a sieve opening must be from 0.001 to 10000 mm (got 1e+308)\n");
  // The ends of the range are sieves.
  EXPECT_EQ(errors_of(h + "0,1\n0.001,1\n1,1\n10000,1\n20000,0\n"),
            "in.csv:6:1: opening_mm: a sieve opening must be from 0.001 to 10000 mm (got 20000)\n");
  EXPECT_EQ(errors_of(h + "0,1\n0.001,1\n0.002,1\n0.004,1\n10000,0\n"), "");
}

TEST(SieveFit, OpeningsCloserThanATenthOfAPercentAreRefused) {
  // Reproduced: 954.5, 954.6 and 955.4 mm under 1e100 g fitted Weibull m = 0.5 with η = 1.3e196 mm
  // and printed a mean of 200 digits. 954.6/954.5 = 1.000105 and 955.4/954.6 = 1.00084, both below
  // 1.001: each is refused at its row (lines 4 and 5); the pan's step (from 0) is not judged.
  const std::string h = "opening_mm,retained_g\n";
  EXPECT_EQ(errors_of(h + "0,2\n954.5,2\n954.6,76\n955.4,1e100\n"),
            "in.csv:4:1: opening_mm: must be at least 0.1 % above the previous opening 954.5 (got 954.6): sieves closer than "
            "that cannot be told apart\n"
            "in.csv:5:1: opening_mm: must be at least 0.1 % above the previous opening 954.6 (got 955.4): sieves closer than "
            "that cannot be told apart\n");
  EXPECT_EQ(errors_of(h + "0,1\n1,1\n1.001,1\n1.002002,1\n"), "");  // exactly 0.1 % apart (1.001 · 1.001 = 1.002001)
}

TEST(SieveFit, ALawWhoseSizesAreBeyondAKilometreIsRefused) {
  // Hand calculation: equal masses on 0.001, 1 and 10000 mm give the log-normal a σ of log₁₀ x of
  // 1/0.1914 = 5.22 decades, so its mean x₅₀·exp((ln 10 · 5.22)²/2) is about 6e31 mm (5.72e31 as
  // computed): finite, but no clod. Refused at the header, as every law is reported or none.
  EXPECT_EQ(errors_of("opening_mm,retained_g\n0,1\n0.001,1\n1,1\n10000,1\n"),
            "in.csv:1:1: log-normal: the fit's mean_mm is 5.72e+31 mm, beyond ±1e+06 mm (slope 0.191409, intercept 3.02643): "
            "the data are too far from this law to report it, and sieve-fit reports every law or none\n");
}

TEST(SieveFit, MoreSievesThanTheLimitAreRefusedAtTheFirstBeyondIt) {
  // 1001 rows (the pan and 1000 sieves of 0.001 … 1 mm): the limit is 1000, so the 1001st row, on
  // line 1002, is refused, and nothing is fitted.
  std::string text = "opening_mm,retained_g\n0,1\n";
  for (int i = 1; i <= 1000; ++i) text += fmt::format("{:g},1\n", i * 0.001);
  EXPECT_EQ(errors_of(text), "in.csv:1002:1: more than 1000 data rows: a sieve stack has a few dozen sieves\n");
  text.resize(text.rfind("1,1\n"));  // 1000 rows
  EXPECT_EQ(errors_of(text), "");
}

TEST(SieveFit, QuotedAndCrlfFilesAsSpreadsheetsWriteThem) {
  // Reproduced: a header "opening_mm","retained_g" was refused line by line. The thesis' worked
  // example saved with every field quoted and CRLF line ends gives the same data and fit.
  const SieveData plain = load("table_3_1_4.csv");
  std::string quoted = "\"opening_mm\",\"retained_g\"\r\n";
  for (std::size_t i = 0; i < plain.opening_mm.size(); ++i)
    quoted += fmt::format("\"{}\",\"{}\"\r\n", plain.opening_mm[i], plain.retained_g[i]);
  const SieveData q = parse_sieve_csv(quoted, "q.csv");
  EXPECT_EQ(q.opening_mm, plain.opening_mm);
  EXPECT_EQ(q.retained_g, plain.retained_g);
  EXPECT_EQ(fit_sieve(q).law(Law::weibull_m2).line.slope, fit_sieve(plain).law(Law::weibull_m2).line.slope);
  // A bad value in a quoted field is at the field's opening quote: "x" at line 3, column 5.
  EXPECT_EQ(errors_of("\"opening_mm\",\"retained_g\"\r\n\"0\",\"1\"\r\n\"1\",\"x\"\r\n"),
            "in.csv:3:5: retained_g: must be a number\n");
}

TEST(SieveFit, PointsAllOfOneShareAreAnErrorAtTheFirstOfThem) {
  // Hand-made: nothing on the 1 and 2 mm sieves, so R1 = 0.9 at 1, 2 and 4 mm: the log-normal (the
  // first law) has three equal points; blamed on the mass of the 1 mm row (line 3, column 3).
  EXPECT_EQ(errors_of("opening_mm,retained_g\n0,10\n1,0\n2,0\n4,90\n"),
            "in.csv:3:3: log-normal: its points (openings 1, 2, 4 mm) all have the same R1 = 0.9: no line can be fitted\n");
}

TEST(SieveFit, ALawWhoseResultsOverflowIsAnErrorNotAnInfinity) {
  // Hand calculation: 1e-13 g on the 0.001 and 0.002 mm sieves, so U = 0.5 − 5e-14, 0.5, 0.5 + 5e-14
  // at log x = −3, −2.699, 4; the probit heights differ by ±5e-14·√(2π) = ±1.253e-13 and the
  // log-normal slope is Sxy/Sxx = 8.771e-13/31.32 = 2.80e-14, so σ_g = 10^(1/slope) overflows.
  // Every number printed must be finite, so the file is refused, at the header (line 1).
  EXPECT_EQ(errors_of("opening_mm,retained_g\n0,1\n0.001,1e-13\n0.002,1e-13\n10000,1\n"),
            "in.csv:1:1: log-normal: the fit's sigma_g is not a finite number (slope 2.79875e-14, intercept 3.09023): the "
            "data are too far from this law to report it, and sieve-fit reports every law or none\n");
}

TEST(SieveFit, SharesNearZeroAndOneKeepTheirDigits) {
  // Hand-made: 1e-20 g in the pan and on the top sieve around 1 g on each of the others, total 3 g.
  // At 8 mm R1 = 1e-20/3: the share below as 1 − R1 is exactly 1, whose probit is infinite; taken
  // as −Φ⁻¹(R1) it is finite. At 1 mm R1 rounds to 1 but U = 1e-20/3 > 0: −ln R1 is taken as U.
  // So all four sieves are points of every law (each has mass above and below it), all finite.
  SieveData d{{0, 1, 2, 4, 8}, {1e-20, 1, 1, 1, 1e-20}, {}, "tails"};
  const auto res = fit_sieve(d);
  for (const auto& f : res.laws) {
    EXPECT_EQ(f.line.points, 4) << key(f.law);
    EXPECT_TRUE(std::isfinite(f.line.slope) && std::isfinite(f.line.r)) << key(f.law);
    EXPECT_TRUE(std::isfinite(f.mean_mm) && std::isfinite(f.sd_mm)) << key(f.law);
  }
}

TEST(SieveFit, ARowThatFailsToParseIsNotJudgedAgainst) {
  // The second data row follows an unparseable first row: it is not the file's first row (no "pan"
  // complaint) and has nothing to be compared with (no order complaint); only the bad field is reported.
  const std::string h = "opening_mm,retained_g\n";
  EXPECT_EQ(errors_of(h + "0,\xff\xfe\n1,2\n"), "in.csv:2:3: retained_g: byte 0xFF is not UTF-8 (tillsim reads CSV files as UTF-8)\n");
  // The same for a row the reader leaves out (three fields).
  EXPECT_EQ(errors_of(h + "0,1,2\n1,2\n"), "in.csv:2:1: expected 2 comma-separated fields (opening_mm,retained_g), found 3\n");
  EXPECT_EQ(errors_of(h + "0,1\n4,2\nz,1\n2,3\n"), "in.csv:4:1: opening_mm: must be a number\n");
  // The order is still checked between two rows that parsed.
  EXPECT_EQ(errors_of(h + "0,1\nz,1\n4,2\n2,3\n"),
            "in.csv:3:1: opening_mm: must be a number\n"
            "in.csv:5:1: opening_mm: openings must increase, finest first (got 2 after 4)\n");
}

TEST(SieveFit, MassesWhoseSumOverflowsAreReportedAsSuch) {
  // Five finite masses of 1e308 sum to inf (the largest double is about 1.8e308); in file order the
  // sum first overflows at the second row, line 3, its mass at column 3.
  const std::string h = "opening_mm,retained_g\n";
  EXPECT_EQ(errors_of(h + "0,1e308\n1,1e308\n2,1e308\n4,1e308\n8,1e308\n"),
            "in.csv:3:3: retained_g: the masses up to this row sum to more than the largest representable number: "
            "scale them down\n");
}

TEST(SieveFit, AConstantLineIsAnInputError) {
  // Hand-made: R₁ = 0.9 at 1, 2 and 4 mm (nothing on the 1 and 2 mm sieves): no line for any law.
  SieveData d{{0, 1, 2, 4}, {10, 0, 0, 90}, {}, "flat"};
  EXPECT_THROW((void)fit_sieve(d), core::InputError);
}

}  // namespace
}  // namespace tillsim::soil
