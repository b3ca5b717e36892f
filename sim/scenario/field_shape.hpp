#pragma once
// Private to the scenario module: a field given by its boundary, read from its file and framed
// for its driving direction, so that the planners see the rectangle of the field frame.

#include <string>
#include <string_view>
#include <vector>

#include "tillsim/core/diagnostic.hpp"
#include "tillsim/scenario/scenario.hpp"

namespace tillsim::scenario::detail {

/// Reads field.boundary_file (relative to the scenario file `scenario_file`) into
/// field.boundary_m, checked; its problems (key field.boundary_file) when it cannot.
[[nodiscard]] std::vector<core::KeyProblem> read_boundary(Scenario& s, const std::string& scenario_file);

/// Whether `key_path` is a key the boundary file is read by (the file, its feature, the CRS):
/// read as the scenario is loaded, not at every derive().
[[nodiscard]] bool reads_the_boundary_file(std::string_view key_path);

/// Frames the field for its driving direction: a boundary's rectangle of the frame becomes
/// length_m × width_m, with the frame and the sides' names. Idempotent, as derive() must be.
void derive_shape(Scenario& s, std::vector<core::KeyProblem>& problems);

}  // namespace tillsim::scenario::detail
