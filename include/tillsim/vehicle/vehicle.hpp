#pragma once
/// The tractor and its implement, as the scenario describes them. Defaults: the paper's Ford NAA
/// (30 hp) with a two-bottom 14" moldboard plow (seed 000 §II).

#include <string>

namespace tillsim::vehicle {

/// Scenario section `tractor`.
struct TractorDef {
  std::string name = "Ford NAA";
  double min_turn_radius_m = 2.65;  ///< r; the paper implies 2r = 5.3 m (plowing-model.md §1)
};

/// Scenario section `implement`.
struct ImplementDef {
  std::string kind = "moldboard_plow";
  double width_m = 0.7;    ///< b, working width
  double speed_m_s = 1.0;  ///< V1, straight working speed
};

}  // namespace tillsim::vehicle
