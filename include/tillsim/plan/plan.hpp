#pragma once
/// A plan: the ordered operations that work a whole field, built from its geometry (inner block in
/// lands, then the periphery by one method). Pure: no time is assigned here (see timing/).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tillsim/core/diagnostic.hpp"
#include "tillsim/field/field.hpp"
#include "tillsim/path/path.hpp"
#include "tillsim/plan/plan_def.hpp"
#include "tillsim/turn/turn_type.hpp"
#include "tillsim/vehicle/vehicle.hpp"

namespace tillsim::timing {
class TimeModel;
}

namespace tillsim::plan {

/// What an operation does; the summary breaks time down by these.
enum class OpKind {
  work,      ///< a working pass or run at the working speed
  turn,      ///< a 180° headland turn between two passes
  reverse,   ///< a reverse-plowing run: reverse x with the plow lifted, then plow x
  corner,    ///< a semi-continuous corner: lift, turn 90°, reverse to the bund, lower
  arc,       ///< a plowing arc of the continuous method
  transfer,  ///< moving between two operations without working
};
inline constexpr int kOpKinds = 6;
/// "work", "turn", "reverse", "corner", "arc", "transfer".
[[nodiscard]] const char* name(OpKind k);

/// Which part of the field an operation belongs to.
enum class Part { inner, headland_strip, headland_corner, back_half, ring, ring_corner };
/// "inner", "headland_strip", ...
[[nodiscard]] const char* name(Part p);

/// One operation in the field frame (origin at the lower-left corner, x across, y along).
struct Operation {
  OpKind kind = OpKind::work;
  Part part = Part::inner;
  Eigen::Vector2d start{0, 0};
  Eigen::Vector2d end{0, 0};
  double heading_rad = 0.0;   ///< driving heading at the start (0 = +x, π/2 = +y)
  double length_m = 0.0;      ///< worked length (work, reverse, arc) or distance (transfer)
  double interval_m = 0.0;    ///< turn: distance between the passes; corner: reverse distance
  std::optional<turn::TurnType> turn_type;  ///< turns only
  double worked_width_m = 0.0;  ///< width plowed (the last strip may be clipped); 0 when not working
  double weight = 1.0;          ///< how many such operations this stands for (fractional accounting)
  int section = 0;              ///< land (inner block) or headland (1, 2), 0 when none
  int lap = 0;                  ///< ring lap, from the outside (1…), 0 when none
  /// The manoeuvre as driven: segments with their direction (cusps) and whether the implement
  /// works. Consecutive operations of a discrete plan join in position and heading. Empty but for
  /// transfers when the plan was built without paths (PlanInput::paths).
  path::Path path;
  /// Worked area of this operation, weight included, m².
  [[nodiscard]] double worked_area_m2() const { return weight * worked_width_m * length_m; }
};

/// Area the plan leaves unplowed or plows twice, with its cause (m², weight included).
struct AreaNote {
  double area_m2 = 0.0;
  std::string reason;
};

/// A whole-field plan for one peripheral method.
struct Plan {
  Peripheral method = Peripheral::semi_continuous;  ///< never `best`
  Accounting accounting = Accounting::discrete;
  std::vector<Operation> ops;
  std::vector<AreaNote> unplowed;     ///< known gaps (rounding, the strip left by 1 mixed strip)
  std::vector<AreaNote> plowed_twice; ///< known overlaps (continuous arcs in the corners)
  double field_area_m2 = 0.0;
  /// Why the plan does not work the whole field by design (mixed with one headland strip), empty
  /// when it does; `best` never picks such a plan.
  std::string incomplete;
  int inner_passes = 0;       ///< passes of the inner block (discrete accounting)
  int passes_per_section = 0; ///< n = round(w/b)
};

/// Everything the planner needs.
struct PlanInput {
  field::FieldDef field;
  vehicle::TractorDef tractor;
  vehicle::ImplementDef implement;
  PlanDef plan;
  Accounting accounting = Accounting::discrete;
  /// Give every operation its path. Without, only transfers have one: the plan, its times under
  /// a model that does not read paths, and its totals are the same, several times faster (sweeps).
  bool paths = true;
  /// Without paths, still find each transfer's path for its length (a time model that reads it).
  /// Without either, a transfer has no path and length 0.
  bool transfer_lengths = true;
};

/// The plan for `method` (not `best`). Turn types come from the plan's turn policy, which may ask
/// the time model (policy `fastest`). Throws std::invalid_argument when the plan is impossible;
/// check() first to get the reasons by key.
[[nodiscard]] Plan build_plan(const PlanInput& in, Peripheral method, const timing::TimeModel& model);

/// Why the plan cannot be built, by scenario key (field.width_m, plan.turn_policy, ...): the
/// geometry below, then whatever stops a plan from being built or timed (it builds them).
[[nodiscard]] std::vector<core::KeyProblem> check(const PlanInput& in, const timing::TimeModel& model);
/// The cheap part of check: sizes that no plan can work (W − 2l < b, l < b, …), without building one.
[[nodiscard]] std::vector<core::KeyProblem> check_geometry(const PlanInput& in);

/// The most operations one plan may hold; check_geometry refuses, before building, a field whose
/// estimated_operations exceed it.
inline constexpr std::size_t kMaxOperations = 250'000;
/// An upper estimate of a plan's operations for any method: 2·⌈W/b⌉ + 16·⌈l/b⌉ + 16.
[[nodiscard]] double estimated_operations(const PlanInput& in);

/// Passes per land n = round(w/b), at least 1.
[[nodiscard]] int passes_per_section(const PlanInput& in);

/// The slot order of a block of `passes` slots worked in lands of `per_section` (gathering:
/// centre out, lands following where the previous one ended; casting: edges in). Slot 0 is at the
/// block's low edge. Exposed for tests.
[[nodiscard]] std::vector<int> pass_order(int passes, int per_section, InnerPattern pattern);

}  // namespace tillsim::plan
