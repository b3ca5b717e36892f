#pragma once
/// The coverage map of a run: the field and its headlands, every pass and every manoeuvre along its
/// real path, coloured by kind and turn type, reverse segments dashed, with axes in metres, the
/// start and the order of the lands, a legend, a scale bar and an inset.

#include <string>

#include "tillsim/field/field.hpp"
#include "tillsim/run/run.hpp"
#include "tillsim/vehicle/footprint.hpp"

namespace tillsim::report {

/// The map as an SVG document: one <g class="op"> per operation (data-kind, data-turn), drawn in
/// plain y-down SVG coordinates (the field's y is flipped in code, so arcs bend the right way), north
/// up, or, for a field more than 5 times longer than wide, a quarter turn clockwise with the passes
/// left to right. Manoeuvres are drawn along the reference point's path; a working segment is drawn
/// where the implement's cut passes (behind the reference point and beside it, by `reach`), the
/// ground it works. When the run checked clearance, a cross marks the worst pose of every operation
/// that leaves the field, `fp` is outlined at the worst pose of all (<g class="worst">) and a note
/// says in words how far it reaches out. The inset is drawn again at its scale, not scaled, so its
/// lines and markers keep the map's screen widths. Deterministic: the same input, the same bytes.
[[nodiscard]] std::string field_map_svg(const field::FieldDef& field, const run::MethodResult& r,
                                        const vehicle::Footprint& fp, const vehicle::Reach& reach, const std::string& title);

/// The map's colour of a kind of operation (a turn of no known type: its turns take their type's),
/// so that every picture of a run colours a kind alike.
[[nodiscard]] const char* kind_colour(route::OpKind kind);

}  // namespace tillsim::report
