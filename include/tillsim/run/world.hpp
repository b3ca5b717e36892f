#pragma once
/// A world you step: a scenario's field, its agents (a tractor with its implement; one for now)
/// working their routes, and the event kernel. Each operation of an agent's route is two events,
/// its start and its end, and the next starts when it ends; `step()` fires one event.
///
/// With `plan.peripheral: best` the world simulates every registered method in turn, in registry
/// order, each on a clock of its own that starts at 0, and its result is the chosen one. The plan
/// of a method is built when its turn comes, once.

#include <memory>
#include <string_view>

#include "tillsim/run/run.hpp"
#include "tillsim/scenario/scenario.hpp"

namespace tillsim::run {

class World {
 public:
  /// Throws Unworkable when no method can work the field (known only once every candidate has
  /// been planned, so the first method that can is simulated at once).
  explicit World(const scenario::Scenario& s, const Options& options = {});
  /// The world reads the scenario as it goes: it must outlive the world, so a temporary cannot.
  World(scenario::Scenario&&, const Options& = {}) = delete;
  World(const scenario::Scenario&&, const Options& = {}) = delete;
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  /// Fires the next event, or, when the method being simulated has none left, finishes it and
  /// starts the next candidate (its first event not yet fired); false when every candidate has run.
  bool step();
  /// Runs to the end.
  void run();
  [[nodiscard]] bool done() const;
  /// The clock of the method being simulated (of the last one, once done), s.
  [[nodiscard]] double now_s() const;
  /// The method being simulated, or, once done, the chosen one.
  [[nodiscard]] std::string_view method() const;
  /// Every method simulated so far, and, once done, the choice.
  [[nodiscard]] const RunResult& result() const;
  [[nodiscard]] RunResult take_result() &&;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tillsim::run
