#include "field_shape.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <filesystem>

#include <fmt/format.h>

#include "tillsim/field/boundary_file.hpp"
#include "tillsim/field/shape.hpp"
#include "tillsim/field/sides.hpp"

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
    f.boundary_ground_area_m2 = read.ground_area_m2;
    f.boundary_area_ratio = read.area_ratio;
  } catch (const field::BoundaryFileError& e) {
    problems.push_back({kBoundaryFile, e.what()});
  }
  return problems;
}

namespace {
void shape_of(Scenario& s, std::vector<core::KeyProblem>& problems);
}  // namespace

void derive_shape(Scenario& s, std::vector<core::KeyProblem>& problems) {
  shape_of(s, problems);
  if (field::is_polygon(s.field) && s.accounting == plan::Accounting::fractional)
    problems.push_back({"accounting", "is fractional, which counts the closed form's rectangle; a field of another shape is "
                                      "planned with discrete accounting"});
}

namespace {
void shape_of(Scenario& s, std::vector<core::KeyProblem>& problems) {
  auto& f = s.field;
  f.frame = {};
  f.side_names.clear();
  f.framed_m.clear();
  f.edge_names.clear();
  const bool angle_given = was_given(s, &plan::PlanDef::driving_angle_deg);
  const bool boundary = !f.boundary_m.empty();
  const bool parallelogram = f.shape == "parallelogram", trapezoid = f.shape == "trapezoid";
  if (was_given(s, &field::FieldDef::skew_deg) && !parallelogram)
    problems.push_back({"field.skew_deg", "is the lean of a parallelogram's sides: give it with field.shape: parallelogram"});
  if (was_given(s, &field::FieldDef::taper) && !trapezoid)
    problems.push_back({"field.taper", "is the ratio of a trapezoid's ends: give it with field.shape: trapezoid"});
  if (boundary && (parallelogram || trapezoid))
    problems.push_back({"field.shape", "is given with a boundary: give either a shape of length_m and width_m or the boundary"});
  if (!boundary) {
    // A rectangle given by its sides runs its passes along length_m.
    if (s.plan.driving_angle_best)
      problems.push_back({"plan.driving_angle_deg",
                          "is best, which tries the directions of a field given as field.boundary_m or field.boundary_file; a "
                          "field given by length_m and width_m runs its passes along length_m"});
    else if (angle_given && std::fmod(std::abs(s.plan.driving_angle_deg - 90.0), 180.0) != 0.0)
      problems.push_back({"plan.driving_angle_deg",
                          fmt::format("is {:g}°, but a field given by length_m and width_m runs its passes along length_m "
                                      "(90°): for passes along width_m swap the two, or give the field as field.boundary_m",
                                      s.plan.driving_angle_deg)});
    if (parallelogram || trapezoid) {
      // In the frame: the near end on y = 0, the far one on y = L, both across the passes.
      const double W = f.width_m, L = f.length_m;
      field::Polygon v;
      if (parallelogram) {
        const double lean = L * std::tan(f.skew_deg * std::numbers::pi / 180.0);
        v = {{0, 0}, {W, 0}, {W + lean, L}, {lean, L}};
      } else {
        const double near = 2 * W / (1 + f.taper), far = f.taper * near;
        v = {{-near / 2, 0}, {near / 2, 0}, {far / 2, L}, {-far / 2, L}};
      }
      const double x0 = std::min({v[0].x(), v[1].x(), v[2].x(), v[3].x()});
      for (auto& p : v) p.x() -= x0;
      const field::FramedBoundary framed = field::frame_boundary(v, 90.0);
      if (framed.rectangle) return;  // no lean, no taper: the rectangle itself
      if (framed.width_m > field::kMaxBoundaryExtentM)
        problems.push_back({parallelogram ? "field.skew_deg" : "field.taper",
                            fmt::format("makes the field {:.6g} m wide across the passes; it may be at most {:g} m", framed.width_m,
                                        field::kMaxBoundaryExtentM)});
      else
        f.framed_m = framed.vertices, f.edge_names = framed.edge_names;
    }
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

  // `best` is settled when the scenario runs; until then the boundary lies in its default frame.
  const double angle = angle_given && !s.plan.driving_angle_best
                           ? s.plan.driving_angle_deg
                           : field::longest_side_angle_deg(f.boundary_m, 2 * s.tractor.min_turn_radius_m, f.corner_deg, f.simplify_m);
  const field::FramedBoundary framed = field::frame_boundary(f.boundary_m, angle);
  const char* key = from_file ? kBoundaryFile : kBoundaryM;
  if (std::max(framed.width_m, framed.length_m) > field::kMaxBoundaryExtentM) {
    problems.push_back({key, fmt::format("the field is {:.6g} m × {:.6g} m in its frame; a side may be at most {:g} m", framed.width_m,
                                         framed.length_m, field::kMaxBoundaryExtentM)});
    return;
  }
  f.width_m = framed.width_m;
  f.length_m = framed.length_m;
  f.frame = framed.frame;
  f.side_names = framed.side_names;
  // Not its frame's rectangle: planned as the polygon it is.
  if (!framed.rectangle) f.framed_m = framed.vertices, f.edge_names = framed.edge_names;
}
}  // namespace

}  // namespace tillsim::scenario::detail
