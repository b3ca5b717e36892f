#pragma once
/// Calibration: least-squares fits (Eigen) of the paper's measurements (Appendices 1-4), as the
/// paper's own straight lines and as the kinematic time model, per turn type and jointly.

#include <string>
#include <string_view>
#include <vector>

#include "tillsim/turn/turn_type.hpp"
#include "tillsim/vehicle/vehicle.hpp"

namespace tillsim::timing {

/// One measured point: a series (omega, v, figure8, u, reverse_run, corner, arc_speed), x in m and
/// the measured y (s, or m/s for arc_speed).
struct Measurement {
  std::string series;
  double x_m = 0.0;
  double y = 0.0;
  int line = 0;  ///< its line in the input file (0 when built in code), for messages
};

/// The transcription shipped with tillsim (scenarios/paper/appendix_measurements.csv, built in).
[[nodiscard]] std::string_view builtin_appendix_csv();
/// The most rows a measurement file may have (every fit is linear in them; the paper has 61).
inline constexpr std::size_t kMaxMeasurements = 10000;
/// Parses `series,x_m,y` rows (core::read_csv, at most kMaxMeasurements); throws core::InputError
/// with every problem at once. `header_line`, when given, receives the header's line (where a
/// problem of the data as a whole is reported).
[[nodiscard]] std::vector<Measurement> parse_measurements(std::string_view text, const std::string& file_name,
                                                          int* header_line = nullptr);

/// The fitted speeds a kinematic fit may give, m/s (the range of a tractor's speeds elsewhere): a
/// time that does not grow with the path length gives a speed of 10¹⁵ m/s or below 0.
inline constexpr double kMinFittedSpeed_m_s = 0.01, kMaxFittedSpeed_m_s = 50;

/// An ordinary least-squares fit with standard errors.
struct Fit {
  std::vector<std::string> names;  ///< one per parameter
  std::vector<double> value;
  std::vector<double> se;          ///< standard errors, from s² (XᵀX)⁻¹
  std::vector<double> residuals;   ///< measured − fitted, in input order
  double r2 = 0.0;
  double rms = 0.0;                ///< root-mean-square residual
  int n = 0;
};

/// y = slope·x + intercept over one series (names "slope", "intercept"), docs/validation.md §4.
[[nodiscard]] Fit fit_line(const std::vector<Measurement>& points);

/// The series names of the four measured turn types, in the order of turn::kTurnTypes.
[[nodiscard]] std::vector<std::string> turn_series();

/// The kinematic model per turn type: t = t0 + L(x)/v, with L the type's path length at radius r
/// (names "fixed_s", "s_per_m"; 1/v = s_per_m).
[[nodiscard]] Fit fit_turn_kinematic(turn::TurnType type, const std::vector<Measurement>& points, double radius_m);

/// The kinematic model over every measured turn at once: t = lift_lower + forward straight /
/// travel speed + forward arc / turn speed + reverse / reverse speed + cusps · cusp time.
/// Parameters: "lift_lower_s", "s_per_m_travel", "s_per_m_turn", "s_per_m_reverse", "cusp_s".
[[nodiscard]] Fit fit_joint_kinematic(const std::vector<Measurement>& turns, double radius_m);

/// The tractor whose kinematic parameters are a joint fit (speeds = 1/fitted s per m; the reverse
/// turning speed, which no measured turn uses, is set to the reverse speed).
[[nodiscard]] vehicle::TractorDef tractor_from(const Fit& joint, vehicle::TractorDef base);

/// The turn type a series names (omega, v, figure8, u).
[[nodiscard]] turn::TurnType turn_of_series(std::string_view series);

}  // namespace tillsim::timing
