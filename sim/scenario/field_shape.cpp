#include "field_shape.hpp"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "tillsim/field/boundary_file.hpp"
#include "tillsim/field/shape.hpp"

namespace tillsim::scenario::detail {

namespace {
const char* const kBoundaryM = "field.boundary_m";
const char* const kBoundaryFile = "field.boundary_file";
}  // namespace

bool reads_the_boundary_file(std::string_view key_path) {
  return key_path == kBoundaryFile || key_path == "field.boundary_feature" || key_path == "field.crs";
}

std::vector<core::KeyProblem> read_boundary(Scenario& s, const std::string& scenario_file) {
  auto& f = s.field;
  std::filesystem::path path(f.boundary_file);
  if (path.is_relative()) path = std::filesystem::path(scenario_file).parent_path() / path;
  std::vector<core::KeyProblem> problems;
  try {
    const field::FileBoundary read = field::read_boundary_file(path.string(), f.boundary_feature, f.crs);
    for (const auto& p : field::check_boundary(read.vertices_m)) {
      // A vertex is named in the file's own coordinates, where its author can find it.
      const std::string vertex =
          p.vertex ? fmt::format("vertex {} ({:.10g}, {:.10g}): ", *p.vertex, read.source[*p.vertex].x(), read.source[*p.vertex].y()) : "";
      problems.push_back({kBoundaryFile, fmt::format("{}: {}the boundary {}", read.feature, vertex, p.message)});
    }
    if (!problems.empty()) return problems;
    f.boundary_m = read.vertices_m;
    f.boundary_origin_m = read.origin_m;
    f.boundary_crs = read.crs;
  } catch (const field::BoundaryFileError& e) {
    problems.push_back({kBoundaryFile, e.what()});
  }
  return problems;
}

void derive_shape(Scenario& s, std::vector<core::KeyProblem>& problems) {
  auto& f = s.field;
  f.frame = {};
  f.side_names.clear();
  const bool angle_given = was_given(s, &plan::PlanDef::driving_angle_deg);
  const bool boundary = !f.boundary_m.empty();
  if (!boundary) {
    // A rectangle given by its sides runs its passes along length_m.
    if (angle_given && std::fmod(std::abs(s.plan.driving_angle_deg - 90.0), 180.0) != 0.0)
      problems.push_back({"plan.driving_angle_deg",
                          fmt::format("is {:g}°, but a field given by length_m and width_m runs its passes along length_m "
                                      "(90°): for passes along width_m swap the two, or give the field as field.boundary_m",
                                      s.plan.driving_angle_deg)});
    return;
  }
  const std::size_t before = problems.size();
  const char* const both = "is given with a boundary: give either the rectangle (length_m and width_m) or the boundary";
  if (was_given(s, &field::FieldDef::length_m)) problems.push_back({"field.length_m", both});
  if (was_given(s, &field::FieldDef::width_m)) problems.push_back({"field.width_m", both});
  const bool from_file = !f.boundary_file.empty();
  if (from_file && was_given(s, &field::FieldDef::boundary_m))
    problems.push_back({kBoundaryFile, "is given with field.boundary_m: give one boundary"});
  if (!from_file)  // a file's boundary was checked as it was read, its vertices named in its own coordinates
    for (const auto& p : field::check_boundary(f.boundary_m))
      problems.push_back({p.vertex ? fmt::format("{}[{}]", kBoundaryM, *p.vertex) : kBoundaryM, "the boundary " + p.message});
  if (problems.size() > before) return;

  const double angle = angle_given ? s.plan.driving_angle_deg : field::longest_edge_angle_deg(f.boundary_m);
  const field::FramedBoundary framed = field::frame_boundary(f.boundary_m, angle);
  const char* key = from_file ? kBoundaryFile : kBoundaryM;
  if (!framed.rectangle) {
    problems.push_back({key, fmt::format("the field is not a rectangle with its sides along and across passes at {:g}° (within "
                                         "{:g} m): tillsim plans such rectangles only, so far; its methods on other shapes "
                                         "are not built yet",
                                         framed.frame.driving_angle_deg, field::kRectangleToleranceM)});
    return;
  }
  if (std::max(framed.width_m, framed.length_m) > field::kMaxBoundaryExtentM) {
    problems.push_back({key, fmt::format("the field is {:.6g} m × {:.6g} m in its frame; a side may be at most {:g} m", framed.width_m,
                                         framed.length_m, field::kMaxBoundaryExtentM)});
    return;
  }
  f.width_m = framed.width_m;
  f.length_m = framed.length_m;
  f.frame = framed.frame;
  f.side_names = framed.side_names;
}

}  // namespace tillsim::scenario::detail
