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

/// The members a problem or a question names; the scenario layer knows their keys.
struct Members {
  core::Subject rotor_rpm = of(&ImplementDef::rotor_rpm), pto_rpm = of(&ImplementDef::pto_rpm),
                reduction_ratio = of(&ImplementDef::reduction_ratio), speed_m_s = of(&ImplementDef::speed_m_s),
                gears_m_s = of(&ImplementDef::gears_m_s), pitch_m = of(&ImplementDef::pitch_m),
                depth_m = of(&ImplementDef::depth_m), max_untilled_share = of(&ImplementDef::max_untilled_share),
                relief_angle_deg = of(&ImplementDef::relief_angle_deg), min_pitch_m = of(&ImplementDef::min_pitch_m),
                max_pitch_m = of(&ImplementDef::max_pitch_m), body_width_m = of(&ImplementDef::body_width_m);
  template <class T>
  static core::Subject of(T ImplementDef::*m) {
    return core::Subject::of(m);
  }
};
const Members& members() {
  static const Members m;
  return m;
}

/// Which of the setting's three quantities the scenario gave, and by which keys.
struct Roles {
  bool rotor_rpm = false, pto = false, ratio = false, speed = false, gears = false, pitch = false;
  explicit Roles(const ImplementDef& i, const GivenKey& given)
      : rotor_rpm(given(members().rotor_rpm)),
        pto(given(members().pto_rpm)),
        ratio(given(members().reduction_ratio)),
        speed(given(members().speed_m_s)),
        gears(given(members().gears_m_s) && !i.gears_m_s.empty()),
        pitch(given(members().pitch_m)) {}
  [[nodiscard]] bool rotor() const { return rotor_rpm || (pto && ratio); }
  /// The given key a problem of the setting itself is blamed on: the pitch, else the forward
  /// speed, else the rotor speed (λ, the bite and the checks follow from p and v/n).
  [[nodiscard]] core::Subject setting_member() const {
    const Members& m = members();
    if (pitch) return m.pitch_m;
    if (gears) return m.gears_m_s;
    if (speed) return m.speed_m_s;
    if (rotor_rpm) return m.rotor_rpm;
    if (pto) return m.pto_rpm;
    return m.pitch_m;
  }
  /// The PTO pair's member that was given.
  [[nodiscard]] core::Subject pto_member() const { return pto ? members().pto_rpm : members().reduction_ratio; }
};

/// The member a failed check is blamed on: its own limit when the scenario set it, else the setting.
core::Subject member_of(const std::string& code, double pitch_m, const ImplementDef& i, const Roles& roles,
                        const GivenKey& given) {
  const Members& m = members();
  auto own = [&](const core::Subject& limit) { return given(limit) ? limit : roles.setting_member(); };
  if (code == "depth_above_rolling_line") return own(m.depth_m);
  if (code == "untilled_share") return own(m.max_untilled_share);
  if (code == "blade_back") return own(m.relief_angle_deg);
  if (code == "pitch_window") return own(pitch_m < i.min_pitch_m ? m.min_pitch_m : m.max_pitch_m);
  return roles.setting_member();  // lambda_not_below_1, no_intersection
}

std::string codes(const std::vector<rotary::Reason>& rs) {
  std::string s;
  for (const auto& r : rs) s += (s.empty() ? "" : ", ") + r.code;
  return s;
}

/// Every gear at the rotor speed, slowest first; with a target pitch, a gear whose pitch exceeds
/// it fails too (the target is an upper limit, v = min(v_p, v_gear): docs/scenario-schema.md, "A rotary tiller's setting").
std::vector<GearTrial> try_gears(const ImplementDef& i, std::optional<double> target_pitch_m) {
  std::vector<double> speeds = i.gears_m_s;
  std::sort(speeds.begin(), speeds.end());
  std::vector<GearTrial> out;
  const auto rotor = rotor_of(i);
  for (double v : speeds) {
    const auto s = rotary::from_speed_and_rpm(rotor, v, i.rotor_rpm);
    GearTrial g{v, s.pitch_m, rotary::check(rotor, s, i.depth_m, limits_of(i))};
    if (target_pitch_m && s.pitch_m > *target_pitch_m * (1 + 1e-12))
      g.failed.push_back({"above_target_pitch", fmt::format("pitch {:.4g} m is above the target {:g} m", s.pitch_m, *target_pitch_m)});
    out.push_back(std::move(g));
  }
  return out;
}

/// The fastest gear that passes every check.
std::optional<std::size_t> fastest_passing(const std::vector<GearTrial>& gears) {
  for (std::size_t k = gears.size(); k-- > 0;)
    if (gears[k].failed.empty()) return k;
  return std::nullopt;
}

// The ranges a working speed and a rotor speed must stay in, given or derived (the loader's
// bounds on implement.speed_m_s and implement.rotor_rpm): times stay finite.
constexpr double kMinSpeed = 0.01, kMaxSpeed = 50.0, kMinRpm = 1.0, kMaxRpm = 2000.0;

}  // namespace

const std::vector<core::Subject>& rotary_only_members() {
  using I = ImplementDef;
  static const std::vector<core::Subject> keys{
      Members::of(&I::radius_m),           Members::of(&I::blades_per_plane), Members::of(&I::rotor_rpm),
      Members::of(&I::pto_rpm),            Members::of(&I::reduction_ratio),  Members::of(&I::depth_m),
      Members::of(&I::pitch_m),            Members::of(&I::gears_m_s),        Members::of(&I::max_untilled_share),
      Members::of(&I::relief_angle_deg),   Members::of(&I::min_pitch_m),      Members::of(&I::max_pitch_m),
      Members::of(&I::rotor_type)};
  return keys;
}

double RotaryTiller::loosened_m3_per_m2() const { return bite ? depth_m * (1.0 - bite->untilled_share) : 0.0; }

std::vector<core::Problem> setting_conflicts(const ImplementDef& i, const GivenKey& given) {
  const Roles roles(i, given);
  std::vector<core::Problem> out;
  if (roles.rotor_rpm && (roles.pto || roles.ratio))
    out.push_back({roles.pto_member(),
                   "the rotor speed is given twice: use implement.rotor_rpm or implement.pto_rpm with implement.reduction_ratio"});
  else if (roles.pto != roles.ratio)
    out.push_back({roles.pto_member(),
                   fmt::format("needs {} too (the rotor turns at pto_rpm / reduction_ratio)",
                               roles.pto ? "implement.reduction_ratio" : "implement.pto_rpm")});
  if (roles.speed && roles.gears)
    out.push_back({members().gears_m_s, "give the forward speed once: implement.speed_m_s or implement.gears_m_s"});
  else if (roles.rotor() && roles.speed && roles.pitch)
    out.push_back({members().pitch_m,
                   "over-determined: rotor speed, forward speed and pitch are tied by p = 60 v / (z n); give two of them"});
  return out;
}

std::vector<core::Problem> resolve_setting(ImplementDef& i, const GivenKey& given) {
  std::vector<core::Problem> out = setting_conflicts(i, given);
  if (!out.empty()) return out;
  const Roles roles(i, given);
  if (roles.pto) i.rotor_rpm = i.pto_rpm / i.reduction_ratio;
  const auto rotor = rotor_of(i);
  rotary::Setting s;
  if (roles.gears) {
    const auto trials = try_gears(i, roles.pitch ? std::optional(i.pitch_m) : std::nullopt);
    const auto k = fastest_passing(trials);
    if (!k) {
      std::string why;
      for (const auto& g : trials)
        why += fmt::format("{}{:g} m/s (p = {:.4g} m): {}", why.empty() ? "" : "; ", g.speed_m_s, g.pitch_m, codes(g.failed));
      return {{members().gears_m_s, fmt::format("no gear passes the rotary checks at {:.4g} rpm: {}", i.rotor_rpm, why)}};
    }
    s = rotary::from_speed_and_rpm(rotor, trials[*k].speed_m_s, i.rotor_rpm);
  } else if (roles.speed && roles.pitch) {
    s = rotary::from_speed_and_pitch(rotor, i.speed_m_s, i.pitch_m);
  } else if (roles.speed) {
    s = rotary::from_speed_and_rpm(rotor, i.speed_m_s, i.rotor_rpm);
  } else {
    s = rotary::from_rpm_and_pitch(rotor, i.rotor_rpm, i.pitch_m);
  }
  i.rotor_rpm = s.rpm;
  i.speed_m_s = s.speed_m_s;
  if (!(roles.gears && roles.pitch)) i.pitch_m = s.pitch_m;  // with gears a given pitch stays the target
  if (!(s.speed_m_s >= kMinSpeed && s.speed_m_s <= kMaxSpeed))
    out.push_back({roles.setting_member(), fmt::format("gives a working speed of {:.4g} m/s ({:.4g} rpm, pitch {:.4g} m); it must "
                                                    "be within {:g}…{:g} m/s",
                                                    s.speed_m_s, s.rpm, s.pitch_m, kMinSpeed, kMaxSpeed)});
  if (!(s.rpm >= kMinRpm && s.rpm <= kMaxRpm))
    out.push_back({roles.pto ? members().pto_rpm : roles.setting_member(),
                   fmt::format("gives a rotor speed of {:.4g} rpm; it must be within {:g}…{:g} rpm", s.rpm, kMinRpm, kMaxRpm)});
  return out;
}

std::vector<core::Problem> resolve_rotary(ImplementDef& i, const GivenKey& given) {
  std::vector<core::Problem> out;
  if (!is_rotary(i)) {
    for (const core::Subject& k : rotary_only_members())
      if (given(k)) out.push_back({k, "is read only for a rotary tiller (implement.kind: rotary_tiller)"});
    return out;
  }
  if (i.min_pitch_m > i.max_pitch_m)
    out.push_back({members().min_pitch_m, fmt::format("must be ≤ implement.max_pitch_m = {:g} m (got {:g})", i.max_pitch_m,
                                                        i.min_pitch_m)});
  if (i.body_width_m < i.width_m)
    out.push_back({members().body_width_m,
                   fmt::format("must be ≥ implement.width_m = {:g} m: the rotor's cover spans its cut (got {:g}{})", i.width_m,
                               i.body_width_m, given(members().body_width_m) ? "" : ", the plow's default: give the tiller's overall width")});
  auto setting = resolve_setting(i, given);
  if (!setting.empty()) {
    out.insert(out.end(), setting.begin(), setting.end());
    return out;
  }
  const Roles roles(i, given);
  const rotary::Setting s = rotary::from_speed_and_rpm(rotor_of(i), i.speed_m_s, i.rotor_rpm);
  for (const auto& r : rotary::check(rotor_of(i), s, i.depth_m, limits_of(i)))
    out.push_back({member_of(r.code, s.pitch_m, i, roles, given),
                   fmt::format("the rotary setting ({:.4g} rpm, {:.4g} m/s, pitch {:.4g} m, depth {:g} m) fails the check {}: {}",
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

RotaryTiller rotary_tiller(const ImplementDef& i, const GivenKey& given) {
  RotaryTiller t;
  t.rotor = rotor_of(i);
  t.setting = rotary::from_speed_and_rpm(t.rotor, i.speed_m_s, i.rotor_rpm);
  t.limits = limits_of(i);
  t.depth_m = i.depth_m;
  t.kinematics = rotary::kinematics(t.rotor, t.setting);
  t.bite = rotary::bite(t.rotor, t.setting, i.depth_m);
  t.angles_at_depth = rotary::angles_at(t.rotor, t.setting, i.depth_m);
  t.tip_speed_bottom_m_s = rotary::tip_speed_m_s(t.rotor, t.setting, 0.0);
  t.tip_speed_surface_m_s = rotary::tip_speed_m_s(t.rotor, t.setting, i.depth_m);
  t.tip_accel_surface_m_s2 = rotary::tip_accel_m_s2(t.rotor, t.setting, i.depth_m);
  if (!i.gears_m_s.empty()) {
    t.gears = try_gears(i, given(members().pitch_m) ? std::optional(i.pitch_m) : std::nullopt);
    t.gear = fastest_passing(t.gears);
  }
  t.failed = rotary::check(t.rotor, t.setting, i.depth_m, t.limits);
  return t;
}

}  // namespace tillsim::vehicle
