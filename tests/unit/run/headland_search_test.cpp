// The headland search: its answer against the single-turn bisection of every turn the plan makes
// (an independent path to the same number), the runs on either side of it, and random machines.
#include "tillsim/run/headland.hpp"

#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tillsim/check/clearance.hpp"
#include "tillsim/run/run.hpp"
#include "tillsim/run/world.hpp"
#include "tillsim/scenario/load.hpp"
#include "tillsim/vehicle/footprint.hpp"

namespace tillsim {
namespace {

using route::OpKind;

/// A small field, so that the search (every 1 cm from the bound up) stays quick.
scenario::Scenario small_field(const std::string& method) {
  scenario::Scenario s;
  s.field = field::rectangle(60, 30, 7);
  s.plan.peripheral = method;
  return s;
}

std::size_t leaving_at(scenario::Scenario s, double headland_m) {
  s.field.headland_m = headland_m;
  return run::simulate(s).result().clearance.leaving;
}

TEST(HeadlandSearch, TheAnswerIsTheDeepestTurnsNeedAndTheRunsOnEitherSideAgree) {
  // Semi-continuous: every corner and transfer stays inside (the outer laps are moved in), so the
  // plan needs what its deepest inner turn needs. The bisection of each turn alone, started where
  // the implement lifts (the hitch offset, 0.75 m, past the headland's edge), at the interval the
  // reference point drives, gives that need; the search must land on it rounded up to 1 cm.
  auto s = small_field("semi_continuous");
  const auto found = run::find_min_headland(s, std::string("semi_continuous"));
  ASSERT_EQ(found.methods.size(), 1u);
  const auto& a = found.methods[0];
  ASSERT_TRUE(a.min_headland_m) << a.reason;
  EXPECT_TRUE(a.fails_again_at_m.empty());

  s.field.headland_m = *a.min_headland_m;
  const auto r = run::simulate(s).result();
  EXPECT_EQ(r.clearance.leaving, 0u);
  EXPECT_NEAR(r.total_s, a.total_s_at_min, 1e-9);
  EXPECT_GT(leaving_at(s, *a.min_headland_m - 0.01), 0u);

  const auto checker = check::make_box2d_checker(0.01);
  const auto fp = vehicle::make_footprint(s.tractor, s.implement);
  double deepest = 0.0;
  for (const auto& op : r.plan.ops) {
    if (op.kind != OpKind::turn || op.part != route::Part::inner) continue;
    const auto start = op.path.start();
    const Eigen::Vector2d left(-std::sin(start.heading_rad), std::cos(start.heading_rad));
    const double x = std::abs((op.path.end().p - start.p).dot(left));
    const auto need = check::min_headland_m(*checker, *op.turn_type, s.tractor.min_turn_radius_m, x, fp,
                                            s.implement.hitch_offset_m, 1e-4);
    ASSERT_TRUE(need);
    deepest = std::max(deepest, *need);
  }
  EXPECT_NEAR(*a.min_headland_m, std::ceil(deepest * 100 - 1e-3) / 100, 0.011);
}

TEST(HeadlandSearch, NoWidthBelowTheBoundAndEveryWidthBelowTheAnswerLeaves) {
  // The bound: the tractor's front when the implement lifts at the headland's edge, hitch offset
  // 0.75 m + (3.02 − 0.6) m = 3.17 m (hand).
  auto s = small_field("continuous");
  const auto found = run::find_min_headland(s, std::string("continuous"));
  EXPECT_NEAR(found.from_m, 3.17, 1e-9);
  EXPECT_NEAR(found.to_m, (30 - 0.7) / 2, 1e-9);  // the widest the field admits: W − 2l ≥ b
  const auto& a = found.methods[0];
  ASSERT_TRUE(a.min_headland_m) << a.reason;
  for (double w = *a.min_headland_m - 0.01; w >= found.from_m - 1e-9; w -= 0.37)  // a sample of the widths below
    EXPECT_GT(leaving_at(s, w), 0u) << w;
}

TEST(HeadlandSearch, AMethodThatNeverFitsSaysWhy) {
  // A tractor that turns in 8 m: the Ω between two passes 0.7 m apart reaches r + √(4r² − (r +
  // x/2)²) = 8 + √(256 − 69.72) = 21.65 m beyond where it starts (formulas §2.4, the path alone),
  // more than the widest headland the 60 m field admits (14.65 m).
  auto s = small_field("mixed");
  s.tractor.min_turn_radius_m = 8.0;
  const auto found = run::find_min_headland(s, std::string("mixed"));
  const auto& a = found.methods[0];
  EXPECT_FALSE(a.min_headland_m);
  EXPECT_NE(a.reason.find("turn omega"), std::string::npos) << a.reason;
  EXPECT_NE(a.reason.find("bund"), std::string::npos) << a.reason;
}

TEST(HeadlandSearch, RandomMachinesFitAtTheAnswerAndNotACentimetreBelowIt) {
  // Random tractors and implements on a small field: at the answer nothing leaves, 1 cm less
  // something does; worked + unplowed − plowed twice is the field, within 0.01 %.
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  int answered = 0;
  for (int k = 0; k < 3; ++k) {
    auto s = small_field("semi_continuous");
    s.tractor.min_turn_radius_m = 2.0 + 1.5 * u01(rng);
    s.tractor.length_m = 2.5 + 1.5 * u01(rng);
    s.tractor.width_m = 1.2 + 0.8 * u01(rng);
    s.tractor.rear_overhang_m = 0.4 + 0.4 * u01(rng);
    s.implement.width_m = 0.6 + 0.8 * u01(rng);
    s.implement.body_width_m = s.implement.width_m + 0.2;
    s.implement.hitch_offset_m = 0.4 + 0.6 * u01(rng);
    s.implement.length_m = 0.8 + 1.0 * u01(rng);
    s.implement.lateral_offset_m = -0.2 + 0.4 * u01(rng);
    const auto found = run::find_min_headland(s, std::string("semi_continuous"));
    const auto& a = found.methods[0];
    if (!a.min_headland_m) continue;
    ++answered;
    EXPECT_EQ(leaving_at(s, *a.min_headland_m), 0u) << k;
    if (*a.min_headland_m - 0.01 >= found.from_m - 1e-9) EXPECT_GT(leaving_at(s, *a.min_headland_m - 0.01), 0u) << k;
    s.field.headland_m = *a.min_headland_m;
    const auto r = run::simulate(s).result();
    EXPECT_NEAR(r.area.worked_m2 + r.area.unplowed_m2 - r.area.plowed_twice_m2, r.area.field_m2, 1e-4 * r.area.field_m2) << k;
  }
  EXPECT_GT(answered, 0);
}

TEST(HeadlandSearch, UpwardToTheFirstWidthThatFitsGivesTheAnswerOfEveryWidthSimulated) {
  // The same answer as simulating every width (the search as it was), from fewer widths: those
  // up to the answer, (answer − bound)/1 cm + 1 of them.
  auto s = small_field("semi_continuous");
  const auto upward = run::find_min_headland(s, std::string("semi_continuous"));
  const auto every = run::find_min_headland(s, std::string("semi_continuous"), true);
  const auto& a = upward.methods[0];
  const auto& b = every.methods[0];
  ASSERT_TRUE(a.min_headland_m && b.min_headland_m);
  EXPECT_EQ(*a.min_headland_m, *b.min_headland_m);
  EXPECT_EQ(a.total_s_at_min, b.total_s_at_min);
  EXPECT_EQ(a.limiting_operation, b.limiting_operation);
  EXPECT_EQ(a.simulated, static_cast<int>(std::lround((*a.min_headland_m - upward.from_m) * 100)) + 1);
  EXPECT_LT(a.simulated, upward.widths);
  EXPECT_EQ(b.simulated, every.widths);
  EXPECT_FALSE(upward.all);
  EXPECT_TRUE(every.all);
}

TEST(HeadlandSearch, NoWidthNarrowerThanTheImplementIsTriedAndAFieldNoneFitsIsRefusedAtOnce) {
  // A 5 m implement: the bound is its width, not the machine's 3.17 m reach (hand).
  auto s = small_field("semi_continuous");
  s.implement.width_m = 5.0;
  const auto range = run::headland_range(s, 1);
  EXPECT_NEAR(range.from_m, 5.0, 1e-12);
  EXPECT_NEAR(range.to_m, (30 - 5.0) / 2, 1e-12);
  EXPECT_TRUE(range.problems.empty());
  // A 20 m implement on the 30 m wide field: headlands of at most (30 − 20)/2 = 5 m, narrower than
  // the implement: nothing is simulated, the implement is to blame.
  s.implement.width_m = 20.0;
  const auto none = run::headland_range(s, 1);
  EXPECT_EQ(none.widths, 0);
  ASSERT_EQ(none.problems.size(), 1u);
  EXPECT_EQ(none.problems[0].key_path, "implement.width_m");
  EXPECT_NE(none.problems[0].message.find("at most (30 − 20)/2 = 5.00 m"), std::string::npos) << none.problems[0].message;
  EXPECT_THROW((void)run::find_min_headland(s, std::string("semi_continuous")), core::UsageError);
}

TEST(HeadlandSearch, ItsWorkIsCountedAsDoneAndBounded) {
  // A 2 km square field with the 0.7 m plow: (2000 − 0.7)/2 − 3.17 m in 1 cm is 99 649 widths, each
  // plan up to 2·⌈2000/0.7⌉ + 16·⌈999.65/0.7⌉ + 16 = 28 596 operations (hand): 2.8e9 for one method
  // if every plan ran to its end. The plans that leave stop at their first leaving operation, and
  // the search is not refused.
  scenario::Scenario s;
  s.field = field::rectangle(2000, 2000, 7);
  const auto range = run::headland_range(s, 1);
  EXPECT_EQ(range.widths, 99649);
  EXPECT_NEAR(range.trial_work, 28596, 1.0);
  EXPECT_NEAR(range.work, 99649.0 * 28596, 1.0);
  const auto found = run::find_min_headland(s, std::string("semi_continuous"));
  ASSERT_TRUE(found.methods[0].min_headland_m);
  EXPECT_TRUE(found.methods[0].bounded.empty());
  EXPECT_GT(found.work_done, 0.0);
  EXPECT_LE(found.work_done, run::kMaxHeadlandSearchWork);
  // A bound below one plan's most refuses the search before any width (the CLI exits 2).
  try {
    (void)run::find_min_headland(s, std::string("semi_continuous"), false, std::nullopt, 28000);
    FAIL() << "searched";
  } catch (const core::UsageError& e) {
    EXPECT_EQ(std::string(e.what()), "a plan of this field may take up to 2.86e+04 operations' work, more than the 2.8e+04 a whole search "
                                     "may do: a headland search cannot simulate even one width");
  }
  // The small field with room for about 40 widths' plans: the search stops where the work done
  // leaves no room for the next width's, with no answer, and says so. Each width is counted as its
  // plan took, so the stop is the same whatever the cores.
  auto f = small_field("semi_continuous");
  const auto r = run::headland_range(f, 1);
  const double bound = 40 * r.trial_work;
  const auto stopped = run::find_min_headland(f, std::string("semi_continuous"), true, std::nullopt, bound);
  const auto& a = stopped.methods[0];
  EXPECT_FALSE(a.bounded.empty());
  EXPECT_NE(a.bounded.find("stopped it after"), std::string::npos) << a.bounded;
  EXPECT_LT(a.simulated, stopped.widths);
  // Each width taken had room for its plan's most (its estimate, plus a trial's 16 besides).
  EXPECT_LE(stopped.work_done, bound + 16);
  EXPECT_GT(stopped.work_done + r.trial_work, bound);
  const auto again = run::find_min_headland(f, std::string("semi_continuous"), true, std::nullopt, bound);
  EXPECT_EQ(again.methods[0].simulated, a.simulated);
  EXPECT_EQ(again.work_done, stopped.work_done);
}

/// The operations' ends, to compare two plans.
std::vector<std::array<double, 4>> ends(const plan::Plan& p) {
  std::vector<std::array<double, 4>> out;
  for (const auto& op : p.ops) out.push_back({op.start.x(), op.start.y(), op.end.x(), op.end.y()});
  return out;
}

TEST(HeadlandSearch, APlanThatStopsAtItsFirstLeavingOperationHasTheWholePlansOperationsUpToIt) {
  // The search's trials stop planning at the first operation that leaves: the rectangle and a
  // GPS-traced parcel, every method, at widths where plans leave and where they fit. The stopped
  // plan must be the whole plan's first operations, up to and with its first leaving one, and say
  // the same of it (the search reports it).
  std::vector<std::pair<scenario::Scenario, std::vector<double>>> cases;
  cases.emplace_back(small_field("semi_continuous"), std::vector<double>{5.0, 8.0, 12.0});
  cases.emplace_back(scenario::load_file(std::string(TILLSIM_SOURCE_DIR) + "/scenarios/examples/parcel_gps.yaml"),
                     std::vector<double>{9.0, 15.0});
  for (auto& [base, widths] : cases)
    for (const char* method : {"semi_continuous", "mixed", "continuous", "back"})
      for (const double w : widths) {
        scenario::Scenario s = base;
        s.field.headland_m = w;
        s.plan.peripheral = method;
        s.clearance.mode = check::ClearanceMode::report;
        const std::string what = fmt::format("{} at {} m, {}", s.name, w, method);
        std::optional<run::World> full, stopped;
        try {
          full.emplace(s, run::Options{.totals_only = true});
        } catch (const run::Unworkable&) {  // the method cannot work the field at this width: nor can the trial
          EXPECT_THROW(stopped.emplace(s, run::Options{.first_leaving_only = true, .totals_only = true}), run::Unworkable) << what;
          continue;
        }
        full->run();
        stopped.emplace(s, run::Options{.first_leaving_only = true, .totals_only = true});
        stopped->run();
        const auto& a = full->result().result();
        const auto& b = stopped->result().result();
        std::optional<std::size_t> first;
        for (std::size_t i = 0; i < a.clearance.by_op.size() && !first; ++i)
          if (a.clearance.leaves(*a.clearance.by_op[i])) first = i;
        EXPECT_EQ(b.plan.stopped_leaving, first.has_value()) << what;
        auto want = ends(a.plan);
        if (first) want.resize(*first + 1);
        EXPECT_EQ(ends(b.plan), want) << what;
        EXPECT_EQ(b.clearance.leaving, first ? 1u : 0u) << what;
        if (first) {
          ASSERT_TRUE(b.clearance.worst_op) << what;
          EXPECT_EQ(*b.clearance.worst_op, *first) << what;
          EXPECT_EQ(b.clearance.worst().min_clearance_m, a.clearance.by_op[*first]->min_clearance_m) << what;
        }
      }
}

}  // namespace
}  // namespace tillsim
