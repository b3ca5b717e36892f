// Values a hostile or careless user gives that the loader once accepted, mislocated or explained
// badly: control characters in text, an empty fleet, fleets that run refuses, huge sweep ranges and
// keys that change nothing. Each expected line and column is counted by hand in the text of the
// test (1-based); each limit is the one the loader documents (docs/scenario-schema.md).
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "diagnostics_of.hpp"
#include "tillsim/scenario/load.hpp"

namespace tillsim::scenario {
namespace {

using testing::diagnostics;
using testing::sweep_diagnostics;
using testing::usage_error;

const std::string kField = "schema_version: 1\nfield: {width_m: 50, length_m: 200}\n";

// A control character in a text value (a name, a feature, a path): refused at the value, named as
// U+XXXX, whatever front end gave it. YAML's double-quoted escapes \x01, \e and \0 make U+0001,
// U+001B and U+0000.
TEST(HostileText, AControlCharacterInANameIsRefusedAtTheValue) {
  // `name: "` is 6 characters: the value starts in column 7; "ab" puts the character at byte 3.
  EXPECT_EQ(diagnostics(kField + "name: \"ab\\x01\"\n"),
            std::vector<std::string>{"s.yaml:3:7: name: must not hold control characters (got U+0001 at byte 3)"});
  EXPECT_EQ(diagnostics(kField + "name: \"\\e[31mred\"\n"),
            std::vector<std::string>{"s.yaml:3:7: name: must not hold control characters (got U+001B at byte 1)"});
  EXPECT_EQ(diagnostics(kField + "name: \"a\\0b\"\n"),
            std::vector<std::string>{"s.yaml:3:7: name: must not hold control characters (got U+0000 at byte 2)"});
  // DEL and C1 (U+0085, NEL: C2 85, written as its bytes: yaml-cpp makes YAML's \\N a lone 0x85) too; a block scalar's line feed as well (`name: |` at 3:7).
  EXPECT_EQ(diagnostics(kField + "name: \"\\x7f\"\n"),
            std::vector<std::string>{"s.yaml:3:7: name: must not hold control characters (got U+007F at byte 1)"});
  EXPECT_EQ(diagnostics(kField + "name: \"\xC2\x85\"\n"),
            std::vector<std::string>{"s.yaml:3:7: name: must not hold control characters (got U+0085 at byte 1)"});
  EXPECT_EQ(diagnostics(kField + "name: |\n  two\n  lines\n"),
            std::vector<std::string>{"s.yaml:3:7: name: must not hold control characters (got U+000A at byte 4)"});
  // Every text key: the tractor's name (`tractor: {name: ` is 16 characters), a fleet entry's, the
  // boundary's feature and CRS, a file's path.
  EXPECT_EQ(diagnostics(kField + "tractor: {name: \"\\e\"}\n"),
            std::vector<std::string>{"s.yaml:3:17: tractor.name: must not hold control characters (got U+001B at byte 1)"});
  EXPECT_EQ(diagnostics(kField + "fleet: [{tractor: {name: \"\\x01\"}}]\n"),
            std::vector<std::string>{
                "s.yaml:3:26: fleet[0].tractor.name: must not hold control characters (got U+0001 at byte 1)"});
  EXPECT_EQ(diagnostics("schema_version: 1\nfield: {boundary_file: \"a\\x01.geojson\"}\n"),
            std::vector<std::string>{"s.yaml:2:24: field.boundary_file: must not hold control characters (got U+0001 at byte 2)"});
  EXPECT_EQ(diagnostics(kField + "time_model: {stochastic: {replications: 2, data: \"\\t\"}}\n"),
            std::vector<std::string>{
                "s.yaml:3:50: time_model.stochastic.data: must not hold control characters (got U+0009 at byte 1)"});
  // A name key: an enumeration holding one is told so rather than listed the allowed names.
  EXPECT_EQ(diagnostics(kField + "plan: {peripheral: \"mixed\\e\"}\n"),
            std::vector<std::string>{"s.yaml:3:20: plan.peripheral: must not hold control characters (got U+001B at byte 6)"});
  // Printable text beyond ASCII stays welcome: é, U+00A0 (the first after C1), 耕.
  EXPECT_EQ(load_string(kField + "name: \"caf\xC3\xA9\xC2\xA0\xE8\x80\x95\"\n", "s.yaml").name, "caf\xC3\xA9\xC2\xA0\xE8\x80\x95");
}

TEST(HostileText, AControlCharacterThroughSetIsAUsageErrorShownEscaped) {
  // The override's own text is quoted with its characters escaped, so none reaches the terminal.
  EXPECT_EQ(usage_error(kField, {"name=a\x1b[2J"}), "--set name=a\\x1b[2J: must not hold control characters (got U+001B at byte 2)");
  EXPECT_EQ(usage_error(kField, {"tractor.name=\x7f"}),
            "--set tractor.name=\\x7f: must not hold control characters (got U+007F at byte 1)");
  EXPECT_EQ(usage_error(kField, {"tractor.name=\xC2\x9B"}),
            "--set tractor.name=\\u009b: must not hold control characters (got U+009B at byte 1)");
}

TEST(HostileText, AControlCharacterInASweepIsRefusedAtTheValue) {
  const std::string head = "schema_version: 1\nscenario: " + std::string(TILLSIM_SOURCE_DIR) + "/scenarios/paper/default.yaml\n";
  // `name: "` 6 characters, `set: {tractor.name: ` 20, `axes: {tractor.name: [` 22.
  EXPECT_EQ(sweep_diagnostics(head + "name: \"\\e\"\naxes: {ratio: [1]}\n"),
            std::vector<std::string>{"w.yaml:3:7: name: must not hold control characters (got U+001B at byte 1)"});
  EXPECT_EQ(sweep_diagnostics(head + "set: {tractor.name: \"\\x01\"}\naxes: {ratio: [1]}\n"),
            std::vector<std::string>{"w.yaml:3:21: set.tractor.name: must not hold control characters (got U+0001 at byte 1)"});
  EXPECT_EQ(sweep_diagnostics(head + "axes: {tractor.name: [a, \"b\\x01\"]}\n"),
            std::vector<std::string>{"w.yaml:3:26: axes.tractor.name: must not hold control characters (got U+0001 at byte 2)"});
  // `scenario: "` is 11 characters.
  EXPECT_EQ(sweep_diagnostics("schema_version: 1\nscenario: \"a\\x01.yaml\"\naxes: {ratio: [1]}\n"),
            std::vector<std::string>{"w.yaml:2:11: scenario: must not hold control characters (got U+0001 at byte 2)"});
}

TEST(HostileText, KeysAndGroupsAreQuotedEscaped) {
  // A repeated key that holds a control character is quoted with it escaped (\e at 3:1 and 4:1).
  EXPECT_EQ(diagnostics(kField + "\"\\e\": 1\n\"\\e\": 2\n"),
            (std::vector<std::string>{"s.yaml:3:1: \\x1b: unknown key '\\x1b'",
                                      "s.yaml:4:1: \\x1b: duplicate key '\\x1b' (first at line 3)"}));
  const std::string head = "schema_version: 1\nscenario: " + std::string(TILLSIM_SOURCE_DIR) + "/scenarios/paper/default.yaml\n";
  EXPECT_EQ(sweep_diagnostics(head + "axes: {ratio: [1]}\noutputs: [\"\\e\"]\n"),
            std::vector<std::string>{"w.yaml:4:11: outputs: unknown group '\\x1b' (groups: totals, breakdown, closed_form, "
                                     "efficiency, methods, clearance, replications)"});
}

// What `run` refuses of a fleet's machines, the load refuses, located: each machine is checked as
// it runs, with its own tractor, implement and time model. Such fleets once loaded and then
// stopped `run` with exit 1 and no location.
TEST(HostileFleet, WhatRunRefusesOfAMachineTheLoadRefusesAtItsKey) {
  // Tillers work no reverse runs, which the mixed method's corners are (`plan: {` at 3:1, its key
  // peripheral at 3:8). Every machine alike: the scenario's problem, said once.
  const std::string mixed = kField + "plan: {peripheral: mixed}\n";
  const std::string refusal = "the mixed method works the headland corners with reverse-plowing runs, which tillsim refuses "
                              "for a rotary tiller (a rotary works forward only); semi_continuous has none";
  EXPECT_EQ(diagnostics(mixed + "fleet: [{count: 2, implement: {kind: rotary_tiller}}]\n"),
            std::vector<std::string>{"s.yaml:3:8: plan.peripheral: " + refusal});
  // One machine of two: at its entry, which is what differs (`fleet: [{count: 1}, ` puts it at 4:21).
  EXPECT_EQ(diagnostics(mixed + "fleet: [{count: 1}, {implement: {kind: rotary_tiller}}]\n"),
            std::vector<std::string>{"s.yaml:4:21: fleet[1]: plan.peripheral: " + refusal});
  // `best` finds the method every machine can work (semi_continuous).
  EXPECT_NO_THROW((void)load_string(kField + "plan: {peripheral: best}\nfleet: [{count: 1}, {implement: {kind: rotary_tiller}}]\n", "s.yaml"));
  // A tractor that cannot drive the continuous method's 3.5 m arcs, priced by paths (kinematic),
  // at its entry (5:21).
  EXPECT_EQ(diagnostics(kField + "plan: {peripheral: continuous}\ntime_model: {kind: kinematic}\n"
                                 "fleet: [{count: 1}, {tractor: {min_turn_radius_m: 5}}]\n"),
            std::vector<std::string>{"s.yaml:5:21: fleet[1]: plan.arc_radius_m: arc tighter than the tractor can turn: "
                                     "plan.arc_radius_m = 3.5 m < tractor.min_turn_radius_m = 5 m; the kinematic time model "
                                     "prices the arcs as driven"});
  // A machine's own sizes (its rear overhang past its length) at the key its entry gives (5:15).
  EXPECT_EQ(diagnostics(kField + "fleet:\n  - {count: 1}\n  - tractor: {rear_overhang_m: 4}\n"),
            std::vector<std::string>{"s.yaml:5:15: fleet[1].tractor.rear_overhang_m: must be less than tractor.length_m "
                                     "(3.02 m), got 4 m"});
}

TEST(HostileFleet, AnEmptyFleetSaysItListsNoMachine) {
  // `fleet: []` is a list, only an empty one: the message says so, at the key (line 3, column 1).
  EXPECT_EQ(diagnostics(kField + "fleet: []\n"),
            std::vector<std::string>{"s.yaml:3:1: fleet: must list at least one machine, each a map of count, tractor and "
                                     "implement (got an empty list)"});
  // Not a list at all keeps its own message.
  EXPECT_EQ(diagnostics(kField + "fleet: 2\n"),
            std::vector<std::string>{"s.yaml:3:1: fleet: must be a list of machines, each a map of count, tractor and "
                                     "implement (got 2)"});
}

// A sweep's size is the product of its axes' counts, each range's count worked out from its
// from, to and step (or count) before any value is made: three ranges of 9·10⁶ values are refused
// at once. Their values are each out of their key's range (headland ≤ 1000 m, sides ≤ 10000 m), so
// a reader that made the values first would report those and never the product.
TEST(HostileSweep, TheProductOfTheAxesIsCheckedBeforeAnyValueIsMade) {
  const std::string head = "schema_version: 1\nscenario: " + std::string(TILLSIM_SOURCE_DIR) + "/scenarios/paper/default.yaml\n";
  // (9·10⁶)³ = 7.29·10²⁰ points; `axes:` at 3:1.
  EXPECT_EQ(sweep_diagnostics(head + "axes:\n  field.headland_m: {from: 1, to: 9000000, step: 1}\n"
                                     "  field.width_m: {from: 1, to: 9000000, step: 1}\n"
                                     "  field.length_m: {from: 1, to: 9e6, count: 9e6}\n"),
            std::vector<std::string>{"w.yaml:3:1: axes: 7.29e+20 points; a sweep holds at most 1e+08"});
  // A list counts its items: 2 × 10⁸ (a range of 10⁸ values, more than an axis holds, is refused by itself).
  EXPECT_EQ(sweep_diagnostics(head + "axes:\n  plan.peripheral: [mixed, back]\n  field.headland_m: {from: 1, to: 1e7, step: 1}\n"
                                     "  field.width_m: {from: 1, to: 10, step: 1}\n"),
            std::vector<std::string>{"w.yaml:3:1: axes: 200000000 points; a sweep holds at most 1e+08"});
  // Within the limit the values are made and judged as before: 1001 m is the first headland over 1000 m.
  EXPECT_EQ(sweep_diagnostics(head + "axes:\n  field.headland_m: {from: 1, to: 2000, step: 1}\n"),
            std::vector<std::string>{"w.yaml:4:3: axes.field.headland_m: must be ≤ 1000 (got 1001)"});
  // An axis's own limit, 10⁷ values, from the arithmetic too: (10⁷ − 0)/1 + 1 values, stated
  // exactly (the step's value at 4:48).
  EXPECT_EQ(sweep_diagnostics(head + "axes:\n  clearance.margin_m: {from: 0, to: 1e7, step: 1}\n"),
            std::vector<std::string>{"w.yaml:4:48: axes.clearance.margin_m.step: gives 10000001 values; an axis holds at most 1e+07"});
}

// Keys that change nothing in the scenario given are named, one warning line per reason, as the
// keys of the other time model always were.
TEST(UnreadKeys, KeysOfAGisFileAFleetAMethodOrTheClearanceCheckAreNamedWhereNothingReadsThem) {
  const auto warnings = [](const std::string& yaml, const std::vector<std::string>& axes = {}) {
    return unread_keys_warnings(load_string(yaml, "s.yaml"), axes);
  };
  using Lines = std::vector<std::string>;
  EXPECT_EQ(warnings(kField), Lines{});
  // The CRS and the feature choose and project a GIS file's boundary: nothing reads them without one.
  EXPECT_EQ(warnings("schema_version: 1\nfield: {width_m: 50, length_m: 200, crs: EPSG:32652, boundary_feature: plot 3}\n"),
            Lines{"warning: field.boundary_feature, field.crs are read only with field.boundary_file (they choose a GIS file's "
                  "feature and its projection); this scenario's field is given by length_m and width_m, so they change nothing"});
  EXPECT_EQ(warnings("schema_version: 1\nfield: {boundary_m: [[0, 0], [50, 0], [50, 200], [0, 200]], crs: EPSG:3857}\n"),
            Lines{"warning: field.crs is read only with field.boundary_file (they choose a GIS file's feature and its "
                  "projection); this scenario's field is given by field.boundary_m, so it changes nothing"});
  // A fleet's keys without a fleet of two machines or more; an axis of fleet.count makes one.
  const std::string fleet_keys = kField + "plan: {fleet_assignment: round_robin, fleet_entry_interval_s: 60}\n";
  EXPECT_EQ(warnings(fleet_keys),
            Lines{"warning: plan.fleet_assignment, plan.fleet_entry_interval_s are read only for a fleet of two machines or "
                  "more (fleet:); this scenario has one machine, so they change nothing"});
  EXPECT_EQ(warnings(fleet_keys + "fleet: [{count: 1}]\n"), warnings(fleet_keys));
  EXPECT_EQ(warnings(fleet_keys + "fleet: [{count: 2}]\n"), Lines{});
  EXPECT_EQ(warnings(fleet_keys, {"fleet.count"}), Lines{});
  // A method's own keys under another method (the default semi_continuous); `best` runs every
  // method, and so does a sweep with an axis of plan.peripheral.
  const std::string method_keys = kField + "plan: {mixed_headland_strips: 1, arc_radius_m: 4}\ntime_model: {arc_speed_m_s: 0.9}\n";
  EXPECT_EQ(warnings(method_keys),
            (Lines{"warning: plan.mixed_headland_strips is read only by the mixed method; this scenario's is semi_continuous "
                   "(plan.peripheral), so it changes nothing",
                   "warning: plan.arc_radius_m is read only by the continuous method; this scenario's is semi_continuous "
                   "(plan.peripheral), so it changes nothing",
                   "warning: time_model.arc_speed_m_s is read only by the continuous method; this scenario's is "
                   "semi_continuous (plan.peripheral), so it changes nothing"}));
  EXPECT_EQ(warnings(kField + "plan: {peripheral: best, mixed_headland_strips: 1, arc_radius_m: 4}\n"), Lines{});
  EXPECT_EQ(warnings(method_keys, {"plan.peripheral"}), Lines{});
  EXPECT_EQ(warnings(kField + "plan: {peripheral: mixed, corner_distance: physical}\n"),
            Lines{"warning: plan.corner_distance is read only by the semi_continuous method; this scenario's is mixed "
                  "(plan.peripheral), so it changes nothing"});
  // The sampled clearance check's step without a clearance check.
  EXPECT_EQ(warnings(kField + "clearance: {mode: off, step_m: 0.05}\n"),
            Lines{"warning: clearance.step_m is read only when the clearance is checked; this scenario's clearance.mode is "
                  "off, so it changes nothing"});
  EXPECT_EQ(warnings(kField + "clearance: {mode: off, step_m: 0.05}\n", {"clearance.mode"}), Lines{});
  // The time model's own, as before, beside them.
  EXPECT_EQ(warnings(kField + "tractor: {cusp_s: 3}\nclearance: {mode: off, step_m: 0.05}\n"),
            (Lines{"warning: tractor.cusp_s is read only by the kinematic time model; this scenario's is paper "
                   "(time_model.kind), so it changes nothing",
                   "warning: clearance.step_m is read only when the clearance is checked; this scenario's clearance.mode is "
                   "off, so it changes nothing"}));
}

}  // namespace
}  // namespace tillsim::scenario
