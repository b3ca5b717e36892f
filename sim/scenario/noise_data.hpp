#pragma once
// Private to the scenario module: the calibration data a stochastic run draws its noise from, read
// as the scenario is loaded.

#include <string>
#include <string_view>
#include <vector>

#include "tillsim/core/diagnostic.hpp"
#include "tillsim/scenario/scenario.hpp"

namespace tillsim::scenario::detail {

inline constexpr const char* kNoiseDataKey = "time_model.stochastic.data";

/// Reads time_model.stochastic.data (relative to the scenario file `scenario_file`) into
/// time_model.stochastic.measurements; its problems (key time_model.stochastic.data) when it cannot.
[[nodiscard]] std::vector<core::KeyProblem> read_noise_data(Scenario& s, const std::string& scenario_file);

}  // namespace tillsim::scenario::detail
