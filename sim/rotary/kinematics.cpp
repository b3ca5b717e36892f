#include "tillsim/rotary/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace tillsim::rotary {

namespace {
constexpr double kPi = std::numbers::pi;
double deg(double rad) { return rad * 180.0 / kPi; }
double z_of(const Rotor& r) { return static_cast<double>(r.blades_per_plane); }
double rolling_m(const Rotor& r, const Setting& s) { return z_of(r) * s.pitch_m / (2 * kPi); }
}  // namespace

// p = 60 v / (z n): the book's v = pn/60 (z = 1) with the blades of one plane sharing the advance.
Setting from_speed_and_rpm(const Rotor& r, double v, double n) { return {v, n, 60.0 * v / (z_of(r) * n)}; }
Setting from_speed_and_pitch(const Rotor& r, double v, double p) { return {v, 60.0 * v / (z_of(r) * p), p}; }
Setting from_rpm_and_pitch(const Rotor& r, double n, double p) { return {p * z_of(r) * n / 60.0, n, p}; }

Kinematics kinematics(const Rotor& r, const Setting& s) {
  Kinematics k;
  k.a_m = rolling_m(r, s);
  k.omega_rad_s = kPi * s.rpm / 30.0;
  k.circumferential_speed_m_s = r.radius_m * k.omega_rad_s;
  k.lambda = s.speed_m_s / k.circumferential_speed_m_s;
  return k;
}

Eigen::Vector2d trochoid(const Rotor& r, const Setting& s, double theta) {
  const double a = rolling_m(r, s), R = r.radius_m;
  return {a * theta - R * std::sin(theta), R * (1 - std::cos(theta))};
}

Angles angles_at(const Rotor& r, const Setting& s, double y) {
  // (2.8), (2.13) with p = 2πa/z·z: the book's 2π/p becomes 1/a for z blades per plane.
  const double R = r.radius_m, a = rolling_m(r, s), root = std::sqrt(std::max(0.0, y * (2 * R - y)));
  Angles out;
  out.alpha = std::atan2(root, a - (R - y));
  out.alpha_as_printed = std::atan(root / (a - (R - y)));
  out.gamma = std::asin(std::clamp(1 - y / R, -1.0, 1.0));
  out.beta = out.alpha - out.gamma;
  out.delta = std::atan2(a * root, R * (R - a) + a * y);
  return out;
}

double tip_speed_m_s(const Rotor& r, const Setting& s, double y) {
  const double a = rolling_m(r, s), R = r.radius_m;
  return s.speed_m_s * std::sqrt(std::pow(1 - R / a, 2) + 2 * y / a);  // (2.11): 2πr/p = r/a, 4πy/p = 2y/a
}

double tip_accel_m_s2(const Rotor& r, const Setting& s, double y) {
  const double a = rolling_m(r, s), R = r.radius_m;
  const double root = std::sqrt(std::max(0.0, y * (2 * R - y)));
  return std::pow(s.speed_m_s / a, 2) * root / std::sqrt(std::pow(1 - R / a, 2) + 2 * y / a);  // (2.12) in SI
}

std::optional<double> theta7_rad(const Rotor& r, const Setting& s) {
  const double R = r.radius_m, a = rolling_m(r, s), half = s.pitch_m / 2;
  auto f = [&](double t) { return R * std::sin(t) - a * t - half; };
  if (a >= R) return std::nullopt;
  const double peak = std::acos(a / R);  // f is concave with its maximum here
  if (!(f(peak) > 0)) return std::nullopt;
  double lo = 0.0, hi = peak;  // f(0) = −p/2 < 0 < f(peak)
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0 ? hi : lo) = mid;
  }
  double t = 0.5 * (lo + hi);
  for (int i = 0; i < 3; ++i) {  // polish: f' = r cos θ − a > 0 on [0, peak)
    const double d = R * std::cos(t) - a;
    if (d <= 0) break;
    t -= f(t) / d;
  }
  return t;
}

double theta7_approx_rad(const Rotor& r, const Setting& s) {
  return (s.pitch_m / 2) / (r.radius_m - rolling_m(r, s));
}

std::optional<Bite> bite(const Rotor& r, const Setting& s, double h) {
  const auto t7 = theta7_rad(r, s);
  if (!t7) return std::nullopt;
  const double R = r.radius_m, a = rolling_m(r, s), p = s.pitch_m, t = *t7;
  Bite b;
  b.theta7_rad = t;
  b.ridge_height_m = R * (1 - std::cos(t));
  b.ridge_area_m2 = R * (p - R * t + std::sin(t) * (2 * a - R * std::cos(t)));
  b.area_m2 = p * h - b.ridge_area_m2;
  b.area_approx_m2 = p * (h - 0.5 * R * (1 - std::sqrt(1 - std::pow(p / (2 * R), 2))));
  b.ridge_as_printed_m2 = R * (p + R * t) - R * std::sin(t) * (p / kPi - R * std::cos(t));
  b.area_as_printed_m2 = p * h - b.ridge_as_printed_m2;
  b.untilled_share = b.ridge_area_m2 / (p * h);
  return b;
}

std::vector<Reason> check(const Rotor& r, const Setting& s, double h, const Limits& lim) {
  std::vector<Reason> out;
  const auto k = kinematics(r, s);
  if (!(k.lambda < 1))
    out.push_back({"lambda_not_below_1", fmt::format("λ = v/v_r = {:.4g} must be below 1: the tip no longer cuts backwards "
                                                     "at the bottom", k.lambda)});
  const auto b = bite(r, s, h);
  if (!b) out.push_back({"no_intersection", "successive trochoids do not intersect: no bite is formed"});
  if (h > r.radius_m - k.a_m)
    out.push_back({"depth_above_rolling_line", fmt::format("depth {:g} m must be ≤ r − a = {:.4g} m (the bite formula needs it)",
                                                           h, r.radius_m - k.a_m)});
  if (b && b->untilled_share > lim.max_untilled_share)
    out.push_back({"untilled_share", fmt::format("the uncut ridge is {:.3g} % of p·h, above the limit {:.3g} %",
                                                 100 * b->untilled_share, 100 * lim.max_untilled_share)});
  if (const double d = angles_at(r, s, h).delta; !(d < lim.relief_angle_rad))
    out.push_back({"blade_back", fmt::format("θδ(h) = {:.3g}° is not below the blade relief angle {:.3g}°: the blade's back "
                                             "would press on uncut soil (a design rule, not from seed 001)",
                                             deg(d), deg(lim.relief_angle_rad))});
  if (s.pitch_m < lim.min_pitch_m || s.pitch_m > lim.max_pitch_m)
    out.push_back({"pitch_window", fmt::format("pitch {:g} m is outside the window {:g}…{:g} m", s.pitch_m, lim.min_pitch_m,
                                               lim.max_pitch_m)});
  return out;
}

}  // namespace tillsim::rotary
