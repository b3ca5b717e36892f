#include "tillsim/scenario/load.hpp"

#include <stdexcept>

#include "tillsim/plan/plan.hpp"
#include "tillsim/timing/time_model.hpp"

namespace tillsim::scenario {

std::vector<core::KeyProblem> check(const Scenario& s) {
  std::unique_ptr<timing::TimeModel> model;
  try {
    model = timing::make_time_model(s.time_model, s.tractor, s.implement);
  } catch (const std::invalid_argument& e) {
    return {{"time_model.kind", e.what()}};
  }
  return plan::check({s.field, s.tractor, s.implement, s.plan, s.accounting}, *model);
}

}  // namespace tillsim::scenario
