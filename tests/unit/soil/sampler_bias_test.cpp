// The equal-sphere cutting model of seed 002 §3.2 against the thesis' Tables 3-2-3 to 3-2-6
// (docs/validation.md §9, docs/errata.md S6) and exact geometry.
#include "tillsim/soil/sampler_bias.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace tillsim::soil {
namespace {

constexpr double pi = std::numbers::pi;

TEST(SamplerBias, SphereInCylinderVolumeIsExact) {
  // Hand calculation: a sphere on the cylinder axis keeps (4π/3)(r³ − (r² − R²)^{3/2}) (the sphere minus
  // two caps); relative error below 2e-5 at the slice count used.
  for (const auto& [r, R] : {std::pair{5.0, 3.0}, std::pair{64.0, 50.0}}) {
    const double exact = 4 * pi / 3 * (r * r * r - std::pow(r * r - R * R, 1.5));
    EXPECT_NEAR(sphere_in_cylinder_volume(r, R, 0), exact, 2e-5 * exact);
  }
  EXPECT_NEAR(sphere_in_cylinder_volume(1, 50, 10), 4 * pi / 3, 1e-12);
  EXPECT_EQ(sphere_in_cylinder_volume(1, 50, 51), 0.0);
}

TEST(SamplerBias, SeparatorCutLatticeReproducesTable325) {
  // Table 3-2-5, lattice, printed to 0.01: every cell within ±0.01 (one unit of the last printed digit),
  // not "exactly": the sieve cell at SPL 50/PD 2 computes 0.2934 (0.29) against the printed 0.30
  // (errata S8); the other cells round to the printed values.
  const double spl50[3][5] = {{0.43, 0.86, 1.71, 3.41, 6.92}, {0.45, 0.89, 1.77, 3.54, 7.36}, {0.30, 0.59, 1.17, 2.33, 4.94}};
  for (int j = 0; j < 5; ++j) {
    const auto e = separator_cut(Arrangement::lattice, std::pow(2.0, j + 1), 50);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(e[k].effect_pct, spl50[k][j], 0.01) << "PD " << std::pow(2, j + 1) << " def " << k;
  }
  const auto e = separator_cut(Arrangement::lattice, 128, 150);  // 8.93 / 9.27 / 6.13
  EXPECT_NEAR(e[0].effect_pct, 8.93, 0.01);
  EXPECT_NEAR(e[1].effect_pct, 9.27, 0.01);
  EXPECT_NEAR(e[2].effect_pct, 6.13, 0.01);
  // Scale invariance (the geometry scales with the clod): only PD/SPL matters.
  const auto a = separator_cut(Arrangement::lattice, 8, 100), b = separator_cut(Arrangement::lattice, 4, 50);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k].effect_pct, b[k].effect_pct, 1e-9);
}

TEST(SamplerBias, SamplerCutLatticeReproducesTable323ForSmallClods) {
  // Table 3-2-3, lattice, SD 100, PD 2 … 16 (PD/SD ≤ 0.16): within ±0.1 percentage points.
  const double sd100[3][4] = {{0.43, 0.86, 1.69, 3.27}, {0.44, 0.89, 1.80, 3.67}, {0.30, 0.61, 1.26, 2.66}};
  for (int j = 0; j < 4; ++j) {
    const auto e = sampler_cut(Arrangement::lattice, std::pow(2.0, j + 1), 100);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(e[k].effect_pct, sd100[k][j], 0.1) << "PD " << std::pow(2, j + 1) << " def " << k;
      // docs/validation.md §9: 0.02 up to PD/SD = 0.08.
      EXPECT_NEAR(e[k].effect_pct, sd100[k][j], j < 3 ? 0.02 : 0.1);
    }
  }
  // Doubling SD halves the effect (the thesis' §3.2.4): SD 200 at PD 8 ≈ SD 100 at PD 4.
  const auto a = sampler_cut(Arrangement::lattice, 8, 200), b = sampler_cut(Arrangement::lattice, 4, 100);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k].effect_pct, b[k].effect_pct, 1e-9);
  // Mean of the positions' mass-mean diameters below PD, and they vary over the positions.
  EXPECT_LT(a[0].mean_mm, 8.0);
  EXPECT_GT(a[0].sd_mm, 0.0);
}

TEST(SamplerBias, LargestSamplerRatioIsBoundedAndScalesAsOneOverSd) {
  // The thesis' §3.2.4: the effect is inversely proportional to SD at fixed PD, so at SD/PD = 1000 (the limit) it is
  // 1/20 of Table 3-2-3's SD 100, PD 2 (SD/PD = 50): 0.43/20 ≈ 0.0215 % (3-axis), 0.30/20 = 0.015 % (sieve).
  // The largest allowed ratio must finish (only the cut clods are integrated) and one more is refused.
  const auto e = sampler_cut(Arrangement::lattice, 0.1, 100);
  EXPECT_NEAR(e[0].effect_pct, 0.43 / 20, 0.002);
  EXPECT_NEAR(e[2].effect_pct, 0.30 / 20, 0.002);
  EXPECT_THROW((void)sampler_cut(Arrangement::lattice, 0.1, 100.001), std::invalid_argument);
  EXPECT_THROW((void)sampler_cut(Arrangement::close_packed, 0.05, 500), std::invalid_argument);
}

TEST(SamplerBias, MeshesAndRatiosBeyondTheLimitsAreRefusedBeforeAnyWork) {
  // The work grows as steps² (sampler) and positions × SPL/PD (separator): a fuzzer's steps of 10⁶
  // would be 10¹² positions, and SPL/PD of 10¹² would overflow the int count of clods. Refused at once.
  EXPECT_THROW((void)sampler_cut(Arrangement::lattice, 8, 100, 101), std::invalid_argument);
  EXPECT_THROW((void)sampler_cut(Arrangement::lattice, 8, 100, 0), std::invalid_argument);
  EXPECT_THROW((void)separator_cut(Arrangement::lattice, 8, 50, 1001), std::invalid_argument);
  EXPECT_THROW((void)separator_cut(Arrangement::lattice, 1e-9, 5000), std::invalid_argument);
  // The edges are allowed: 100 steps (10201 positions), 1000 phases, SPL/PD = 10⁶.
  EXPECT_NO_THROW((void)sampler_cut(Arrangement::lattice, 8, 16.5, 100));
  EXPECT_NO_THROW((void)separator_cut(Arrangement::lattice, 8, 50, 1000));
  EXPECT_NO_THROW((void)separator_cut(Arrangement::lattice, 0.001, 1000, 1));
}

TEST(SamplerBias, CloseClodsArrangementAgreesLooselyWithTables324And325) {
  // Table 3-2-4, close-packed, SD 100, PD 8: 1.68 / 1.79 / 1.25 (±10 % relative: the thesis' close
  // packing is not recoverable, erratum S6).
  const auto s = sampler_cut(Arrangement::close_packed, 8, 100);
  EXPECT_NEAR(s[0].effect_pct, 1.68, 0.17);
  EXPECT_NEAR(s[1].effect_pct, 1.79, 0.18);
  EXPECT_NEAR(s[2].effect_pct, 1.25, 0.13);
  // Table 3-2-5 close-packed SPL 50, PD 16: 3.57 / 3.78 / 2.52; a uniform-phase column, computed
  // independently, gives 3.45 / 3.59 / 2.37 (the thesis' counting logic differs; erratum S6).
  const auto p = separator_cut(Arrangement::close_packed, 16, 50);
  EXPECT_NEAR(p[0].effect_pct, 3.45, 0.01);
  EXPECT_NEAR(p[1].effect_pct, 3.59, 0.01);
  EXPECT_NEAR(p[2].effect_pct, 2.37, 0.01);
}

TEST(SamplerBias, FivePercentDesignRule) {
  // The thesis' §3.2.5: with SPL 50 and 5 % tolerated, SD 100 is valid to 8 mm, SD 200 to 16 mm (sum of the effects,
  // 3-axis diameter; Table 3-2-6 gives 3.39 and 5.08 %).
  auto both = [](double pd, double sd) {
    return sampler_cut(Arrangement::lattice, pd, sd)[0].effect_pct + separator_cut(Arrangement::lattice, pd, 50)[0].effect_pct;
  };
  EXPECT_LT(both(8, 100), 5.0);
  EXPECT_GT(both(16, 100), 5.0);
  EXPECT_NEAR(both(16, 200), 5.08, 0.1);
}

}  // namespace
}  // namespace tillsim::soil
