#pragma once
// Private to the run module: one agent working a plan's operations one after another through the
// event kernel. Each operation is two events, its start and its end, and the next starts when it
// ends. The world drives the model's durations through it; each replication of a stochastic run
// drives its own.

#include <cstdint>
#include <vector>

#include "tillsim/des/simulation.hpp"
#include "tillsim/route/operation.hpp"
#include "tillsim/run/run.hpp"

namespace tillsim::run::detail {

class Chain {
 public:
  /// `durations_s[i]` is operation i's, weight applied; the chain writes `records[i]` (sized to the
  /// operations). All three must outlive the chain's events.
  Chain(const std::vector<route::Operation>& ops, const std::vector<double>& durations_s, std::vector<OperationRecord>& records)
      : ops_(&ops), durations_s_(&durations_s), records_(&records) {}

  /// Schedules the first operation's start at 0 on `sim`. Actions capture only (this, i), which
  /// des::Action stores inline, without allocating.
  void start(des::Simulation& sim) {
    if (!ops_->empty()) sim.schedule_at(0.0, (*ops_)[0].agent, "op_start", 0, [this](des::Simulation& k) { op_start(k, 0); });
  }
  /// Events fired so far.
  [[nodiscard]] std::size_t events() const { return events_; }
  /// Whether the clock never went back (checked at every event).
  [[nodiscard]] bool monotonic() const { return monotonic_; }
  /// When the last operation ended (0 for none).
  [[nodiscard]] double end_s() const { return records_->empty() ? 0.0 : records_->back().end_s; }

 private:
  void fired(double t_s) {
    if (t_s < last_s_) monotonic_ = false;
    last_s_ = t_s;
    ++events_;
  }
  void op_start(des::Simulation& k, std::size_t i) {
    fired(k.now());
    OperationRecord& rec = (*records_)[i];
    rec.start_s = k.now();
    rec.agent = (*ops_)[i].agent;
    rec.duration_s = (*durations_s_)[i];
    k.schedule(rec.duration_s, rec.agent, "op_end", static_cast<std::int64_t>(i), [this, i](des::Simulation& k2) { op_end(k2, i); });
  }
  void op_end(des::Simulation& k, std::size_t i) {
    fired(k.now());
    (*records_)[i].end_s = k.now();
    if (i + 1 < ops_->size())
      k.schedule(0.0, (*ops_)[i + 1].agent, "op_start", static_cast<std::int64_t>(i + 1),
                 [this, i](des::Simulation& k2) { op_start(k2, i + 1); });
  }

  const std::vector<route::Operation>* ops_;
  const std::vector<double>* durations_s_;
  std::vector<OperationRecord>* records_;
  std::size_t events_ = 0;
  double last_s_ = 0.0;
  bool monotonic_ = true;
};

}  // namespace tillsim::run::detail
