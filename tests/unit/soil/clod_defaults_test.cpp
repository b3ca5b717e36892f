// The clod-size defaults of seed 002 (docs/soil-clods.md): the Weibull identities of Tables
// 3-1-13/3-1-14, the shipped rows against the thesis' printed values, and the lookup's flags.
#include "tillsim/soil/clod_defaults.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tillsim/core/diagnostic.hpp"

namespace tillsim::soil {
namespace {

bool has(const ClodDistribution& d, const std::string& flag) {
  return std::find(d.flags.begin(), d.flags.end(), flag) != d.flags.end();
}

TEST(Weibull, Table3114ClosedForms) {
  // Table 3-1-14's constants: m = 2 mean (0.886 − b)/a, SD 0.463/a, x50 (0.833 − b)/a; m = 1 (1 − b)/a,
  // 1/a, (0.693 − b)/a; m = 0.5 (2 − b)/a, 4.472/a, (0.480 − b)/a (3-digit constants: ±1e-3/a).
  const double a = 0.05, b = 0.1;
  const Weibull w2{2, a, b}, w1{1, a, b}, w05{0.5, a, b};
  EXPECT_NEAR(w2.mean_mm(), (0.886 - b) / a, 1e-3 / a);
  EXPECT_NEAR(w2.sd_mm(), 0.463 / a, 1e-3 / a);
  EXPECT_NEAR(w2.x50_mm(), (0.833 - b) / a, 1e-3 / a);
  EXPECT_NEAR(w1.mean_mm(), (1 - b) / a, 1e-12);
  EXPECT_NEAR(w1.sd_mm(), 1 / a, 1e-12);
  EXPECT_NEAR(w1.x50_mm(), (std::log(2.0) - b) / a, 1e-12);
  EXPECT_NEAR(w05.mean_mm(), (2 - b) / a, 1e-9);
  EXPECT_NEAR(w05.sd_mm(), std::sqrt(20.0) / a, 1e-9);  // Table 3-1-13: variance 20α⁴ with α = 1/a^{1/2}
  EXPECT_NEAR(w05.x50_mm(), (0.480 - b) / a, 1e-3 / a);
  // Table 3-1-13 population form, m = 2: mean √(πα)/2 + γ with α = η², γ = −b/a.
  EXPECT_NEAR(w2.mean_mm(), std::sqrt(std::numbers::pi * w2.eta_mm() * w2.eta_mm()) / 2 + w2.gamma_mm(), 1e-9);
  // Round trip through from_mean_sd, and the virtual sieve analysis sums to 1.
  for (const auto& w : {w2, w1, w05}) {
    const auto back = Weibull::from_mean_sd(w.m, w.mean_mm(), w.sd_mm());
    EXPECT_NEAR(back.a_per_mm, w.a_per_mm, 1e-12);
    EXPECT_NEAR(back.b, w.b, 1e-12);
    const auto fr = w.mass_fractions({0, 2, 8, 31.5});
    double s = 0;
    for (double v : fr) s += v;
    EXPECT_NEAR(s, 1.0, 1e-12);
    EXPECT_NEAR(fr[0], w.passing(2), 1e-12);
  }
}

TEST(Weibull, ForwardFromTable315AndTable339) {
  // Table 3-1-5's a 0.0217, b 0.0660 give the thesis' mean 37.8 ± 0.1 and SD 21.4 ± 0.2 (erratum S3).
  const Weibull t315{2, 0.0217, 0.0660};
  EXPECT_NEAR(t315.mean_mm(), 37.8, 0.1);
  EXPECT_NEAR(t315.sd_mm(), 21.4, 0.2);
  // Table 3-3-9 base: a 0.0237, b 0.0861 → mean 33.8, SD 19.5 (printed).
  const Weibull t339{2, 0.0237, 0.0861};
  EXPECT_NEAR(t339.mean_mm(), 33.8, 0.05);
  EXPECT_NEAR(t339.sd_mm(), 19.5, 0.05);
}

TEST(ClodDefaults, EveryShippedRowNamesItsSourceAndMatchesTheThesis) {
  const auto& t = clod_default_table();
  ASSERT_EQ(t.size(), 8u);
  for (const auto& r : t) {
    EXPECT_NE(r.source.find("Table 3-"), std::string::npos) << r.id;
    EXPECT_GT(r.weibull.a_per_mm, 0) << r.id;
  }
  // Table 3-3-10 base means and SDs (printed) come back out of the rows built from them.
  const double mean[] = {8.6, 11.5, 8.4, 4.8, 6.8}, sd[] = {14.3, 14.0, 10.5, 12.7, 7.2};
  for (int k = 0; k < 5; ++k) {
    const auto& r = t[2 + k];
    EXPECT_EQ(r.id, "dc_upland_ex" + std::to_string(k + 1));
    EXPECT_NEAR(r.weibull.mean_mm(), mean[k], 1e-9);
    EXPECT_NEAR(r.weibull.sd_mm(), sd[k], 1e-9);
  }
  // The pooled upland row is the average of examples 2, 3 and 5 (hand calculation: 8.9 mm, 10.567 mm).
  const auto& pooled = t[7];
  EXPECT_EQ(pooled.id, "dc_upland_m1");
  EXPECT_NEAR(pooled.weibull.mean_mm(), (mean[1] + mean[2] + mean[4]) / 3, 1e-9);
  EXPECT_NEAR(pooled.weibull.sd_mm(), (sd[1] + sd[2] + sd[4]) / 3, 1e-3);
  EXPECT_EQ(pooled.weibull.m, 1.0);
}

TEST(ClodDefaults, LookupInsideTheData) {
  // Up-cut, alluvial paddy, pitch 29 mm, lower layer: Table 3-1-5 itself, unflagged but empirical.
  const auto d = clod_distribution(RotorType::up_cut, Soil::alluvial_paddy, Layer::lower, 0.029);
  EXPECT_EQ(d.row_id, "uc_alluvial_p29_lower");
  EXPECT_TRUE(d.empirical_default);
  EXPECT_FALSE(d.clamped);
  EXPECT_TRUE(d.flags.empty());
  EXPECT_NEAR(d.mean_mm, 37.8, 0.1);  // Table 3-1-5
  EXPECT_NEAR(d.sd_mm, 21.4, 0.1);
  // Hand calculation: passing 20 mm = 1 − exp(−(20·0.0217 + 0.0660)²) = 22.2 %.
  EXPECT_NEAR(d.passing_20mm_pct, 100 * (1 - std::exp(-std::pow(20 * 0.0217 + 0.0660, 2))), 1e-9);
  EXPECT_NE(d.source.find("Table 3-1-5"), std::string::npos);
  // Pitch 48 mm: the Table 3-3-9 row; its layer is not stated.
  const auto e = clod_distribution(RotorType::up_cut, Soil::alluvial_paddy, Layer::upper, 0.048);
  EXPECT_EQ(e.row_id, "uc_alluvial_p46_50");
  EXPECT_FALSE(e.clamped);
  EXPECT_TRUE(has(e, "layer_not_in_data"));
  EXPECT_NEAR(e.mean_mm, 33.8, 0.05);
}

TEST(ClodDefaults, OutsideTheDataClampsAndFlags) {
  // Pitch 13 mm: below every row, the 29 mm row unchanged.
  const auto lo = clod_distribution(RotorType::up_cut, Soil::alluvial_paddy, Layer::lower, 0.013);
  EXPECT_EQ(lo.row_id, "uc_alluvial_p29_lower");
  EXPECT_TRUE(lo.clamped);
  EXPECT_TRUE(has(lo, "pitch_clamped"));
  // Pitch 95 mm: the 46–50 mm row.
  const auto hi = clod_distribution(RotorType::up_cut, Soil::alluvial_paddy, Layer::lower, 0.095);
  EXPECT_EQ(hi.row_id, "uc_alluvial_p46_50");
  EXPECT_TRUE(hi.clamped);
  // Between the rows: the nearer one (35 mm is 6 from 29 and 11 from 46).
  EXPECT_EQ(clod_distribution(RotorType::up_cut, Soil::alluvial_paddy, Layer::lower, 0.035).row_id,
            "uc_alluvial_p29_lower");
  EXPECT_EQ(clod_distribution(RotorType::up_cut, Soil::alluvial_paddy, Layer::lower, 0.040).row_id, "uc_alluvial_p46_50");
  // Down-cut on the paddy: no row, the up-cut one flagged.
  const auto dc = clod_distribution(RotorType::down_cut, Soil::alluvial_paddy, Layer::upper, 0.029);
  EXPECT_TRUE(has(dc, "rotor_not_in_data"));
  // Upland: no pitch reported; the pooled m = 1 row (fine-rich, reverse-J: more passes 10 mm than on the paddy).
  const auto up = clod_distribution(RotorType::down_cut, Soil::diluvial_upland, Layer::middle, 0.032);
  EXPECT_EQ(up.row_id, "dc_upland_m1");
  EXPECT_TRUE(up.clamped);
  EXPECT_TRUE(has(up, "pitch_not_in_data"));
  EXPECT_TRUE(has(up, "layer_not_in_data"));
  EXPECT_EQ(up.weibull.m, 1.0);
  EXPECT_GT(up.passing_10mm_pct, lo.passing_10mm_pct);
  EXPECT_THROW((void)clod_distribution(RotorType::down_cut, Soil::diluvial_upland, Layer::middle, 0.0), std::invalid_argument);
  const auto layers = clod_layers(RotorType::up_cut, Soil::alluvial_paddy, 0.029);
  ASSERT_EQ(layers.size(), 3u);
  EXPECT_EQ(layers[0].layer, Layer::upper);
  EXPECT_TRUE(has(layers[0], "layer_not_in_data"));
  EXPECT_FALSE(has(layers[2], "layer_not_in_data"));
}

TEST(ClodDefaults, BadTableRowsAreReportedAllAtOnce) {
  const std::string h = "id,rotor,soil,layer,pitch_min_mm,pitch_max_mm,m,a_per_mm,b,mean_mm,sd_mm,role,source\n";
  try {
    (void)parse_clod_table(h + "x,sideways,alluvial_paddy,any,,,3,0.02,0.1,,,default,\n", "t.csv");
    FAIL();
  } catch (const core::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 3u);
    EXPECT_EQ(e.diagnostics()[0].str(), "t.csv:2:3: rotor: must be up_cut or down_cut");
    EXPECT_EQ(e.diagnostics()[1].message, "m: the thesis' shapes are 0.5, 1 and 2");
    EXPECT_EQ(e.diagnostics()[2].message, "source: every row names its source");
  }
  EXPECT_THROW((void)parse_clod_table(h + "x,down_cut,alluvial_paddy,any,,,2,0.02,0.1,30,10,default,s\n", "t.csv"),
               core::InputError);  // both a line and moments
}

}  // namespace
}  // namespace tillsim::soil
