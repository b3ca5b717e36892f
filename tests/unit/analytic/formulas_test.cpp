// The closed forms (1)-(15) of seed 000 in the published, exact and repaired variants.
// Expected values: the reference values of docs/formulas.md §4-§6 and docs/errata.md (computed from
// the paper's formulas), the closed-form columns of the golden vectors (docs/validation.md §2), or
// hand calculation from the printed formulas (noted beside each).
#include "tillsim/analytic/formulas.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace tillsim::analytic {
namespace {

const Coefficients paper{};

Layout field(double w, double len, double l = 7.0) {
  return {.width_m = w, .length_m = len, .headland_m = l, .section_m = 7.0};
}

TEST(InnerField, SectionTimeExactAndPublished) {
  // (1)': t1' = 10(L − 2l) + 112.64; exact 10(L − 2l) + 112.534 (E4). L = 100: 972.64 / 972.534.
  EXPECT_NEAR(section_time_published_s(100, 7), 972.64, 1e-9);
  EXPECT_NEAR(section_time_s(paper, field(35, 100)), 860 + 112.5336, 1e-3);
  // (2) = t1/(w(L − 2l)) = 1/b + 112.53/(7·86) (hand).
  EXPECT_NEAR(section_unit_time_s_m2(paper, field(35, 100)), 1 / 0.7 + 112.5336 / (7 * 86), 1e-6);
}

TEST(InnerField, BlockAndUnitTime) {
  // (3): (W − 2l)/w sections of t1; W = 35 → 3 sections (hand).
  const Layout f = field(35, 100);
  EXPECT_NEAR(inner_block_time_s(paper, f, 21), 3 * section_time_s(paper, f), 1e-9);
  // (3)' and (3)'' with the printed 1.4 and 16.09.
  EXPECT_NEAR(inner_block_time_published_s(35, 100, 7), 1.4 * 21 * 86 + 16.09 * 21, 1e-9);
  EXPECT_NEAR(inner_block_full_width_published_s(35, 100, 7), 1.4 * 35 * 86 + 16.09 * 35, 1e-9);
  // (4) Jc does not depend on W and equals (2); (4)' = 1.4 + 16.09/(L − 2l).
  EXPECT_NEAR(inner_unit_time_s_m2(paper, field(35, 100)), inner_unit_time_s_m2(paper, field(70, 100)), 1e-12);
  EXPECT_NEAR(inner_unit_time_s_m2(paper, f), section_unit_time_s_m2(paper, f), 1e-12);
  EXPECT_NEAR(inner_unit_time_published_s_m2(100, 7), 1.4 + 16.09 / 86, 1e-12);
}

TEST(Peripheral, MixedExpansionTruncates8point248To8point24) {
  // (5)' factored = 10.278l² − 2.8l² + 0.77l² + ... = 8.248l² + 34.15l + 1.4Wl + 33.46; the
  // printed expansion has 8.24, so they differ by exactly 0.008l² for every W and l (E3).
  for (double w : {20.0, 35.0, 100.0})
    for (double l : {3.0, 7.0, 10.0})
      EXPECT_NEAR(mixed_headlands_factored_published_s(w, l) - mixed_headlands_published_s(w, l), 0.008 * l * l,
                  1e-9);
  // Ta1 exact at l = 7: 40 reverse runs of 17.6 s + 10(W − 14) + C(7)/b (docs/formulas.md §5.1; hand).
  EXPECT_NEAR(mixed_headlands_time_s(paper, field(50, 200), 1), 704 + 360 + 112.5336, 1e-3);
  EXPECT_NEAR(mixed_headlands_time_s(paper, field(50, 200), 2), 704 + 2 * (360 + 112.5336), 1e-3);
}

TEST(Peripheral, MixedAndBackUnitTimesCrossAt18m) {
  // (6)'' 96.6/W + 1.4 = (8)' 5.139 + 28.55/W at W = 18.2 (printed 18, E13).
  const double w = (96.61 - 28.55) / (5.139 - 1.4);
  EXPECT_NEAR(w, 18.20, 5e-3);
  EXPECT_NEAR(mixed_headlands_unit_time_published_s_m2(w, 7.0), back_headlands_unit_time_published_s_m2(w), 1e-3);
  EXPECT_NEAR(mixed_headlands_unit_time_published_s_m2(18.0, 7.0), 96.61 / 18 + 1.4, 1e-9);
  // (7)' and (8) exact: Ta2 = (4l/b)(0.9W + 5); Ja2 = 3.6/b + 20/(Wb).
  EXPECT_NEAR(back_headlands_time_s(paper, field(30, 100)), 40 * (0.9 * 30 + 5), 1e-9);
  EXPECT_NEAR(back_headlands_unit_time_s_m2(paper, field(30, 100)), 3.6 / 0.7 + 20 / (30 * 0.7), 1e-12);
  EXPECT_NEAR(back_headlands_published_s(30, 7), 5.139 * 210 + 28.55 * 7, 1e-9);
}

TEST(Peripheral, RepairedMixedAndBackCrossAt28m) {
  // E9a: with both strips, Ta1 = 20W + 649.07 meets Ta2 = 36W + 200 at W = 28.07 (hand).
  const double w = (649.067 - 200) / 16;
  EXPECT_NEAR(w, 28.07, 5e-3);
  const Layout f = field(w, 150);
  EXPECT_NEAR(total_time_s(paper, f, Method::mixed, Variant::repaired), total_time_s(paper, f, Method::back, Variant::repaired), 0.01);
}

TEST(Peripheral, SemiContinuousRing) {
  // (9): 2(l/b)(W + L − 2l) + 4(l/b)·13.6 = 20(W + L − 14) + 544 at the paper's values (hand).
  EXPECT_NEAR(semi_continuous_ring_time_s(paper, field(35, 100)), 20 * 121 + 544, 1e-9);
  // (10)'' printed 1.42 + 38.76/(W + L − 14); exact 1.4286 + 38.857/(W + L − 14) (E14).
  EXPECT_NEAR(semi_continuous_ring_unit_time_published_s_m2(35, 100, 7), 1.42 + 38.76 / 121, 1e-12);
  EXPECT_NEAR(semi_continuous_ring_unit_time_s_m2(paper, field(35, 100)), 1 / 0.7 + 544.0 / 14 / 121, 1e-12);
  EXPECT_NEAR(semi_continuous_ring_published_s(35, 100, 7), 2.85 * 7 * 121 + 5.7 * 7 * 13.6, 1e-9);
}

TEST(Peripheral, ContinuousIsAlways96sSlowerThanSemiContinuousAtL7) {
  // docs/formulas.md §5.4: exact Ta4 − Ta3 = 96.3 s for every field (86.4 s from the printed Ta's).
  for (double w : {20.0, 31.6, 60.0})
    for (double len : {50.0, 126.5, 300.0}) {
      const Layout f = field(w, len);
      EXPECT_NEAR(continuous_ring_time_s(paper, f) - semi_continuous_ring_time_s(paper, f), 96.3, 0.05);
      EXPECT_NEAR(continuous_ring_published_s(w, len, 7) - semi_continuous_ring_published_s(w, len, 7), 86.38, 0.005);
    }
  // (12)'' at l = 7: 1.42 + 45/(W + L − 14).
  EXPECT_NEAR(continuous_ring_unit_time_published_s_m2(35, 100, 7), 1.42 + 45.0 / 121, 1e-12);
  // Residue: r1√2/b = 7.07 runs of 9.90 m, 22.82 s each, at each of 4 corners (docs/formulas.md §5.4; hand).
  const double runs = 3.5 * std::numbers::sqrt2 / 0.7;
  EXPECT_NEAR(runs, 7.07, 5e-3);
  EXPECT_NEAR(paper.reverse_run(7 * std::numbers::sqrt2), 22.82, 5e-3);
}

TEST(Peripheral, SmallestPlowingRadiusIsBestForTheContinuousMethod) {
  // docs/formulas.md §5.4 (hand calculation with (11)): with the App. 4 fit v = 0.0571·r1 + 0.590,
  // Ta4 rises from 3525.8 s to 4057.2 s as r1 goes from 3.5 to 7 m (W = 31.6, L = 126.5).
  auto ta4 = [](double r1) {
    Coefficients c;
    c.arc_radius_m = r1;
    c.arc_speed_m_s = 0.0571 * r1 + 0.590;
    return continuous_ring_time_s(c, field(31.6, 126.5));
  };
  EXPECT_NEAR(ta4(3.5), 3526, 0.5);
  EXPECT_NEAR(ta4(7.0), 4057, 0.5);
}

TEST(Totals, PublishedExpansionsReDerivedNumerically) {
  // (13) = (3)'' + (5)' (expanded) and (14) = (3)' + (9)', for any W, L, l (the paper's expansions).
  for (double w : {20.0, 35.0, 80.0})
    for (double len : {40.0, 150.0, 400.0})
      for (double l : {4.0, 7.0, 9.0}) {
        EXPECT_NEAR(mixed_total_published_s(w, len, l),
                    inner_block_full_width_published_s(w, len, l) + mixed_headlands_published_s(w, l), 1e-8);
        EXPECT_NEAR(semi_continuous_total_published_s(w, len, l),
                    inner_block_time_published_s(w, len, l) + semi_continuous_ring_published_s(w, len, l), 1e-8);
      }
  // (13)' = 1.4WL + 6.29W + 676.27 and (14)' = 1.4WL + 16.44W + 0.35L + 312.48 at l = 7.
  for (double w : {20.0, 35.0, 80.0})
    for (double len : {40.0, 150.0, 400.0}) {
      EXPECT_NEAR(mixed_total_published_s(w, len, 7), 1.4 * w * len + 6.29 * w + 676.27, 1e-8);
      EXPECT_NEAR(semi_continuous_total_published_s(w, len, 7), 1.4 * w * len + 16.44 * w + 0.35 * len + 312.48, 1e-8);
      // (13)'' and (14)'' are the same totals per m² (with the corrected 676.27, E1).
      EXPECT_NEAR(mixed_total_unit_time_published_s_m2(w, len) * w * len, mixed_total_published_s(w, len, 7), 1e-8);
      EXPECT_NEAR(semi_continuous_total_unit_time_published_s_m2(w, len) * w * len,
                  semi_continuous_total_published_s(w, len, 7), 1e-8);
    }
}

TEST(Totals, CrossoverLine15) {
  // (13)' − (14)' = −10.15W − 0.35L + 363.79, zero on W = −0.0345L + 35.84 (to rounding).
  for (double len : {50.0, 100.0, 300.0}) {
    const double w = crossover_width_published_unrounded_m(len);
    EXPECT_NEAR(mixed_total_published_s(w, len, 7), semi_continuous_total_published_s(w, len, 7), 1e-8);
    EXPECT_NEAR(crossover_width_published_m(len), w, 0.01 + 1e-4 * len);
    // Exact arithmetic: W* = 35.76 m with no L term (E8).
    EXPECT_NEAR(*crossover_width_m(paper, field(30, len), Variant::exact), 35.76, 0.005);
  }
  EXPECT_NEAR(crossover_width_published_m(100), 32.39, 1e-9);
  // Repaired (E9): mixed − semi is a constant +330.1 s, so there is no crossover.
  EXPECT_FALSE(crossover_width_m(paper, field(30, 100), Variant::repaired));
}

TEST(Totals, AllThreeVariantsOfA35By100mField) {
  // W = 35, L = 100: published mixed 5796.42, semi 5822.88; exact semi 5881.60; repaired mixed 6211.74
  // (docs/formulas.md §10, computed from (13), (14) and their exact forms).
  const Layout f = field(35, 100);
  const auto pub = published_totals(paper, f);
  ASSERT_TRUE(pub);
  EXPECT_NEAR(pub->mixed_s, 5796.42, 0.005);
  EXPECT_NEAR(pub->semi_continuous_s, 5822.88, 0.005);
  EXPECT_EQ(pub->best, Method::mixed);
  EXPECT_NEAR(total_time_s(paper, f, Method::semi_continuous, Variant::exact), 5881.60, 0.005);
  EXPECT_NEAR(total_time_s(paper, f, Method::mixed, Variant::repaired), 6211.74, 0.01);
}

struct Golden {
  Method method;
  double w, len, exact_s, printed_s;
};

TEST(Totals, ClosedFormColumnsOfTheGoldenVectors) {
  // Closed-form columns of the golden vectors (docs/validation.md §2): exact (semi: Tt2_exact; mixed:
  // Tt1_repaired) and printed.
  const Golden rows[] = {
      {Method::semi_continuous, 28, 100, 4769.07, 4727.80}, {Method::semi_continuous, 35, 150, 8381.60, 8290.38},
      {Method::semi_continuous, 49, 200, 15106.67, 14908.04}, {Method::mixed, 35, 100, 6211.74, 5796.42},
      {Method::mixed, 49, 150, 11936.80, 11274.48},         {Method::mixed, 70, 200, 21774.40, 20716.57}};
  for (const auto& g : rows) {
    const Layout f = field(g.w, g.len);
    const Variant v = g.method == Method::mixed ? Variant::repaired : Variant::exact;
    EXPECT_NEAR(total_time_s(paper, f, g.method, v), g.exact_s, 0.005) << g.w << " x " << g.len;
    const double printed = g.method == Method::mixed ? mixed_total_published_s(g.w, g.len, 7)
                                                     : semi_continuous_total_published_s(g.w, g.len, 7);
    EXPECT_NEAR(printed, g.printed_s, 0.005) << g.w << " x " << g.len;
  }
}

TEST(Totals, ExactTotalsAreWLOverBPlusALineInW) {
  // docs/formulas.md §6.2: Tt1_exact = WL/b + 6.0762W + 676.53; Tt2_exact = WL/b + 16.0762W + 318.93.
  for (double w : {20.0, 50.0})
    for (double len : {60.0, 250.0}) {
      const Layout f = field(w, len);
      EXPECT_NEAR(total_time_s(paper, f, Method::mixed, Variant::exact), w * len / 0.7 + 6.0762 * w + 676.53, 0.01);
      EXPECT_NEAR(total_time_s(paper, f, Method::semi_continuous, Variant::exact),
                  w * len / 0.7 + 16.0762 * w + 318.93, 0.01);
    }
}

TEST(Totals, RepairedMixedIs330sWorseThanSemiContinuousEverywhere) {
  // E9a: Tt1_repaired − Tt2_exact = +330.1 s for every field.
  for (double w : {15.0, 30.0, 60.0, 120.0})
    for (double len : {30.0, 100.0, 500.0}) {
      const Layout f = field(w, len);
      EXPECT_NEAR(total_time_s(paper, f, Method::mixed, Variant::repaired) -
                      total_time_s(paper, f, Method::semi_continuous, Variant::repaired),
                  330.1, 0.05);
      EXPECT_EQ(method_totals(paper, f, Variant::repaired).best, Method::semi_continuous);
    }
}

TEST(Totals, RepairedDiffersFromExactOnlyForMixed) {
  const Layout f = field(40, 160);
  const auto e = method_totals(paper, f, Variant::exact);
  const auto r = method_totals(paper, f, Variant::repaired);
  EXPECT_EQ(e[Method::back], r[Method::back]);
  EXPECT_EQ(e[Method::semi_continuous], r[Method::semi_continuous]);
  EXPECT_EQ(e[Method::continuous], r[Method::continuous]);
  // The missing strip: l(W − 2l)/(bV1) + C(l)/b = 10·26 + 112.53 s (E9).
  EXPECT_NEAR(r[Method::mixed] - e[Method::mixed], 260 + 112.5336, 1e-3);
}

TEST(Totals, ExactAcceptsOtherHeadlandsAndSections) {
  // Hand: W = 40, L = 120, l = 5, w = 5.6 (8 passes): C(5.6) = 60.473 + 0.55·5.6² + 4·5.6 − 36.6495.
  Layout f{.width_m = 40, .length_m = 120, .headland_m = 5, .section_m = 5.6};
  const double c56 = 60.473 + 0.55 * 5.6 * 5.6 + 4 * 5.6 - 36.6495;
  const double inner = 30.0 / 5.6 * (5.6 / 0.7 * 110 + c56 / 0.7);
  const double ring = 2 * (5 / 0.7) * (40 + 120 - 10) + 4 * (5 / 0.7) * (0.8 * 5 + 8);
  EXPECT_NEAR(total_time_s(paper, f, Method::semi_continuous, Variant::exact), inner + ring, 1e-6);
}

TEST(PublishedTotals, OnlyWhereThePrintedCoefficientsApply) {
  std::string why;
  EXPECT_TRUE(published_totals(paper, field(35, 100, 5.0)));  // any l when w = 7 m
  Layout f = field(35, 100);
  f.section_m = 6.3;
  EXPECT_FALSE(published_totals(paper, f, &why));
  EXPECT_NE(why.find("w = 7 m"), std::string::npos);
  Coefficients other;
  other.plow_width_m = 0.9;
  EXPECT_FALSE(published_totals(other, field(35, 100), &why));
  EXPECT_NE(why.find("regressions"), std::string::npos);
  // Constants that do not enter (13) or (14) leave the published totals valid.
  Coefficients unused = paper;
  unused.turn_figure8 = {1, 1};
  unused.arc_speed_m_s = 0.5;
  EXPECT_TRUE(published_totals(unused, field(35, 100)));
  EXPECT_THROW((void)total_time_s(paper, field(35, 100), Method::mixed, Variant::published), std::invalid_argument);
}

TEST(Jt1Constant, PrintedConstantIsAMisprint) {
  // E1: (13)' = 8.24·49 + 34.15·7 + 33.46 = 676.27, printed 696.27 in (13)''.
  EXPECT_NEAR(8.24 * 49 + 34.15 * 7 + 33.46, kJt1ConstantCorrect, 1e-9);
  EXPECT_NEAR(mixed_total_unit_time_published_s_m2(35, 100, kJt1ConstantPrinted) -
                  mixed_total_unit_time_published_s_m2(35, 100, kJt1ConstantCorrect),
              20.0 / 3500, 1e-12);
}

TEST(LayoutProblems, NameTheMemberAndTheAllowedRange) {
  EXPECT_TRUE(layout_problems(paper, field(14.7, 14.7)).empty());  // W − 2l = b exactly is allowed
  auto p = layout_problems(paper, field(14.6, 100));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].member, "width_m");
  EXPECT_EQ(p[0].message, "must be ≥ 2·headland + plow width = 14.7 m (got 14.6)");
  p = layout_problems(paper, field(10, 10));
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[1].member, "length_m");
  p = layout_problems(paper, field(50, 200, 0.5));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].member, "headland_m");
  EXPECT_EQ(p[0].message, "must be ≥ the plow width 0.7 m (got 0.5)");
  p = layout_problems(paper, field(std::nan(""), -3));
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].message, "must be a finite number > 0 (got nan)");
  EXPECT_EQ(p[1].message, "must be a finite number > 0 (got -3)");
  Layout f = field(50, 200);
  f.section_m = 0.5;
  p = layout_problems(paper, f);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].member, "section_m");
}

}  // namespace
}  // namespace tillsim::analytic
