#pragma once
// Private to the scenario module: a field given by its boundary, read from its file and framed
// for its driving direction, so that the planners see the rectangle of the field frame.

#include <optional>
#include <string>
#include <vector>

#include "tillsim/core/diagnostic.hpp"
#include "tillsim/scenario/scenario.hpp"

namespace tillsim::scenario::detail {

/// Reads field.boundary_file (relative to the scenario file `scenario_file`) into
/// field.boundary_m, checked; the problem (key field.boundary_file) when it cannot.
[[nodiscard]] std::optional<core::KeyProblem> read_boundary(Scenario& s, const std::string& scenario_file);

/// Frames the field for its driving direction: a boundary's rectangle of the frame becomes
/// length_m × width_m, with the frame and the sides' names. Idempotent, as derive() must be.
void derive_shape(Scenario& s, std::vector<core::KeyProblem>& problems);

}  // namespace tillsim::scenario::detail
