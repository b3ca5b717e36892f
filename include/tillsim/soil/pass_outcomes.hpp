#pragma once
/// What one rotary pass does to the soil, for a run's summary: the clod-size
/// distribution of each layer (clod_defaults.hpp) and the layer composition after the pass
/// (transfer.hpp), once over the field and twice where strips were worked twice. EMPIRICAL
/// DEFAULTS from seed 002's few measurements (docs/soil-clods.md, docs/soil-movement.md), not a
/// model of the rotor: every result carries its source and flags.

#include <string>
#include <vector>

#include "tillsim/soil/clod_defaults.hpp"
#include "tillsim/soil/transfer.hpp"

namespace tillsim::soil {

/// The setting and field a pass outcome is asked for.
struct PassSetting {
  RotorType rotor = RotorType::down_cut;
  Soil soil = Soil::alluvial_paddy;
  double pitch_m = 0.08;
  double depth_m = 0.12;
  double area_once_m2 = 0.0;   ///< worked once
  double area_twice_m2 = 0.0;  ///< worked twice (overlaps at a clipped last strip, headland corners)
};

struct PassOutcomes {
  PassSetting setting;
  std::vector<ClodDistribution> clods;  ///< upper, middle, lower (0–5, 5–10, 10–15 cm)
  TransferMatrix transfer;
  LayerComposition once;                ///< after one pass
  LayerComposition twice;               ///< after two (R², flagged an extrapolation); used when area_twice_m2 > 0
  /// Flags of the whole (the depth outside the data, for example), as sentences.
  std::vector<std::string> flags;
};

/// Throws std::invalid_argument for a pitch or depth that is not a finite number > 0.
[[nodiscard]] PassOutcomes pass_outcomes(const PassSetting& s);

}  // namespace tillsim::soil
