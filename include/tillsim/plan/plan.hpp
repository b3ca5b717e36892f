#pragma once
/// A plan: the ordered operations that work a whole field, built from its geometry (the inner
/// block in lands, then the periphery by one method). Pure: no time is assigned here (timing/).
///
/// The stages: the field's geometry (field/) → the inner block's lands and passes, in the order of
/// an inner pattern → the periphery, by a peripheral method (plan/method.hpp; each method is one
/// file of sim/plan/methods/) → the route, with transfers → paths. A planner (plan/planner.hpp)
/// turns what a method asks for into operations under an accounting: discrete (whole passes, as a
/// tractor drives) or fractional (the closed form's real counts).

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tillsim/core/subject.hpp"
#include "tillsim/field/field.hpp"
#include "tillsim/plan/plan_def.hpp"
#include "tillsim/route/operation.hpp"
#include "tillsim/vehicle/vehicle.hpp"

namespace tillsim::timing {
class TimeModel;
}

namespace tillsim::plan {

class PeripheralMethod;

/// Area the plan leaves unplowed or plows twice, with its cause (m², weight included).
struct AreaNote {
  double area_m2 = 0.0;
  std::string reason;
  /// Of area_m2, what lies in each inner land (by the `section` of its Part::inner operations),
  /// the rest lying in the periphery: the jobs a fleet's machines share a plan out in, each taking
  /// the part of the notes of its own plan that lies in its jobs. Made by the discrete planner of a
  /// rectangle (the plans a fleet shares); empty otherwise.
  std::vector<std::pair<int, double>> by_land_m2;
  [[nodiscard]] bool operator==(const AreaNote&) const = default;
};

/// A whole-field plan for one peripheral method.
struct Plan {
  const PeripheralMethod* method = nullptr;
  Accounting accounting = Accounting::discrete;
  std::vector<route::Operation> ops;
  std::vector<AreaNote> unplowed;     ///< known gaps (rounding, the strip left by 1 mixed strip)
  std::vector<AreaNote> plowed_twice; ///< known overlaps (continuous arcs in the corners)
  double field_area_m2 = 0.0;
  /// Why the plan does not work the whole field by design (mixed with one headland strip), empty
  /// when it does; `best` never picks such a plan.
  std::string incomplete;
  /// What the plan asks of the machine that it cannot do as planned (an arc tighter than its
  /// turning radius): the paper's accounting prices it all the same, but it does not fit, so
  /// `best` with clearance.mode: error passes it over.
  std::vector<std::string> flags;
  /// Where the plan is driven otherwise than the paper's operations say, to keep the machine in
  /// the field (turns driven as another type); the paper's accounting prices them as the paper's.
  std::vector<std::string> driven;
  int inner_passes = 0;       ///< passes of the inner block (discrete accounting)
  /// A field of another shape than the rectangle: the area the inner passes cover (its polygons'
  /// outer rings, in the field frame), for the map; and how the boundary was simplified for the
  /// plan (vertices and area it removed, inside the boundary as given).
  std::vector<field::Polygon> inner_area;
  std::size_t simplified_vertices = 0;
  double simplified_area_m2 = 0.0;
  /// A field of another shape: the part of the unplowed area that no rule of placing the machine
  /// explains (pieces no strip covers, beyond what passes moved in or stopped short leave).
  double coverage_gap_m2 = 0.0;
  int passes_per_section = 0; ///< n = round(w/b)
  /// Planning stopped at an operation that leaves (PlanInput::stop_if_leaves): its last.
  bool stopped_leaving = false;
  /// The method's name ("semi_continuous", ...).
  [[nodiscard]] std::string_view method_name() const;
};

/// Everything the planner needs.
struct PlanInput {
  field::FieldDef field;
  vehicle::TractorDef tractor;
  vehicle::ImplementDef implement;
  PlanDef plan;
  Accounting accounting = Accounting::discrete;
  /// clearance.margin_m: how close to a bund the machine may come; a discrete plan places it so.
  double margin_m = 0.0;
  /// Give every operation its path. Without, only transfers have one: the plan, its times under
  /// a model that does not read paths, and its totals are the same, several times faster (sweeps).
  bool paths = true;
  /// Without paths, still find each transfer's path for its length (a time model that reads it).
  /// Without either, a transfer has no path and length 0.
  bool transfer_lengths = true;
  /// Word the plan's notes (the areas left or worked twice, the turns driven as another type).
  /// Without, every note is still made with its area and in its place, but its reason is empty:
  /// for callers that print none (sweeps), which then do not format them.
  bool note_texts = true;
  /// Measure what the strips of a field of another shape than the rectangle cover (its notes of
  /// the areas left and worked twice, from GEOS). Without, those notes are not made: for the load's
  /// check, which only asks whether each method can plan the field.
  bool coverage = true;
  /// Stop planning at the first operation this says leaves the field (a search that asks only
  /// whether a plan stays inside): the plan then holds the operations up to that one and
  /// `stopped_leaving` is set. Planning is deterministic and no operation is changed once made, so
  /// the whole plan would have had the same operations up to it.
  std::function<bool(const route::Operation&)> stop_if_leaves;
};

/// Why a method cannot work a field: the setting to blame and the reason.
struct Infeasible {
  core::Subject subject;
  std::string reason;
};

/// A plan, or why there is none.
struct Outcome {
  std::optional<Plan> plan;
  Infeasible why;  ///< when there is no plan
  [[nodiscard]] bool ok() const { return plan.has_value(); }
};

/// Poses of the machine this thread's planners have tested against the bunds of fields of other
/// shapes than the rectangle so far: most of the work of such a plan (the headland search counts it
/// against its bound).
[[nodiscard]] std::uint64_t poses_tested_on_this_thread();

/// The plan of `method`. Turn types come from the plan's turn policy, which may ask the time model
/// (policy `fastest`).
[[nodiscard]] Outcome build_plan(const PlanInput& in, const PeripheralMethod& method, const timing::TimeModel& model);

/// Every operation of `plan` within a reach of the field's bounding box (100 m, 4 times the turning
/// radius and the machine's length, twice the headland, beyond it): an operation further out is a
/// planner's bug, thrown as std::logic_error (an internal error), never a total. build_plan checks
/// every plan so.
void check_plan_extent(const PlanInput& in, const Plan& plan);

/// Why the plan cannot be built: the geometry below, then whatever stops a plan of the scenario's
/// method (every method for `best`, which needs one) from being built or timed (it builds them).
[[nodiscard]] std::vector<core::Problem> check(const PlanInput& in, const timing::TimeModel& model);
/// The cheap part of check: sizes that no plan can work (W − 2l < b, l < b, …), without building one.
[[nodiscard]] std::vector<core::Problem> check_geometry(const PlanInput& in);
/// The rest of check, for a field check_geometry passes: times the model makes negative, else, when
/// no candidate method can work the field, why each cannot (`best` needs one).
[[nodiscard]] std::vector<core::Problem> check_methods(const PlanInput& in, const timing::TimeModel& model);

/// A problem of one of several machines (a fleet's): its index and the problem.
struct MachineProblem {
  std::size_t machine = 0;
  core::Problem problem;
};
/// check_methods for machines that share each method's plan out (a fleet's, each with its own
/// tractor, implement and time model): a method can work the field when it can plan it for every
/// machine, timed by the machine's model, with the same inner lands for each (inner_lands).
/// `best` needs one such method; a machine whose plan has other lands than the first's is told
/// so (with an empty subject). Each problem names the machine that stops the method.
[[nodiscard]] std::vector<MachineProblem> check_methods(const std::vector<PlanInput>& machines,
                                                        const std::vector<const timing::TimeModel*>& models);
/// The inner lands of a plan in the order it works them (the section of each run of its leading
/// Part::inner operations): a fleet's machines share them out, so their plans must have the same.
[[nodiscard]] std::vector<int> inner_lands(const Plan& p);

/// The most operations one plan may hold; check_geometry refuses, before building, a field whose
/// estimated_operations exceed it.
inline constexpr std::size_t kMaxOperations = 250'000;
/// An upper estimate of a plan's operations for any method: 2·⌈W/b⌉ + 16·⌈l/b⌉ + 16 on a rectangle;
/// on a polygon of n vertices 3·⌈W/b⌉ + (4n + 16)·⌈l/b⌉ + 16 (every side's run, corner and reverse
/// runs in every lap).
[[nodiscard]] double estimated_operations(const PlanInput& in);

/// How many vertex visits of cutting a line against a boundary (GEOS) take the time of planning
/// one operation, measured on the polygon planner (docs/performance.md).
inline constexpr double kVertexVisitsPerOperation = 25.0;
/// The most work planning one method may take, in operations (estimated_plan_work); check_geometry
/// refuses more before building.
inline constexpr double kMaxPlanWork = 500'000.0;
/// An upper estimate of the work of building one method's plan, in operations: the rectangle's
/// are its operations; a polygon's add every line of passes cut against every vertex,
/// ⌈W/b⌉·n / kVertexVisitsPerOperation.
[[nodiscard]] double estimated_plan_work(const PlanInput& in);

/// The most directions `plan.driving_angle_deg: best` tries: the 180 whole degrees, then at most
/// 12 golden sections within 1° of the best (run/driving_angle.cpp).
inline constexpr int kDrivingAnglesTried = 192;
/// The most work that search may take, in operations (estimated_angle_search_work); the scenario's
/// check refuses more before it starts.
inline constexpr double kMaxAngleSearchWork = 1e7;
/// An upper estimate of the search's work with `methods` candidate methods: at each angle tried,
/// every candidate's plan built twice (the angle's check and its run), the field a polygon of its
/// boundary's vertices as wide across as its bounding box's diagonal.
[[nodiscard]] double estimated_angle_search_work(const PlanInput& in, std::size_t methods);

/// Passes per land n = round(w/b), at least 1.
[[nodiscard]] int passes_per_section(const PlanInput& in);

/// The slot order of a block of `passes` slots worked in lands of `per_section` by the named inner
/// pattern. Slot 0 is at the block's low edge. Exposed for tests.
[[nodiscard]] std::vector<int> pass_order(int passes, int per_section, std::string_view pattern);

}  // namespace tillsim::plan
