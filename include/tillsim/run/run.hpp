#pragma once
/// Running a scenario: plan every method asked for, drive each plan through the discrete-event
/// engine with the scenario's time model, account for time and area, and set the closed form of
/// the paper beside the result.

#include <array>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "tillsim/check/clearance.hpp"
#include "tillsim/plan/plan.hpp"
#include "tillsim/scenario/scenario.hpp"
#include "tillsim/soil/pass_outcomes.hpp"
#include "tillsim/timing/noise.hpp"
#include "tillsim/vehicle/rotary_tiller.hpp"

namespace tillsim::run {

/// One operation as the engine ran it: its price (what it cost) and when.
struct OperationRecord {
  double start_s = 0.0;
  double end_s = 0.0;
  double duration_s = 0.0;  ///< weight × the time model's duration
  int agent = 0;            ///< the machine that did it
};

/// Worked area against the field's, with the gaps and overlaps explained (m²).
struct AreaAccount {
  double field_m2 = 0.0;
  std::array<double, route::kOpKinds> worked_by_kind_m2{};
  double worked_m2 = 0.0;
  double unplowed_m2 = 0.0;
  double plowed_twice_m2 = 0.0;
  std::vector<plan::AreaNote> unplowed;
  std::vector<plan::AreaNote> plowed_twice;
};

/// The paper's closed form for the same field and method (analytic/), s.
struct ClosedForm {
  std::optional<double> published_s;  ///< (13)'/(14)'; only mixed and semi-continuous with w = 7 m and the paper's constants
  double exact_s = 0.0;
  double repaired_s = 0.0;
  /// Where the run departs from what the closed form assumes (the paper's turn rule and time model,
  /// corners at x = l), so a difference is not mistaken for an error; empty when it does not.
  std::string note;
};

/// The footprint swept along every operation, working passes included, against the bunds, when the
/// scenario's clearance.mode is not off.
struct ClearanceReport {
  bool checked = false;
  std::vector<std::optional<check::Clearance>> by_op;  ///< one per plan operation
  std::size_t checked_ops = 0;                         ///< operations checked
  std::size_t leaving = 0;                             ///< of them, those that come closer to a bund than the margin
  double margin_m = 0.0;                               ///< clearance.margin_m
  std::vector<std::string> bunds;                      ///< the field's edges, by name (field::Boundary)
  std::vector<std::size_t> leaving_by_bund;            ///< per edge: leaving operations whose worst pose is measured to it
  /// Whether an operation's clearance leaves the field or comes closer than the margin (by more than
  /// 0.1 mm, the resolution of the checker's single-precision distances).
  [[nodiscard]] bool leaves(const check::Clearance& m) const { return m.crosses || m.min_clearance_m < margin_m - 1e-4; }
  std::optional<std::size_t> worst_op;                 ///< the operation with the smallest clearance
  [[nodiscard]] const check::Clearance& worst() const { return *by_op[*worst_op]; }
};

/// What a rotary tiller's run did besides its times: the setting as run, with its kinematics and
/// checks, the soil it loosened and the soil outcomes of its passes (seed 002's empirical defaults).
struct RotaryOutcome {
  vehicle::ImplementDef implement;  ///< the tiller it is of (a fleet's machines may differ)
  vehicle::RotaryTiller tiller;
  double loosened_m3 = 0.0;  ///< A·h·(1 − R/(p·h)) over the area worked
  soil::PassOutcomes soil;
};

/// A time over the replications of a stochastic run, s: percentiles by nearest rank (the
/// ⌈p·N⌉-th smallest), the standard deviation of the sample (N − 1).
struct Spread {
  double mean_s = 0.0, sd_s = 0.0, sem_s = 0.0, p05_s = 0.0, p50_s = 0.0, p95_s = 0.0;
};
[[nodiscard]] Spread spread_of(std::vector<double> values_s);

/// One method over the replications of a stochastic run (time_model.stochastic).
struct MethodReplications {
  std::vector<double> total_s;                                 ///< one per replication
  std::vector<std::array<double, route::kOpKinds>> by_kind_s;  ///< one per replication
  Spread total;
  std::array<Spread, route::kOpKinds> by_kind;
  /// The share of the replications in which `best` would have chosen this method (ranked as it
  /// ranks the deterministic totals; ties to the method simulated first).
  double p_fastest = 0.0;
};

/// One machine of a fleet over a method's run (run/fleet.hpp).
struct AgentAccount {
  int agent = 0;
  int entry = 0;                ///< its fleet entry
  std::string name;             ///< its tractor's name
  double enter_s = 0.0;         ///< when it started its first operation
  double leave_s = 0.0;         ///< when it ended its last
  double busy_s = 0.0;          ///< its operations' durations, summed
  double waiting_s = 0.0;       ///< held for another machine's work
  double idle_s = 0.0;          ///< the makespan less its busy and waiting time
  double worked_m2 = 0.0;
  std::vector<int> lands;       ///< the inner lands it worked, in its order
  bool periphery = false;       ///< it worked the headlands or the ring
  /// A rotary tiller's outcome over the jobs it worked, when the fleet's machines are not all one
  /// tiller (whose outcome is then the method's, over the whole field, as a lone tiller's).
  std::optional<RotaryOutcome> rotary;
};

/// A machine held before one of its operations until another's work let it go on.
struct WaitRecord {
  int agent = 0;
  std::size_t before_op = 0;  ///< the operation it waited to start (an index into the plan)
  double start_s = 0.0, end_s = 0.0;
  std::string why;
};

/// How close the footprints of two machines came, sampled along their paths at uniform progress
/// within each operation and at every event.
struct SeparationReport {
  bool checked = false;
  std::size_t samples = 0;        ///< instants at which two machines were in the field together
  std::size_t overlapping = 0;    ///< of them, those at which two footprints overlap
  std::optional<double> min_distance_m;  ///< the least gap between two footprints (negative: overlap depth)
  double at_s = 0.0;              ///< when
  int agent_a = 0, agent_b = 0;   ///< between which machines
};

/// One peripheral method, simulated.
struct MethodResult {
  plan::Plan plan;
  std::vector<OperationRecord> records;  ///< one per plan operation
  double total_s = 0.0;  ///< when the last operation ended: a fleet's makespan
  std::array<double, route::kOpKinds> time_by_kind_s{};
  std::array<double, route::kOpKinds> count_by_kind{};  ///< weights summed (whole numbers when discrete)
  std::map<std::string, double> turns_by_type;          ///< weights summed per turn type
  AreaAccount area;
  /// The paper's closed form for the same field and method; none for a method the paper has no
  /// formula for.
  std::optional<ClosedForm> closed_form;
  ClearanceReport clearance;
  std::optional<RotaryOutcome> rotary;  ///< for a rotary tiller
  std::size_t events = 0;       ///< events the engine fired
  bool time_monotonic = true;   ///< the clock never went back (checked at every event)
  double theoretical_time_s = 0.0;  ///< plowed area / (b·V1): ASABE EP496's theoretical time
  /// A fleet's run (empty without a fleet): each machine's account, the waits, the separation of
  /// the machines, and the order in which the operations started (indices into the plan).
  std::vector<AgentAccount> agents;
  std::vector<WaitRecord> waits;
  SeparationReport separation;
  std::vector<std::size_t> firing_order;
  /// A stochastic run's replications; the totals above stay the deterministic ones.
  std::optional<MethodReplications> replications;
  [[nodiscard]] double field_efficiency() const { return theoretical_time_s / total_s; }
  /// Effective field capacity over the area actually plowed, ha/h.
  [[nodiscard]] double capacity_ha_h() const {
    return (area.field_m2 - area.unplowed_m2) / 1e4 / (total_s / 3600.0);
  }
};

/// A method `best` could not use, and why.
struct Skipped {
  std::string method;
  plan::Infeasible why;
};

/// The residuals a stochastic run drew from, per noise class (timing::NoiseClass order): how many,
/// and their standard deviation (s; m/s for arc speeds); a class without data has none.
struct NoiseSeries {
  std::size_t residuals = 0;
  double sd = 0.0;
};

struct RunResult {
  std::vector<MethodResult> methods;  ///< the one asked for, or every feasible one for `best`
  /// A stochastic run's noise, one entry per noise class (set by replicate()).
  std::optional<std::array<NoiseSeries, timing::kNoiseClasses>> noise;
  std::vector<Skipped> skipped;
  /// The fastest that works the whole field and, with clearance.mode: error, stays inside it; when
  /// none does, the fastest complete one (the one asked for when not `best`).
  std::size_t chosen = 0;
  [[nodiscard]] const MethodResult& result() const { return methods[chosen]; }
};

/// How much of a run to keep.
struct Options {
  /// Only the totals, breakdowns and accounting matter (sweeps): operations get no paths when the
  /// time model does not read them and clearance is off, and the plan's notes keep their areas but
  /// not their words (PlanInput::note_texts). The numbers are the same either way.
  bool summary_only = false;
  /// Whether a plan fits is all that matters (the headland search): the clearance check stops at
  /// the first operation that leaves, so `leaving` is 0 or 1 and the worst is that one; a lone
  /// machine's plan stops there too (plan::Plan::stopped_leaving), its totals those of the
  /// operations up to it.
  bool first_leaving_only = false;
  /// Only the totals and the choice matter (the driving-angle search): a field of another shape
  /// than the rectangle is not measured for the area it leaves and works twice (a GEOS union of
  /// every strip), so its area account has no notes. The times and the choice are the same.
  bool totals_only = false;
  /// Whether a stochastic scenario's replications are run (the searches, which read only the
  /// deterministic totals, do without, as do sweeps that do not ask for the replications group).
  bool replicate = true;
  /// Threads for the replications (0: one a core); the results do not depend on it.
  unsigned jobs = 1;
};

/// Why a scenario cannot be run: no method can work its field (the method asked for, or every
/// registered one for `best`); each reason names the setting to blame.
class Unworkable : public std::runtime_error {
 public:
  Unworkable(std::string what, std::vector<Skipped> reasons) : std::runtime_error(std::move(what)), reasons_(std::move(reasons)) {}
  [[nodiscard]] const std::vector<Skipped>& reasons() const { return reasons_; }

 private:
  std::vector<Skipped> reasons_;
};

/// Simulates a valid scenario (see scenario::check) to the end: World(s, options).run(). Throws
/// Unworkable when no method can work it. Deterministic: the same scenario gives the same result,
/// bit for bit.
[[nodiscard]] RunResult simulate(const scenario::Scenario& s, const Options& options = {});

/// How `best` ranks a method (the smallest first): a plan that works the whole field before one that
/// does not, then, with clearance.mode: error, one that stays inside it, then the faster (total_s,
/// the method's total or one replication's).
[[nodiscard]] std::tuple<bool, bool, double> choice_rank(const scenario::Scenario& s, const MethodResult& m, double total_s);

/// The planner's input from a scenario.
[[nodiscard]] plan::PlanInput plan_input(const scenario::Scenario& s);

}  // namespace tillsim::run
