// The noise of stochastic runs: residuals per class, reproducible streams, and the floor of every
// noisy time.
#include "tillsim/timing/noise.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>

#include "tillsim/timing/calibrate.hpp"

namespace tillsim::timing {

const char* name(NoiseDistribution d) { return d == NoiseDistribution::normal ? "normal" : "residuals"; }

const char* name(NoiseClass c) {
  static constexpr std::array<const char*, kNoiseClasses> kNames{"u",           "omega",  "figure8",  "v",
                                                                 "other_turn", "reverse_run", "corner", "arc_speed"};
  return kNames[static_cast<int>(c)];
}

namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::optional<NoiseClass> class_of_series(std::string_view series) {
  for (int c = 0; c < kNoiseClasses; ++c)
    if (series == name(static_cast<NoiseClass>(c))) return static_cast<NoiseClass>(c);
  return std::nullopt;
}

}  // namespace

Stream::Stream(std::uint64_t seed, std::uint64_t replication, std::uint64_t agent, std::uint64_t noise_class)
    : engine_(splitmix64(splitmix64(splitmix64(splitmix64(seed) ^ replication) ^ agent) ^ noise_class)) {}

double Stream::uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

double Stream::normal() {
  const double u1 = 1.0 - uniform();  // (0, 1]: the logarithm stays finite
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

Noise::Noise(const TimeModelDef& def, const TimeModel& model, const vehicle::TractorDef& t, const vehicle::ImplementDef& i)
    : distribution_(def.stochastic.distribution) {
  const std::vector<Measurement> points = def.stochastic.measurements.empty()
                                              ? parse_measurements(builtin_appendix_csv(), "appendix_measurements.csv")
                                              : def.stochastic.measurements;
  for (const Measurement& m : points) {
    const auto c = class_of_series(m.series);
    if (!c) continue;
    std::optional<double> line;
    switch (*c) {
      case NoiseClass::u:
      case NoiseClass::omega:
      case NoiseClass::figure8:
      case NoiseClass::v: line = model.turn_s(turn_of_series(m.series), m.x_m); break;
      case NoiseClass::reverse_run: line = def.reverse_run(m.x_m); break;
      case NoiseClass::corner: line = def.corner(m.x_m); break;
      case NoiseClass::arc_speed: line = def.arc_speed_m_s; break;
      case NoiseClass::other_turn: break;
    }
    if (line) residuals_[static_cast<int>(*c)].push_back(m.y - *line);
  }
  auto& pool = residuals_[static_cast<int>(NoiseClass::other_turn)];
  for (int c = 0; c < kNoiseClasses; ++c) {
    auto& r = residuals_[c];
    if (r.size() < 2) {  // one point has no scatter
      r.clear();
      continue;
    }
    double mean = 0.0;
    for (double e : r) mean += e;
    mean /= static_cast<double>(r.size());
    double ss = 0.0;
    for (double& e : r) e -= mean, ss += e * e;
    sd_[c] = std::sqrt(ss / static_cast<double>(r.size() - 1));
    if (c <= static_cast<int>(NoiseClass::v)) pool.insert(pool.end(), r.begin(), r.end());
  }
  if (pool.size() >= 2) {
    double ss = 0.0;
    for (double e : pool) ss += e * e;  // each part is centred, so the pool is too
    sd_[static_cast<int>(NoiseClass::other_turn)] = std::sqrt(ss / static_cast<double>(pool.size() - 1));
  } else {
    pool.clear();
  }
  top_speed_m_s_ = std::max({t.travel_speed_m_s, t.turn_speed_m_s, t.reverse_speed_m_s, t.reverse_turn_speed_m_s,
                             t.working_arc_speed_m_s, i.speed_m_s, def.arc_speed_m_s});
}

std::optional<NoiseClass> Noise::class_of(const route::Operation& op) const {
  std::optional<NoiseClass> c;
  switch (op.kind) {
    case route::OpKind::work:
    case route::OpKind::transfer: return std::nullopt;
    case route::OpKind::reverse: c = NoiseClass::reverse_run; break;
    case route::OpKind::corner: c = NoiseClass::corner; break;
    case route::OpKind::arc: c = NoiseClass::arc_speed; break;
    case route::OpKind::turn:
      c = NoiseClass::other_turn;
      if (op.turn_type)
        if (const auto measured = class_of_series(turn::name(*op.turn_type)); measured && !residuals(*measured).empty()) c = measured;
      break;
  }
  if (residuals(*c).empty()) return std::nullopt;
  return c;
}

double Noise::draw(NoiseClass c, Stream& stream) const {
  if (distribution_ == NoiseDistribution::normal) return sd(c) * stream.normal();
  const auto& r = residuals(c);
  const auto k = static_cast<std::size_t>(stream.uniform() * static_cast<double>(r.size()));
  return r[std::min(k, r.size() - 1)];
}

double Noise::minimum_s(const route::Operation& op) const { return op.weight * op.path.length_m() / top_speed_m_s_; }

double Noise::apply(const route::Operation& op, double model_s, double e) const {
  double t = model_s;
  if (op.kind == route::OpKind::arc) {
    // The arc's speed as the model has it, plus the draw; a speed at or below zero is no speed.
    const double speed = model_s > 0.0 ? op.weight * op.paper.length_m / model_s : 0.0;
    t = speed + e > 0.0 ? op.weight * op.paper.length_m / (speed + e) : 0.0;
  } else {
    t = model_s + op.weight * e;
  }
  return std::max(t, minimum_s(op));
}

}  // namespace tillsim::timing
