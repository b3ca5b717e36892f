#include "tillsim/turn/turn_type.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>


namespace tillsim::turn {

std::string_view name(TurnType t) {
  switch (t) {
    case TurnType::u: return "u";
    case TurnType::omega: return "omega";
    case TurnType::figure8: return "figure8";
    case TurnType::v: return "v";
    case TurnType::fishtail: return "fishtail";
    case TurnType::rs_ccc: return "rs_ccc";
    case TurnType::hook_away: return "hook_away";
    case TurnType::hook_toward: return "hook_toward";
  }
  return "?";
}

std::optional<TurnType> turn_type_from_name(std::string_view s) {
  for (TurnType t : kTurnTypes)
    if (name(t) == s) return t;
  return std::nullopt;
}

bool Domain::contains(double x) const {
  constexpr double kTol = 1e-9;  // intervals are multiples of b computed in floating point
  return x >= min_m - kTol && x <= max_m + kTol;
}

Domain domain(TurnType t, double r) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  switch (t) {
    case TurnType::u: return {2.0 * r, inf};
    case TurnType::omega: return {0.0, 2.0 * r};
    case TurnType::figure8: return {0.0, 6.0 * r};
    case TurnType::v: return {0.0, inf};
    case TurnType::fishtail: return {0.0, 2.0 * r};
    case TurnType::rs_ccc: return {0.0, 2.0 * r};
    case TurnType::hook_away:
    case TurnType::hook_toward: return {0.0, inf};
  }
  return {0.0, 0.0};
}

std::optional<TurnPolicy> TurnPolicy::from_name(std::string_view s) {
  TurnPolicy p;
  if (s == "paper") return p;
  if (s == "fastest") {
    p.kind_ = Kind::fastest;
    return p;
  }
  if (const auto t = turn_type_from_name(s)) {
    p.kind_ = Kind::fixed;
    p.fixed_ = *t;
    return p;
  }
  return std::nullopt;
}

std::vector<std::string> TurnPolicy::names() {
  std::vector<std::string> out{"paper", "fastest"};
  for (TurnType t : kTurnTypes) out.emplace_back(turn::name(t));
  return out;
}

std::string TurnPolicy::name() const {
  switch (kind_) {
    case Kind::paper: return "paper";
    case Kind::fastest: return "fastest";
    case Kind::fixed: return std::string(turn::name(fixed_));
  }
  return "?";
}

std::optional<TurnType> TurnPolicy::choose(double x, double r, const TurnPricer& price,
                                           std::string* why) const {
  switch (kind_) {
    case Kind::paper:  // the paper's rule: Ω below 2r, U at or above (seed 000 §III.1.가)
      return x < 2.0 * r - 1e-9 ? TurnType::omega : TurnType::u;
    case Kind::fixed: {
      const Domain d = domain(fixed_, r);
      if (!d.contains(x)) {
        if (why)
          *why = fmt::format("{} turns need an interval in [{:g}, {:g}] m (r = {:g} m), the plan needs {:g} m",
                             turn::name(fixed_), d.min_m, d.max_m, r, x);
        return std::nullopt;
      }
      if (!price.time_s(fixed_, x)) {
        if (why)
          *why = fmt::format("the {} time model has no time for {} turns (the kinematic model prices every type)",
                             price.model_name, turn::name(fixed_));
        return std::nullopt;
      }
      return fixed_;
    }
    case Kind::fastest: {
      std::optional<TurnType> best;
      std::optional<double> best_s;
      for (TurnType t : kTurnTypes) {
        if (!domain(t, r).contains(x)) continue;
        const auto s = price.time_s(t, x);
        if (s && (!best_s || *s < *best_s)) best = t, best_s = s;
      }
      if (!best && why) *why = fmt::format("no turn type the {} time model prices can make {:g} m", price.model_name, x);
      return best;
    }
  }
  return std::nullopt;
}

std::vector<double> TurnPolicy::breakpoints(double a, double b, double r, const TurnPricer& price) const {
  std::vector<double> out;
  auto add = [&](double x) {
    if (x > a && x < b) out.push_back(x);
  };
  if (kind_ == Kind::paper) add(2.0 * r);
  if (kind_ == Kind::fastest) {
    // Domain edges, then every change of the fastest type located by bisection on a fine scan.
    for (TurnType t : kTurnTypes) {
      add(domain(t, r).min_m);
      add(domain(t, r).max_m);
    }
    const int steps = 1000;
    auto pick = [&](double x) { return choose(x, r, price); };
    for (int i = 0; i < steps; ++i) {
      double lo = a + (b - a) * i / steps, hi = a + (b - a) * (i + 1) / steps;
      if (pick(lo) == pick(hi)) continue;
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        (pick(mid) == pick(lo) ? lo : hi) = mid;
      }
      add(0.5 * (lo + hi));
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end(), [](double p, double q) { return std::abs(p - q) < 1e-9; }),
              out.end());
  }
  return out;
}

}  // namespace tillsim::turn
