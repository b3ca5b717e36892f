// Stochastic runs: the noise's residuals, the streams, the floor, and the replications' statistics,
// determinism and common random numbers. Expected values are hand calculations from the paper's
// appendix data (scenarios/paper/appendix_measurements.csv) or statistical bounds stated beside them.
#include <cmath>

#include <gtest/gtest.h>

#include "tillsim/run/replications.hpp"
#include "tillsim/run/run.hpp"
#include "tillsim/scenario/load.hpp"
#include "tillsim/timing/noise.hpp"

namespace tillsim {
namespace {

using timing::NoiseClass;

scenario::Scenario stochastic(const std::string& method, int replications) {
  scenario::Scenario s;  // the paper's default field, 50 m × 200 m, headland 7 m
  s.plan.peripheral = method;
  s.clearance.mode = check::ClearanceMode::off;
  s.time_model.stochastic.replications = replications;
  return s;
}

TEST(Noise, OmegaResidualsAreTheAppendixPointsAboutTheLineCentred) {
  // Ω: y = 13 − 0.6x at x = 0.7 … 4.9 gives 12.58 12.16 11.74 11.32 10.90 10.48 10.06; the
  // appendix has 12.6 12.1 11.7 11.2 10.9 10.4 10.0, so the residuals are 0.02 −0.06 −0.04 −0.12
  // 0 −0.08 −0.06, of mean −0.048571; centred, their sample sd is 0.047410 s (by hand).
  const scenario::Scenario s;
  const auto model = timing::make_time_model(s.time_model, s.tractor, s.implement);
  const timing::Noise noise(s.time_model, *model, s.tractor, s.implement);
  const auto& r = noise.residuals(NoiseClass::omega);
  ASSERT_EQ(r.size(), 7u);
  EXPECT_NEAR(r[0], 0.02 + 0.048571, 1e-6);
  EXPECT_NEAR(r[3], -0.12 + 0.048571, 1e-6);
  double sum = 0.0;
  for (double e : r) sum += e;
  EXPECT_NEAR(sum, 0.0, 1e-12);
  EXPECT_NEAR(noise.sd(NoiseClass::omega), 0.047410, 1e-6);
  // The pool of unmeasured turn types holds every measured turn's residuals: 10 + 7 + 13 + 6.
  EXPECT_EQ(noise.residuals(NoiseClass::other_turn).size(), 36u);
}

TEST(Noise, ATimeNeverGoesBelowItsPathAtTheTopSpeed) {
  const scenario::Scenario s;
  const auto model = timing::make_time_model(s.time_model, s.tractor, s.implement);
  const timing::Noise noise(s.time_model, *model, s.tractor, s.implement);
  route::Operation op;
  op.kind = route::OpKind::turn;
  op.turn_type = turn::TurnType::omega;
  op.path.straight(31.5, path::Drive::forward);
  // The top speed of the default machine is its reverse speed, 3.15 m/s: 31.5 m take 10 s.
  EXPECT_NEAR(noise.minimum_s(op), 10.0, 1e-12);
  EXPECT_NEAR(noise.apply(op, 12.0, -5.0), 10.0, 1e-12);
  EXPECT_NEAR(noise.apply(op, 12.0, -1.5), 10.5, 1e-12);
  // An arc's draw is of speed: 7 m at 0.8 m/s is 8.75 s; at 0.8 − 0.1 m/s it is 10 s.
  route::Operation arc;
  arc.kind = route::OpKind::arc;
  arc.paper.length_m = 7.0;
  EXPECT_NEAR(noise.apply(arc, 8.75, -0.1), 10.0, 1e-12);
}

TEST(Stream, IsTheSameForTheSameKeyAndUniformAndNormalAsStated) {
  timing::Stream a(1, 2, 0, 3), b(1, 2, 0, 3), c(1, 3, 0, 3);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double x = a.uniform();
    EXPECT_EQ(x, b.uniform());
    differs = differs || x != c.uniform();
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 1.0);
  }
  EXPECT_TRUE(differs);
  // 10⁵ normals: the mean's standard error is 0.0032 and the variance's 0.0045; 5 of each allowed.
  timing::Stream n(7, 0, 0, 0);
  double sum = 0.0, ss = 0.0;
  constexpr int kN = 100000;
  for (int i = 0; i < kN; ++i) {
    const double z = n.normal();
    sum += z, ss += z * z;
  }
  EXPECT_NEAR(sum / kN, 0.0, 5 * 0.0032);
  EXPECT_NEAR(ss / kN, 1.0, 5 * 0.0045);
}

TEST(Replications, TheMeanConvergesToTheDeterministicTotal) {
  // The residuals are centred and the turns and corners take them additively, so the mean of the
  // replications estimates the deterministic total: within 4 standard errors (a fixed seed, so the
  // test gives the same answer every time; 4 sem fails by chance with probability 6e-5).
  for (const char* method : {"mixed", "semi_continuous"}) {
    for (auto d : {timing::NoiseDistribution::residuals, timing::NoiseDistribution::normal}) {
      auto s = stochastic(method, 4000);
      s.time_model.stochastic.distribution = d;
      const auto r = run::simulate(s, {.jobs = 2});
      const auto& m = r.result();
      ASSERT_TRUE(m.replications);
      const auto& t = m.replications->total;
      EXPECT_GT(t.sd_s, 0.1) << method;  // ~100 manoeuvres of sd ≈ 0.05 s each
      EXPECT_NEAR(t.mean_s, m.total_s, 4 * t.sem_s) << method;
      EXPECT_LE(t.p05_s, t.p50_s);
      EXPECT_LE(t.p50_s, t.p95_s);
      // Passes carry no noise.
      EXPECT_EQ(m.replications->by_kind[static_cast<int>(route::OpKind::work)].sd_s, 0.0);
      EXPECT_EQ(m.replications->by_kind[static_cast<int>(route::OpKind::work)].mean_s, m.time_by_kind_s[0]);
    }
  }
}

TEST(Replications, DoNotDependOnTheNumberOfThreads) {
  const auto s = stochastic("best", 300);
  const auto one = run::simulate(s, {.jobs = 1});
  const auto two = run::simulate(s, {.jobs = 2});
  const auto many = run::simulate(s, {.jobs = 7});
  ASSERT_EQ(one.methods.size(), 4u);
  for (std::size_t m = 0; m < one.methods.size(); ++m) {
    EXPECT_EQ(one.methods[m].replications->total_s, two.methods[m].replications->total_s);
    EXPECT_EQ(one.methods[m].replications->total_s, many.methods[m].replications->total_s);
    EXPECT_EQ(one.methods[m].replications->p_fastest, many.methods[m].replications->p_fastest);
  }
  // A seed of its own gives other draws.
  auto other = s;
  other.time_model.stochastic.seed = 2;
  EXPECT_NE(run::simulate(other).methods[0].replications->total_s, one.methods[0].replications->total_s);
}

TEST(Replications, CompareMethodsWithCommonRandomNumbers) {
  // Semi-continuous and continuous turn at the same Ω turns (51 each on this field), which take the
  // same draws in both; so the turns' time differs between them by far less than it would with
  // independent draws, whose difference has the variance of both together.
  const auto r = run::simulate(stochastic("best", 2000));
  const auto& semi = *r.methods[2].replications;
  const auto& cont = *r.methods[3].replications;
  ASSERT_EQ(r.methods[2].plan.method_name(), "semi_continuous");
  ASSERT_EQ(r.methods[3].plan.method_name(), "continuous");
  const int turn = static_cast<int>(route::OpKind::turn);
  std::vector<double> diff;
  for (std::size_t k = 0; k < semi.by_kind_s.size(); ++k) diff.push_back(semi.by_kind_s[k][turn] - cont.by_kind_s[k][turn]);
  const double independent = std::hypot(semi.by_kind[turn].sd_s, cont.by_kind[turn].sd_s);
  EXPECT_GT(independent, 0.3);
  EXPECT_LT(run::spread_of(diff).sd_s, 0.1 * independent);
  // p_fastest sums to 1 over the methods.
  double share = 0.0;
  for (const auto& m : r.methods) share += m.replications->p_fastest;
  EXPECT_NEAR(share, 1.0, 1e-12);
}

TEST(Spread, PercentilesAreByNearestRank) {
  // 1 … 20: the 5th percentile is the ⌈0.05·20⌉ = 1st value, the 50th the 10th, the 95th the 19th;
  // the mean is 10.5 and the sample sd √35 (n(n+1)/12 for 1 … n).
  std::vector<double> v;
  for (int i = 20; i >= 1; --i) v.push_back(i);
  const auto x = run::spread_of(v);
  EXPECT_EQ(x.p05_s, 1.0);
  EXPECT_EQ(x.p50_s, 10.0);
  EXPECT_EQ(x.p95_s, 19.0);
  EXPECT_DOUBLE_EQ(x.mean_s, 10.5);
  EXPECT_NEAR(x.sd_s, std::sqrt(35.0), 1e-12);
  EXPECT_NEAR(x.sem_s, std::sqrt(35.0 / 20), 1e-12);
}

TEST(StochasticScenario, RefusesWhatCannotBeReplicated) {
  const std::string base = "schema_version: 1\nfield: {width_m: 50, length_m: 200}\n";
  try {
    (void)scenario::load_string(base + "accounting: fractional\ntime_model: {stochastic: {replications: 10}}\n", "s.yaml");
    FAIL() << "fractional accounting was replicated";
  } catch (const core::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_NE(e.diagnostics()[0].message.find("time_model.stochastic.replications: cannot replicate fractional"), std::string::npos);
    EXPECT_EQ(e.diagnostics()[0].line, 4);
  }
  try {
    (void)scenario::load_string(base + "time_model:\n  stochastic: {seed: 3, distribution: normal}\n", "s.yaml");
    FAIL() << "a seed without replications was taken";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.diagnostics().size(), 2u);  // both keys, at once
  }
  try {
    (void)scenario::load_string(base + "time_model: {stochastic: {replications: 10, data: no_such_file.csv}}\n", "s.yaml");
    FAIL() << "a missing data file was taken";
  } catch (const core::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_NE(e.diagnostics()[0].message.find("time_model.stochastic.data"), std::string::npos);
  }
}

}  // namespace
}  // namespace tillsim
