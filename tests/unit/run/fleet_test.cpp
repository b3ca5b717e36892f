// Fleets: one machine as a fleet is the lone machine; two identical machines on equal lands split
// them evenly (the makespan worked from the lone machine's own operations); and, on random fleets
// and fields, no land has two machines, the periphery waits for every land, and no two footprints
// overlap.
#include <algorithm>
#include <map>
#include <random>

#include <gtest/gtest.h>

#include "tillsim/report/report.hpp"
#include "tillsim/run/run.hpp"
#include "tillsim/scenario/load.hpp"

namespace tillsim::run {
namespace {

scenario::Scenario field(double width_m, double length_m, const std::string& method) {
  scenario::Scenario s;
  s.field.width_m = width_m;
  s.field.length_m = length_m;
  s.plan.peripheral = method;
  return s;
}

TEST(Fleet, OfOneMachineIsTheLoneMachine) {
  for (const char* method : {"mixed", "back", "semi_continuous", "continuous"}) {
    const auto lone = field(50, 200, method);
    auto one = lone;
    ASSERT_EQ(scenario::set_key(one, "fleet.count", "1"), "");
    const auto a = simulate(lone), b = simulate(one);
    EXPECT_EQ(a.result().total_s, b.result().total_s) << method;
    EXPECT_EQ(report::events_csv(a.result()), report::events_csv(b.result())) << method;
    EXPECT_EQ(a.result().time_by_kind_s, b.result().time_by_kind_s) << method;
  }
}

TEST(Fleet, TwoIdenticalMachinesSplitEqualLandsEvenly) {
  // 42 m = two 7 m headlands and four lands of ten 0.7 m passes. The lone machine works land 1,
  // turns onto land 2, works it, turns onto land 3 ... then the ring. Shared: machine 1 works lands
  // 1-2 (with its turn 1→2), machine 2 lands 3-4 (with its turn 3→4); they end together, so the
  // ring goes to machine 1 (ties to the first), which transfers to it (0 s in the paper's model)
  // once machine 2's last pass has ended at the same instant: no wait. Makespan = lands 1-2 and
  // their turn, then the ring.
  const auto lone_s = field(42, 150, "semi_continuous");
  auto two_s = lone_s;
  ASSERT_EQ(scenario::set_key(two_s, "fleet.count", "2"), "");
  const auto lone = simulate(lone_s), two = simulate(two_s);
  const auto& l = lone.result();
  std::map<int, double> land_s;  // land → its operations' time, the turn onto the next land included
  double ring_s = 0.0, inner_s = 0.0;
  for (std::size_t i = 0; i < l.plan.ops.size(); ++i) {
    const auto& op = l.plan.ops[i];
    if (op.part == route::Part::inner) land_s[op.section] += l.records[i].duration_s, inner_s += l.records[i].duration_s;
    else ring_s += l.records[i].duration_s;
  }
  ASSERT_EQ(land_s.size(), 4u);
  const auto& t = two.result();
  ASSERT_EQ(t.agents.size(), 2u);
  EXPECT_EQ(t.agents[0].lands, (std::vector<int>{1, 2}));
  EXPECT_EQ(t.agents[1].lands, (std::vector<int>{3, 4}));
  EXPECT_TRUE(t.agents[0].periphery);
  // Lands 1-3 each end with their turn onto the next; land 4 ends on a pass, so the turn from land
  // 2 onto land 3, which neither machine drives, is land_s[2] − land_s[4], and machine 1's lands
  // take land_s[1] + land_s[4] (a land, its turn, a land).
  EXPECT_NEAR(t.total_s, land_s[1] + land_s[4] + ring_s, 1e-6);
  EXPECT_NEAR(t.agents[1].busy_s, land_s[3] + land_s[4], 1e-6);
  // Half the inner time each, but for that turn.
  const double turn_2_3 = land_s[2] - land_s[4];
  EXPECT_GT(turn_2_3, 0.0);
  EXPECT_NEAR(t.agents[0].busy_s - ring_s, (inner_s - turn_2_3) / 2, 1e-6);
  EXPECT_TRUE(t.waits.empty());
  EXPECT_EQ(t.agents[0].waiting_s, 0.0);
  EXPECT_NEAR(t.agents[1].idle_s, ring_s, 1e-6);
  EXPECT_EQ(t.separation.overlapping, 0u);
  EXPECT_LT(t.total_s, 0.5 * l.total_s + ring_s);
}

TEST(Fleet, RandomFleetsKeepALandToAMachineThePeripheryLastAndTheirFootprintsApart) {
  std::mt19937 rng(20261222);  // fixed: the same fields every time
  const char* methods[] = {"mixed", "back", "semi_continuous", "continuous"};
  for (int trial = 0; trial < 12; ++trial) {
    auto s = field(30 + static_cast<double>(rng() % 90), 60 + static_cast<double>(rng() % 240), methods[rng() % 4]);
    const int n = 2 + static_cast<int>(rng() % 3);
    s.fleet.clear();
    s.fleet.push_back({n - 1, {}});
    s.fleet.push_back({1, {{"implement.speed_m_s", "1.3"}, {"tractor.name", "other"}}});
    if (rng() % 2) s.plan.fleet_assignment = plan::FleetAssignment::round_robin;
    SCOPED_TRACE(::testing::Message() << "trial " << trial << ": " << s.field.width_m << " × " << s.field.length_m << " m, "
                                      << s.plan.peripheral << ", " << n << " machines, " << plan::name(s.plan.fleet_assignment));
    ASSERT_TRUE(scenario::check(s).empty());
    const auto r = simulate(s).result();
    std::map<int, int> land_agent;
    double inner_end = 0.0, periphery_start = 1e300;
    for (std::size_t i = 0; i < r.plan.ops.size(); ++i) {
      const auto& op = r.plan.ops[i];
      if (op.part == route::Part::inner && op.kind != route::OpKind::transfer) {
        const auto [it, fresh] = land_agent.emplace(op.section, op.agent);
        EXPECT_EQ(it->second, op.agent) << "land " << op.section << " has two machines";
        inner_end = std::max(inner_end, r.records[i].end_s);
      } else if (op.part != route::Part::inner && op.kind != route::OpKind::transfer) {
        periphery_start = std::min(periphery_start, r.records[i].start_s);
      }
    }
    EXPECT_GE(periphery_start, inner_end - 1e-9);
    EXPECT_TRUE(r.separation.checked);
    // Balanced blocks of two lands or more keep a land between machines at work; a block of one
    // land (or round robin) works beside another machine's land, and the report may say so.
    const bool apart = s.plan.fleet_assignment == plan::FleetAssignment::balanced &&
                       std::all_of(r.agents.begin(), r.agents.end(), [](const auto& a) { return a.lands.size() != 1; });
    if (apart) {
      EXPECT_EQ(r.separation.overlapping, 0u);
    }
    EXPECT_TRUE(r.waits.empty());  // the periphery's machine is the last to end its lands
    double busy = 0.0;
    for (const auto& a : r.agents) {
      EXPECT_NEAR(a.busy_s + a.waiting_s + a.idle_s, r.total_s, 1e-6);
      busy += a.busy_s;
    }
    double durations = 0.0;
    for (const auto& rec : r.records) durations += rec.duration_s;
    EXPECT_NEAR(busy, durations, 1e-6);
    EXPECT_TRUE(r.time_monotonic);
  }
}

TEST(Fleet, RefusesMachinesOfOtherWidthsAndNamesTheEntry) {
  auto s = field(50, 200, "best");
  s.fleet = {{1, {}}, {1, {{"implement.width_m", "1.4"}}}};
  const auto problems = scenario::check(s);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].key_path, "fleet[1].implement.width_m");
}

// The area account of a fleet whose machines differ (a longer tractor stops its passes shorter, a
// wider one or one that turns wider moves its passes beside a bund further in): worked − worked
// twice + unplowed = the field, each job's areas taken from the plan of the machine that works it,
// no area negative and none "not explained". A fleet's notes once came from the first machine's
// plan alone: a longer second tractor gave "plowed twice −74.86 m²: not explained by the plan".
TEST(Fleet, TheAreaAccountOfMachinesThatDifferAddsUp) {
  const std::vector<std::vector<std::pair<std::string, std::string>>> others{
      {{"tractor.length_m", "8"}},       {{"tractor.rear_overhang_m", "2.5"}}, {{"tractor.min_turn_radius_m", "40"}},
      {{"tractor.width_m", "3"}},        {{"implement.length_m", "4"}},
      {{"tractor.min_turn_radius_m", "12"}, {"tractor.length_m", "5"}, {"implement.speed_m_s", "1.3"}}};
  int notes_named = 0;
  for (const auto& other : others)
    for (const bool other_first : {false, true})
      for (const char* method : {"mixed", "back", "semi_continuous", "continuous"})
        for (const auto rule : {plan::FleetAssignment::balanced, plan::FleetAssignment::round_robin}) {
          auto s = field(60, 120, method);
          s.plan.fleet_assignment = rule;
          s.clearance.mode = check::ClearanceMode::off;  // the separation check is not what is tested
          const scenario::FleetEntry lone{1, {}}, differ{1, other};
          s.fleet = other_first ? std::vector{differ, lone} : std::vector{lone, differ};
          SCOPED_TRACE(::testing::Message() << other.front().first << "=" << other.front().second << (other_first ? " first, " : " second, ")
                                            << method << ", " << plan::name(rule));
          ASSERT_TRUE(scenario::check(s).empty());
          const auto r = simulate(s).result();
          const auto& a = r.area;
          EXPECT_NEAR(a.worked_m2 - a.plowed_twice_m2 + a.unplowed_m2, a.field_m2, 1e-6 * a.field_m2);
          double unplowed = 0.0, twice = 0.0;
          for (const auto& n : a.unplowed) {
            EXPECT_GT(n.area_m2, 0.0) << n.reason;
            unplowed += n.area_m2;
          }
          for (const auto& n : a.plowed_twice) {
            EXPECT_GT(n.area_m2, 0.0) << n.reason;
            EXPECT_EQ(n.reason.find("not explained"), std::string::npos) << n.reason;
            twice += n.area_m2;
            notes_named += n.reason.rfind("fleet[", 0) == 0 && n.reason.find("]'s plan: ") != std::string::npos;
          }
          EXPECT_NEAR(unplowed, a.unplowed_m2, 1e-9 * a.field_m2);
          EXPECT_NEAR(twice, a.plowed_twice_m2, 1e-6 * a.field_m2);
        }
  EXPECT_GT(notes_named, 0);  // where the plans differ, each entry's part is named
}

// One tiller (a plow scenario whose fleet entry is a rotary tiller) is priced and reported as a
// lone tiller: by the kinematic model a tiller defaults to, with its rotary outcome. A fleet's
// entry was once priced by the scenario's model (the plow's paper model) and had no outcome.
TEST(Fleet, OfOneTillerIsTheLoneTiller) {
  auto lone = field(50, 200, "semi_continuous");
  ASSERT_EQ(scenario::set_key(lone, "implement.kind", "rotary_tiller"), "");
  ASSERT_TRUE(scenario::derive(lone).empty());
  auto one = field(50, 200, "semi_continuous");
  one.fleet = {{1, {{"implement.kind", "rotary_tiller"}}}};
  ASSERT_TRUE(scenario::derive(one).empty());
  ASSERT_TRUE(scenario::check(one).empty());
  ASSERT_EQ(lone.time_model.kind, "kinematic");
  const auto a = simulate(lone), b = simulate(one);
  EXPECT_EQ(a.result().total_s, b.result().total_s);
  EXPECT_EQ(report::events_csv(a.result()), report::events_csv(b.result()));
  ASSERT_TRUE(b.result().rotary.has_value());
  EXPECT_EQ(b.result().rotary->loosened_m3, a.result().rotary->loosened_m3);
  EXPECT_EQ(b.result().rotary->tiller.setting.pitch_m, a.result().rotary->tiller.setting.pitch_m);
}

// A plow and a tiller: each priced as it would be alone, the tiller's outcome its own, over the
// jobs it worked (its worked area less what it worked twice, loosened to the tiller's depth).
TEST(Fleet, APlowAndATillerHaveEachTheirOwn) {
  auto s = field(50, 200, "semi_continuous");
  s.fleet = {{1, {}}, {1, {{"implement.kind", "rotary_tiller"}}}};
  ASSERT_TRUE(scenario::check(s).empty());
  const auto m = simulate(s).result();
  EXPECT_FALSE(m.rotary.has_value());
  ASSERT_EQ(m.agents.size(), 2u);
  EXPECT_FALSE(m.agents[0].rotary.has_value());
  ASSERT_TRUE(m.agents[1].rotary.has_value());
  const auto& o = *m.agents[1].rotary;
  EXPECT_EQ(o.implement.kind, "rotary_tiller");
  const double once = o.soil.setting.area_once_m2, twice = o.soil.setting.area_twice_m2;
  EXPECT_NEAR(once + 2 * twice, m.agents[1].worked_m2, 1e-6);
  EXPECT_NEAR(o.loosened_m3, (once + twice) * o.tiller.loosened_m3_per_m2(), 1e-9);
  // The tiller priced by the kinematic model: its passes at its own 0.5 m/s (the book's standard
  // setting), the plow's at its 1 m/s.
  for (std::size_t i = 0; i < m.plan.ops.size(); ++i) {
    const auto& op = m.plan.ops[i];
    if (op.kind != route::OpKind::work || op.part != route::Part::inner || op.paper.length_m < 1) continue;
    const double speed = (op.paper.length_m - op.unworked_m) / m.records[i].duration_s;
    EXPECT_NEAR(speed, op.agent == 0 ? 1.0 : 0.5, 0.05) << "operation " << i;
  }
}

}  // namespace
}  // namespace tillsim::run
