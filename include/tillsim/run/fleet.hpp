#pragma once
/// Several machines on one field (scenario `fleet:`). Each machine's plan is the method's plan of
/// the whole field for that machine; the machines share it out:
///
/// - The inner lands (the same lands for every machine, as they share one working width) go to
///   the machines by plan.fleet_assignment: `balanced`, contiguous blocks, the first machine's the
///   westmost, chosen so that the latest expected end of a block (each machine's own times, from
///   its entry) is as early as it can be; `round_robin`, land k to machine (k − 1) mod N. A land has
///   one machine, so no two ever work in the same land.
/// - The periphery (headland strips or the ring), which borders every land, is worked after every
///   land is done, by one machine: the one whose inner work is expected to end last (ties to the
///   first machine), so that none waits parked in a headland beside lands still being worked. A
///   machine whose lands end before the others' would wait for them, as an event of its own. The
///   ring's laps run round all four sides, so they are not split between machines. A machine whose
///   work is done leaves the field (its road is not modelled, as the paper's tractor's is not).
/// - Machine k enters at k × plan.fleet_entry_interval_s, at the start pose of its first operation;
///   between two of its jobs that its own plan does not join, it transfers (the shortest forward
///   path at its turning radius) from where it is to where the next one starts.
/// - The machines' footprints are compared along their paths at every event and at uniform
///   progress within each operation, every clearance.step_m of path (SeparationReport).

#include <memory>
#include <variant>
#include <vector>

#include "tillsim/des/simulation.hpp"
#include "tillsim/plan/method.hpp"
#include "tillsim/plan/plan.hpp"
#include "tillsim/run/run.hpp"
#include "tillsim/scenario/load.hpp"
#include "tillsim/scenario/scenario.hpp"
#include "tillsim/timing/time_model.hpp"

namespace tillsim::run {

/// The rule of the work sharing, as the outputs state it.
inline constexpr const char* kFleetRule =
    "inner lands by plan.fleet_assignment (balanced: contiguous blocks, the first machine's westmost, the latest expected "
    "end as early as it can be; round_robin: land k to machine (k-1) mod N), one machine to a land; the headlands or ring "
    "after every land is done, by the machine whose inner work ends last; machine k enters at k times "
    "plan.fleet_entry_interval_s at its first operation's start; transfers between jobs its own plan does not join";

/// One method shared out among the machines, ready to drive.
struct FleetPlan {
  std::vector<std::vector<route::Operation>> ops;  ///< per machine, in its order; op.agent set
  std::vector<std::size_t> gate;                   ///< per machine: the operation that waits for every land (ops.size(): none)
  std::vector<double> enter_s;                     ///< per machine
  std::vector<std::vector<int>> lands;             ///< per machine
  int periphery_agent = -1;
  /// The first machine's plan of the whole field (its areas and counts), with the notes (areas
  /// left and worked twice, flags, turns driven otherwise) of the jobs the machines work, each
  /// job's from its own machine's plan: the same as that plan's when every machine's says the same,
  /// else each entry's part named `fleet[K]'s plan: ...`.
  plan::Plan base;
  /// Per machine: of its jobs, the area its plan leaves unplowed and works twice.
  std::vector<double> unplowed_m2, plowed_twice_m2;
};

/// Shares `method` out among `machines` (scenario::machines), each priced by its model. Infeasible
/// when a machine's plan cannot be built or the machines' plans have different lands.
[[nodiscard]] std::variant<FleetPlan, plan::Infeasible> plan_fleet(const scenario::Scenario& s, const plan::PlanInput& in,
                                                                   const plan::PeripheralMethod& method,
                                                                   const std::vector<scenario::Machine>& machines,
                                                                   const std::vector<std::unique_ptr<timing::TimeModel>>& models);

/// Drives a FleetPlan through an event kernel with the given durations (per machine, per
/// operation, weight applied), writing records in the plan's order of machines and operations.
class FleetDriver {
 public:
  FleetDriver(const FleetPlan& plan, const std::vector<std::vector<double>>& durations_s);
  /// Schedules every machine's entry on `sim`.
  void start(des::Simulation& sim);
  [[nodiscard]] std::size_t events() const { return events_; }
  [[nodiscard]] double end_s() const { return end_s_; }
  /// Whether the clock never went back (checked at every event).
  [[nodiscard]] bool monotonic() const { return monotonic_; }
  /// Per machine, per operation.
  [[nodiscard]] const std::vector<std::vector<OperationRecord>>& records() const { return records_; }
  [[nodiscard]] const std::vector<WaitRecord>& waits() const { return waits_; }
  /// (machine, operation) in the order the operations started.
  [[nodiscard]] const std::vector<std::pair<int, std::size_t>>& started() const { return started_; }

 private:
  void op_start(des::Simulation& k, std::uint32_t a, std::uint32_t i);
  void op_end(des::Simulation& k, std::uint32_t a, std::uint32_t i);

  const FleetPlan* plan_;
  const std::vector<std::vector<double>>* durations_s_;
  std::vector<std::vector<OperationRecord>> records_;
  std::vector<WaitRecord> waits_;
  std::vector<std::pair<int, std::size_t>> started_;
  std::vector<std::size_t> inner_left_;  ///< per machine: inner operations still to end
  std::size_t machines_with_inner_ = 0;
  int waiting_ = -1;                     ///< the machine held at its gate
  std::size_t events_ = 0;
  double end_s_ = 0.0;
  double last_s_ = 0.0;
  bool monotonic_ = true;
  void fired(double t_s) {
    if (t_s < last_s_) monotonic_ = false;
    last_s_ = t_s;
    ++events_;
  }
};

/// The footprints of every pair of machines along their records (SeparationReport).
[[nodiscard]] SeparationReport check_separation(const FleetPlan& plan, const std::vector<std::vector<OperationRecord>>& records,
                                                const std::vector<scenario::Machine>& machines, double step_m);

}  // namespace tillsim::run
