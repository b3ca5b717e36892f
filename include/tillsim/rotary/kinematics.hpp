#pragma once
/// The rotary tiller of seed 001 (Nagahiro, ch. 2, eqs. (2.1)-(2.20)): blade-tip kinematics, the
/// trochoid, the angles between path, blade and soil, the uncut ridge and the bite, with the
/// corrections of docs/errata.md R1-R8 next to the formulas as printed. SI units throughout (the book mixes
/// m/s with cm, erratum R5). Pure functions.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace tillsim::rotary {

/// The rotor and how it is driven. z blades cut in one plane (the book assumes z = 1, R6).
struct Rotor {
  double radius_m = 0.25;  ///< r, blade-tip radius
  int blades_per_plane = 1;  ///< z
};

/// Speeds of one setting: any two of forward speed, rotor speed and pitch give the third.
struct Setting {
  double speed_m_s = 0.5;  ///< v, forward (tilling) speed
  double rpm = 375.0;      ///< n, rotor speed
  double pitch_m = 0.08;   ///< p = 60 v / (z n): advance between successive bites in one plane
};
[[nodiscard]] Setting from_speed_and_rpm(const Rotor& r, double speed_m_s, double rpm);
[[nodiscard]] Setting from_speed_and_pitch(const Rotor& r, double speed_m_s, double pitch_m);
[[nodiscard]] Setting from_rpm_and_pitch(const Rotor& r, double rpm, double pitch_m);

/// Derived rates (the book's ch. 2 relations, generalised to z blades, docs/errata.md R6).
struct Kinematics {
  double a_m = 0.0;            ///< radius of the rolling circle a = v/ω = z p / 2π, (2.2)
  double omega_rad_s = 0.0;    ///< ω = π n / 30, (2.6)
  double circumferential_speed_m_s = 0.0;  ///< v_r = r ω
  double lambda = 0.0;         ///< λ = v / v_r = a / r
};
[[nodiscard]] Kinematics kinematics(const Rotor& r, const Setting& s);

/// The tip at rotor angle θ (θ = 0 lowest), (2.1): x = aθ − r sin θ forward, y = r(1 − cos θ)
/// above the furrow bottom, m.
[[nodiscard]] Eigen::Vector2d trochoid(const Rotor& r, const Setting& s, double theta_rad);

/// Angles at height y above the furrow bottom, on the branch sin ωt ≥ 0 of (2.5), rad.
struct Angles {
  double alpha = 0.0;  ///< θα, trajectory tangent against the x axis, (2.8) with atan2 (0…π), R3
  double alpha_as_printed = 0.0;  ///< the literal principal-value arctan of (2.8)
  double gamma = 0.0;  ///< θγ = asin(1 − y/r), (2.9)
  double beta = 0.0;   ///< θβ = θα − θγ, (2.10)
  double delta = 0.0;  ///< θδ between v_r and v_t, (2.13)
};
[[nodiscard]] Angles angles_at(const Rotor& r, const Setting& s, double y_m);

/// Absolute tip speed v_t (2.11), m/s, and its rate of change a_t (2.12) in SI, m/s², at height y.
[[nodiscard]] double tip_speed_m_s(const Rotor& r, const Setting& s, double y_m);
[[nodiscard]] double tip_accel_m_s2(const Rotor& r, const Setting& s, double y_m);

/// θ7, where two successive trochoids intersect: the root of r sin θ − aθ − p/2 = 0 (2.17) on
/// [0, acos(a/r)] (bisection, then Newton); empty when they do not intersect.
[[nodiscard]] std::optional<double> theta7_rad(const Rotor& r, const Setting& s);
/// (2.19): θ7 ≈ (p/2) / (r − a), always below the exact root; an approximation of it only where
/// the trochoids intersect (a < r; at a = r it divides by 0).
[[nodiscard]] double theta7_approx_rad(const Rotor& r, const Setting& s);

/// The side-view areas of one bite at depth h, m².
struct Bite {
  double theta7_rad = 0.0;
  double ridge_height_m = 0.0;   ///< y7 = r(1 − cos θ7)
  double ridge_area_m2 = 0.0;    ///< R, (2.15) corrected: r{p − rθ7 + sin θ7 (2a − r cos θ7)}
  double area_m2 = 0.0;          ///< A = p h − R, (2.16) corrected
  double area_approx_m2 = 0.0;   ///< (2.20): p[h − ½ r (1 − √(1 − (p/2r)²))]
  double area_as_printed_m2 = 0.0;  ///< (2.16) as printed, with the positive θ7: negative (R1)
  double ridge_as_printed_m2 = 0.0; ///< (2.15) as printed
  double untilled_share = 0.0;   ///< R / (p h)
};
/// Empty when the trochoids do not intersect.
[[nodiscard]] std::optional<Bite> bite(const Rotor& r, const Setting& s, double depth_m);

/// Limits of the feasibility checks (docs/validation.md §8). The blade-back condition and the limits
/// are design choices, not the book's (it gives no numbers for them).
struct Limits {
  double max_untilled_share = 0.10;
  double relief_angle_rad = 0.17453292519943295;  ///< ε = 10°: the blade's back must clear θδ(h)
  double min_pitch_m = 0.02, max_pitch_m = 0.20;   ///< a soil-dependent window (a parameter)
};

/// One failed check: a stable code and what failed, with the numbers.
struct Reason {
  std::string code;  ///< lambda_not_below_1, no_intersection, depth_above_rolling_line, untilled_share, blade_back, pitch_window
  std::string message;
};
/// Every check that fails for this setting at depth h (empty: feasible).
[[nodiscard]] std::vector<Reason> check(const Rotor& r, const Setting& s, double depth_m, const Limits& limits = {});

}  // namespace tillsim::rotary
