#include "tillsim/run/headland.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "tillsim/core/parallel.hpp"
#include "tillsim/plan/method.hpp"
#include "tillsim/plan/plan.hpp"
#include "tillsim/run/world.hpp"
#include "tillsim/vehicle/footprint.hpp"

namespace tillsim::run {
namespace {

/// What one width gives one method.
struct Trial {
  bool admitted = false;  ///< the method can plan the field at this width
  bool fits = false;
  double total_s = 0.0;
  std::string worst;      ///< the operation nearest a bund, and by how much it leaves
};

std::string describe(const MethodResult& m) {
  const auto& c = m.clearance;
  if (!c.worst_op) return "";
  const auto& op = m.plan.ops[*c.worst_op];
  const auto& w = c.worst();
  const std::string what = route::label(op);
  // Over the bund, by how far; or inside it but within the margin, by how much it misses the margin.
  const bool over = w.min_clearance_m < 0;
  return fmt::format("{} ({}, operation #{}), {:.3f} m {} the {} bund", what, route::name(op.part), *c.worst_op,
                     over ? -w.min_clearance_m : c.margin_m - w.min_clearance_m, over ? "beyond" : "inside the margin of",
                     c.bunds[w.edge]);
}

Trial trial(const scenario::Scenario& base, const std::string& method, double headland_m) {
  scenario::Scenario s = base;
  s.field.headland_m = headland_m;
  s.plan.peripheral = method;
  if (s.clearance.mode == check::ClearanceMode::off) s.clearance.mode = check::ClearanceMode::report;
  Trial t;
  if (!plan::check_geometry(run::plan_input(s)).empty()) return t;
  try {
    World w(s, Options{.summary_only = false, .first_leaving_only = true});
    w.run();
    const MethodResult& m = w.result().result();
    t.admitted = true;
    t.fits = m.clearance.leaving == 0 && m.plan.flags.empty();
    t.total_s = m.total_s;
    t.worst = m.plan.flags.empty() ? describe(m) : m.plan.flags.front();
  } catch (const Unworkable&) {
  }
  return t;
}

}  // namespace

HeadlandSearch find_min_headland(const scenario::Scenario& s, const std::optional<std::string>& method) {
  HeadlandSearch out;
  // At a bund the implement is lifted with its front on the headland's inner edge, and the tractor's
  // front is then that far ahead of it: no turn, whatever its type, needs less.
  const auto r = vehicle::reach(s.tractor, s.implement);
  const double bound = r.implement_front_m + r.front_m + s.clearance.margin_m;
  out.bound_why = fmt::format("the tractor's front is {:.2f} m ahead of the implement's working section when it lifts at "
                              "the headland's edge, plus clearance.margin_m = {:g} m",
                              r.implement_front_m + r.front_m, s.clearance.margin_m);
  const int lo = static_cast<int>(std::ceil(bound * 100 - 1e-9));
  const double widest = (std::min(s.field.width_m, s.field.length_m) - s.implement.width_m) / 2;
  const int hi = static_cast<int>(std::floor(widest * 100 + 1e-9));
  out.from_m = lo / 100.0;
  out.to_m = hi / 100.0;
  out.widths = std::max(0, hi - lo + 1);
  std::vector<std::string> names;
  if (method) names.push_back(*method);
  else
    for (const auto* m : plan::methods()) names.emplace_back(m->name());
  for (const auto& name : names) {
    // The widths on every core, each trial in its own slot: the answer does not depend on which
    // thread ran which width.
    std::vector<Trial> trials(static_cast<std::size_t>(out.widths));
    core::for_each_index(trials.size(), 0, [&](std::size_t i) { trials[i] = trial(s, name, (lo + static_cast<int>(i)) / 100.0); });
    HeadlandAnswer a;
    a.method = name;
    std::optional<std::size_t> first;
    for (std::size_t i = 0; i < trials.size(); ++i) {
      if (!trials[i].admitted) continue;
      if (!first && trials[i].fits) first = i;
      else if (first && !trials[i].fits) a.fails_again_at_m.push_back((lo + static_cast<int>(i)) / 100.0);
    }
    if (first) {
      a.min_headland_m = (lo + static_cast<int>(*first)) / 100.0;
      a.total_s_at_min = trials[*first].total_s;
      a.limiting_operation = *first > 0 ? trials[*first - 1].worst : out.bound_why;
    } else {
      std::optional<std::size_t> last;
      for (std::size_t i = 0; i < trials.size(); ++i)
        if (trials[i].admitted) last = i;
      a.reason = !last ? fmt::format("the method cannot plan this field at any headland from {:.2f} to {:.2f} m", out.from_m, out.to_m)
                       : fmt::format("some operation leaves at every headland from {:.2f} to {:.2f} m; at {:.2f} m: {}", out.from_m,
                                     out.to_m, (lo + static_cast<int>(*last)) / 100.0, trials[*last].worst);
      if (last) a.limiting_operation = trials[*last].worst;
    }
    out.methods.push_back(std::move(a));
  }
  return out;
}

}  // namespace tillsim::run
