// A world stepped by hand: the same result as run() to the bit, its clock, and `best`'s candidates
// each on a clock of its own. Expected totals are the run's own (the same scenario run twice).
#include "tillsim/run/world.hpp"

#include <gtest/gtest.h>

namespace tillsim::run {
namespace {

scenario::Scenario paper(const std::string& method) {
  scenario::Scenario s;  // the paper's default field, 50 m × 200 m, headland 7 m
  s.plan.peripheral = method;
  s.clearance.mode = check::ClearanceMode::off;
  return s;
}

TEST(World, SteppingByHandEqualsRunningToTheEnd) {
  for (const std::string m : {"semi_continuous", "best"}) {
    const auto s = paper(m);
    World stepped(s);
    std::size_t events = 0;
    double last = 0.0;
    while (stepped.step()) {
      ++events;
      ASSERT_GE(stepped.now_s(), 0.0);
      if (m != "best") {
        ASSERT_GE(stepped.now_s(), last);  // one kernel: the clock never goes back
      }
      last = stepped.now_s();
    }
    EXPECT_TRUE(stepped.done());
    EXPECT_FALSE(stepped.step());
    World whole(s);
    whole.run();
    const auto& a = stepped.result();
    const auto& b = whole.result();
    ASSERT_EQ(a.methods.size(), b.methods.size());
    EXPECT_EQ(a.chosen, b.chosen);
    EXPECT_EQ(stepped.method(), whole.method());
    std::size_t all = 0;
    for (std::size_t i = 0; i < a.methods.size(); ++i) {
      EXPECT_EQ(a.methods[i].total_s, b.methods[i].total_s);  // bit for bit
      EXPECT_EQ(a.methods[i].records.size(), b.methods[i].records.size());
      all += a.methods[i].events;
    }
    // Each true step() fired an event, or found the method's events done and started the next.
    EXPECT_EQ(events, all + a.methods.size() - 1) << m;
  }
}

TEST(World, TheResultIsWhatSimulateGives) {
  const auto s = paper("best");
  World w(s);
  w.run();
  const auto r = simulate(s);
  EXPECT_EQ(w.result().result().total_s, r.result().total_s);
  EXPECT_EQ(w.method(), "semi_continuous");  // the paper's field: Table 1's choice at L/W 4, 1 ha
  EXPECT_EQ(w.now_s(), w.result().methods.back().total_s);  // the last candidate's clock at its end
}

TEST(World, BestRunsEveryCandidateOnAClockOfItsOwn) {
  const auto s = paper("best");
  World w(s);
  EXPECT_EQ(w.method(), "mixed");  // the registry's first
  while (w.method() == "mixed" && w.step()) {
  }
  EXPECT_EQ(w.method(), "back");
  EXPECT_LT(w.now_s(), 1.0);  // back's clock starts at 0
}

TEST(World, AFieldNoMethodCanWorkIsUnworkableWithEveryReason) {
  auto s = paper("best");
  s.plan.turn_policy = "u";  // inner intervals from b = 0.7 m < 2r: no method can turn
  try {
    World w(s);
    FAIL() << "no Unworkable";
  } catch (const Unworkable& e) {
    EXPECT_STREQ(e.what(), "no peripheral method can work this field");
    EXPECT_EQ(e.reasons().size(), 4u);
  }
}

TEST(World, ASummaryOnlyRunKeepsEveryNoteAndItsAreaButNotItsWords) {
  // The paper's field: every method leaves strips short of the bunds (noted), mixed and
  // continuous note more; the totals and areas must not depend on whether the notes are worded.
  auto s = paper("best");
  s.plan.mixed_headland_strips = 1;  // mixed notes its unplowed headland strip too
  World full(s), summary(s, Options{.summary_only = true});
  full.run(), summary.run();
  const auto& a = full.result();
  const auto& b = summary.result();
  ASSERT_EQ(a.methods.size(), b.methods.size());
  std::size_t notes = 0;
  for (std::size_t i = 0; i < a.methods.size(); ++i) {
    const auto& x = a.methods[i];
    const auto& y = b.methods[i];
    EXPECT_EQ(x.total_s, y.total_s);
    EXPECT_EQ(x.area.unplowed_m2, y.area.unplowed_m2);
    EXPECT_EQ(x.area.plowed_twice_m2, y.area.plowed_twice_m2);
    ASSERT_EQ(x.plan.unplowed.size(), y.plan.unplowed.size());
    ASSERT_EQ(x.plan.plowed_twice.size(), y.plan.plowed_twice.size());
    // (The driven notes need the paths, which a summary-only run does not follow.)
    for (std::size_t k = 0; k < x.plan.unplowed.size(); ++k) {
      EXPECT_EQ(x.plan.unplowed[k].area_m2, y.plan.unplowed[k].area_m2);
      EXPECT_FALSE(x.plan.unplowed[k].reason.empty());
      EXPECT_TRUE(y.plan.unplowed[k].reason.empty());
      ++notes;
    }
    EXPECT_EQ(x.plan.incomplete, y.plan.incomplete);  // `best` reads it: always worded
  }
  EXPECT_GE(notes, 5u);
}

}  // namespace
}  // namespace tillsim::run
