// The replications of a stochastic run, each in a slot of its own so that threads cannot change
// them.
#include "tillsim/run/replications.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "chain.hpp"
#include "tillsim/core/parallel.hpp"
#include "tillsim/timing/noise.hpp"

namespace tillsim::run {

Spread spread_of(std::vector<double> v) {
  Spread out;
  if (v.empty()) return out;
  const std::size_t n = v.size();
  double sum = 0.0;
  for (double x : v) sum += x;
  out.mean_s = sum / static_cast<double>(n);
  double ss = 0.0;
  for (double x : v) ss += (x - out.mean_s) * (x - out.mean_s);
  out.sd_s = n > 1 ? std::sqrt(ss / static_cast<double>(n - 1)) : 0.0;
  out.sem_s = out.sd_s / std::sqrt(static_cast<double>(n));
  std::sort(v.begin(), v.end());
  const auto rank = [&](std::size_t percent) { return v[std::max<std::size_t>(1, (percent * n + 99) / 100) - 1]; };
  out.p05_s = rank(5);
  out.p50_s = rank(50);
  out.p95_s = rank(95);
  return out;
}

namespace {

/// One replication's draws: per (machine, class) a stream, the draws taken from it so far, and a
/// cursor that rewind() sets back for the next method, so that the k-th operation of a class in
/// every method reads the same k-th draw (common random numbers).
class Draws {
 public:
  Draws(const timing::Noise& noise, std::uint64_t seed, std::uint64_t replication) : noise_(noise), seed_(seed), replication_(replication) {}
  double next(int agent, timing::NoiseClass c) {
    const auto key = std::pair(agent, static_cast<int>(c));
    auto it = streams_.find(key);
    if (it == streams_.end())
      it = streams_.emplace(key, Drawn{timing::Stream(seed_, replication_, static_cast<std::uint64_t>(agent), static_cast<std::uint64_t>(c)), {}, 0}).first;
    auto& d = it->second;
    if (d.read == d.values.size()) d.values.push_back(noise_.draw(c, d.stream));
    return d.values[d.read++];
  }
  void rewind() {
    for (auto& [key, d] : streams_) d.read = 0;
  }

 private:
  struct Drawn {
    timing::Stream stream;
    std::vector<double> values;
    std::size_t read;
  };
  const timing::Noise& noise_;
  std::uint64_t seed_, replication_;
  std::map<std::pair<int, int>, Drawn> streams_;
};

}  // namespace

void replicate(const scenario::Scenario& s, const timing::TimeModel& model, RunResult& r, unsigned jobs) {
  const auto& def = s.time_model.stochastic;
  const timing::Noise noise(s.time_model, model, s.tractor, s.implement);
  const auto n = static_cast<std::size_t>(def.replications);
  auto& series = r.noise.emplace();
  for (int c = 0; c < timing::kNoiseClasses; ++c) {
    const auto k = static_cast<timing::NoiseClass>(c);
    series[c] = {noise.residuals(k).size(), noise.sd(k)};
  }
  // Per method, each operation's class (or none), found once.
  std::vector<std::vector<std::optional<timing::NoiseClass>>> classes(r.methods.size());
  for (std::size_t m = 0; m < r.methods.size(); ++m) {
    for (const auto& op : r.methods[m].plan.ops) classes[m].push_back(noise.class_of(op));
    auto& reps = r.methods[m].replications.emplace();
    reps.total_s.assign(n, 0.0);
    reps.by_kind_s.assign(n, {});
  }
  core::for_each_index(n, jobs, [&](std::size_t k) {
    Draws draws(noise, static_cast<std::uint64_t>(def.seed), k);
    std::vector<double> durations_s;
    std::vector<OperationRecord> records;
    for (std::size_t m = 0; m < r.methods.size(); ++m) {
      MethodResult& method = r.methods[m];
      const auto& ops = method.plan.ops;
      draws.rewind();
      durations_s.resize(ops.size());
      auto& by_kind = method.replications->by_kind_s[k];
      for (std::size_t i = 0; i < ops.size(); ++i) {
        double t = method.records[i].duration_s;
        if (const auto c = classes[m][i]) t = noise.apply(ops[i], t, draws.next(ops[i].agent, *c));
        durations_s[i] = t;
        by_kind[static_cast<int>(ops[i].kind)] += t;
      }
      records.assign(ops.size(), {});
      des::Simulation sim;
      detail::Chain chain(ops, durations_s, records);
      chain.start(sim);
      sim.run();
      method.replications->total_s[k] = chain.end_s();
    }
  });
  for (auto& method : r.methods) {
    auto& reps = *method.replications;
    reps.total = spread_of(reps.total_s);
    for (int kind = 0; kind < route::kOpKinds; ++kind) {
      std::vector<double> v(n);
      for (std::size_t k = 0; k < n; ++k) v[k] = reps.by_kind_s[k][kind];
      reps.by_kind[kind] = spread_of(std::move(v));
    }
  }
  // Which method `best` would have chosen in each replication.
  std::vector<std::size_t> firsts(r.methods.size(), 0);
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t first = 0;
    for (std::size_t m = 1; m < r.methods.size(); ++m)
      if (choice_rank(s, r.methods[m], r.methods[m].replications->total_s[k]) <
          choice_rank(s, r.methods[first], r.methods[first].replications->total_s[k]))
        first = m;
    ++firsts[first];
  }
  for (std::size_t m = 0; m < r.methods.size(); ++m)
    r.methods[m].replications->p_fastest = static_cast<double>(firsts[m]) / static_cast<double>(n);
}

}  // namespace tillsim::run
