#pragma once
/// The tractor and its implement, as the scenario describes them. Defaults: the paper's Ford NAA
/// (30 hp) with a two-bottom 14" moldboard plow (seed 000 §II).

#include <numbers>
#include <string>
#include <vector>

#include "tillsim/rotary/kinematics.hpp"

namespace tillsim::vehicle {

/// Scenario section `tractor`. The speeds and times are the kinematic time model's; their
/// defaults are the joint least-squares fit of that model to the paper's Appendix 1 turn times
/// (`tillsim calibrate`, docs/validation.md §4), rounded.
struct TractorDef {
  std::string name = "Ford NAA";
  double min_turn_radius_m = 2.65;     ///< r; the paper implies 2r = 5.3 m (docs/formulas.md §1)
  double travel_speed_m_s = 0.79;      ///< forward on straights, implement lifted (fit: 0.790)
  double turn_speed_m_s = 2.37;        ///< forward on arcs, implement lifted (fit: 2.370)
  double reverse_speed_m_s = 3.15;     ///< in reverse on straights (fit: 3.146)
  double reverse_turn_speed_m_s = 3.15; ///< in reverse on arcs; never measured, so the reverse speed
  double cusp_s = 2.78;                ///< one change of direction: stop, gear change, start (fit: 2.775)
  double lift_lower_s = 5.22;          ///< lifting the implement at the start of a manoeuvre and lowering it at its end (fit: 5.219)
  double working_arc_speed_m_s = 0.8;  ///< plowing on an arc (the continuous method's r1 = 3.5 m, Appendix 4)
  // The footprint (vehicle/footprint.hpp). The seed gives no dimensions: length and width are
  // Ford's published figures for the NAA (119 in × 64.75 in; wheelbase 73.875 in); the overhang is
  // an estimate (the rear tyres, 10-28, about 1.22 m across, are the rearmost part). docs/design.md §Footprint.
  double length_m = 3.02;              ///< overall length
  double width_m = 1.64;               ///< overall width
  double rear_overhang_m = 0.6;        ///< from the rear axle (the reference point) back to the tractor's rear
};

/// Scenario section `implement`: a moldboard plow (seed 000) or a rotary tiller (seed 001).
struct ImplementDef {
  std::string kind = "moldboard_plow";  ///< moldboard_plow or rotary_tiller
  double width_m = 0.7;    ///< b, working width
  double speed_m_s = 1.0;  ///< V1, straight working speed; a rotary tiller's follows from its rotor (vehicle/rotary_tiller.hpp)
  // The implement's footprint, centred behind the tractor. Estimates for a three-point mounted
  // two-bottom 14" plow (docs/design.md §Footprint), not figures of the seed.
  double hitch_offset_m = 0.75;  ///< from the rear axle back to the implement's front (the lower-link hitch points)
  double length_m = 1.5;         ///< along the tractor, hitch frame to the rear bottom's tail
  double body_width_m = 0.9;     ///< overall width across (the cut is width_m; moldboards and frame reach wider)
  /// The cut's centre, to the right of the tractor's centre line (negative: to the left); the
  /// implement's body is centred on the cut. For a mounted plow the right rear tyre runs in the last
  /// furrow, so the cut's right edge lies at that tyre's inner face: with the NAA's narrowest rear
  /// tread, 48 in (1.22 m), and 10-28 tyres (0.25 m wide), 0.61 − 0.13 − b/2 = 0.13 m for b = 0.7 m.
  double lateral_offset_m = 0.13;

  // kind: rotary_tiller only (docs/scenario-schema.md). The defaults are the book's standard case
  // (r = 25 cm, z = 1, n = 375 rpm, p = 8 cm, hence 0.5 m/s; h = 12 cm). Of rotor speed, forward
  // speed and pitch, two are given and the third follows (vehicle::resolve_rotary).
  double radius_m = 0.25;         ///< r, blade-tip radius
  int blades_per_plane = 1;       ///< z
  double rotor_rpm = 375.0;       ///< n; or pto_rpm / reduction_ratio
  double pto_rpm = 540.0;         ///< PTO speed, when the rotor speed is given as PTO speed and reduction
  double reduction_ratio = 1.44;  ///< PTO turns per rotor turn: n = pto_rpm / reduction_ratio
  double depth_m = 0.12;          ///< h, tilling depth
  double pitch_m = 0.08;          ///< p, target tilling pitch
  std::vector<double> gears_m_s;  ///< forward speeds of the gears: the fastest whose pitch passes the checks is used
  /// down_cut (正転, turning as the wheels do: seed 001's rotor) or up_cut (逆転, with rake); the
  /// soil outcomes of seed 002 depend on it, seed 001's kinematics are a down-cut rotor's.
  std::string rotor_type = "down_cut";
  // Limits of the feasibility checks (design choices, not the book's: docs/validation.md §8),
  // rotary::Limits' defaults.
  double max_untilled_share = rotary::Limits{}.max_untilled_share;  ///< of R / (p h)
  double relief_angle_deg = rotary::Limits{}.relief_angle_rad * 180.0 / std::numbers::pi;  ///< ε: the blade back must clear θδ(h)
  double min_pitch_m = rotary::Limits{}.min_pitch_m, max_pitch_m = rotary::Limits{}.max_pitch_m;  ///< the soil's pitch window
};

/// Whether the implement is a rotary tiller (lifted for every manoeuvre, never driven backwards engaged).
[[nodiscard]] inline bool is_rotary(const ImplementDef& i) { return i.kind == "rotary_tiller"; }

}  // namespace tillsim::vehicle
