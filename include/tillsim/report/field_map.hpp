#pragma once
/// The coverage map of a run: the field and its headlands, every pass and every manoeuvre along its
/// real path, coloured by kind and turn type, reverse segments dashed, with a legend and a scale bar.

#include <string>

#include "tillsim/field/field.hpp"
#include "tillsim/run/run.hpp"
#include "tillsim/vehicle/footprint.hpp"

namespace tillsim::report {

/// The map as an SVG document: one <g class="op"> per operation (data-kind, data-turn), drawn in
/// plain y-down SVG coordinates (the field's y is flipped in code, so arcs bend the right way).
/// Manoeuvres are drawn along the reference point's path; a working segment is drawn where the
/// implement's cut passes (behind the reference point and beside it, by `reach`), the ground it
/// works. When the run checked clearance, a cross marks the worst pose of every operation that
/// leaves the field and `fp` is outlined at the worst pose of all (<g class="worst">).
[[nodiscard]] std::string field_map_svg(const field::FieldDef& field, const run::MethodResult& r,
                                        const vehicle::Footprint& fp, const vehicle::Reach& reach, const std::string& title);

}  // namespace tillsim::report
