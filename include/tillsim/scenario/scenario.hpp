#pragma once
/// A scenario: plain definition structs in SI units, filled from YAML by scenario::load_file
/// (docs/scenario-schema.md lists every key). Nothing here knows YAML.

#include <functional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tillsim/check/clearance.hpp"
#include "tillsim/core/subject.hpp"
#include "tillsim/field/field.hpp"
#include "tillsim/plan/plan_def.hpp"
#include "tillsim/timing/time_model.hpp"
#include "tillsim/vehicle/vehicle.hpp"

namespace tillsim::scenario {

/// One entry of `fleet:`: `count` identical machines, each the scenario's own tractor and implement
/// with the entry's keys set over them (scenario::machines resolves them).
struct FleetEntry {
  int count = 1;
  /// The entry's keys as scenario key paths ("tractor.min_turn_radius_m") and the text given, in
  /// the order written.
  std::vector<std::pair<std::string, std::string>> keys;
};
/// The most machines a fleet may hold.
inline constexpr int kMaxMachines = 16;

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
  /// Several machines sharing the field; empty: the scenario's one tractor and implement.
  std::vector<FleetEntry> fleet;
  /// The members the file or an override gave (a key in other units gives its SI member); every
  /// other member holds its default. scenario::derive reads it (what a rotary tiller's setting
  /// follows from; the time model a rotary defaults to).
  std::set<core::Subject> given;
};

/// Whether `s` gave a member, as vehicle::GivenKey asks it.
[[nodiscard]] inline auto given_key(const Scenario& s) {
  return [&s](const core::Subject& member) { return s.given.count(member) != 0; };
}
/// Whether `s` gave the member `m`: was_given(s, &vehicle::ImplementDef::pitch_m). The member must
/// be declared in its section's struct itself: a member of a base (TimeModelDef's measured times)
/// names the base, so ask `s.given.count(core::Subject::member<Section>(m))` for those.
template <class Owner, class T>
[[nodiscard]] bool was_given(const Scenario& s, T Owner::*m) {
  return s.given.count(core::Subject::of(m)) != 0;
}

}  // namespace tillsim::scenario
