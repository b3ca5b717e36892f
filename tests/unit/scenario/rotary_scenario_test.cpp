// A rotary tiller as a scenario implement: the setting resolved from the keys given, its checks as
// scenario errors, the methods refused for a rotary (it never works in reverse), and the defaults.
// Expected speeds and pitches are hand calculations of p = 60 v / (z n) (docs/scenario-schema.md);
// lines and columns are counted 1-based in the inline YAML.
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "diagnostics_of.hpp"
#include "tillsim/scenario/load.hpp"
#include "tillsim/sweep/sweep.hpp"

namespace tillsim::scenario {
namespace {

/// The book's field with a rotary implement; `implement` holds the extra keys, one per line.
std::string rotary_yaml(const std::string& implement, const std::string& more = "") {
  return "schema_version: 1\n"
         "field: {length_m: 200, width_m: 50, headland_m: 7}\n"
         "implement:\n"
         "  kind: rotary_tiller\n"
         "  width_m: 1.6\n"
         "  body_width_m: 1.75\n" +
         implement + more;
}

std::vector<std::string> errors(const std::string& yaml) { return testing::diagnostics(yaml, {}, "r.yaml"); }

bool has_line(const std::vector<std::string>& lines, const std::string& start, const std::string& part) {
  for (const auto& l : lines)
    if (l.rfind(start, 0) == 0 && l.find(part) != std::string::npos) return true;
  return false;
}

TEST(RotaryScenario, TheBooksStandardCaseIsTheDefaultAndRunsTheKinematicModel) {
  const Scenario s = load_string(rotary_yaml(""), "r.yaml");
  EXPECT_DOUBLE_EQ(s.implement.rotor_rpm, 375.0);
  EXPECT_DOUBLE_EQ(s.implement.pitch_m, 0.08);
  EXPECT_NEAR(s.implement.speed_m_s, 0.5, 1e-12);  // 0.08 · 1 · 375 / 60
  EXPECT_EQ(s.time_model.kind, "kinematic");
}

TEST(RotaryScenario, AGivenTimeModelIsKept) {
  const Scenario s = load_string(rotary_yaml("", "time_model: {kind: paper}\n"), "r.yaml");
  EXPECT_EQ(s.time_model.kind, "paper");
}

TEST(RotaryScenario, AnyTwoOfRotorSpeedForwardSpeedAndPitchSetTheThird) {
  Scenario s = load_string(rotary_yaml("  rotor_rpm: 375\n  speed_m_s: 0.4\n"), "r.yaml");
  EXPECT_NEAR(s.implement.pitch_m, 0.064, 1e-12);  // 60 · 0.4 / 375
  s = load_string(rotary_yaml("  speed_m_s: 0.6\n  pitch_m: 0.09\n"), "r.yaml");
  EXPECT_NEAR(s.implement.rotor_rpm, 400.0, 1e-9);  // 60 · 0.6 / 0.09
  s = load_string(rotary_yaml("  pto_rpm: 540\n  reduction_ratio: 1.8\n  pitch_m: 0.1\n"), "r.yaml");
  EXPECT_NEAR(s.implement.rotor_rpm, 300.0, 1e-9);  // 540 / 1.8
  EXPECT_NEAR(s.implement.speed_m_s, 0.5, 1e-12);   // 0.1 · 300 / 60
  s = load_string(rotary_yaml("  blades_per_plane: 2\n  rotor_rpm: 200\n  pitch_m: 0.06\n"), "r.yaml");
  EXPECT_NEAR(s.implement.speed_m_s, 0.4, 1e-12);  // 0.06 · 2 · 200 / 60
}

TEST(RotaryScenario, TheFastestGearWhosePitchPassesIsUsed) {
  // At 375 rpm the gears give p = 60 v / 375 = 0.048, 0.08 and 0.24 m; 0.24 m is outside the
  // default pitch window (≤ 0.2 m; its ridge is also above 10 % of p·h), so the 0.5 m/s gear is used.
  const Scenario s = load_string(rotary_yaml("  rotor_rpm: 375\n  gears_m_s: [0.3, 1.5, 0.5]\n"), "r.yaml");
  EXPECT_NEAR(s.implement.speed_m_s, 0.5, 1e-12);
  EXPECT_NEAR(s.implement.pitch_m, 0.08, 1e-12);
  // The same list as an override's text.
  const Scenario o = load_string(rotary_yaml("  rotor_rpm: 375\n"), "r.yaml", {parse_override("implement.gears_m_s=0.3, 1.5,0.5")});
  EXPECT_EQ(o.implement.gears_m_s, (std::vector<double>{0.3, 1.5, 0.5}));
  EXPECT_NEAR(o.implement.speed_m_s, 0.5, 1e-12);
}

TEST(RotaryScenario, NoPassingGearIsAnErrorAtTheGearsNamingEachGearsChecks) {
  const auto e = errors(rotary_yaml("  gears_m_s: [1.5, 2]\n"));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_TRUE(has_line(e, "r.yaml:7:3: implement.gears_m_s: no gear passes the rotary checks at 375 rpm: 1.5 m/s (p = 0.24 m): "
                          "untilled_share, pitch_window; ",
                       "2 m/s (p = 0.32 m): "))
      << e[0];
}

TEST(RotaryScenario, BadListsAreRejectedAtTheKey) {
  const auto e = errors(rotary_yaml("  gears_m_s: [0.3, -1]\n  pitch_m: [0.1]\n"));
  EXPECT_TRUE(has_line(e, "r.yaml:7:3: implement.gears_m_s: must be a list of 1 to 32 finite numbers > 0", "(got [0.3,-1])"));
  EXPECT_TRUE(has_line(e, "r.yaml:8:3: implement.pitch_m: must be a finite number > 0", "(got a sequence)"));
}

TEST(RotaryScenario, AnOverDeterminedSettingIsAnError) {
  const auto e = errors(rotary_yaml("  rotor_rpm: 375\n  speed_m_s: 0.5\n  pitch_m: 0.08\n"));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_TRUE(has_line(e, "r.yaml:9:3: implement.pitch_m: over-determined", "give two of them")) << e[0];
}

TEST(RotaryScenario, TheRotorSpeedIsGivenOnceAndThePtoPairWhole) {
  auto e = errors(rotary_yaml("  rotor_rpm: 375\n  pto_rpm: 540\n  reduction_ratio: 1.44\n"));
  EXPECT_TRUE(has_line(e, "r.yaml:8:3: implement.pto_rpm: the rotor speed is given twice", "")) << e.front();
  e = errors(rotary_yaml("  pto_rpm: 540\n"));
  EXPECT_TRUE(has_line(e, "r.yaml:7:3: implement.pto_rpm: needs implement.reduction_ratio too", "")) << e.front();
}

TEST(RotaryScenario, EachFailedCheckIsAnErrorNamingItsReasonCode) {
  // One case built to fail each check (hand reasoning on the checks of docs/validation.md §8, with
  // the standard case's reference values there):
  struct Case {
    std::string keys, at, code;
  };
  const std::vector<Case> cases{
      // v_r = 0.25 · 20π/30 = 0.524 m/s < v = 0.6 m/s: λ = 1.15 (and no bite forms).
      // A failed check is blamed on its own limit when the file gives it, else on the setting's
      // given keys: the pitch, else the speed, else the rotor speed.
      {"  rotor_rpm: 20\n  speed_m_s: 0.6\n", "r.yaml:8:3: implement.speed_m_s:", "lambda_not_below_1"},
      {"  rotor_rpm: 20\n  speed_m_s: 0.6\n", "r.yaml:8:3: implement.speed_m_s:", "no_intersection"},
      // h = 0.24 m > r − a = 0.25 − 0.08/2π = 0.237 m.
      {"  depth_m: 0.24\n", "r.yaml:7:3: implement.depth_m:", "depth_above_rolling_line"},
      // The ridge is 0.991 % of p·h at the standard case (0.95175 cm² / 96 cm²).
      {"  max_untilled_share: 0.005\n", "r.yaml:7:3: implement.max_untilled_share:", "untilled_share"},
      // θδ(h = 12 cm) = 2.56° at the standard case.
      {"  relief_angle_deg: 2\n", "r.yaml:7:3: implement.relief_angle_deg:", "blade_back"},
      {"  pitch_m: 0.25\n", "r.yaml:7:3: implement.pitch_m:", "pitch_window"},
  };
  for (const auto& c : cases) {
    const auto e = errors(rotary_yaml(c.keys));
    EXPECT_TRUE(has_line(e, c.at, "fails the check " + c.code + ":")) << c.code << ": " << (e.empty() ? "" : e.front());
  }
}

TEST(RotaryScenario, MethodsWithReverseRunsAreRefusedAndBestSkipsThem) {
  for (const char* m : {"mixed", "back", "continuous"}) {
    const auto e = errors(rotary_yaml("", std::string("plan: {peripheral: ") + m + "}\n"));
    ASSERT_EQ(e.size(), 1u) << m;
    EXPECT_TRUE(has_line(e, "r.yaml:7:8: plan.peripheral: the " + std::string(m) + " method works", "reverse-plowing runs"))
        << e[0];
  }
  (void)load_string(rotary_yaml("", "plan: {peripheral: best}\n"), "r.yaml");  // semi_continuous remains
}

TEST(RotaryScenario, RotaryKeysAreRefusedForAPlow) {
  const auto e = errors("schema_version: 1\nfield: {length_m: 200, width_m: 50}\nimplement: {pitch_m: 0.1, depth_m: 0.1}\n");
  EXPECT_TRUE(has_line(e, "r.yaml:3:13: implement.pitch_m: is read only for a rotary tiller", ""));
  EXPECT_TRUE(has_line(e, "r.yaml:3:27: implement.depth_m: is read only for a rotary tiller", ""));
}

TEST(RotaryScenario, TheCoverSpansTheCut) {
  const auto e = errors("schema_version: 1\nfield: {length_m: 200, width_m: 50}\n"
                        "implement: {kind: rotary_tiller, width_m: 1.6, body_width_m: 1.5}\n");
  EXPECT_TRUE(has_line(e, "r.yaml:3:48: implement.body_width_m: must be ≥ implement.width_m = 1.6 m", "(got 1.5)"));
  // Not given: the default (the plow's 0.9 m) is too narrow, and the section is pointed at.
  const auto f = errors("schema_version: 1\nfield: {length_m: 200, width_m: 50}\nimplement: {kind: rotary_tiller, width_m: 1.6}\n");
  EXPECT_TRUE(has_line(f, "r.yaml:3:1: implement.body_width_m: must be ≥ implement.width_m = 1.6 m",
                       "(got 0.9, the plow's default: give the tiller's overall width)"));
}

TEST(RotaryScenario, DerivingAgainAfterAKeyChangesStartsFromTheDefaults) {
  // Speed given, pitch derived (0.064 m at 375 rpm); a rotor speed set later derives it anew:
  // 60 · 0.4 / 300 = 0.08 m, not the stale 0.064 m.
  Scenario s = load_string(rotary_yaml("  speed_m_s: 0.4\n"), "r.yaml");
  EXPECT_NEAR(s.implement.pitch_m, 0.064, 1e-12);
  ASSERT_EQ(set_key(s, "implement.rotor_rpm", "300"), "");
  EXPECT_TRUE(derive(s).empty());
  EXPECT_NEAR(s.implement.pitch_m, 0.08, 1e-12);
  // Switched to a plow: the derived speed and time model go back to the plow's defaults.
  Scenario t = load_string(rotary_yaml(""), "r.yaml");
  EXPECT_NEAR(t.implement.speed_m_s, 0.5, 1e-12);
  ASSERT_EQ(set_key(t, "implement.kind", "moldboard_plow"), "");
  ASSERT_EQ(set_key(t, "implement.width_m", "0.7"), "");
  EXPECT_TRUE(derive(t).empty());
  EXPECT_DOUBLE_EQ(t.implement.speed_m_s, 1.0);
  EXPECT_EQ(t.time_model.kind, "paper");
}

TEST(RotaryScenario, EverySweepPointDerivesItsOwnSetting) {
  SweepDef d;
  d.base = load_string(rotary_yaml("  pitch_m: 0.08\n"), "r.yaml");
  d.axes = {{"implement.rotor_rpm", {"300", "450"}}};
  EXPECT_NEAR(sweep::scenario_at(d, 0).implement.speed_m_s, 0.4, 1e-12);  // 0.08 · 300 / 60
  EXPECT_NEAR(sweep::scenario_at(d, 1).implement.speed_m_s, 0.6, 1e-12);  // 0.08 · 450 / 60
}

TEST(RotaryScenario, ASweepWhoseKeysClashAtEveryPointIsAnErrorOfTheFile) {
  // scenarios/paper/rotary.yaml gives rotor_rpm and pitch_m; `set` adds the speed: every point
  // would be over-determined.
  const std::string file = std::string(TILLSIM_SOURCE_DIR) + "/scenarios/sweeps/clash.yaml";
  try {
    (void)load_sweep_string("schema_version: 1\nscenario: ../paper/rotary.yaml\nset: {implement.speed_m_s: 0.4}\n"
                            "axes:\n  implement.depth_m: [0.1, 0.12]\n",
                            file);
    ADD_FAILURE() << "no InputError";
  } catch (const core::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].str(), file + ":4:1: implement.pitch_m: over-determined: rotor speed, forward speed and pitch "
                                               "are tied by p = 60 v / (z n); give two of them (the scenario, set and axes "
                                               "give these keys at every point)");
  }
}

TEST(RotaryScenario, DerivedSpeedsAndRotorSpeedsStayInTheKeysRanges) {
  // 3000 / 0.01 = 300 000 rpm; at p = 8 cm that is 400 m/s.
  auto e = errors(rotary_yaml("  pto_rpm: 3000\n  reduction_ratio: 0.01\n"));
  EXPECT_TRUE(has_line(e, "r.yaml:7:3: implement.pto_rpm: gives a working speed of 400 m/s", "within 0.01…50 m/s"))
      << (e.empty() ? "" : e.front());
  EXPECT_TRUE(has_line(e, "r.yaml:7:3: implement.pto_rpm: gives a rotor speed of 3e+05 rpm", "within 1…2000 rpm"));
  // 60 · 0.5 / 0.001 = 30 000 rpm from a speed and a pitch.
  e = errors(rotary_yaml("  speed_m_s: 0.5\n  pitch_m: 0.001\n  min_pitch_m: 0\n"));
  EXPECT_TRUE(has_line(e, "r.yaml:8:3: implement.pitch_m: gives a rotor speed of 3e+04 rpm", ""));
}

TEST(RotaryScenario, TheChecksAreReportedWithTheOtherProblemsAtAGivenKey) {
  // The cover too narrow and a pitch of 0.5 m: both are reported (all problems at once), the
  // failed checks at the pitch the file gave.
  const auto e = errors("schema_version: 1\nfield: {length_m: 200, width_m: 50}\n"
                        "implement: {kind: rotary_tiller, width_m: 1.6, pitch_m: 0.5}\n");
  EXPECT_TRUE(has_line(e, "r.yaml:3:1: implement.body_width_m: must be", ""));
  EXPECT_TRUE(has_line(e, "r.yaml:3:48: implement.pitch_m:", "fails the check pitch_window"));
  // Only the speed given: a failed check is blamed on it.
  const auto f = errors(rotary_yaml("  speed_m_s: 3\n"));
  EXPECT_TRUE(has_line(f, "r.yaml:7:3: implement.speed_m_s:", "fails the check pitch_window")) << f.front();
}

TEST(RotaryScenario, AGivenPitchIsTheGearsUpperLimit) {
  // At 375 rpm: 0.3 → 0.048 m, 0.5 → 0.08 m, 0.9 → 0.144 m; a target of 0.1 m leaves 0.5 m/s.
  const Scenario s = load_string(rotary_yaml("  gears_m_s: [0.3, 0.5, 0.9]\n  pitch_m: 0.1\n"), "r.yaml");
  EXPECT_NEAR(s.implement.speed_m_s, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(s.implement.pitch_m, 0.1);  // the target stays as given
  const auto e = errors(rotary_yaml("  gears_m_s: [0.9]\n  pitch_m: 0.1\n"));
  EXPECT_TRUE(has_line(e, "r.yaml:7:3: implement.gears_m_s: no gear passes", "0.9 m/s (p = 0.144 m): above_target_pitch"));
}

TEST(RotaryScenario, ARejectedKindLeavesTheTillersKeysUnjudged) {
  const auto e = errors("schema_version: 1\nfield: {length_m: 200, width_m: 50}\n"
                        "implement: {kind: rotary_tiler, width_m: 1.6, pitch_m: 0.08}\n");
  ASSERT_EQ(e.size(), 1u) << e.back();
  EXPECT_TRUE(has_line(e, "r.yaml:3:13: implement.kind: must be one of moldboard_plow, rotary_tiller", ""));
}

TEST(RotaryScenario, AListWithAnItemThatIsNotANumberIsNamed) {
  const auto e = errors(rotary_yaml("  gears_m_s: [0.3, ~]\n"));
  EXPECT_TRUE(has_line(e, "r.yaml:7:3: implement.gears_m_s:", "(got a list with an item that is not a number)"));
}

TEST(RotaryScenario, TheEchoHoldsTheRouteTheRotorSpeedTook) {
  auto keys = [](const Scenario& s) {
    std::vector<std::string> out;
    for (const auto& kv : flatten(s)) out.push_back(kv.key_path);
    return out;
  };
  auto has = [](const std::vector<std::string>& ks, const char* k) { return std::find(ks.begin(), ks.end(), k) != ks.end(); };
  const auto direct = keys(load_string(rotary_yaml("  rotor_rpm: 300\n"), "r.yaml"));
  EXPECT_TRUE(has(direct, "implement.rotor_rpm"));
  EXPECT_FALSE(has(direct, "implement.pto_rpm"));
  EXPECT_FALSE(has(direct, "implement.gears_m_s"));
  const auto pto = keys(load_string(rotary_yaml("  pto_rpm: 540\n  reduction_ratio: 1.8\n"), "r.yaml"));
  EXPECT_TRUE(has(pto, "implement.pto_rpm"));
  EXPECT_TRUE(has(pto, "implement.reduction_ratio"));
}

}  // namespace
}  // namespace tillsim::scenario
