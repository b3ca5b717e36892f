#include "tillsim/scenario/load.hpp"

#include <cmath>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include <gtest/gtest.h>

#include "diagnostics_of.hpp"
#include "tillsim/timing/time_model.hpp"
#include "tillsim/turn/turn_type.hpp"

// Every expected message, line and column below is written by hand from the fixture text
// (tests/data/bad/*.yaml and the inline YAML): lines and columns are counted 1-based in the file,
// the key's own position for any problem with its value; numbers are the defaults of the
// definition structs or the values written in the YAML.

namespace tillsim::scenario {
namespace {

const std::string kBad = std::string(TILLSIM_SOURCE_DIR) + "/tests/data/bad/";

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += (s.empty() ? "" : "\n") + l;
  return s;
}

using testing::diagnostics;

/// The same for a fixture of tests/data/bad; "FILE" in `expected` stands for the fixture's path.
void expect_fixture(const std::string& name, std::vector<std::string> expected) {
  const std::string path = kBad + name;
  for (auto& e : expected) e.replace(0, 4, path);
  try {
    (void)load_file(path);
    ADD_FAILURE() << name << ": no InputError";
  } catch (const core::InputError& e) {
    std::vector<std::string> got;
    for (const auto& d : e.diagnostics()) got.push_back(d.str());
    EXPECT_EQ(got, expected) << name;
    EXPECT_EQ(std::string(e.what()), join(expected)) << name;
  }
}

/// The UsageError message of a load with overrides.
std::string usage_error(const std::string& yaml, const std::vector<std::string>& sets) {
  std::vector<Override> overrides;
  for (const auto& s : sets) overrides.push_back(parse_override(s));
  try {
    (void)load_string(yaml, "s.yaml", overrides);
  } catch (const core::UsageError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no UsageError";
  return {};
}

const std::string kMinimal = "schema_version: 1\nfield:\n  length_m: 200\n  width_m: 50\n";

// ---------------------------------------------------------------------------------------------
// One fixture per error class.

TEST(LoadFile, MissingFileCannotBeOpened) {
  try {
    (void)load_file(kBad + "no_such_file.yaml");
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].line, 0);
    EXPECT_STREQ(e.what(), (kBad + "no_such_file.yaml: cannot open: No such file or directory").c_str());
  }
}

TEST(LoadFile, DirectoryCannotBeOpened) {
  try {
    (void)load_file(kBad);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), (kBad + ": cannot open: is a directory, not a file").c_str());
  }
}

TEST(LoadFile, SyntaxErrorIsOneDiagnosticAtTheParsersPosition) {
  // The flow map opened on line 3 is still open at line 4; yaml-cpp stops at that line's ':' (column 10).
  expect_fixture("syntax_error.yaml", {"FILE:4:10: syntax error: end of map flow not found"});
}

TEST(LoadFile, EmptyFileIsOneErrorWithoutPosition) {
  expect_fixture("empty.yaml", {"FILE: empty scenario: expected a map of keys starting with 'schema_version: 1'"});
}

TEST(LoadFile, TopLevelMustBeAMap) {
  expect_fixture("not_a_map.yaml", {"FILE:2:1: the top level must be a map of keys (got a sequence)"});
}

TEST(LoadFile, SecondDocumentIsAnError) {
  expect_fixture("two_documents.yaml", {"FILE:5:1: a scenario file holds one YAML document (found a second one)"});
}

TEST(LoadFile, UnknownKeysSuggestOnlyCloseNames) {
  expect_fixture("unknown_key.yaml", {
                                         "FILE:6:3: field.headlnd_m: unknown key 'headlnd_m' (did you mean 'headland_m'?)",
                                         "FILE:7:3: field.colour: unknown key 'colour'",
                                     });
}

TEST(LoadFile, UnknownSectionSuggestsTheSectionAndItsRequiredKeysAreMissing) {
  expect_fixture("unknown_section.yaml", {
                                             "FILE:1:1: field.length_m: required key is missing",
                                             "FILE:1:1: field.width_m: required key is missing",
                                             "FILE:3:1: fild: unknown key 'fild' (did you mean 'field'?)",
                                         });
}

TEST(LoadFile, DuplicateKeyNamesTheFirstLine) {
  expect_fixture("duplicate_key.yaml", {"FILE:6:3: field.width_m: duplicate key 'width_m' (first at line 5)"});
}

TEST(LoadFile, WrongTypes) {
  expect_fixture("wrong_type.yaml", {
                                        "FILE:4:3: field.length_m: must be a finite number > 0 (got a map)",
                                        "FILE:5:3: field.width_m: must be a finite number > 0 (got a sequence)",
                                        "FILE:6:1: tractor: must be a map of keys (got Ford NAA)",
                                    });
}

TEST(LoadFile, NonNumbers) {
  expect_fixture("not_a_number.yaml", {
                                          "FILE:4:3: field.length_m: must be a finite number > 0 (got 200 m)",
                                          "FILE:5:3: field.width_m: must be a finite number > 0 (got fifty)",
                                      });
}

TEST(LoadFile, NullValueIsReportedAtItsKey) {
  // yaml-cpp puts the null value's mark on the next token (6:1); the key is at 5:3.
  expect_fixture("null_value.yaml", {"FILE:5:3: field.width_m: must be a finite number > 0 (got no value)"});
}

TEST(LoadFile, MissingRequiredKeysAtTheParentOrTheTop) {
  expect_fixture("missing_required.yaml", {
                                              "FILE:1:1: schema_version: required key is missing",
                                              "FILE:3:1: field.width_m: required key is missing",
                                          });
}

TEST(LoadFile, OutOfRange) {
  // `turn_u: {` is 11 characters, so slope_s_per_m starts in column 12.
  expect_fixture("out_of_range.yaml", {
                                          "FILE:5:3: field.width_m: must be a finite number > 0 (got -3)",
                                          "FILE:7:3: time_model.transfer_speed_m_s: must be a finite number ≥ 0 (got -1)",
                                          "FILE:8:3: time_model.arc_speed_m_s: must be a finite number > 0 (got 0)",
                                          "FILE:9:12: time_model.turn_u.slope_s_per_m: must be a finite number (got .nan)",
                                      });
}

TEST(LoadFile, BadEnumeratorsListTheAllowedValues) {
  expect_fixture("bad_enum.yaml", {
                                      "FILE:7:3: implement.kind: must be one of moldboard_plow, rotary_tiller (got chisel_plow)",
                                      "FILE:9:3: plan.peripheral: must be one of mixed, back, semi_continuous, "
                                      "continuous, best (got spiral)",
                                      "FILE:10:3: plan.pass_rounding: must be one of ceil, nearest (got floor)",
                                      "FILE:11:1: accounting: must be one of discrete, fractional (got exact)",
                                  });
}

TEST(LoadFile, BadIntegers) {
  expect_fixture("bad_integer.yaml", {
                                         "FILE:2:1: schema_version: must be 1 (got 2)",
                                         "FILE:7:3: plan.mixed_headland_strips: must be 1 or 2 (got 1.5)",
                                     });
}

TEST(LoadFile, EveryProblemOfTheFileAtOnceInFileOrder) {
  expect_fixture("many_errors.yaml", {
                                         "FILE:3:1: field.width_m: required key is missing",
                                         "FILE:4:3: field.length_m: must be a finite number > 0 (got 0)",
                                         "FILE:5:3: field.widht_m: unknown key 'widht_m' (did you mean 'width_m'?)",
                                         "FILE:6:3: field.length_m: duplicate key 'length_m' (first at line 4)",
                                         "FILE:8:3: tractor.min_turn_radius_m: must be a finite number > 0 (got small)",
                                         "FILE:9:1: implement: must be a map of keys (got a sequence)",
                                         "FILE:11:3: plan.inner_pattern: must be one of gathering, casting (got spiral)",
                                         "FILE:12:3: plan.section_m: must be a finite number > 0 (got no value)",
                                     });
}

// Lists owned by other modules are spelled from their own functions.
TEST(LoadString, TurnPolicyAndTimeModelKindListTheirModulesNames) {
  std::string policies, kinds;
  for (const auto& n : turn::TurnPolicy::names()) policies += (policies.empty() ? "" : ", ") + n;
  for (const auto& n : timing::time_model_kinds()) kinds += (kinds.empty() ? "" : ", ") + n;
  const auto one_of = [](const std::string& list) {
    return list.find(',') == std::string::npos ? "must be " + list : "must be one of " + list;
  };
  EXPECT_EQ(diagnostics(kMinimal + "plan:\n  turn_policy: slowest\ntime_model:\n  kind: magic\n"),
            (std::vector<std::string>{
                "s.yaml:6:3: plan.turn_policy: " + one_of(policies) + " (got slowest)",
                "s.yaml:8:3: time_model.kind: " + one_of(kinds) + " (got magic)",
            }));
}

TEST(LoadString, TrailingEmptyDocumentIsHarmless) {
  EXPECT_EQ(load_string(kMinimal + "---\n", "s.yaml").field.width_m, 50.0);
}

TEST(LoadString, MultiLineValueIsShownOnOneLine) {
  EXPECT_EQ(diagnostics(kMinimal + "plan:\n  section_m: |\n    7\n    14\n"),
            (std::vector<std::string>{"s.yaml:6:3: plan.section_m: must be a finite number > 0 (got 7\\n14\\n)"}));
  // A name's line break is a control character (U+000A), refused at the value (6:15).
  EXPECT_EQ(diagnostics(kMinimal + "plan:\n  peripheral: |\n    back\n    mixed\n"),
            (std::vector<std::string>{"s.yaml:6:15: plan.peripheral: must not hold control characters (got U+000A at byte 5)"}));
}

TEST(LoadString, NonScalarKeyIsReported) {
  EXPECT_EQ(diagnostics(kMinimal + "tractor:\n  ? [a, b]\n  : 3\n"),
            (std::vector<std::string>{"s.yaml:6:5: tractor: a key must be a name (got a sequence)"}));
}

// ---------------------------------------------------------------------------------------------
// Values, defaults, flatten.

TEST(LoadString, DefaultsFillEveryKeyTheFileLeavesOut) {
  const Scenario s = load_string(kMinimal, "s.yaml");
  const std::vector<KeyValue> expected{
      // The defaults of scenario.hpp and the headers it includes, in schema order.
      {"schema_version", 1},
      {"name", std::string("")},
      {"field.length_m", 200.0},
      {"field.width_m", 50.0},
      {"field.headland_m", 7.0},
      {"tractor.name", std::string("Ford NAA")},
      {"tractor.min_turn_radius_m", 2.65},
      {"tractor.travel_speed_m_s", 0.79},
      {"tractor.turn_speed_m_s", 2.37},
      {"tractor.reverse_speed_m_s", 3.15},
      {"tractor.reverse_turn_speed_m_s", 3.15},
      {"tractor.cusp_s", 2.78},
      {"tractor.lift_lower_s", 5.22},
      {"tractor.working_arc_speed_m_s", 0.8},
      {"tractor.length_m", 3.02},
      {"tractor.width_m", 1.64},
      {"tractor.rear_overhang_m", 0.6},
      {"implement.kind", std::string("moldboard_plow")},
      {"implement.width_m", 0.7},
      {"implement.speed_m_s", 1.0},
      {"implement.hitch_offset_m", 0.75},
      {"implement.length_m", 1.5},
      {"implement.body_width_m", 0.9},
      {"implement.lateral_offset_m", 0.13},
      {"plan.inner_pattern", std::string("gathering")},
      {"plan.section_m", 7.0},
      {"plan.pass_rounding", std::string("ceil")},
      {"plan.peripheral", std::string("semi_continuous")},
      {"plan.turn_policy", std::string("paper")},
      {"plan.mixed_headland_strips", 2},
      {"plan.corner_distance", std::string("headland")},
      {"plan.arc_radius_m", 3.5},
      {"time_model.kind", std::string("paper")},
      {"time_model.turn_u.slope_s_per_m", 1.1},
      {"time_model.turn_u.intercept_s", 4.0},
      {"time_model.turn_omega.slope_s_per_m", -0.6},
      {"time_model.turn_omega.intercept_s", 13.0},
      {"time_model.turn_figure8.slope_s_per_m", 0.78},
      {"time_model.turn_figure8.intercept_s", 12.0},
      {"time_model.turn_v.slope_s_per_m", 0.32},
      {"time_model.turn_v.intercept_s", 16.0},
      {"time_model.reverse_run.slope_s_per_m", 1.8},
      {"time_model.reverse_run.intercept_s", 5.0},
      {"time_model.corner.slope_s_per_m", 0.8},
      {"time_model.corner.intercept_s", 8.0},
      {"time_model.arc_speed_m_s", 0.8},
      {"time_model.transfer_speed_m_s", 0.0},
      {"accounting", std::string("discrete")},
      {"clearance.mode", std::string("report")},
      {"clearance.step_m", 0.1},
      {"clearance.margin_m", 0.0},
  };
  const auto got = flatten(s);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].key_path, expected[i].key_path) << i;
    EXPECT_EQ(got[i].value, expected[i].value) << got[i].key_path;
  }
}

// Every key set to a value other than its default.
const std::string kFull = R"(schema_version: 1
name: full example
field:
  length_m: 120
  width_m: 40.5
  headland_m: 6
tractor:
  name: Kubota L1
  min_turn_radius_m: 2.5
  travel_speed_m_s: 1.5
  turn_speed_m_s: 1.2
  reverse_speed_m_s: 0.9
  reverse_turn_speed_m_s: 0.8
  cusp_s: 2
  lift_lower_s: 1.5
  working_arc_speed_m_s: 0.7
  length_m: 2.8
  width_m: 1.5
  rear_overhang_m: 0.55
implement:
  kind: moldboard_plow
  width_m: 0.6
  speed_m_s: 1.2
  hitch_offset_m: 0.7
  length_m: 1.2
  body_width_m: 0.8
  lateral_offset_m: -0.1
plan:
  inner_pattern: casting
  section_m: 6
  pass_rounding: nearest
  peripheral: best
  turn_policy: fastest
  mixed_headland_strips: 1
  corner_distance: physical
  arc_radius_m: 3
time_model:
  kind: paper
  turn_u: {slope_s_per_m: 1.2, intercept_s: 4.5}
  turn_omega: {slope_s_per_m: -0.5, intercept_s: 12}
  turn_figure8: {slope_s_per_m: 0.7, intercept_s: 11}
  turn_v:
    slope_s_per_m: 0.3
    intercept_s: 15
  reverse_run: {slope_s_per_m: 1.7, intercept_s: 4}
  corner: {slope_s_per_m: 0.9, intercept_s: +7.5}
  arc_speed_m_s: 0.9
  transfer_speed_m_s: 1.5e0
accounting: fractional
clearance: {mode: error, step_m: 0.02, margin_m: 0.25}
)";

TEST(LoadString, FullScenarioRoundTripsThroughFlatten) {
  const Scenario s = load_string(kFull, "full.yaml");
  EXPECT_EQ(s.plan.peripheral, "best");
  EXPECT_EQ(s.time_model.turn_v, (core::LinearFit{0.3, 15.0}));
  const std::vector<KeyValue> expected{
      {"schema_version", 1},
      {"name", std::string("full example")},
      {"field.length_m", 120.0},
      {"field.width_m", 40.5},
      {"field.headland_m", 6.0},
      {"tractor.name", std::string("Kubota L1")},
      {"tractor.min_turn_radius_m", 2.5},
      {"tractor.travel_speed_m_s", 1.5},
      {"tractor.turn_speed_m_s", 1.2},
      {"tractor.reverse_speed_m_s", 0.9},
      {"tractor.reverse_turn_speed_m_s", 0.8},
      {"tractor.cusp_s", 2.0},
      {"tractor.lift_lower_s", 1.5},
      {"tractor.working_arc_speed_m_s", 0.7},
      {"tractor.length_m", 2.8},
      {"tractor.width_m", 1.5},
      {"tractor.rear_overhang_m", 0.55},
      {"implement.kind", std::string("moldboard_plow")},
      {"implement.width_m", 0.6},
      {"implement.speed_m_s", 1.2},
      {"implement.hitch_offset_m", 0.7},
      {"implement.length_m", 1.2},
      {"implement.body_width_m", 0.8},
      {"implement.lateral_offset_m", -0.1},
      {"plan.inner_pattern", std::string("casting")},
      {"plan.section_m", 6.0},
      {"plan.pass_rounding", std::string("nearest")},
      {"plan.peripheral", std::string("best")},
      {"plan.turn_policy", std::string("fastest")},
      {"plan.mixed_headland_strips", 1},
      {"plan.corner_distance", std::string("physical")},
      {"plan.arc_radius_m", 3.0},
      {"time_model.kind", std::string("paper")},
      {"time_model.turn_u.slope_s_per_m", 1.2},
      {"time_model.turn_u.intercept_s", 4.5},
      {"time_model.turn_omega.slope_s_per_m", -0.5},
      {"time_model.turn_omega.intercept_s", 12.0},
      {"time_model.turn_figure8.slope_s_per_m", 0.7},
      {"time_model.turn_figure8.intercept_s", 11.0},
      {"time_model.turn_v.slope_s_per_m", 0.3},
      {"time_model.turn_v.intercept_s", 15.0},
      {"time_model.reverse_run.slope_s_per_m", 1.7},
      {"time_model.reverse_run.intercept_s", 4.0},
      {"time_model.corner.slope_s_per_m", 0.9},
      {"time_model.corner.intercept_s", 7.5},
      {"time_model.arc_speed_m_s", 0.9},
      {"time_model.transfer_speed_m_s", 1.5},
      {"accounting", std::string("fractional")},
      {"clearance.mode", std::string("error")},
      {"clearance.step_m", 0.02},
      {"clearance.margin_m", 0.25},
  };
  const auto got = flatten(s);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].key_path, expected[i].key_path) << i;
    EXPECT_EQ(got[i].value, expected[i].value) << got[i].key_path;
  }

  // Writing the flattened values back as overrides on a minimal file gives the same scenario.
  std::vector<Override> overrides;
  for (const auto& kv : got) {
    const std::string v = std::visit(
        [](const auto& x) -> std::string {
          if constexpr (std::is_same_v<std::decay_t<decltype(x)>, std::string>)
            return x;
          else
            return std::to_string(x);
        },
        kv.value);
    overrides.push_back(parse_override(kv.key_path + "=" + v));
  }
  const auto again = flatten(load_string(kMinimal, "s.yaml", overrides));
  ASSERT_EQ(again.size(), got.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(again[i].value, got[i].value) << got[i].key_path;
}

TEST(LoadString, QuotedNumbersAndNegativeZeroRead) {
  const Scenario s = load_string(kMinimal + "time_model:\n  turn_u: {slope_s_per_m: '-0', intercept_s: \"3\"}\n", "s.yaml");
  EXPECT_EQ(s.time_model.turn_u, (core::LinearFit{0.0, 3.0}));
  EXPECT_FALSE(std::signbit(s.time_model.turn_u.slope));
}

TEST(LoadString, NullNameIsEmpty) { EXPECT_EQ(load_string("name:\n" + kMinimal, "s.yaml").name, ""); }

// ---------------------------------------------------------------------------------------------
// Overrides.

TEST(ParseOverride, SplitsAtTheFirstEquals) {
  const Override o = parse_override("name=a=b");
  EXPECT_EQ(o.key_path, "name");
  EXPECT_EQ(o.value, "a=b");
  EXPECT_EQ(o.text, "name=a=b");
  EXPECT_EQ(parse_override("name=").value, "");
}

TEST(ParseOverride, NeedsAKeyAndAnEquals) {
  for (const std::string bad : {"=3", "field.width_m", ""}) {
    try {
      (void)parse_override(bad);
      ADD_FAILURE() << bad;
    } catch (const core::UsageError& e) {
      EXPECT_EQ(std::string(e.what()), "--set " + bad + ": expected key.path=value");
    }
  }
}

TEST(Overrides, ApplyInOrderOverTheFile) {
  const Scenario s = load_string(kMinimal, "s.yaml",
                                 {parse_override("field.width_m=60"), parse_override("plan.peripheral=best"),
                                  parse_override("field.width_m=70"), parse_override("name=from the command line"),
                                  parse_override("time_model.turn_u.intercept_s=-2")});
  EXPECT_EQ(s.field.width_m, 70.0);
  EXPECT_EQ(s.field.length_m, 200.0);
  EXPECT_EQ(s.plan.peripheral, "best");
  EXPECT_EQ(s.name, "from the command line");
  EXPECT_EQ(s.time_model.turn_u, (core::LinearFit{1.1, -2.0}));
}

TEST(Overrides, UnknownKeySuggestsTheClosest) {
  EXPECT_EQ(usage_error(kMinimal, {"field.widht_m=3"}),
            "--set field.widht_m=3: unknown key 'widht_m' (did you mean 'width_m'?)");
  EXPECT_EQ(usage_error(kMinimal, {"fild.width_m=3"}), "--set fild.width_m=3: unknown key 'fild' (did you mean 'field'?)");
  EXPECT_EQ(usage_error(kMinimal, {"seed=3"}), "--set seed=3: unknown key 'seed'");
  EXPECT_EQ(usage_error(kMinimal, {"time_model.turn_u.slope=3"}),
            "--set time_model.turn_u.slope=3: unknown key 'slope' (did you mean 'slope_s_per_m'?)");
  // A key without its unit finds every spelling of it.
  EXPECT_EQ(usage_error(kMinimal, {"implement.speed=7"}),
            "--set implement.speed=7: unknown key 'speed' (did you mean 'speed_m_s' or 'speed_km_h'?)");
}

TEST(Overrides, OnlyLeavesCanBeSet) {
  EXPECT_EQ(usage_error(kMinimal, {"field=3"}),
            "--set field=3: 'field' is a section, not a key (its keys: length_m, width_m, headland_m, soil, boundary_m, boundary_file, shape, skew_deg, taper, boundary_feature, crs, simplify_m, corner_deg)");
  EXPECT_EQ(usage_error(kMinimal, {"field.width_m.x=3"}), "--set field.width_m.x=3: 'field.width_m' is a key, not a section");
}

TEST(Overrides, BadValueUsesTheKeysOwnRule) {
  EXPECT_EQ(usage_error(kMinimal, {"field.width_m=abc"}), "--set field.width_m=abc: must be a finite number > 0 (got abc)");
  EXPECT_EQ(usage_error(kMinimal, {"field.width_m="}), "--set field.width_m=: must be a finite number > 0 (got no value)");
  EXPECT_EQ(usage_error(kMinimal, {"field.width_m=inf"}), "--set field.width_m=inf: must be a finite number > 0 (got inf)");
  EXPECT_EQ(usage_error(kMinimal, {"accounting=exact"}),
            "--set accounting=exact: must be one of discrete, fractional (got exact)");
  EXPECT_EQ(usage_error(kMinimal, {"schema_version=2"}), "--set schema_version=2: must be 1 (got 2)");
}

TEST(Overrides, FirstBadOverrideIsReported) {
  EXPECT_EQ(usage_error(kMinimal, {"field.width_m=60", "field.length_m=-1", "nope=1"}),
            "--set field.length_m=-1: must be a finite number > 0 (got -1)");
}

TEST(Overrides, AnInvalidFileIsReportedBeforeAnyOverride) {
  EXPECT_EQ(diagnostics("schema_version: 1\nfield:\n  length_m: 200\n  width_m: -1\n", {parse_override("nope=1")}),
            (std::vector<std::string>{"s.yaml:4:3: field.width_m: must be a finite number > 0 (got -1)"}));
}

// ---------------------------------------------------------------------------------------------
// Problems across keys (scenario::check). The rule used: the headland must be at least the plow
// width, l ≥ b, and the field at least 2l + b wide; check's own wording is not pinned here, only
// where each problem is reported and that it names the key.

TEST(Check, ProblemOfAFileKeyIsReportedAtThatKey) {
  // l = 0.5 < b = 0.7 (the default).
  const auto ds = diagnostics("schema_version: 1\nfield:\n  length_m: 200\n  width_m: 50\n  headland_m: 0.5\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].rfind("s.yaml:5:3: field.headland_m: ", 0), 0u) << ds[0];
}

TEST(Check, ProblemOfAKeyAbsentFromTheFileIsReportedAtItsSectionOrTheTop) {
  // b = 8 exceeds l = 7 (field.headland_m not in the file: at `field:`, 2:1) and w = 7 (plan.section_m,
  // no plan section in the file: 1:1). W = 50 ≥ 2·7 + 8 = 22 and L = 200 are fine.
  const auto ds = diagnostics(kMinimal + "implement:\n  width_m: 8\n");
  ASSERT_EQ(ds.size(), 2u);
  EXPECT_EQ(ds[0].rfind("s.yaml:1:1: plan.section_m: ", 0), 0u) << ds[0];
  EXPECT_EQ(ds[1].rfind("s.yaml:2:1: field.headland_m: ", 0), 0u) << ds[1];
}

TEST(Check, ProblemOfAnOverriddenKeyIsAUsageErrorNamingTheOverride) {
  // W = 10 < 2·7 + 0.7 = 14.7, and l = 0.5 < b = 0.7; both keys were set on the command line.
  const std::string msg = usage_error(kMinimal, {"field.width_m=10", "field.headland_m=0.5"});
  EXPECT_NE(msg.find("--set field.headland_m=0.5: "), std::string::npos) << msg;
  EXPECT_EQ(msg.find("field.width_m=10"), std::string::npos) << msg;  // with l = 0.5, 2l + b = 1.7 ≤ 10
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;

  const std::string two = usage_error(kMinimal, {"field.width_m=10", "field.length_m=10"});
  EXPECT_EQ(two.rfind("--set ", 0), 0u) << two;
  EXPECT_NE(two.find("--set field.width_m=10: "), std::string::npos) << two;
  EXPECT_NE(two.find("\n--set field.length_m=10: "), std::string::npos) << two;
}

TEST(Check, FileProblemsComeBeforeOverrideProblems) {
  // The file's l = 0.5 < b; the override's W = 1 < 2·0.5 + 0.7 = 1.7: only the file is reported.
  const auto ds = diagnostics("schema_version: 1\nfield:\n  length_m: 200\n  width_m: 50\n  headland_m: 0.5\n",
                              {parse_override("field.width_m=1")});
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].rfind("s.yaml:5:3: field.headland_m: ", 0), 0u) << ds[0];
}

TEST(Check, ProblemsAnOverrideCausesInOtherKeysAreTheOverrides) {
  // A valid file; b = 8 m makes l = 7 and w = 7 too small (hand: 7 < 8). Exit 2, not 3.
  EXPECT_EQ(usage_error(kMinimal, {"implement.width_m=8"}),
            "--set implement.width_m=8: field.headland_m: must be ≥ implement.width_m = 8 m (got 7)\n"
            "--set implement.width_m=8: plan.section_m: must be ≥ implement.width_m = 8 m (got 7)");
}

}  // namespace
}  // namespace tillsim::scenario

namespace tillsim::scenario {
namespace {

TEST(Defaults, TheReverseTurnSpeedFollowsTheReverseSpeedUnlessGiven) {
  // Its default is the reverse speed (no turn was measured reversing on an arc), so it follows a
  // reverse speed the file or an override gives.
  const std::string base = "schema_version: 1\nfield: {length_m: 100, width_m: 30}\n";
  const auto s = load_string(base + "tractor: {reverse_speed_m_s: 1.5}\n", "s.yaml");
  EXPECT_EQ(s.tractor.reverse_turn_speed_m_s, 1.5);
  const auto both = load_string(base + "tractor: {reverse_speed_m_s: 1.5, reverse_turn_speed_m_s: 0.9}\n", "s.yaml");
  EXPECT_EQ(both.tractor.reverse_turn_speed_m_s, 0.9);
  const auto over = load_string(base, "s.yaml", {parse_override("tractor.reverse_speed_km_h=3.6")});
  EXPECT_EQ(over.tractor.reverse_turn_speed_m_s, 1.0);
  EXPECT_EQ(load_string(base, "s.yaml").tractor.reverse_turn_speed_m_s, 3.15);
}

}  // namespace
}  // namespace tillsim::scenario

namespace tillsim::scenario {
namespace {

TEST(UnreadKeys, ASweepsAxesCountAsGivenAndAKindAxisSilencesTheWarning) {
  const Scenario s = load_string("schema_version: 1\nfield: {length_m: 100, width_m: 30}\n", "s.yaml");  // paper, plow
  using Lines = std::vector<std::string>;
  EXPECT_EQ(unread_keys_warnings(s), Lines{});
  // An axis in km/h stands for its m/s key, which only the kinematic model reads.
  EXPECT_EQ(unread_keys_warnings(s, {"tractor.turn_speed_km_h"}),
            Lines{"warning: tractor.turn_speed_m_s is read only by the kinematic time model; this scenario's is paper "
                  "(time_model.kind), so it changes nothing"});
  // Points of either kind of model, or of either implement (whose kind decides the model), read it.
  EXPECT_EQ(unread_keys_warnings(s, {"tractor.turn_speed_km_h", "time_model.kind"}), Lines{});
  EXPECT_EQ(unread_keys_warnings(s, {"tractor.turn_speed_km_h", "implement.kind"}), Lines{});
}

}  // namespace
}  // namespace tillsim::scenario
