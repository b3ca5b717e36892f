#pragma once
/// Vertical soil movement by the KCl/EC tracer method of seed 002 (Moriizumi 1990, Ch. 4,
/// §4.1.3.2): the EC mixing law (19), the forward model M = E·R (23), the linear
/// estimator over three plots (20)–(23), the inequality estimator for one plot (24)–(36), the
/// proportional EC-sum correction, and the consistency figures. docs/soil-movement.md.
///
/// Layers are 0 = upper, 1 = middle, 2 = lower (the thesis' 5 cm layers). R(i, j) is the share of
/// pre-tillage layer i that ends in post-tillage layer j (移動・残存割合), as a fraction (the CLI
/// prints per cent). EC values are in µS/cm, the thesis' unit (a conductivity, not an SI base unit;
/// names carry _uS_cm).

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace tillsim::soil {

inline constexpr std::array<std::string_view, 3> kLayerNames{"upper", "middle", "lower"};

/// Eq. (19), generalised to n components: the EC of a mixture is the mass-weighted mean of the
/// components' EC. Masses in any one unit; throws std::invalid_argument if the sizes differ, a
/// mass is negative or they sum to 0.
[[nodiscard]] double ec_mix(std::span<const double> ec_uS_cm, std::span<const double> mass);

/// Forward model (23): M = E·R. Row p of E holds plot p's pre-tillage EC by layer; row p of the
/// result its post-tillage EC by layer. For one plot (a row vector) this is M_j = Σ_i E_i R_ij, the
/// mixing law (19) with post-layer j made of R_ij of every pre-layer i (equal layer masses).
[[nodiscard]] Eigen::Matrix3d forward(const Eigen::Matrix3d& E_uS_cm, const Eigen::Matrix3d& R);
[[nodiscard]] Eigen::RowVector3d forward(const Eigen::RowVector3d& E_uS_cm, const Eigen::Matrix3d& R);

/// The thesis' proportional correction (比例配分方式, §4.1.3.2): the post-tillage EC of a plot
/// rescaled so that its sum equals the pre-tillage sum.
[[nodiscard]] Eigen::RowVector3d correct_ec_sum(const Eigen::RowVector3d& post_uS_cm, const Eigen::RowVector3d& pre_uS_cm);

/// Deviation of the EC sums, (ΣM − ΣE)/ΣE × 100 (Tables 4-2-5, 4-2-9), in per cent.
[[nodiscard]] double ec_sum_deviation_pct(const Eigen::RowVector3d& post_uS_cm, const Eigen::RowVector3d& pre_uS_cm);

/// The linear method (20)–(23): R = E⁻¹·M, one column per post-tillage layer. Row p of E and M is
/// the plot with KCl in layer p (X, Y, Z). Throws std::invalid_argument when E is singular
/// (reciprocal condition number below 1e-12).
[[nodiscard]] Eigen::Matrix3d estimate_linear(const Eigen::Matrix3d& E_uS_cm, const Eigen::Matrix3d& M_uS_cm);

/// The inequality method (24)–(32) for the plot with KCl in layer k: the row R(k, ·) bounded by
/// the two extreme cases (33)–(35), in which post-layer j is KCl soil mixed with one of the two
/// other pre-layers only. Bounds as fractions.
struct RowBounds {
  int kcl_layer = 0;
  std::array<double, 3> lower{}, upper{}, midpoint{};
  /// upper − lower per post-layer j, in per cent: eq. (36) (printed for j = 1).
  std::array<double, 3> width_pct{};
  /// The two non-KCl layers' EC are in the reverse of the order Table 4-1-5 assumes
  /// (E13 > E12, E23 > E21, E32 > E31), so its inequalities are flipped (§4.1.3.2).
  bool flipped = false;
  /// Table 4-1-5's conditions that fail (a > 0, b > 0, E_km > M_kj > the larger non-KCl EC, and
  /// the two non-KCl ECs unequal), one sentence each. The bounds are still computed.
  std::vector<std::string> conditions_failed;
};
/// Throws std::invalid_argument when a or b is 0 (the KCl layer's EC equals another layer's): the
/// bounds divide by them.
[[nodiscard]] RowBounds estimate_bounds(const Eigen::RowVector3d& pre_uS_cm, const Eigen::RowVector3d& post_uS_cm, int kcl_layer);

/// Eq. (36): the width of the estimate of R11 in per cent, for KCl in the upper layer
/// (Table 4-1-6): {(M11 − E12)/b − (M11 − E13)/a} × 100, a = E1m − E13, b = E1m − E12.
[[nodiscard]] double bounds_width_pct(double M11_uS_cm, double E1m_uS_cm, double E12_uS_cm, double E13_uS_cm);

/// Row sums and column sums of R, per cent: after the EC-sum correction the rows sum to 100; the
/// columns sum to 100 only if R is also column-stochastic (equal post-layer masses, erratum M2).
struct Sums {
  std::array<double, 3> rows_pct{}, columns_pct{};
};
[[nodiscard]] Sums sums(const Eigen::Matrix3d& R);

// ---- Measurements: one file of plots, grouped in cases -----------------------------------------

/// One plot: KCl soil in one layer, the EC of every layer before and after tillage.
struct Plot {
  std::string name;
  int kcl_layer = 0;
  Eigen::RowVector3d pre_uS_cm = Eigen::RowVector3d::Zero(), post_uS_cm = Eigen::RowVector3d::Zero();
  int line = 0;  ///< of its pre-tillage row, for messages
};

/// Plots under the same conditions (a sampling point b₂, a pitch): the linear method needs one plot
/// with KCl in each layer; the inequality method works on each plot alone.
struct Case {
  std::string name;
  std::vector<Plot> plots;
};

/// The EC values a movement file may give, µS/cm: from below ultra-pure water (0.055) to far above
/// any soil; the floor keeps the bounds' divisions (by differences of two ECs) finite.
inline constexpr double kMinEc_uS_cm = 0.001, kMaxEc_uS_cm = 1e6;
/// How far, relatively, a plot's KCl layer's pre-tillage EC must stand from each other layer's
/// (the thesis' stand 10 times apart): the bounds divide by the difference.
inline constexpr double kMinKclContrast = 0.001;

/// The most rows a movement file may have (10000 plots): the JSON output holds about 1.7 kB a plot.
inline constexpr std::size_t kMaxMovementRows = 20000;

/// The CSV header of a movement file (docs/soil-movement.md): one row per plot and stage.
inline constexpr std::string_view kMovementCsvHeader = "case,plot,kcl_layer,stage,upper_uS_cm,middle_uS_cm,lower_uS_cm";

/// Parses a movement CSV (core::read_csv). Every problem (header, field count, unknown layer or
/// stage, an EC outside kMinEc_uS_cm…kMaxEc_uS_cm, a pre-tillage KCl-layer EC within
/// kMinKclContrast of another layer's, a plot without its pre or post row or with two of one, two plots of a case with KCl in
/// the same layer, more than kMaxMovementRows rows) is reported at once as core::InputError,
/// FILE:LINE:COL.
/// Cases keep their order of first appearance, plots theirs within a case.
[[nodiscard]] std::vector<Case> parse_movement_csv(std::string_view text, const std::string& file_name);

/// What the thesis computes from one case. The results point into the Case they came from, which
/// must outlive them.
struct PlotResult {
  const Plot* plot = nullptr;
  double ec_sum_deviation_pct = 0.0;  ///< before the correction (Tables 4-2-5, 4-2-9)
  Eigen::RowVector3d post_used_uS_cm = Eigen::RowVector3d::Zero();  ///< corrected, or as measured
  RowBounds bounds;
};
struct CaseResult {
  const Case* source = nullptr;
  bool ec_sum_corrected = true;
  std::vector<PlotResult> plots;
  /// The linear method (23), when the case has a plot with KCl in each layer.
  std::optional<Eigen::Matrix3d> R_linear;
  /// Inequality midpoints, row k from the plot with KCl in layer k (empty rows: no such plot).
  std::array<std::optional<std::array<double, 3>>, 3> R_midpoint;
};

/// Analyses one case: the EC-sum deviation of each plot, then (with `correct`, the thesis' way)
/// the proportional correction, the bounds of every plot and, with all three layers, the linear R.
[[nodiscard]] CaseResult analyse(const Case& c, bool correct = true);

/// The element-wise mean of several cases' R (the thesis' "mean" rows of Tables 4-2-7 and 4-2-8
/// average the points b₂–b₄). A row is present when it is present in every case.
struct MeanResult {
  std::optional<Eigen::Matrix3d> R_linear;
  std::array<std::optional<std::array<double, 3>>, 3> R_midpoint;
};
[[nodiscard]] MeanResult mean(std::span<const CaseResult> results);

}  // namespace tillsim::soil
