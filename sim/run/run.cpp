#include "tillsim/run/run.hpp"

#include "tillsim/run/world.hpp"

namespace tillsim::run {

plan::PlanInput plan_input(const scenario::Scenario& s) { return {s.field, s.tractor, s.implement, s.plan, s.accounting, s.clearance.margin_m}; }

RunResult simulate(const scenario::Scenario& s, const Options& options) {
  World world(s, options);
  world.run();
  return std::move(world).take_result();
}

}  // namespace tillsim::run
