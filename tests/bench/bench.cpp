// tillsim's benchmarks (Google Benchmark): the event kernel alone, one paper field planned and
// simulated, and all 88 Table 1 cells (the paper time model, no clearance check, summary only);
// the largest traced boundary cut into corners and sides, and simplified.
// Not part of the test run: build/bin/tillsim_bench (docs/performance.md has the commands).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "tillsim/analytic/table1.hpp"
#include "tillsim/core/memory.hpp"
#include "tillsim/des/simulation.hpp"
#include "tillsim/field/sides.hpp"
#include "tillsim/run/run.hpp"
#include "../unit/field/traces.hpp"

namespace {

using namespace tillsim;

/// One event at a time: each action schedules the next (a tractor's operations in a row).
void BM_KernelChain(benchmark::State& state) {
  const auto n = static_cast<std::int64_t>(state.range(0));
  for (auto _ : state) {
    des::Simulation sim;
    std::int64_t left = n;
    struct Next {
      std::int64_t* left;
      void operator()(des::Simulation& s) const {
        if (--*left > 0) s.schedule(1.0, 0, "e", *left, *this);
      }
    };
    sim.schedule_at(0.0, 0, "e", 0, Next{&left});
    benchmark::DoNotOptimize(sim.run());
  }
  state.SetItemsProcessed(state.iterations() * n);
  state.counters["events_per_s"] = benchmark::Counter(static_cast<double>(state.iterations() * n), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_KernelChain)->Arg(1 << 16);

/// 1024 events pending at random times; each fired event schedules another (a busy queue).
void BM_KernelQueue(benchmark::State& state) {
  const auto n = static_cast<std::int64_t>(state.range(0));
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> delay(0.0, 10.0);
  std::vector<double> delays(4096);
  for (auto& d : delays) d = delay(rng);
  for (auto _ : state) {
    des::Simulation sim;
    std::int64_t left = n;
    std::size_t k = 0;
    struct Again {
      std::int64_t* left;
      std::size_t* k;
      const std::vector<double>* delays;
      void operator()(des::Simulation& s) const {
        if (--*left > 0) s.schedule((*delays)[(*k)++ & 4095], 0, "e", 0, *this);
      }
    };
    for (int i = 0; i < 1024; ++i) sim.schedule_at(delays[static_cast<std::size_t>(i)], 0, "e", 0, Again{&left, &k, &delays});
    benchmark::DoNotOptimize(sim.run());
  }
  state.SetItemsProcessed(state.iterations() * (n + 1023));
}
BENCHMARK(BM_KernelQueue)->Arg(1 << 16);

scenario::Scenario paper_field(const std::string& m) {
  scenario::Scenario s;  // the paper's setting: 1 ha, L/W = 4 (50 m × 200 m), headland 7 m
  s.plan.peripheral = m;
  s.clearance.mode = check::ClearanceMode::off;
  return s;
}

/// BM_OneField's argument: 0…3 one method, 4 `best`.
constexpr const char* kOneFieldMethods[] = {"mixed", "back", "semi_continuous", "continuous", "best"};

/// Plan and simulate one paper field with one method, summary only.
void BM_OneField(benchmark::State& state) {
  const char* method = kOneFieldMethods[state.range(0)];
  const auto s = paper_field(method);
  std::size_t ops = 0;
  for (auto _ : state) {
    const auto r = run::simulate(s, {.summary_only = true});
    ops = r.result().plan.ops.size();
    benchmark::DoNotOptimize(r.result().total_s);
  }
  state.counters["operations"] = static_cast<double>(ops);
  state.SetLabel(method);
}
BENCHMARK(BM_OneField)->DenseRange(0, 4)->Unit(benchmark::kMicrosecond);

/// One field of the paper's setting at L/W = 4 from 0.1 ha to 100 ha (the argument in tenths of
/// a hectare), one method (the second argument, as BM_OneField's) or `best`: the time per field
/// against its number of operations, which must grow linearly.
void BM_FieldSize(benchmark::State& state) {
  auto s = paper_field(kOneFieldMethods[state.range(1)]);
  const double area_m2 = static_cast<double>(state.range(0)) * 1e3;
  s.field.width_m = std::sqrt(area_m2 / 4), s.field.length_m = 4 * s.field.width_m;
  std::size_t ops = 0;
  for (auto _ : state) {
    const auto r = run::simulate(s, {.summary_only = true});
    ops = 0;
    for (const auto& m : r.methods) ops += m.plan.ops.size();
    benchmark::DoNotOptimize(r.result().total_s);
  }
  state.counters["operations"] = static_cast<double>(ops);
  state.counters["s_per_operation"] =
      benchmark::Counter(static_cast<double>(ops) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel(kOneFieldMethods[state.range(1)]);
}
BENCHMARK(BM_FieldSize)->ArgsProduct({{1, 3, 10, 30, 100, 300, 1000}, {2, 4}})->Unit(benchmark::kMicrosecond);

/// The 88 feasible cells of Table 1, each with `best` (four methods), summary only.
void BM_Table1Cells(benchmark::State& state) {
  const auto rows = analytic::regenerate_table1(analytic::parse_table1_csv(analytic::builtin_table1_csv(), "table1"));
  std::vector<scenario::Scenario> cells;
  for (const auto& r : rows)
    if (r.feasible) {
      auto s = paper_field("best");
      s.field.width_m = r.width_m, s.field.length_m = r.length_m;
      cells.push_back(s);
    }
  for (auto _ : state)
    for (const auto& s : cells) benchmark::DoNotOptimize(run::simulate(s, {.summary_only = true}).result().total_s);
  state.counters["cells"] = static_cast<double>(cells.size());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(cells.size()));
}
BENCHMARK(BM_Table1Cells)->Unit(benchmark::kMillisecond);

/// About the largest boundary accepted (field::kMaxBoundaryVertices, 10 000): a 499 m square
/// traced every 0.1–0.3 m with ±1 cm of noise, cut into corners and sides (a 9 m window).
field::Polygon largest_trace() {
  std::mt19937 rng(1);
  field::test::Turtle t(0, 0, 0);
  for (int k = 0; k < 4; ++k) t.straight(499).turn(90);
  return t.trace(rng, 0.1, 0.3, 0.01);
}

void BM_OutlineLargestTrace(benchmark::State& state) {
  const field::Polygon v = largest_trace();
  for (auto _ : state) benchmark::DoNotOptimize(field::outline(v, 9.0).corners.size());
  state.counters["vertices"] = static_cast<double>(v.size());
}
BENCHMARK(BM_OutlineLargestTrace)->Unit(benchmark::kMillisecond);

/// The same trace simplified within 0.15 m, inside only.
void BM_SimplifyLargestTrace(benchmark::State& state) {
  const field::Polygon v = largest_trace();
  for (auto _ : state) benchmark::DoNotOptimize(field::simplify(v, 0.15).polygon.size());
  state.counters["vertices"] = static_cast<double>(v.size());
}
BENCHMARK(BM_SimplifyLargestTrace)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  tillsim::core::keep_freed_memory();  // as the tillsim binary does (core/memory.hpp)
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
