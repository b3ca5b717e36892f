#pragma once
/// Scenario section `plan` and the top-level `accounting` key: how the field is to be worked.

#include <string>

namespace tillsim::plan {

/// How a width that is not a whole number of passes is covered.
enum class PassRounding { ceil, nearest };
/// The peripheral-method name that simulates every registered method and keeps the fastest.
inline constexpr const char* kBest = "best";
/// Reverse distance of a semi-continuous corner: the paper's x = l for every lap, or the physical
/// d_k + r of lap k (d_k = (k − ½)b from the bund).
enum class CornerDistance { headland, physical };
/// discrete: whole passes, one turn between consecutive passes, as a tractor drives.
/// fractional: the closed form's own approximations (real pass and section counts, the phantom
/// transition, section-average turn times), so totals equal the exact/repaired closed forms.
enum class Accounting { discrete, fractional };

/// Scenario section `plan`.
/// How a fleet shares the inner lands: `balanced`, contiguous blocks of lands whose expected times
/// (each machine's own) are as even as they can be; `round_robin`, land k to machine k mod N.
enum class FleetAssignment { balanced, round_robin };

struct PlanDef {
  /// Order of the passes in a land, by the name of a registered inner pattern (plan/method.hpp):
  /// gathering (內返耕法, centre outwards) or casting (外返耕法, edges inwards).
  std::string inner_pattern = "gathering";
  double section_m = 7.0;  ///< w, land width; n = round(w/b) passes
  PassRounding pass_rounding = PassRounding::ceil;
  /// How the periphery is plowed, by the name of a registered method (mixed, back,
  /// semi_continuous, continuous, ...), or kBest.
  std::string peripheral = "semi_continuous";
  std::string turn_policy = "paper";  ///< see turn::TurnPolicy::from_name
  int mixed_headland_strips = 2;      ///< 2 = the physical field; 1 = the paper's accounting (E9)
  CornerDistance corner_distance = CornerDistance::headland;
  double arc_radius_m = 3.5;  ///< r1, plowing radius of the continuous method's corners
  /// The passes' direction, degrees counter-clockwise from +x (east), modulo 180. Unless given: 90
  /// for a rectangle (along length_m), a boundary's longest edge for a boundary.
  double driving_angle_deg = 90.0;
  /// `driving_angle_deg: best`: the run tries the directions and keeps the fastest
  /// (run::settle_driving_angle); driving_angle_deg is then the one it found.
  bool driving_angle_best = false;
  /// How a fleet's machines share the inner lands (run/fleet.hpp).
  FleetAssignment fleet_assignment = FleetAssignment::balanced;
  /// Machine k of a fleet enters the field k × this after the first, s.
  double fleet_entry_interval_s = 0.0;
};

// Scenario names of the enumerators ("ceil", "headland", ...).
[[nodiscard]] const char* name(PassRounding v);
[[nodiscard]] const char* name(CornerDistance v);
[[nodiscard]] const char* name(Accounting v);
[[nodiscard]] const char* name(FleetAssignment v);

}  // namespace tillsim::plan
