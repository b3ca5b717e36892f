#pragma once
/// A rotary tiller as a scenario implement (docs/scenario-schema.md): its setting resolved from the
/// keys a scenario gives, the feasibility checks as scenario problems, and what a run reports.
/// The kinematics are seed 001's (rotary/kinematics.hpp); this file only joins them to ImplementDef.

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tillsim/core/subject.hpp"
#include "tillsim/rotary/kinematics.hpp"
#include "tillsim/vehicle/vehicle.hpp"

namespace tillsim::vehicle {

/// Whether the scenario gave a member of ImplementDef (in its file or an override); the others hold
/// their defaults.
using GivenKey = std::function<bool(const core::Subject& member)>;

/// The members of ImplementDef only a rotary tiller reads (radius_m, ..., rotor_type).
[[nodiscard]] const std::vector<core::Subject>& rotary_only_members();

/// One gear of implement.gears_m_s, tried.
struct GearTrial {
  double speed_m_s = 0.0;
  double pitch_m = 0.0;
  std::vector<rotary::Reason> failed;  ///< empty: the gear passes every check
};

/// A resolved tiller and its numbers at the tilling depth.
struct RotaryTiller {
  rotary::Rotor rotor;
  rotary::Setting setting;
  rotary::Limits limits;
  double depth_m = 0.0;
  rotary::Kinematics kinematics;
  std::optional<rotary::Bite> bite;
  rotary::Angles angles_at_depth;
  double tip_speed_bottom_m_s = 0.0;  ///< v_t at y = 0: v_r − v, (2.11)
  double tip_speed_surface_m_s = 0.0; ///< v_t at y = h, where the blade leaves the soil
  double tip_accel_surface_m_s2 = 0.0; ///< a_t at y = h, (2.12)
  std::vector<GearTrial> gears;        ///< every gear when implement.gears_m_s is given, slowest first
  std::optional<std::size_t> gear;     ///< the gear used (index into gears)
  std::vector<rotary::Reason> failed;  ///< checks the setting fails (empty for a valid scenario)
  /// Loosened soil per square metre worked, m³/m²: h·(1 − R/(p·h)) (B·v·h·(1 − R/(p·h)) per second: docs/validation.md §8.1).
  [[nodiscard]] double loosened_m3_per_m2() const;
};

/// One feasibility check of a resolved tiller, for reports: its reason code, what was compared
/// ("λ = 0.0637 < 1") and whether it passed.
struct CheckLine {
  std::string code;
  std::string what;
  bool passed = true;
};
/// The six checks of rotary::check in its order (docs/validation.md §8).
[[nodiscard]] std::vector<CheckLine> check_lines(const RotaryTiller& t);

/// Which keys of a rotary setting clash, whatever their values: the rotor or forward speed given
/// twice, half of the PTO pair, all three of rotor speed, forward speed and pitch.
[[nodiscard]] std::vector<core::Problem> setting_conflicts(const ImplementDef& implement, const GivenKey& given);

/// The setting of a rotary implement, in place: of rotor speed (rotor_rpm, or pto_rpm /
/// reduction_ratio), forward speed (speed_m_s, or the fastest passing gear of gears_m_s, a given
/// pitch_m then being the largest pitch allowed) and pitch_m, the two given set the third; what is
/// not given takes its default, the rotor speed first, then the pitch. Writes rotor_rpm, speed_m_s
/// and (unless it is a gear's target) pitch_m. The problems by key: the rotor or forward speed given
/// twice, half of the PTO pair, an over-determined setting, no passing gear, or a derived speed or
/// rotor speed out of range (0.01…50 m/s, 1…2000 rpm). `tillsim rotary` resolves its options so too.
[[nodiscard]] std::vector<core::Problem> resolve_setting(ImplementDef& implement, const GivenKey& given);

/// resolve_setting, and every other problem of a rotary implement: the cover narrower than the cut,
/// a pitch window upside down, each failed feasibility check (named by its reason code, at the key
/// it is most about that the scenario gave: its own limit, else the pitch, the speed or the rotor
/// speed). For a plow: any rotary key given.
[[nodiscard]] std::vector<core::Problem> resolve_rotary(ImplementDef& implement, const GivenKey& given);

/// The tiller a resolved implement describes (kind rotary_tiller); `given` tells a gear's target pitch.
[[nodiscard]] RotaryTiller rotary_tiller(const ImplementDef& implement, const GivenKey& given);

}  // namespace tillsim::vehicle
