#pragma once
/// The layer-to-layer transfer matrix of one rotary pass by rotor type and pitch: empirical defaults
/// from seed 002 (Moriizumi 1990, Ch. 4, Tables 4-2-7 and 4-3-3/4-3-4), and the layer composition after one
/// or more passes. The thesis has no physics that maps a rotor to soil movement, only four single-pass
/// experiments on one field; everything here is flagged as an empirical default. docs/soil-movement.md.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "tillsim/soil/rotor_type.hpp"

namespace tillsim::soil {


struct TransferMatrix {
  /// R(i, j): share of pre-tillage layer i (0 upper, 1 middle, 2 lower; 5 cm each) ending in
  /// post-tillage layer j. Rows sum to 1.
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  RotorType rotor = RotorType::down_cut;
  double pitch_m = 0.0;       ///< as asked
  double pitch_used_m = 0.0;  ///< inside the data's pitch range
  bool pitch_clamped = false;  ///< the asked pitch lies outside the data: the nearest end is used
  /// Rows that are not data but a completion (down-cut rows 2 and 3: see complete_circulant).
  std::array<bool, 3> row_completed{};
  bool empirical_default = true;  ///< always: single-pass plot data of one field and soil
  std::string source;             ///< the tables the rows come from
  /// Every flag as a sentence, for reports.
  std::vector<std::string> flags;
};

/// The transfer matrix of one pass (see docs/soil-movement.md §6):
/// - up-cut with rake: the mean matrix of Table 4-2-7 (pitch 32 mm; any pitch outside the printed
///   31.5–32.5 mm is clamped and flagged);
/// - down-cut: the upper row from Tables 4-3-3 and 4-3-4 (EC-sum correction, inequality midpoints:
///   the row of each pitch 20.8, 31.3, 41.6, 52.1, 72.8 mm), linear in pitch between them, clamped and
///   flagged outside 20.8–72.8 mm; rows 2 and 3 completed by complete_circulant and flagged.
/// Throws std::invalid_argument for a pitch that is not a finite number > 0.
[[nodiscard]] TransferMatrix transfer_matrix(RotorType rotor, double pitch_m);

/// The down-cut upper rows by pitch as the library derives them from the shipped Tables 4-3-3 and
/// 4-3-4 (scenarios/soil/movement_pitch_series.csv, built in): pitch in m and the row in shares.
struct PitchRow {
  double pitch_m = 0.0;
  Eigen::RowVector3d row = Eigen::RowVector3d::Zero();
};
[[nodiscard]] const std::vector<PitchRow>& down_cut_pitch_rows();

/// A doubly stochastic completion of a measured upper row r = (r11, r12, r13): the circulant
/// [[r11, r12, r13], [r13, r11, r12], [r12, r13, r11]]. Every layer keeps the share r11, and the
/// columns sum to 1 (equal layer masses). With Fig. 4-2-3's down-cut row (35.6, 28.0, 36.4) it gives
/// the pattern §4.2.3 describes in words: pre-middle mostly to the upper layer, pre-lower mostly to
/// the middle. It is a modelling choice, not thesis data (erratum M5).
[[nodiscard]] Eigen::Matrix3d complete_circulant(const Eigen::RowVector3d& upper_row);

/// The soil layers after `passes` passes over the same strip (headland overlaps, double tilling).
struct LayerComposition {
  int passes = 1;
  /// R^passes: share of original layer i found in layer j after the passes (rows sum to 1).
  Eigen::Matrix3d moved = Eigen::Matrix3d::Identity();
  /// Column j: what layer j is made of, the shares of original layers i (columns sum to 1;
  /// `moved` with its columns normalised, i.e. equal layer masses).
  Eigen::Matrix3d composition = Eigen::Matrix3d::Identity();
  /// passes > 1: the thesis measured single passes only, so repeating R is an extrapolation.
  bool extrapolated = false;
  std::vector<std::string> flags;  ///< the matrix's flags, then the extrapolation flag
};
/// Throws std::invalid_argument for passes < 0 (0 passes: the identity, untilled) or above
/// kMaxPasses (the work is one 3×3 product a pass).
inline constexpr int kMaxPasses = 100;
[[nodiscard]] LayerComposition layer_composition(const Eigen::Matrix3d& R, int passes);
[[nodiscard]] LayerComposition layer_composition(const TransferMatrix& t, int passes);

}  // namespace tillsim::soil
