#pragma once
/// A scenario: plain definition structs in SI units, filled from YAML by scenario::load_file
/// (docs/scenario-schema.md lists every key). Nothing here knows YAML.

#include <string>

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
};

}  // namespace tillsim::scenario
