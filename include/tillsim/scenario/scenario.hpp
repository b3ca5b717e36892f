#pragma once
/// A scenario: plain definition structs in SI units, filled from YAML by scenario::load_file
/// (docs/scenario-schema.md lists every key). Nothing here knows YAML.

#include <functional>
#include <set>
#include <string>
#include <string_view>

#include "tillsim/check/clearance.hpp"
#include "tillsim/field/field.hpp"
#include "tillsim/plan/plan_def.hpp"
#include "tillsim/timing/time_model.hpp"
#include "tillsim/vehicle/vehicle.hpp"

namespace tillsim::scenario {

struct Scenario {
  int schema_version = 1;
  std::string name;
  field::FieldDef field;
  vehicle::TractorDef tractor;
  vehicle::ImplementDef implement;
  plan::PlanDef plan;
  timing::TimeModelDef time_model;
  plan::Accounting accounting = plan::Accounting::discrete;
  check::ClearanceDef clearance;
  /// The key paths the file or an override gave; every other key holds its default. scenario::derive
  /// reads it (what a rotary tiller's setting follows from; the time model a rotary defaults to).
  std::set<std::string, std::less<>> given;
};

/// Whether `s` gave a key, as vehicle::GivenKey asks it.
[[nodiscard]] inline auto given_key(const Scenario& s) {
  return [&s](std::string_view key_path) { return s.given.count(key_path) != 0; };
}

}  // namespace tillsim::scenario
