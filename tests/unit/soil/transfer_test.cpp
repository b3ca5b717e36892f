// The transfer matrix by rotor type and pitch and the layer composition after repeated passes
// (seed 002 defaults, docs/soil-movement.md §6).
#include "tillsim/soil/transfer.hpp"

#include <cmath>

#include <Eigen/Core>
#include <gtest/gtest.h>

namespace tillsim::soil {
namespace {

bool has_flag(const std::vector<std::string>& flags, const std::string& part) {
  for (const auto& f : flags)
    if (f.find(part) != std::string::npos) return true;
  return false;
}

TEST(SoilTransfer, UpCutIsTheMeanMatrixOfTable427) {
  // Table 4-2-7, mean rows, per cent.
  const double t427[3][3] = {{40.9, 36.8, 22.3}, {35.3, 33.4, 31.3}, {28.8, 29.7, 41.5}};
  const auto t = transfer_matrix(RotorType::up_cut, 0.032);
  EXPECT_FALSE(t.pitch_clamped);
  EXPECT_TRUE(t.empirical_default);
  EXPECT_EQ(t.row_completed, (std::array<bool, 3>{false, false, false}));
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(t.R(i, j) * 100, t427[i][j]);
    EXPECT_NEAR(t.R.row(i).sum(), 1.0, 1e-12);
  }
  EXPECT_NE(t.source.find("Table 4-2-7"), std::string::npos);
  // Only 32 mm was measured: another pitch is clamped to it and flagged.
  const auto far = transfer_matrix(RotorType::up_cut, 0.050);
  EXPECT_TRUE(far.pitch_clamped);
  EXPECT_DOUBLE_EQ(far.pitch_used_m, 0.032);
  EXPECT_EQ(far.R, t.R);
  EXPECT_TRUE(has_flag(far.flags, "outside the data"));
}

TEST(SoilTransfer, DownCutUpperRowFollowsThePitchSeries) {
  // The upper rows recomputed independently from the means of Tables 4-3-3 + 4-3-4 (docs/validation.md
  // §10), per cent, at the five pitches of Table 4-3-2; ±1 %, the looseness the thesis' own text values
  // need (within 0.4 % of these rows, erratum M4), and in fact to the recomputation's 0.1 %.
  struct P { double pitch_mm, up, mid, low; };
  for (const P p : {P{20.8, 34.1, 34.7, 31.2}, P{31.3, 32.9, 37.7, 29.4}, P{41.6, 38.7, 39.1, 22.2}, P{52.1, 39.7, 38.5, 21.8},
                    P{72.8, 55.9, 27.6, 16.5}}) {
    const auto t = transfer_matrix(RotorType::down_cut, p.pitch_mm / 1000);
    EXPECT_FALSE(t.pitch_clamped) << p.pitch_mm;
    EXPECT_NEAR(t.R(0, 0) * 100, p.up, 1.0) << p.pitch_mm;
    EXPECT_NEAR(t.R(0, 1) * 100, p.mid, 1.0) << p.pitch_mm;
    EXPECT_NEAR(t.R(0, 2) * 100, p.low, 1.0) << p.pitch_mm;
    EXPECT_NEAR(t.R(0, 2) * 100, p.low, 0.1) << p.pitch_mm;  // and in fact to the recomputation's digit
  }
  // Between two plots: linear in pitch (hand calculation: halfway between C and D).
  const auto c = transfer_matrix(RotorType::down_cut, 0.0416), d = transfer_matrix(RotorType::down_cut, 0.0521);
  const auto half = transfer_matrix(RotorType::down_cut, (0.0416 + 0.0521) / 2);
  EXPECT_LT((half.R.row(0) - (c.R.row(0) + d.R.row(0)) / 2).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(SoilTransfer, DownCutRowsTwoAndThreeAreACompletionAndFlagged) {
  const auto t = transfer_matrix(RotorType::down_cut, 0.040);
  EXPECT_EQ(t.row_completed, (std::array<bool, 3>{false, true, true}));
  EXPECT_TRUE(has_flag(t.flags, "not data"));
  EXPECT_TRUE(has_flag(t.flags, "empirical default"));
  // Doubly stochastic and non-negative.
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(t.R.row(i).sum(), 1.0, 1e-12);
    EXPECT_NEAR(t.R.col(i).sum(), 1.0, 1e-12);
  }
  EXPECT_GE(t.R.minCoeff(), 0.0);
}

TEST(SoilTransfer, CirculantCompletionShowsTheDownCutPatternOfSection423) {
  // Fig. 4-2-3 (down-cut, pitch 20 mm): upper row 35.6 / 28.0 / 36.4 %; the text: pre-middle goes
  // mostly to the upper layer, pre-lower mostly to the middle layer.
  const Eigen::Matrix3d R = complete_circulant(Eigen::RowVector3d(0.356, 0.280, 0.364));
  Eigen::Index j = 0;
  R.row(1).maxCoeff(&j);
  EXPECT_EQ(j, 0);
  R.row(2).maxCoeff(&j);
  EXPECT_EQ(j, 1);
  EXPECT_DOUBLE_EQ(R(0, 2), 0.364);
}

TEST(SoilTransfer, PitchOutsideTheSeriesIsClampedAndFlagged) {
  const auto lo = transfer_matrix(RotorType::down_cut, 0.013), hi = transfer_matrix(RotorType::down_cut, 0.095);
  EXPECT_TRUE(lo.pitch_clamped);
  EXPECT_TRUE(hi.pitch_clamped);
  EXPECT_NEAR(lo.pitch_used_m, 0.0208, 1e-12);
  EXPECT_NEAR(hi.pitch_used_m, 0.0728, 1e-12);
  EXPECT_EQ(lo.R, transfer_matrix(RotorType::down_cut, 0.0208).R);
  EXPECT_TRUE(has_flag(hi.flags, "clamped to 72.8 mm"));
  EXPECT_THROW((void)transfer_matrix(RotorType::down_cut, 0.0), std::invalid_argument);
  EXPECT_THROW((void)transfer_matrix(RotorType::up_cut, std::nan("")), std::invalid_argument);
}

TEST(SoilTransfer, RepeatedPassesApplyRAgainAndAreFlagged) {
  const auto t = transfer_matrix(RotorType::up_cut, 0.032);
  const auto one = layer_composition(t, 1);
  EXPECT_FALSE(one.extrapolated);
  EXPECT_LT((one.moved - t.R).cwiseAbs().maxCoeff(), 1e-15);
  const auto two = layer_composition(t, 2);
  EXPECT_TRUE(two.extrapolated);
  EXPECT_TRUE(has_flag(two.flags, "extrapolation"));
  EXPECT_TRUE(has_flag(two.flags, "empirical default"));  // the matrix's flags come along
  // Hand calculation, R²(0, 0) = Σ_k R(0, k) R(k, 0) = 0.409·0.409 + 0.368·0.353 + 0.223·0.288.
  EXPECT_NEAR(two.moved(0, 0), 0.409 * 0.409 + 0.368 * 0.353 + 0.223 * 0.288, 1e-12);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(two.moved.row(i).sum(), 1.0, 1e-12);        // soil is conserved
    EXPECT_NEAR(two.composition.col(i).sum(), 1.0, 1e-12);  // each layer is made of something
  }
  // Many passes mix completely: every row tends to the same distribution.
  const auto many = layer_composition(t, 60);
  EXPECT_LT((many.moved.row(0) - many.moved.row(2)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(layer_composition(t, 0).moved, Eigen::Matrix3d::Identity());
  EXPECT_THROW((void)layer_composition(t.R, -1), std::invalid_argument);
  // The work is one product a pass: more than 100 passes is refused before it starts (2^31 − 1
  // passes would be two billion products).
  EXPECT_NO_THROW((void)layer_composition(t.R, 100));
  EXPECT_THROW((void)layer_composition(t.R, 101), std::invalid_argument);
}

TEST(SoilTransfer, DoublyStochasticCompositionIsTheMovedMatrix) {
  // For a doubly stochastic R (the down-cut completion) the composition of a layer equals where the
  // layers went (equal masses): composition = moved.
  const auto t = transfer_matrix(RotorType::down_cut, 0.0313);
  const auto c = layer_composition(t, 3);
  EXPECT_LT((c.composition - c.moved).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace tillsim::soil
