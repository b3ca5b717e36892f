// The KCl/EC soil-movement estimators of seed 002 (Moriizumi 1990, Ch. 4) against the thesis'
// tables, transcribed here with their sources (docs/soil-movement.md, docs/validation.md §10).
#include "tillsim/soil/movement.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tillsim/core/diagnostic.hpp"
#include "tillsim/core/io.hpp"

namespace tillsim::soil {
namespace {

using Row = Eigen::RowVector3d;

Eigen::Matrix3d pct(std::array<std::array<double, 3>, 3> m) {
  Eigen::Matrix3d R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] / 100;
  return R;
}

// Table 4-2-6: up-cut, pre-tillage EC (µS/cm), plot means; rows X, Y, Z (KCl upper, middle, lower).
const Eigen::Matrix3d kE426 = (Eigen::Matrix3d() << 2687.3, 205.1, 205.1, 232.2, 2769.6, 234.1, 188.8, 188.0, 2909.3).finished();
// Table 4-2-7, mean rows (linear method), per cent.
const Eigen::Matrix3d kR427 = pct({{{40.9, 36.8, 22.3}, {35.3, 33.4, 31.3}, {28.8, 29.7, 41.5}}});
// Table 4-2-8, mean rows (inequality midpoints), per cent.
const Eigen::Matrix3d kR428 = pct({{{41.3, 36.8, 21.9}, {35.7, 33.4, 30.9}, {29.1, 29.7, 41.2}}});

TEST(SoilMixing, Table413ExperimentI) {
  // Table 4-1-2(1)/4-1-3: 500 g original soil (EC 116) + 100…500 g KCl soil (EC 6445). Calculated EC
  // as printed (whole µS/cm) and recomputed by (19) by hand (e.g. (500·116 + 100·6445)/600 = 1170.8;
  // 1170.8 / 1924.3 / 2489.4 / 2928.9 / 3280.5);
  // deviation (meas − calc)/calc × 100 as printed.
  struct R { double kcl_g, measured, calc_printed, calc_exact, dev_pct; };
  for (const R r : {R{100, 1131, 1171, 1170.8, -3.4}, R{200, 1922, 1924, 1924.3, -0.1}, R{300, 2410, 2489, 2489.4, -3.2},
                    R{400, 2870, 2929, 2928.9, -2.0}, R{500, 3189, 3281, 3280.5, -2.8}}) {
    const std::array<double, 2> ec{116, 6445}, w{500, r.kcl_g};
    const double calc = ec_mix(ec, w);
    EXPECT_NEAR(calc, r.calc_printed, 0.5) << r.kcl_g;
    EXPECT_NEAR(calc, r.calc_exact, 0.05) << r.kcl_g;
    EXPECT_NEAR((r.measured - calc) / calc * 100, r.dev_pct, 0.05) << r.kcl_g;
  }
}

TEST(SoilMixing, Table414ExperimentII) {
  // Table 4-1-2(2)/4-1-4: 300 g original soil (EC 110) + 300 g KCl soil of EC 1142…5189.
  struct R { double kcl_ec, measured, calc_printed, dev_pct; };
  for (const R r : {R{1142, 613, 626, -2.1}, R{2112, 1108, 1111, -0.3}, R{3146, 1666, 1628, 2.3}, R{4205, 2107, 2158, -2.4},
                    R{5189, 2688, 2650, 1.4}}) {
    const std::array<double, 2> ec{110, r.kcl_ec}, w{300, 300};
    const double calc = ec_mix(ec, w);
    EXPECT_NEAR(calc, r.calc_printed, 0.5) << r.kcl_ec;
    // The printed deviations divide by the printed (whole) calculated EC: for I and J the exact
    // 2157.5 and 2649.5 would give −2.3 and +1.5 (docs/soil-movement.md §3).
    EXPECT_NEAR((r.measured - r.calc_printed) / r.calc_printed * 100, r.dev_pct, 0.05) << r.kcl_ec;
    EXPECT_NEAR((r.measured - calc) / calc * 100, r.dev_pct, 0.1) << r.kcl_ec;
  }
}

TEST(SoilMixing, RejectsMassesThatCannotWeigh) {
  const std::array<double, 2> ec{100, 200}, zero{0, 0}, neg{-1, 2};
  const std::array<double, 1> one{1};
  EXPECT_THROW((void)ec_mix(ec, zero), std::invalid_argument);
  EXPECT_THROW((void)ec_mix(ec, neg), std::invalid_argument);
  EXPECT_THROW((void)ec_mix(ec, one), std::invalid_argument);
}

TEST(SoilMovement, Table416WidthsOfTheEstimate) {
  // Table 4-1-6, eq. (36): E12 = 100 µS/cm; rows E1m = 1000, 2000, 3000; columns E13 = 105, 120, 135.
  const std::array<double, 3> e1m{1000, 2000, 3000}, e13{105, 120, 135};
  const double w250[3][3] = {{0.5, 1.9, 3.4}, {0.2, 1.0, 1.7}, {0.2, 0.7, 1.2}};  // (1) M11 = 250
  const double w400[3][3] = {{0.4, 1.5, 2.7}, {0.2, 0.9, 1.6}, {0.2, 0.6, 1.1}};  // (2) M11 = 400
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      EXPECT_NEAR(bounds_width_pct(250, e1m[i], 100, e13[j]), w250[i][j], 0.05) << i << j;
      EXPECT_NEAR(bounds_width_pct(400, e1m[i], 100, e13[j]), w400[i][j], 0.05) << i << j;
      // The same width from the one-plot estimator, for post-layer 1.
      const auto b = estimate_bounds(Row(e1m[i], 100, e13[j]), Row(250, 250, 250), 0);
      EXPECT_NEAR(b.width_pct[0], bounds_width_pct(250, e1m[i], 100, e13[j]), 1e-12);
    }
}

TEST(SoilMovement, ForwardModelThenBothEstimatorsReturnR) {
  // M = E·R with Table 4-2-6's E and Table 4-2-7's R; the linear method returns R.
  const Eigen::Matrix3d M = forward(kE426, kR427);
  EXPECT_LT((estimate_linear(kE426, M) - kR427).cwiseAbs().maxCoeff(), 1e-12);
  // The bounds bracket a row only if R's columns sum to 1: (33)–(35) make post-layer j of R_kj KCl
  // soil and 1 − R_kj other soil. Table 4-2-7's columns sum to 105.0 / 99.9 / 95.1 %, and its R11 =
  // 40.9 % lies outside the bounds from its own M (erratum M2: a bracket test needs a
  // column-stochastic R) ...
  const auto b0 = estimate_bounds(kE426.row(0), M.row(0), 0);
  EXPECT_GT(b0.lower[0], kR427(0, 0));
  // ... while a doubly stochastic R, the circulant of Table 4-2-7's upper row, is bracketed.
  Eigen::Matrix3d D;
  D << 0.409, 0.368, 0.223, 0.223, 0.409, 0.368, 0.368, 0.223, 0.409;
  const Eigen::Matrix3d MD = forward(kE426, D);
  EXPECT_LT((estimate_linear(kE426, MD) - D).cwiseAbs().maxCoeff(), 1e-12);
  for (int k = 0; k < 3; ++k) {
    const auto b = estimate_bounds(kE426.row(k), MD.row(k), k);
    for (int j = 0; j < 3; ++j) {
      EXPECT_LE(b.lower[static_cast<std::size_t>(j)], D(k, j) + 1e-12) << k << j;
      EXPECT_GE(b.upper[static_cast<std::size_t>(j)], D(k, j) - 1e-12) << k << j;
      EXPECT_NEAR(b.midpoint[static_cast<std::size_t>(j)], D(k, j), 0.002) << k << j;  // half-width of §4.2.3's intervals
    }
  }
  // Per plot, the forward model is the mixing law (19) with the column of R as masses.
  for (int j = 0; j < 3; ++j) {
    const std::array<double, 3> ec{kE426(1, 0), kE426(1, 1), kE426(1, 2)}, w{kR427(0, j), kR427(1, j), kR427(2, j)};
    const double col = kR427.col(j).sum();
    EXPECT_NEAR(ec_mix(ec, w) * col, forward(Row(kE426.row(1)), kR427)(j), 1e-9);
  }
}

TEST(SoilMovement, RoundTripTable428MidpointsToTable427) {
  // The mean-case M recovered from Table 4-2-8's midpoints by inverting the midpoint formula
  // (docs/soil-movement.md §5; docs/validation.md §10: X 1230.2, 1118.5, 748.7; Y 1138.7, 1080.3,
  // 1016.9; Z 980.2, 996.5, 1309.4 µS/cm), solved by (23), gives Table 4-2-7 to ±0.1 %.
  Eigen::Matrix3d M;
  M << 1230.2, 1118.5, 748.7, 1138.7, 1080.3, 1016.9, 980.2, 996.5, 1309.4;
  const Eigen::Matrix3d R = estimate_linear(kE426, M);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(R(i, j) * 100, kR427(i, j) * 100, 0.1) << i << j;
  // The same M gives back Table 4-2-8's midpoints (half a unit of the printed 0.1 %).
  for (int k = 0; k < 3; ++k) {
    const auto b = estimate_bounds(kE426.row(k), M.row(k), k);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(b.midpoint[static_cast<std::size_t>(j)] * 100, kR428(k, j) * 100, 0.05) << k << j;
  }
  // Column sums of the printed Table 4-2-7, by hand: 105.0 / 99.9 / 95.1 %; rows 100 (corrected M).
  const Sums s = sums(kR427);
  EXPECT_NEAR(s.columns_pct[0], 105.0, 1e-9);
  EXPECT_NEAR(s.columns_pct[1], 99.9, 1e-9);
  EXPECT_NEAR(s.columns_pct[2], 95.1, 1e-9);
  for (double r : sums(R).rows_pct) EXPECT_NEAR(r, 100, 0.01);
}

TEST(SoilMovement, BoundsFlipWhenTheNonKclOrderIsReversed) {
  // Plot Y of Table 4-2-6: E23 = 234.1 > E21 = 232.2, Table 4-1-5's order; swapping them flips the
  // inequalities (§4.1.3.2) but not the interval.
  const Row pre(232.2, 2769.6, 234.1), post(1138.7, 1080.3, 1016.9);
  const auto b = estimate_bounds(pre, post, 1);
  EXPECT_FALSE(b.flipped);
  EXPECT_TRUE(b.conditions_failed.empty());
  const auto f = estimate_bounds(Row(234.1, 2769.6, 232.2), post, 1);
  EXPECT_TRUE(f.flipped);
  for (std::size_t j = 0; j < 3; ++j) {
    EXPECT_NEAR(f.lower[j], b.lower[j], 1e-15);
    EXPECT_NEAR(f.upper[j], b.upper[j], 1e-15);
    // Hand calculation of (27)–(29): (M − E23)/(E2m − E23) < R2j < (M − E21)/(E2m − E21).
    EXPECT_NEAR(b.lower[j], (post(static_cast<int>(j)) - 234.1) / (2769.6 - 234.1), 1e-15);
    EXPECT_NEAR(b.upper[j], (post(static_cast<int>(j)) - 232.2) / (2769.6 - 232.2), 1e-15);
  }
  // Plot X: E12 = E13 = 205.1 (Table 4-2-6) fails E13 > E12: width 0, reported (erratum M3).
  const auto x = estimate_bounds(kE426.row(0), Row(1230.2, 1118.5, 748.7), 0);
  EXPECT_EQ(x.width_pct[0], 0.0);
  ASSERT_EQ(x.conditions_failed.size(), 1u);
  EXPECT_NE(x.conditions_failed[0].find("E13 = E12"), std::string::npos);
}

TEST(SoilMovement, FailedConditionsAreNamed) {
  // A post-tillage EC above the KCl layer's cannot be a mixture: M11 > E1m is reported.
  const auto b = estimate_bounds(Row(1000, 100, 120), Row(1200, 300, 300), 0);
  ASSERT_FALSE(b.conditions_failed.empty());
  EXPECT_NE(b.conditions_failed[0].find("M11 = 1200 is not < E1m = 1000"), std::string::npos);
}

TEST(SoilMovement, EcSumCorrectionAndDeviation) {
  // Pitch series plot A (Tables 4-3-3, 4-3-4): ΣE = 3537.1, ΣM = 3195.4, so −9.7 % (hand calculation).
  const Row pre(3065.4, 226.6, 245.1), post(1085.4, 1100.6, 1009.4);
  EXPECT_NEAR(ec_sum_deviation_pct(post, pre), -9.7, 0.05);
  const Row c = correct_ec_sum(post, pre);
  EXPECT_NEAR(c.sum(), pre.sum(), 1e-9);
  EXPECT_NEAR(c(0) / c(1), post(0) / post(1), 1e-12);  // proportional
}

TEST(SoilMovement, PitchSeriesUpperRowsFromTheShippedTables) {
  // scenarios/soil/movement_pitch_series.csv = Tables 4-3-3/4-3-4. Expected: the rows recomputed
  // independently from the printed means (docs/validation.md §10, 0.1 % rounding, so ±0.05) and the
  // thesis' text on Fig. 4-3-3 (±0.5 %: it averaged pointwise ratios, erratum M4).
  const std::string path = std::string(TILLSIM_SOURCE_DIR) + "/scenarios/soil/movement_pitch_series.csv";
  const auto cases = parse_movement_csv(core::read_input_file(path), path);
  ASSERT_EQ(cases.size(), 5u);
  const double recomputed[5][3] = {{34.1, 34.7, 31.2}, {32.9, 37.7, 29.4}, {38.7, 39.1, 22.2}, {39.7, 38.5, 21.8}, {55.9, 27.6, 16.5}};
  const double dev[5] = {-9.7, 1.9, -11.3, -13.4, 0.6};  // raw EC-sum deviations of the printed means, by hand
  std::array<CaseResult, 5> r;
  for (std::size_t c = 0; c < 5; ++c) {
    r[c] = analyse(cases[c]);
    ASSERT_EQ(r[c].plots.size(), 1u);
    EXPECT_FALSE(r[c].R_linear);
    EXPECT_NEAR(r[c].plots[0].ec_sum_deviation_pct, dev[c], 0.05) << c;
    for (std::size_t j = 0; j < 3; ++j) EXPECT_NEAR((*r[c].R_midpoint[0])[j] * 100, recomputed[c][j], 0.05) << c << j;
    // §4.3.3: intervals ≤ ±0.7 %.
    for (double w : r[c].plots[0].bounds.width_pct) EXPECT_LE(w / 2, 0.7) << c;
  }
  EXPECT_NEAR((*r[1].R_midpoint[0])[0] * 100, 33.0, 0.5);  // B → upper, the minimum
  EXPECT_NEAR((*r[4].R_midpoint[0])[0] * 100, 55.5, 0.5);  // E → upper, the maximum
  EXPECT_NEAR((*r[0].R_midpoint[0])[2] * 100, 31.0, 0.5);  // A → lower
  EXPECT_NEAR((*r[4].R_midpoint[0])[2] * 100, 16.2, 0.5);  // E → lower
  for (std::size_t c = 0; c < 5; ++c) EXPECT_LE((*r[1].R_midpoint[0])[0], (*r[c].R_midpoint[0])[0] + 1e-12);  // B the minimum
  for (std::size_t c = 0; c + 1 < 5; ++c) EXPECT_GT((*r[c].R_midpoint[0])[2], (*r[c + 1].R_midpoint[0])[2]);  // decreasing
}

TEST(SoilMovement, UpCutPointsReproduceTables427And428) {
  // scenarios/soil/movement_upcut.csv: Table 4-2-6's E and the post-tillage EC reconstructed from
  // Tables 4-2-8/4-2-9 (docs/soil-movement.md §5). The linear R must give Table 4-2-7 (not used to
  // build the file) at every point to ±0.1 %; the midpoints Table 4-2-8 to ±0.05 (by construction);
  // the EC-sum deviations Table 4-2-9 to ±0.05 (by construction).
  const std::string path = std::string(TILLSIM_SOURCE_DIR) + "/scenarios/soil/movement_upcut.csv";
  const auto cases = parse_movement_csv(core::read_input_file(path), path);
  ASSERT_EQ(cases.size(), 3u);
  const std::array<Eigen::Matrix3d, 3> t427{pct({{{38.6, 37.3, 24.1}, {34.6, 31.3, 34.1}, {23.9, 33.8, 42.3}}}),
                                            pct({{{42.5, 36.4, 21.1}, {30.2, 31.9, 37.9}, {31.5, 27.1, 41.4}}}),
                                            pct({{{41.5, 36.6, 21.9}, {41.2, 37.1, 21.7}, {30.8, 28.3, 40.9}}})};
  const std::array<Eigen::Matrix3d, 3> t428{pct({{{38.3, 37.6, 24.1}, {34.3, 31.5, 34.2}, {23.7, 34.0, 42.3}}}),
                                            pct({{{42.9, 36.0, 21.1}, {30.6, 31.5, 37.9}, {31.8, 26.8, 41.4}}}),
                                            pct({{{42.7, 36.7, 20.6}, {42.4, 37.3, 20.3}, {31.7, 28.5, 39.8}}})};
  const double t429[3][3] = {{-4.0, 8.4, -14.5}, {-5.9, 14.4, -13.6}, {-5.2, 9.9, -8.2}};  // points × plots X, Y, Z
  std::vector<CaseResult> rs;
  for (std::size_t c = 0; c < 3; ++c) {
    const CaseResult r = analyse(cases[c]);
    ASSERT_TRUE(r.R_linear) << c;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        EXPECT_NEAR((*r.R_linear)(i, j) * 100, t427[c](i, j) * 100, 0.1) << cases[c].name << " " << i << j;
        EXPECT_NEAR((*r.R_midpoint[static_cast<std::size_t>(i)])[static_cast<std::size_t>(j)] * 100, t428[c](i, j) * 100, 0.05);
      }
    for (std::size_t p = 0; p < 3; ++p) EXPECT_NEAR(r.plots[p].ec_sum_deviation_pct, t429[c][p], 0.05);
    for (double s : sums(*r.R_linear).rows_pct) EXPECT_NEAR(s, 100, 1e-9);  // forced by the correction
    rs.push_back(r);
  }
  const MeanResult m = mean(rs);
  ASSERT_TRUE(m.R_linear);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR((*m.R_linear)(i, j) * 100, kR427(i, j) * 100, 0.1) << i << j;
      // ±0.1: the printed means are of unrounded point values (three of nine differ by 0.07–0.10 from
      // the mean of the printed b2–b4 values, e.g. middle → upper (34.3 + 30.6 + 42.4)/3 = 35.77, printed 35.7).
      EXPECT_NEAR((*m.R_midpoint[static_cast<std::size_t>(i)])[static_cast<std::size_t>(j)] * 100, kR428(i, j) * 100, 0.1);
    }
  // Without the correction the rows no longer sum to 100 (plot X lost 4–6 % of its EC).
  EXPECT_LT(sums(*analyse(cases[0], false).R_linear).rows_pct[0], 97.0);
}

TEST(SoilMovement, MoreRowsThanTheLimitAreRefusedAtTheFirstBeyondIt) {
  // 10000 one-plot cases (20000 rows) are the limit; a 20001st row, on line 20002, is refused.
  std::string text = std::string(kMovementCsvHeader) + "\n";
  for (int i = 0; i < 10000; ++i)
    text += fmt::format("c{0},P,upper,pre,3000,200,250\nc{0},P,upper,post,1000,1100,1000\n", i);
  EXPECT_EQ(parse_movement_csv(text, "m.csv").size(), 10000u);
  text += "c10000,P,upper,pre,3000,200,250\n";
  try {
    (void)parse_movement_csv(text, "m.csv");
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].str(), "m.csv:20002:1: more than 20000 data rows: a movement file holds at most 10000 plots, two rows each");
  }
}

TEST(SoilMovement, AKclLayerEcEqualToAnotherHasNoBounds) {
  // a = E1m − E13 = 0: the bound (M − E13)/a would be ±inf, so the estimate is refused.
  EXPECT_THROW((void)estimate_bounds(Row(300, 100, 300), Row(250, 250, 250), 0), std::invalid_argument);
}

TEST(SoilMovement, ParseReportsEveryProblemWithItsPosition) {
  const std::string text =
      "# test\n"
      "case,plot,kcl_layer,stage,upper_uS_cm,middle_uS_cm,lower_uS_cm\n"
      "p1,X,upper,pre,1000,100,120\n"
      "p1,X,upper,post,400,300,-3\n"     // line 4: negative EC
      "p1,Y,upper,pre,100,1000,100\n"    // line 5: KCl layer taken by X; its EC equals the lower's
      "p1,X,upper,pre,1000,100,120\n"    // line 6: a second pre row
      "p1,Z,bottom,pre,1,2,3\n"          // line 7: unknown layer
      "p1,W,lower,during,1,2,3\n"        // line 8: unknown stage
      "p1,V,lower,post,1,2,x\n"          // line 9: not a number; and V has no pre row
      "p1,U,middle,pre,1,2\n";           // line 10: field count
  try {
    (void)parse_movement_csv(text, "m.csv");
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    std::vector<std::string> got;
    for (const auto& d : e.diagnostics()) got.push_back(d.str());
    const std::vector<std::string> want{
        "m.csv:4:25: lower_uS_cm: must be a number from 0.001 to 1000000 (µS/cm)",
        "m.csv:5:1: plot 'Y' of case 'p1' has no post row",
        "m.csv:5:6: kcl_layer: plot 'X' of case 'p1' (line 3) already has KCl in the upper layer",
        "m.csv:5:16: upper_uS_cm: the KCl layer's pre-tillage EC 100 is within 0.1 % of the lower layer's 100 µS/cm: the "
        "inequality method (24)-(32) divides by their difference",
        "m.csv:6:12: stage: plot 'X' of case 'p1' already has a pre row on line 3",
        "m.csv:7:6: kcl_layer: must be upper, middle or lower (got 'bottom')",
        "m.csv:8:12: stage: must be pre or post (got 'during')",
        "m.csv:9:1: plot 'V' of case 'p1' has no pre row",
        "m.csv:9:21: lower_uS_cm: must be a number from 0.001 to 1000000 (µS/cm)",
        "m.csv:10:1: expected 7 comma-separated fields (case,plot,kcl_layer,stage,upper_uS_cm,middle_uS_cm,lower_uS_cm), found 6",
    };
    EXPECT_EQ(got, want);
  }
}

}  // namespace
}  // namespace tillsim::soil
