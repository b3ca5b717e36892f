#pragma once
/// The coverage map of a run: the field and its headlands, every pass and every manoeuvre along its
/// real path, coloured by kind and turn type, reverse segments dashed, with a legend and a scale bar.

#include <string>

#include "tillsim/field/field.hpp"
#include "tillsim/run/run.hpp"

namespace tillsim::report {

/// The map as an SVG document: one <g class="op"> per operation (data-kind, data-turn), drawn in
/// plain y-down SVG coordinates (the field's y is flipped in code, so arcs bend the right way).
[[nodiscard]] std::string field_map_svg(const field::FieldDef& field, const run::MethodResult& r, const std::string& title);

}  // namespace tillsim::report
