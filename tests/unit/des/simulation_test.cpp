// The event kernel: FIFO order at equal times, run_until, observers, scheduling rules, and the
// chain case (one event pending, kept out of the heap) against a plain ordered queue.
#include "tillsim/des/simulation.hpp"

#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <stdexcept>
#include <utility>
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

/// A plain kernel to hold the real one to: every pending event in a map ordered by (time,
/// insertion sequence), the rule the kernel documents.
struct ReferenceKernel {
  double now_s = 0.0;
  std::uint64_t seq = 0;
  std::map<std::pair<double, std::uint64_t>, std::int64_t> pending;  // -> the event's ref
  void schedule(double delay_s, std::int64_t ref) { pending.emplace(std::pair(now_s + delay_s, seq++), ref); }
};

/// What each fired event schedules, the same for both kernels: a function of its ref alone.
struct Fanout {
  std::uint64_t seed;
  /// 0 to 3 children (mostly 1: chains, with bursts and quiet spells), delays that are often
  /// 0 or equal, so that ties decide the order.
  std::vector<std::pair<double, std::int64_t>> children(std::int64_t ref) const {
    std::mt19937_64 rng(seed * 1000003u + static_cast<std::uint64_t>(ref));
    const int n = std::discrete_distribution<int>({2, 10, 2, 1})(rng);
    std::vector<std::pair<double, std::int64_t>> out;
    for (int c = 0; c < n; ++c) {
      const int kind = static_cast<int>(rng() % 4);
      const double d = kind == 0 ? 0.0 : kind == 1 ? 1.0 : std::uniform_real_distribution<double>(0.0, 5.0)(rng);
      // Unsigned, so that deep chains wrap rather than overflow (a ref only needs to be distinct).
      out.emplace_back(d, static_cast<std::int64_t>(static_cast<std::uint64_t>(ref) * 4u + static_cast<std::uint64_t>(c) + 1u));
    }
    return out;
  }
};

struct Fired {
  std::int64_t ref;
  double time_s;
  bool operator==(const Fired&) const = default;
};

std::vector<Fired> run_kernel(const Fanout& f, int roots, std::size_t limit, double pause_s) {
  Simulation sim;
  std::vector<Fired> fired;
  struct Fire {
    const Fanout* f;
    std::vector<Fired>* fired;
    std::size_t limit;
    void go(Simulation& s, std::int64_t ref) const {
      fired->push_back({ref, s.now()});
      if (fired->size() >= limit) return;
      for (const auto& edge : f->children(ref)) {
        const auto child = edge.second;  // a named variable: clang 14 cannot capture a structured binding
        s.schedule(edge.first, 0, "e", child, [self = this, child](Simulation& s2) { self->go(s2, child); });
      }
    }
  };
  const Fire fire{&f, &fired, limit};
  for (int r = 0; r < roots; ++r)
    sim.schedule_at(0.5 * r, 0, "root", r, [&fire, r](Simulation& s) { fire.go(s, r); });
  sim.run_until(pause_s);  // a stop part way, as a caller stepping the world does
  sim.run();
  return fired;
}

std::vector<Fired> run_reference(const Fanout& f, int roots, std::size_t limit) {
  ReferenceKernel k;
  std::vector<Fired> fired;
  for (int r = 0; r < roots; ++r) k.pending.emplace(std::pair(0.5 * r, k.seq++), r);
  while (!k.pending.empty()) {
    const auto it = k.pending.begin();
    k.now_s = it->first.first;
    const std::int64_t ref = it->second;
    k.pending.erase(it);
    fired.push_back({ref, k.now_s});
    if (fired.size() >= limit) continue;
    for (const auto& [d, child] : f.children(ref)) k.schedule(d, child);
  }
  return fired;
}

TEST(Simulation, FiresInTheOrderOfAPlainOrderedQueueOnRandomSchedules) {
  // One root: a chain that now and then forks (the heap takes over) and dies back to one
  // pending event (the chain case again); several roots: the heap from the start.
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const Fanout f{seed};
    const int roots = seed % 3 == 0 ? 3 : 1;
    const auto got = run_kernel(f, roots, 400, 2.0 + static_cast<double>(seed % 7));
    const auto want = run_reference(f, roots, 400);
    ASSERT_EQ(got, want) << "seed " << seed;
  }
}

TEST(Simulation, AChainKeepsItsEventOutOfTheHeapAndCountsItPending) {
  Simulation sim;
  int fired = 0;
  sim.schedule_at(1.0, 0, "a", 0, [&](Simulation& s) {
    ++fired;
    EXPECT_EQ(s.pending(), 0u);
    s.schedule(1.0, 0, "b", 1, [&](Simulation&) { ++fired; });
    EXPECT_EQ(s.pending(), 1u);
  });
  EXPECT_EQ(sim.pending(), 1u);
  EXPECT_EQ(sim.run_until(1.5), 1u);  // the waiting event's time decides, as a queued one's would
  EXPECT_EQ(sim.pending(), 1u);
  sim.schedule_at(1.5, 0, "c", 2, [&](Simulation&) { fired += 10; });  // a second pending: the heap
  EXPECT_EQ(sim.pending(), 2u);
  EXPECT_EQ(sim.run(), 2u);
  EXPECT_EQ(fired, 12);
  EXPECT_THROW(sim.schedule_at(std::numeric_limits<double>::infinity(), 0, "inf", 0, nullptr), std::invalid_argument);
  EXPECT_THROW(sim.schedule_at(std::numeric_limits<double>::quiet_NaN(), 0, "nan", 0, nullptr), std::invalid_argument);
}

TEST(Simulation, AnActionTooLargeToStoreInlineRunsOnceAndIsFreed) {
  auto owned = std::make_shared<int>(0);
  {
    Simulation sim;
    // A shared_ptr is not trivially copyable: this action lives on the heap.
    sim.schedule_at(1.0, 0, "heap", 0, [owned](Simulation&) { ++*owned; });
    sim.schedule_at(2.0, 0, "never run", 0, [owned](Simulation&) { *owned += 100; });
    EXPECT_EQ(owned.use_count(), 3);
    EXPECT_EQ(sim.run_until(1.5), 1u);
    EXPECT_EQ(*owned, 1);
    EXPECT_EQ(owned.use_count(), 2);  // the fired one is gone, the pending one kept
  }
  EXPECT_EQ(owned.use_count(), 1);  // and freed with the kernel, unfired
  EXPECT_EQ(*owned, 1);
}

}  // namespace
}  // namespace tillsim::des
