#include "tillsim/soil/pass_outcomes.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace tillsim::soil {

PassOutcomes pass_outcomes(const PassSetting& s) {
  if (!(std::isfinite(s.depth_m) && s.depth_m > 0)) throw std::invalid_argument("pass_outcomes: depth must be a finite number > 0");
  PassOutcomes out;
  out.setting = s;
  out.clods = clod_layers(s.rotor, s.soil, s.pitch_m);
  out.transfer = transfer_matrix(s.rotor, s.pitch_m);
  // Every transfer matrix of the thesis was measured in one field (the diluvial upland Andosol, Ch. 4).
  if (s.soil != Soil::diluvial_upland)
    out.transfer.flags.push_back(fmt::format("soil_not_in_data: the soil-movement data are of the diluvial upland only; "
                                             "the matrix stands in for the {}",
                                             name(s.soil)));
  out.once = layer_composition(out.transfer, 1);
  out.twice = layer_composition(out.transfer, 2);
  // The thesis sampled three 5 cm layers of a pass about 15 cm deep (§3.3, §4.2-4.3; Fig. 5-3-1).
  if (std::abs(s.depth_m - 0.15) > 0.02)
    out.flags.push_back(fmt::format("the thesis' layers are three 5 cm layers of a pass about 15 cm deep; this pass is "
                                    "{:g} cm deep, and the layers are kept at 0-5, 5-10 and 10-15 cm",
                                    100 * s.depth_m));
  return out;
}

}  // namespace tillsim::soil
