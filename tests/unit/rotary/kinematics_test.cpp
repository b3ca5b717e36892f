// The rotary-tiller kinematics against the reference values and invariants of docs/validation.md §8:
// values computed from the book's (2.1)-(2.20), corrected (docs/errata.md R1-R8), independently of tillsim.
#include "tillsim/rotary/kinematics.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace tillsim::rotary {
namespace {

constexpr double pi = std::numbers::pi;
double deg(double rad) { return rad * 180 / pi; }
const Rotor standard{.radius_m = 0.25, .blades_per_plane = 1};

TEST(Rotary, KinematicsOfTheStandardCase) {
  // r = 25 cm, p = 8 cm, v = 0.5 m/s: n = 375 rpm, ω = 39.270 s⁻¹, v_r = 9.8175 m/s, λ = 0.05093.
  const auto s = from_speed_and_pitch(standard, 0.5, 0.08);
  EXPECT_NEAR(s.rpm, 375.0, 1e-9);
  const auto k = kinematics(standard, s);
  EXPECT_NEAR(k.omega_rad_s, 39.270, 5e-4);
  EXPECT_NEAR(k.circumferential_speed_m_s, 9.8175, 5e-5);
  EXPECT_NEAR(k.lambda, 0.05093, 5e-6);
  // Any two of speed, rotor speed and pitch give the third.
  EXPECT_NEAR(from_rpm_and_pitch(standard, 375, 0.08).speed_m_s, 0.5, 1e-12);
  EXPECT_NEAR(from_speed_and_rpm(standard, 0.5, 375).pitch_m, 0.08, 1e-12);
  EXPECT_NEAR(from_speed_and_pitch({0.25, 2}, 0.5, 0.08).rpm, 187.5, 1e-9);  // z = 2 halves the rpm (R6)
}

TEST(Rotary, Theta7RidgeAndBiteAnchors) {
  // θ7, ridge and bite, to half a unit in the last digit of the reference values.
  struct Anchor { double p, theta7_deg, ridge_cm2, ridge_approx_cm2, bite_cm2; };
  for (const Anchor a : {Anchor{0.08, 9.70814, 0.95175, 1.28830, 95.0482}, Anchor{0.14, 17.93241, 5.60393, 7.00000, 162.3961}}) {
    const auto s = from_speed_and_pitch(standard, 0.5, a.p);
    const auto b = bite(standard, s, 0.12);
    ASSERT_TRUE(b);
    EXPECT_NEAR(deg(b->theta7_rad), a.theta7_deg, 5e-6) << a.p;
    EXPECT_NEAR(b->ridge_area_m2 * 1e4, a.ridge_cm2, 5e-6) << a.p;
    EXPECT_NEAR((a.p * 0.12 - b->area_approx_m2) * 1e4, a.ridge_approx_cm2, 5e-6) << a.p;
    EXPECT_NEAR(b->area_m2 * 1e4, a.bite_cm2, 5e-5) << a.p;
  }
  // The printed (2.16) at r = 25 cm, p = 8 cm, h = 12 cm: −303.05 cm² (R1, the form not to use).
  EXPECT_NEAR(bite(standard, from_speed_and_pitch(standard, 0.5, 0.08), 0.12)->area_as_printed_m2 * 1e4, -303.05, 5e-3);
}

TEST(Rotary, AngleAndSpeedAnchors) {
  // Angles, tip speed and acceleration: r = 25 cm, p = 8 cm, v = 0.5 m/s, y = 12 cm.
  const auto s = from_speed_and_pitch(standard, 0.5, 0.08);
  const auto a = angles_at(standard, s, 0.12);
  EXPECT_NEAR(deg(a.alpha), 118.774, 5e-4);
  EXPECT_NEAR(deg(a.alpha_as_printed), -61.226, 5e-4);  // the literal arctan, 180° off (R3)
  EXPECT_NEAR(deg(a.gamma), 31.332, 5e-4);
  EXPECT_NEAR(deg(a.beta), 87.441, 5e-4);
  EXPECT_NEAR(deg(a.delta), 2.559, 5e-4);
  EXPECT_NEAR(tip_speed_m_s(standard, s, 0.12), 9.5670, 5e-5);
  EXPECT_NEAR(tip_accel_m_s2(standard, s, 0.12), 17.211, 5e-4);
}

TEST(Rotary, InvariantsOverTheBooksGrid) {
  // Over the r × p × y grid of the book's §2.3 (z = 1, 2, 3), h = 12 cm.
  for (int z : {1, 2, 3})
    for (double r : {0.20, 0.225, 0.25, 0.275, 0.30})
      for (double p : {0.05, 0.08, 0.11, 0.14, 0.17, 0.20}) {
        const Rotor rot{r, z};
        const auto s = from_speed_and_pitch(rot, 0.5, p);
        const auto b = bite(rot, s, 0.12);
        if (!b || 0.12 > r - z * p / (2 * pi)) {  // only several blades at a coarse pitch leave the bite's domain
          EXPECT_GT(z, 1) << r << " " << p;
          continue;
        }
        EXPECT_LT(theta7_approx_rad(rot, s), b->theta7_rad);  // (2.19) underestimates
        EXPECT_GT(b->area_m2, 0.0);
        EXPECT_LT(b->area_m2, p * 0.12);
        if (z == 1) {
          // The printed (2.15) at −θ7 is the corrected one at +θ7 (R1).
          const double t = -b->theta7_rad, a = z * p / (2 * pi);
          const double printed_at_minus = r * (p + r * t) - r * std::sin(t) * (p / pi - r * std::cos(t));
          EXPECT_NEAR(printed_at_minus, b->ridge_area_m2, 1e-9 * b->ridge_area_m2 + 1e-15) << a;
          EXPECT_GT(p * 0.12 - b->area_approx_m2, b->ridge_area_m2);  // the triangle overestimates the ridge
        }
        for (double y = 0.03; y <= 0.12 + 1e-9; y += 0.03) {
          const auto an = angles_at(rot, s, y);
          EXPECT_NEAR(an.beta + an.delta, pi / 2, 1e-12) << r << " " << p << " " << y;
        }
        // Scaling r, p and h by k: angles and θ7 stay, areas scale by k².
        const double k = 1.7;
        const Rotor big{r * k, z};
        const auto sb = from_speed_and_pitch(big, 0.5, p * k);
        const auto bb = bite(big, sb, 0.12 * k);
        EXPECT_NEAR(bb->theta7_rad, b->theta7_rad, 1e-12);
        EXPECT_NEAR(bb->ridge_area_m2, k * k * b->ridge_area_m2, 1e-9 * bb->ridge_area_m2);
        EXPECT_NEAR(bb->area_m2, k * k * b->area_m2, 1e-9 * bb->area_m2);
        EXPECT_NEAR(angles_at(big, sb, 0.06 * k).delta, angles_at(rot, s, 0.06).delta, 1e-12);
      }
}

TEST(Rotary, SpeedAndAccelerationAgreeWithTheTrochoidDifferentiated) {
  // Central differences of (2.3) in time, at the rotor angle where the tip is at height y on the
  // branch sin ωt ≥ 0, against (2.11) and (2.12).
  const auto s = from_speed_and_pitch(standard, 0.5, 0.08);
  const auto k = kinematics(standard, s);
  for (double y : {0.03, 0.06, 0.12, 0.18}) {
    // A step of 1e-3 rad of rotor turn: small against the curvature, large against rounding.
    const double theta = std::acos(1 - y / 0.25), t = theta / k.omega_rad_s, dt = 1e-3 / k.omega_rad_s;
    auto pos = [&](double time) { return trochoid(standard, s, k.omega_rad_s * time); };
    auto speed = [&](double time) { return ((pos(time + dt) - pos(time - dt)) / (2 * dt)).norm(); };
    EXPECT_NEAR(speed(t), tip_speed_m_s(standard, s, y), 1e-6 * speed(t)) << y;
    const double accel = (speed(t + dt) - speed(t - dt)) / (2 * dt);
    EXPECT_NEAR(accel, tip_accel_m_s2(standard, s, y), 1e-6 * std::abs(accel)) << y;
  }
}

TEST(Rotary, EachFeasibilityCheckFailsOnACaseBuiltToFailIt) {
  auto codes = [](const Rotor& r, const Setting& s, double h, const Limits& l = {}) {
    std::vector<std::string> out;
    for (const auto& reason : check(r, s, h, l)) out.push_back(reason.code);
    return out;
  };
  const auto ok = from_speed_and_pitch(standard, 0.5, 0.08);
  EXPECT_TRUE(codes(standard, ok, 0.12).empty());
  // λ ≥ 1: pitch 2πr (z = 1) makes a = r; no loop, no intersection either.
  auto c = codes(standard, from_speed_and_pitch(standard, 0.5, 2 * pi * 0.25 * 1.01), 0.05);
  EXPECT_NE(std::find(c.begin(), c.end(), "lambda_not_below_1"), c.end());
  EXPECT_NE(std::find(c.begin(), c.end(), "no_intersection"), c.end());
  // Depth above the rolling line r − a.
  c = codes(standard, ok, 0.245);
  EXPECT_NE(std::find(c.begin(), c.end(), "depth_above_rolling_line"), c.end());
  // A large ridge share, a small relief angle, a pitch out of the window: limits built to fail.
  EXPECT_EQ(codes(standard, ok, 0.12, {.max_untilled_share = 0.005}), std::vector<std::string>{"untilled_share"});
  EXPECT_EQ(codes(standard, ok, 0.12, {.relief_angle_rad = 0.01}), std::vector<std::string>{"blade_back"});
  EXPECT_EQ(codes(standard, ok, 0.12, {.min_pitch_m = 0.1, .max_pitch_m = 0.2}), std::vector<std::string>{"pitch_window"});
}

}  // namespace
}  // namespace tillsim::rotary
