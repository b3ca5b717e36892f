#include "tillsim/vehicle/rotary_tiller.hpp"

#include <algorithm>
#include <numbers>
#include <string>

#include <fmt/format.h>

namespace tillsim::vehicle {
namespace {

constexpr double kPi = std::numbers::pi;

rotary::Limits limits_of(const ImplementDef& i) {
  rotary::Limits l;
  l.max_untilled_share = i.max_untilled_share;
  l.relief_angle_rad = i.relief_angle_deg * kPi / 180.0;
  l.min_pitch_m = i.min_pitch_m;
  l.max_pitch_m = i.max_pitch_m;
  return l;
}

rotary::Rotor rotor_of(const ImplementDef& i) { return {i.radius_m, i.blades_per_plane}; }

/// The key a failed check is reported at: the setting it is most directly about.
std::string key_of(const std::string& code) {
  if (code == "depth_above_rolling_line") return "implement.depth_m";
  if (code == "blade_back") return "implement.relief_angle_deg";
  if (code == "lambda_not_below_1") return "implement.rotor_rpm";
  return "implement.pitch_m";  // no_intersection, untilled_share, pitch_window
}

std::string codes(const std::vector<rotary::Reason>& rs) {
  std::string s;
  for (const auto& r : rs) s += (s.empty() ? "" : ", ") + r.code;
  return s;
}

std::vector<GearTrial> try_gears(const ImplementDef& i) {
  std::vector<double> speeds = i.gears_m_s;
  std::sort(speeds.begin(), speeds.end());
  std::vector<GearTrial> out;
  const auto rotor = rotor_of(i);
  for (double v : speeds) {
    const auto s = rotary::from_speed_and_rpm(rotor, v, i.rotor_rpm);
    out.push_back({v, s.pitch_m, rotary::check(rotor, s, i.depth_m, limits_of(i))});
  }
  return out;
}

/// The fastest gear that passes every check.
std::optional<std::size_t> fastest_passing(const std::vector<GearTrial>& gears) {
  for (std::size_t k = gears.size(); k-- > 0;)
    if (gears[k].failed.empty()) return k;
  return std::nullopt;
}

}  // namespace

const std::vector<std::string_view>& rotary_only_keys() {
  static const std::vector<std::string_view> keys{
      "implement.radius_m",  "implement.blades_per_plane", "implement.rotor_rpm",          "implement.pto_rpm",
      "implement.reduction_ratio", "implement.depth_m",    "implement.pitch_m",            "implement.gears_m_s",
      "implement.max_untilled_share", "implement.relief_angle_deg", "implement.min_pitch_m", "implement.max_pitch_m"};
  return keys;
}

double RotaryTiller::loosened_m3_per_m(double width_m) const {
  return bite ? width_m * depth_m * (1.0 - bite->untilled_share) : 0.0;
}

std::vector<core::KeyProblem> resolve_rotary(ImplementDef& i, const GivenKey& given) {
  std::vector<core::KeyProblem> out;
  if (!is_rotary(i)) {
    for (std::string_view k : rotary_only_keys())
      if (given(k)) out.push_back({std::string(k), "is a rotary tiller's key (implement.kind: rotary_tiller)"});
    return out;
  }
  // The rotor speed: rotor_rpm, or the PTO pair.
  const bool rpm_given = given("implement.rotor_rpm");
  const bool pto = given("implement.pto_rpm"), ratio = given("implement.reduction_ratio");
  if (rpm_given && (pto || ratio))
    out.push_back({pto ? "implement.pto_rpm" : "implement.reduction_ratio",
                   "the rotor speed is given twice: use implement.rotor_rpm or implement.pto_rpm with implement.reduction_ratio"});
  else if (pto != ratio)
    out.push_back({pto ? "implement.pto_rpm" : "implement.reduction_ratio",
                   fmt::format("needs {} too (the rotor turns at pto_rpm / reduction_ratio)",
                               pto ? "implement.reduction_ratio" : "implement.pto_rpm")});
  else if (pto)
    i.rotor_rpm = i.pto_rpm / i.reduction_ratio;
  const bool has_rotor = rpm_given || (pto && ratio);
  const bool speed_given = given("implement.speed_m_s");
  const bool gears = given("implement.gears_m_s") && !i.gears_m_s.empty();
  const bool has_pitch = given("implement.pitch_m");
  if (speed_given && gears)
    out.push_back({"implement.gears_m_s", "give the forward speed once: implement.speed_m_s or implement.gears_m_s"});
  if (gears && has_pitch)
    out.push_back({"implement.pitch_m",
                   "is chosen with the gear (the fastest of implement.gears_m_s whose pitch passes the checks); give "
                   "the rotor speed instead"});
  else if (has_rotor && (speed_given || gears) && has_pitch)
    out.push_back({"implement.pitch_m",
                   "over-determined: rotor speed, forward speed and pitch are tied by p = 60 v / (z n); give two of them"});
  if (i.min_pitch_m > i.max_pitch_m)
    out.push_back({"implement.min_pitch_m", fmt::format("must be ≤ implement.max_pitch_m = {:g} m (got {:g})", i.max_pitch_m,
                                                        i.min_pitch_m)});
  if (i.body_width_m < i.width_m)
    out.push_back({"implement.body_width_m",
                   fmt::format("must be ≥ implement.width_m = {:g} m: the rotor's cover spans its cut (got {:g}{})", i.width_m,
                               i.body_width_m, given("implement.body_width_m") ? "" : ", the plow's default: give the tiller's overall width")});
  if (!out.empty()) return out;

  const auto rotor = rotor_of(i);
  rotary::Setting s;
  if (gears) {
    const auto trials = try_gears(i);
    const auto k = fastest_passing(trials);
    if (!k) {
      std::string why;
      for (const auto& g : trials) why += fmt::format("{}{:g} m/s (p = {:.4g} m): {}", why.empty() ? "" : "; ", g.speed_m_s, g.pitch_m, codes(g.failed));
      return {{"implement.gears_m_s", fmt::format("no gear passes the rotary checks at {:g} rpm: {}", i.rotor_rpm, why)}};
    }
    s = rotary::from_speed_and_rpm(rotor, trials[*k].speed_m_s, i.rotor_rpm);
  } else if (speed_given && !has_rotor && has_pitch) {
    s = rotary::from_speed_and_pitch(rotor, i.speed_m_s, i.pitch_m);
  } else if (speed_given) {
    s = rotary::from_speed_and_rpm(rotor, i.speed_m_s, i.rotor_rpm);
  } else {
    s = rotary::from_rpm_and_pitch(rotor, i.rotor_rpm, i.pitch_m);
  }
  i.rotor_rpm = s.rpm;
  i.speed_m_s = s.speed_m_s;
  i.pitch_m = s.pitch_m;
  for (const auto& r : rotary::check(rotor, s, i.depth_m, limits_of(i)))
    out.push_back({key_of(r.code), fmt::format("the rotary setting ({:g} rpm, {:.4g} m/s, pitch {:.4g} m, depth {:g} m) "
                                               "fails the check {}: {}",
                                               s.rpm, s.speed_m_s, s.pitch_m, i.depth_m, r.code, r.message)});
  return out;
}

std::vector<CheckLine> check_lines(const RotaryTiller& t) {
  const auto failed = [&t](std::string_view code) {
    return std::any_of(t.failed.begin(), t.failed.end(), [&](const rotary::Reason& r) { return r.code == code; });
  };
  const double deg = 180.0 / kPi, r_minus_a = t.rotor.radius_m - t.kinematics.a_m;
  std::vector<CheckLine> out{
      {"lambda_not_below_1", fmt::format("λ = {:.4g} < 1", t.kinematics.lambda)},
      {"no_intersection", t.bite ? fmt::format("successive trochoids intersect (θ7 = {:.4g}°)", t.bite->theta7_rad * deg)
                                 : std::string("successive trochoids intersect")},
      {"depth_above_rolling_line", fmt::format("h = {:g} m ≤ r − a = {:.4g} m", t.depth_m, r_minus_a)},
      {"untilled_share", fmt::format("uncut ridge {:.3g} % of p·h ≤ {:.3g} %", t.bite ? 100 * t.bite->untilled_share : 100.0,
                                     100 * t.limits.max_untilled_share)},
      {"blade_back", fmt::format("θδ(h) = {:.3g}° < relief angle {:.3g}° (a design rule)", t.angles_at_depth.delta * deg,
                                 t.limits.relief_angle_rad * deg)},
      {"pitch_window", fmt::format("pitch {:.4g} m within {:g}…{:g} m", t.setting.pitch_m, t.limits.min_pitch_m,
                                   t.limits.max_pitch_m)}};
  for (auto& c : out) c.passed = !failed(c.code);
  return out;
}

RotaryTiller rotary_tiller(const ImplementDef& i) {
  RotaryTiller t;
  t.rotor = rotor_of(i);
  t.setting = rotary::from_rpm_and_pitch(t.rotor, i.rotor_rpm, i.pitch_m);
  t.setting.speed_m_s = i.speed_m_s;  // as resolved (the same to rounding)
  t.limits = limits_of(i);
  t.depth_m = i.depth_m;
  t.kinematics = rotary::kinematics(t.rotor, t.setting);
  t.bite = rotary::bite(t.rotor, t.setting, i.depth_m);
  t.angles_at_depth = rotary::angles_at(t.rotor, t.setting, i.depth_m);
  t.tip_speed_bottom_m_s = rotary::tip_speed_m_s(t.rotor, t.setting, 0.0);
  t.tip_speed_surface_m_s = rotary::tip_speed_m_s(t.rotor, t.setting, i.depth_m);
  t.tip_accel_surface_m_s2 = rotary::tip_accel_m_s2(t.rotor, t.setting, i.depth_m);
  if (!i.gears_m_s.empty()) {
    t.gears = try_gears(i);
    t.gear = fastest_passing(t.gears);
  }
  t.failed = rotary::check(t.rotor, t.setting, i.depth_m, t.limits);
  return t;
}

}  // namespace tillsim::vehicle
