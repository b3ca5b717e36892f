// Turn-time regressions, turn distances and the section optimum of seed 000 §III.1.
// Expected values: the reference values of docs/formulas.md §2-§3 (worked from the paper's printed
// regressions) or hand calculation noted beside each.
#include "tillsim/analytic/turn_time.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace tillsim::analytic {
namespace {

constexpr double pi = std::numbers::pi;
const Coefficients paper{};

TEST(TurnTime, RegressionsGiveThePrintedLines) {
  // Appendix 1 lines at x = b = 0.7 m (by hand: figure-8 0.78·0.7 + 12 = 12.546 s, Ω 12.580 s).
  EXPECT_NEAR(turn_time_s(paper, PaperTurn::figure8, 0.7), 12.546, 1e-12);
  EXPECT_NEAR(turn_time_s(paper, PaperTurn::omega, 0.7), 12.58, 1e-12);
  EXPECT_NEAR(turn_time_s(paper, PaperTurn::v, 0.7), 0.32 * 0.7 + 16, 1e-12);
  EXPECT_NEAR(turn_time_s(paper, PaperTurn::u, 7.0), 11.7, 1e-12);
}

TEST(TurnTime, Fig6LinesCrossAtTheHandComputedIntervals) {
  // docs/formulas.md §2.1 (by hand from the lines): 0.725, 5.294 (= 9/1.7), 8.70 and 15.4 m.
  EXPECT_NEAR(crossing_m(paper.turn_figure8, paper.turn_omega), 0.725, 5e-4);
  EXPECT_NEAR(crossing_m(paper.turn_omega, paper.turn_u), 9.0 / 1.7, 1e-12);
  EXPECT_NEAR(paper.turn_u(9.0 / 1.7), 9.82, 5e-3);
  EXPECT_NEAR(crossing_m(paper.turn_figure8, paper.turn_v), 8.70, 5e-3);
  EXPECT_NEAR(crossing_m(paper.turn_v, paper.turn_u), 15.4, 0.05);
}

TEST(TurnTime, ChoiceRuleIsFeasibilityNotTheLowerLine) {
  // Ω below 2r = 5.3 m, U at and above it, although the extrapolated Ω line is lower at 7 m
  // (8.8 s against 11.7 s) and the U line is lower below 5.294 m (docs/formulas.md §2.2, E26).
  EXPECT_EQ(paper_turn_choice(paper, 4.9), PaperTurn::omega);
  EXPECT_EQ(paper_turn_choice(paper, 5.29), PaperTurn::omega);
  EXPECT_EQ(paper_turn_choice(paper, 5.3), PaperTurn::u);
  EXPECT_NEAR(paper_turn_time_s(paper, 7.0), 11.7, 1e-12);
  EXPECT_NEAR(paper.turn_omega(7.0), 8.8, 1e-12);
  EXPECT_NEAR(paper_turn_time_s(paper, 3.5), 10.9, 1e-12);  // the transition turn between lands
}

TEST(TurnDistance, OmegaAndFigure8MatchTheGeometricReconstruction) {
  const double r = 2.65;
  // docs/formulas.md §2.3: SΩ(0) = S8(0) = (7/3)πr, SΩ(2r) = πr = SU(2r), S8(2r) = 3πr.
  EXPECT_NEAR(*turn_distance_m(PaperTurn::omega, r, 0.0), 7.0 / 3.0 * pi * r, 1e-12);
  EXPECT_NEAR(*turn_distance_m(PaperTurn::omega, r, 2 * r), pi * r, 1e-12);
  EXPECT_NEAR(*turn_distance_m(PaperTurn::u, r, 2 * r), pi * r, 1e-12);
  EXPECT_NEAR(*turn_distance_m(PaperTurn::figure8, r, 0.0), 7.0 / 3.0 * pi * r, 1e-12);
  EXPECT_NEAR(*turn_distance_m(PaperTurn::figure8, r, 2 * r), 3.0 * pi * r, 1e-12);
  EXPECT_NEAR(*turn_distance_m(PaperTurn::v, r, 1.0), pi * r + 2 * r + 1.0, 1e-12);
  // By hand at r = 2.65: Ω covers (7/3)πr = 19.43 m at x = 0 and πr = 8.33 m at x = 2r.
  EXPECT_NEAR(*turn_distance_m(PaperTurn::omega, r, 0.0), 19.43, 0.01);
  EXPECT_NEAR(*turn_distance_m(PaperTurn::omega, r, 2 * r), 8.33, 0.01);
}

TEST(TurnDistance, IsEmptyOutsideEachTurnsDomain) {
  const double r = 2.65;
  EXPECT_FALSE(turn_distance_m(PaperTurn::omega, r, 2 * r + 0.01));
  EXPECT_FALSE(turn_distance_m(PaperTurn::u, r, 2 * r - 0.01));
  EXPECT_FALSE(turn_distance_m(PaperTurn::figure8, r, 6 * r + 0.01));
  EXPECT_TRUE(turn_distance_m(PaperTurn::figure8, r, 6 * r));
  EXPECT_FALSE(turn_distance_m(PaperTurn::v, r, -1.0));
  EXPECT_FALSE(turn_distance_m(PaperTurn::v, 0.0, 1.0));
}

TEST(TurnDistance, PaperAveragesAreEndpointMeansAndFiveHalvesIsImpossible) {
  const double r = 2.65;
  // E2: (8/3)πr and (5/3)πr are the means of the endpoint values; (5/2)πr exceeds SΩ's maximum.
  const double omega_mean = (*turn_distance_m(PaperTurn::omega, r, 0) + *turn_distance_m(PaperTurn::omega, r, 2 * r)) / 2;
  const double eight_mean = (*turn_distance_m(PaperTurn::figure8, r, 0) + *turn_distance_m(PaperTurn::figure8, r, 2 * r)) / 2;
  EXPECT_NEAR(*paper_average_distance_m(PaperTurn::omega, r), omega_mean, 1e-12);
  EXPECT_NEAR(*paper_average_distance_m(PaperTurn::figure8, r), eight_mean, 1e-12);
  EXPECT_FALSE(paper_average_distance_m(PaperTurn::u, r));
  EXPECT_GT(2.5 * pi * r, *turn_distance_m(PaperTurn::omega, r, 0.0));
}

TEST(TurnIntegral, A1AndA2GiveTheCorrectedConstant) {
  // §III.1.나: A1 = ∫₀^5.3 (13 − 0.6x) dx = 60.473; A2 = 0.55x² + 4x − 36.6495, so the constant
  // is 60.473 − 36.6495 = 23.8235, not the printed 23.9 (E4).
  EXPECT_NEAR(turn_time_integral_s_m(paper, 5.3), 60.473, 1e-9);
  for (double w : {5.6, 6.3, 7.0, 10.0})
    EXPECT_NEAR(turn_time_integral_s_m(paper, w) - 0.55 * w * w - 4 * w, 23.8235, 1e-9) << w;
  EXPECT_NEAR(section_turn_time_s(paper, 7.0), 112.53, 0.005);  // per 7 m section (printed 112.64)
  EXPECT_NEAR(turn_time_integral_s_m(paper, 3.0), 13 * 3.0 - 0.3 * 9.0, 1e-12);  // Ω branch only
}

TEST(SectionOptimum, IntegralOptimumIs6point58m) {
  // t'(x) = 0.55 − 23.8235/x² = 0 at x = √43.315 = 6.581 m (docs/formulas.md §3.2; printed √43.5 ≒ 6.6,
  // E5).
  EXPECT_NEAR(optimum_section_integral_m(paper), std::sqrt(23.8235 / 0.55), 1e-9);
  EXPECT_NEAR(optimum_section_integral_m(paper), 6.581, 5e-4);
  // Among multiples of b the integral prefers 6.3 m: 11.2465 against 11.2534 s per turn.
  EXPECT_NEAR(turn_time_integral_s_m(paper, 6.3) / 6.3, 11.2465, 5e-5);
  EXPECT_NEAR(turn_time_integral_s_m(paper, 7.0) / 7.0, 11.2534, 5e-5);
}

TEST(SectionOptimum, DiscreteGatheringSumPrefersTenPasses) {
  // docs/formulas.md §3.3, s per metre of width: n = 8 16.171, 9 15.921, 10 15.890, 11 15.910, 12 16.069.
  EXPECT_NEAR(discrete_turn_time_s_per_m(paper, 8), 16.171, 5e-4);
  EXPECT_NEAR(discrete_turn_time_s_per_m(paper, 9), 15.921, 5e-4);
  EXPECT_NEAR(discrete_turn_time_s_per_m(paper, 10), 15.890, 5e-4);
  EXPECT_NEAR(discrete_turn_time_s_per_m(paper, 11), 15.910, 5e-4);
  EXPECT_NEAR(discrete_turn_time_s_per_m(paper, 12), 16.069, 5e-4);
  EXPECT_EQ(optimum_section_discrete_passes(paper), 10);
  // docs/formulas.md §3.3: one full 7 m section sums to 100.33 (9 turns) + 10.90 (transition) = 111.23 s.
  EXPECT_NEAR(discrete_turn_time_s_per_m(paper, 10) * 7.0, 111.23, 0.005);
}

TEST(SectionOptimum, RefittedAppendixLinesKeepTheOptimumNear6point6m) {
  // docs/validation.md §4: with the least-squares Ω and U lines the switch is 5.231 m, x* = 6.553 m,
  // C(7)/b = 112.21 s (hand calculation from the fitted lines).
  Coefficients fit;
  fit.turn_omega = {-0.6122, 12.986};
  fit.turn_u = {1.0758, 4.156};
  fit.min_turn_radius_m = crossing_m(fit.turn_omega, fit.turn_u) / 2.0;
  EXPECT_NEAR(2 * fit.min_turn_radius_m, 5.231, 5e-4);
  EXPECT_NEAR(optimum_section_integral_m(fit), 6.553, 5e-4);
  EXPECT_NEAR(section_turn_time_s(fit, 7.0), 112.21, 5e-3);
}

}  // namespace
}  // namespace tillsim::analytic
