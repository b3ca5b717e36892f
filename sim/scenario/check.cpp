#include "tillsim/scenario/load.hpp"

#include <stdexcept>

#include <fmt/format.h>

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
  auto problems = plan::check({s.field, s.tractor, s.implement, s.plan, s.accounting}, *model);
  if (s.tractor.rear_overhang_m >= s.tractor.length_m)
    problems.push_back({"tractor.rear_overhang_m", fmt::format("must be less than tractor.length_m ({:g} m), got {:g} m",
                                                               s.tractor.length_m, s.tractor.rear_overhang_m)});
  return problems;
}

}  // namespace tillsim::scenario
