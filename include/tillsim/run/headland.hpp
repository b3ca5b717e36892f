#pragma once
/// Which headland does my machine need? For each peripheral method, the narrowest headland (on a
/// 1 cm grid) at which no operation of the whole plan leaves the field or its margin, found by
/// simulating the plans upward from a bound no plan can beat, to the first width that fits (or,
/// asked for all, every width up to the widest the field admits, since leaving need not be
/// monotone in the width: the wider widths at which something leaves again).

#include <optional>
#include <string>
#include <vector>

#include "tillsim/core/diagnostic.hpp"
#include "tillsim/scenario/scenario.hpp"

namespace tillsim::run {

struct HeadlandAnswer {
  std::string method;
  std::optional<double> min_headland_m;  ///< empty: no width fits (reason says why)
  double total_s_at_min = 0.0;           ///< the plan's total at the answer
  /// At 1 cm below the answer (or, with no answer, at the widest width), the operation that comes
  /// closest to a bund, and by how much it leaves.
  std::string limiting_operation;
  /// Wider widths than the answer at which something leaves again (searched for with `all` only).
  std::vector<double> fails_again_at_m;
  std::string reason;                    ///< when there is no answer
  /// Where the search's bound on its work stopped it before the answer or the widest width (why,
  /// and after which width); empty where it did not.
  std::string bounded;
  int simulated = 0;                     ///< widths simulated for this method
};

/// The widths a search tries, known before it starts.
struct HeadlandRange {
  double from_m = 0.0;   ///< the bound: no plan fits a narrower headland (nor one narrower than the implement)
  std::string bound_why;
  double to_m = 0.0;     ///< the widest headland the field admits
  int widths = 0;        ///< widths on the 1 cm grid from from_m to to_m: the most simulated per method
  /// The most one width's plan may take, in operations' work (plan::estimated_plan_work at the
  /// widest width, weighted by what an operation of the field's kind costs).
  double trial_work = 0.0;
  /// That for every width of every method: what the search would take if every plan ran to its end
  /// (the search counts what each took, kMaxHeadlandSearchWork holding it).
  double work = 0.0;
  /// Why no width can fit, by the key to blame (empty when some can): the implement wider than any
  /// headland the field admits, or the machine's reach.
  std::vector<core::KeyProblem> problems;
};

/// The most work a headland search may do, in operations' work: 1¼ to 3⅓ minutes of one core on
/// the fields measured, about half that on two (docs/performance.md). It counts each width's plan as it took: its operations, and
/// on a field of another shape the poses tested against the bunds (kPoseWork each) and the cutting
/// of its lines. Each method searched has an equal share of what the methods before it left, and
/// those their share stopped then go on, in order, each with an equal share of what is left.
inline constexpr double kMaxHeadlandSearchWork = 4e8;
/// One pose of the machine tested against a polygon's bunds, in operations of a rectangle's plan
/// (measured in CPU time: 1.4 µs against 0.3 µs, docs/performance.md).
inline constexpr double kPoseWork = 4.5;
/// A width's trial besides its plan: the scenario copied, the model and checker made.
inline constexpr double kTrialSetupWork = 16.0;
/// What one operation costs a width's trial, in operations of one machine's plan of a rectangle
/// (measured in CPU time, docs/performance.md): a field of another shape's plan is cut out of its
/// polygon with GEOS, paths included, and its clearance sampled (scenarios/examples/l_shaped.yaml:
/// 40 ms a width for about 1200 operations, against the paper field's 0.2 ms for 736); a fleet's
/// is shared out and its machines' separation measured along their paths
/// (scenarios/examples/fleet.yaml: 36 ms for 1438).
inline constexpr double kPolygonTrialWeight = 100.0;
inline constexpr double kFleetTrialWeight = 10.0;

/// The range of a search of `methods` methods, before any is simulated: up to `to_m` when given
/// (a narrower range than the field admits).
[[nodiscard]] HeadlandRange headland_range(const scenario::Scenario& s, std::size_t methods, std::optional<double> to_m = std::nullopt);

struct HeadlandSearch : HeadlandRange {
  bool all = false;  ///< every width was simulated (fails_again_at_m is known)
  double work_done = 0.0;  ///< the work the search did, as its bound counts it
  std::vector<HeadlandAnswer> methods;
};

/// Searches every registered method (or `method`): upward to the first width that fits, or, with
/// `all`, every width (up to `to_m` when given). The scenario's own headland is ignored; clearance is measured whatever its
/// mode (clearance.margin_m and step_m as given). Refuses (core::UsageError) a range with no width,
/// or a field one width's plan of which may take more than kMaxHeadlandSearchWork, before simulating
/// any; stops where the work done reaches that bound (HeadlandAnswer::bounded). `bound` is
/// kMaxHeadlandSearchWork but for tests of it.
[[nodiscard]] HeadlandSearch find_min_headland(const scenario::Scenario& s, const std::optional<std::string>& method, bool all = false,
                                               std::optional<double> to_m = std::nullopt,
                                               double bound = kMaxHeadlandSearchWork);

}  // namespace tillsim::run
