// The event kernel: FIFO order at equal times, run_until, observers, scheduling rules.
#include "tillsim/des/simulation.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace tillsim::des {
namespace {

TEST(Simulation, EqualTimesFireInSchedulingOrder) {
  Simulation sim;
  std::vector<int> fired;
  for (int i = 0; i < 5; ++i) sim.schedule_at(1.0, 0, "e", i, [&fired, i](Simulation&) { fired.push_back(i); });
  sim.schedule_at(0.5, 1, "early", 9, [&fired](Simulation&) { fired.push_back(9); });
  EXPECT_EQ(sim.run(), 6u);
  EXPECT_EQ(fired, (std::vector<int>{9, 0, 1, 2, 3, 4}));
}

TEST(Simulation, ActionsScheduleFurtherEventsAndTheClockFollows) {
  Simulation sim;
  std::vector<double> times;
  sim.schedule_at(0.0, 0, "start", 0, [&](Simulation& s) {
    times.push_back(s.now());
    s.schedule(2.5, 0, "next", 1, [&](Simulation& s2) {
      times.push_back(s2.now());
      s2.schedule(0.0, 0, "same time", 2, [&](Simulation& s3) { times.push_back(s3.now()); });
    });
  });
  sim.run();
  EXPECT_EQ(times, (std::vector<double>{0.0, 2.5, 2.5}));
  EXPECT_DOUBLE_EQ(sim.now(), 2.5);
}

TEST(Simulation, RunUntilStopsAtTheTimeAndKeepsTheRest) {
  Simulation sim;
  int fired = 0;
  for (double t : {1.0, 2.0, 3.0, 4.0}) sim.schedule_at(t, 0, "e", 0, [&](Simulation&) { ++fired; });
  EXPECT_EQ(sim.run_until(2.0), 2u);  // events at exactly t fire
  EXPECT_EQ(fired, 2);
  EXPECT_DOUBLE_EQ(sim.now(), 2.0);
  EXPECT_EQ(sim.pending(), 2u);
  EXPECT_EQ(sim.run_until(2.5), 0u);
  EXPECT_DOUBLE_EQ(sim.now(), 2.5);
  EXPECT_EQ(sim.run(), 2u);
}

TEST(Simulation, ObserversSeeEveryEventWithItsAgentAndTag) {
  Simulation sim;
  std::vector<std::string> seen;
  sim.observe([&](const EventInfo& e) { seen.push_back(std::to_string(e.agent) + ":" + e.tag + "@" + std::to_string(e.seq)); });
  sim.schedule_at(1.0, 7, "b", 0, nullptr);
  sim.schedule_at(0.0, 3, "a", 0, nullptr);  // several agents share one kernel
  sim.run();
  EXPECT_EQ(seen, (std::vector<std::string>{"3:a@1", "7:b@0"}));
}

TEST(Simulation, RefusesEventsInThePastAndNegativeDelays) {
  Simulation sim;
  sim.schedule_at(5.0, 0, "e", 0, nullptr);
  sim.run();
  EXPECT_THROW(sim.schedule_at(4.0, 0, "late", 0, nullptr), std::invalid_argument);
  EXPECT_THROW(sim.schedule(-1.0, 0, "neg", 0, nullptr), std::invalid_argument);
  EXPECT_FALSE(sim.step());
}

}  // namespace
}  // namespace tillsim::des
