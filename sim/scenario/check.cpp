#include "tillsim/scenario/load.hpp"

#include <algorithm>
#include <stdexcept>

#include "tillsim/plan/plan.hpp"
#include "tillsim/timing/time_model.hpp"
#include "tillsim/vehicle/rotary_tiller.hpp"

namespace tillsim::scenario {

std::vector<core::KeyProblem> derive(Scenario& s) {
  using vehicle::ImplementDef;
  // Reset what may have been derived before (a sweep or an override changed a key since).
  const ImplementDef defaults;
  if (!was_given(s, &ImplementDef::speed_m_s)) s.implement.speed_m_s = defaults.speed_m_s;
  if (!was_given(s, &ImplementDef::rotor_rpm)) s.implement.rotor_rpm = defaults.rotor_rpm;
  if (!was_given(s, &ImplementDef::pitch_m)) s.implement.pitch_m = defaults.pitch_m;
  if (!was_given(s, &timing::TimeModelDef::kind))
    s.time_model.kind = vehicle::is_rotary(s.implement) ? "kinematic" : timing::TimeModelDef{}.kind;
  auto problems = vehicle::resolve_rotary(s.implement, given_key(s));
  // The soil is read only by a rotary tiller's soil outcomes.
  if (!vehicle::is_rotary(s.implement) && was_given(s, &field::FieldDef::soil))
    problems.push_back({core::Subject::of(&field::FieldDef::soil), "is read only for a rotary tiller (implement.kind: rotary_tiller)"});
  return key_problems(problems);
}

std::vector<core::KeyProblem> check(const Scenario& s) {
  std::unique_ptr<timing::TimeModel> model;
  try {
    model = timing::make_time_model(s.time_model, s.tractor, s.implement);
  } catch (const std::invalid_argument& e) {
    return key_problems({{core::Subject::of(&timing::TimeModelDef::kind), e.what()}});
  }
  const plan::PlanInput in{s.field, s.tractor, s.implement, s.plan, s.accounting};
  if (auto geometry = plan::check_geometry(in); !geometry.empty()) return key_problems(geometry);
  auto problems = key_problems(plan::check_methods(in, *model));
  // Several methods that cannot work the field (`best`): by key, each message once.
  if (problems.size() > 1) {
    std::stable_sort(problems.begin(), problems.end(), [](const auto& a, const auto& b) { return a.key_path < b.key_path; });
    problems.erase(std::unique(problems.begin(), problems.end(), [](const auto& a, const auto& b) { return a.message == b.message; }),
                   problems.end());
  }
  return problems;
}

}  // namespace tillsim::scenario
