#pragma once
/// The scenario as run, as every output echoes it: every key with its value (defaults and
/// overrides applied), and the hash that identifies it.

#include <string>

#include "tillsim/scenario/scenario.hpp"

namespace tillsim::scenario {

/// flatten(s) as one compact JSON object, the dotted keys nested ({"field": {"width_m": 50, …}, …}).
[[nodiscard]] std::string echo_json(const Scenario& s);

/// FNV-1a 64 (hex) of echo_json(s): the same for the same scenario as run, however it was written.
[[nodiscard]] std::string scenario_hash(const Scenario& s);

}  // namespace tillsim::scenario
