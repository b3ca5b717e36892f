#include "tillsim/run/headland.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "tillsim/core/diagnostic.hpp"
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
  double work = 0.0;      ///< what the plan took, in operations' work, as the search's bound counts it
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
  t.work = kTrialSetupWork;
  if (!plan::check_geometry(run::plan_input(s)).empty()) return t;
  // The plan's operations, the poses it tested against a polygon's bunds (counted on this thread,
  // also where the method finds it cannot plan the field) and the cutting of its lines.
  const plan::PlanInput in = run::plan_input(s);
  const std::uint64_t poses_before = plan::poses_tested_on_this_thread();
  t.work += plan::estimated_plan_work(in) - plan::estimated_operations(in);
  try {
    // Whether it fits and its total: neither needs the area a polygon's strips cover.
    World w(s, Options{.summary_only = false, .first_leaving_only = true, .totals_only = true});
    w.run();
    const MethodResult& m = w.result().result();
    t.admitted = true;
    t.fits = m.clearance.leaving == 0 && m.plan.flags.empty();
    t.work += static_cast<double>(m.plan.ops.size());
    t.total_s = m.total_s;
    t.worst = m.plan.flags.empty() ? describe(m) : m.plan.flags.front();
  } catch (const Unworkable&) {
  }
  t.work += kPoseWork * static_cast<double>(plan::poses_tested_on_this_thread() - poses_before);
  return t;
}

}  // namespace

HeadlandRange headland_range(const scenario::Scenario& s, std::size_t methods, std::optional<double> to_m) {
  HeadlandRange out;
  // At a bund the implement is lifted with its front on the headland's inner edge, and the tractor's
  // front is then that far ahead of it: no turn, whatever its type, needs less. Nor can a plan have
  // a headland narrower than its implement (plan::check_geometry).
  const auto r = vehicle::reach(s.tractor, s.implement);
  const double reach = r.implement_front_m + r.front_m + s.clearance.margin_m, b = s.implement.width_m;
  out.bound_why = b > reach ? fmt::format("a headland must be at least as wide as the implement (implement.width_m = {:g} m)", b)
                            : fmt::format("the tractor's front is {:.2f} m ahead of the implement's working section when it lifts at "
                                          "the headland's edge, plus clearance.margin_m = {:g} m",
                                          r.implement_front_m + r.front_m, s.clearance.margin_m);
  const int lo = static_cast<int>(std::ceil(std::max(reach, b) * 100 - 1e-9));
  const double narrower = std::min(s.field.width_m, s.field.length_m), widest = (narrower - b) / 2;
  const int hi = static_cast<int>(std::floor(std::min(widest, to_m.value_or(widest)) * 100 + 1e-9));
  out.from_m = lo / 100.0;
  out.to_m = hi / 100.0;
  out.widths = std::max(0, hi - lo + 1);
  if (out.widths == 0 && to_m && *to_m < widest) {
    out.problems.push_back({"", fmt::format("--to-m {:g} is below {:.2f} m, the narrowest headland searched ({})", *to_m, out.from_m,
                                            out.bound_why)});
    return out;
  }
  if (out.widths == 0) {
    const std::string side = !s.field.boundary_file.empty()   ? "field.boundary_file"
                             : !s.field.boundary_m.empty()    ? "field.boundary_m"
                             : s.field.width_m <= s.field.length_m ? "field.width_m"
                                                                   : "field.length_m";
    const std::string fits = fmt::format("the field's narrower side, {:g} m, leaves headlands of at most ({:g} − {:g})/2 = {:.2f} m beside "
                                         "the implement's pass",
                                         narrower, narrower, b, std::max(0.0, widest));
    if (b >= reach)
      out.problems.push_back({"implement.width_m", fmt::format("is {:g} m, and a headland must be at least as wide as the implement: {}, "
                                                               "so no headland fits",
                                                               b, fits)});
    else
      out.problems.push_back({side, fmt::format("{}: narrower than the {:.2f} m every headland needs here ({}), so no headland fits", fits,
                                                std::max(reach, b), out.bound_why)});
    return out;
  }
  scenario::Scenario widest_s = s;
  widest_s.field.headland_m = out.to_m;
  out.trial_work = plan::estimated_plan_work(plan_input(widest_s)) * (field::is_polygon(s.field) ? kPolygonTrialWeight : 1.0) *
                   (s.fleet.empty() ? 1.0 : kFleetTrialWeight);
  out.work = static_cast<double>(out.widths) * static_cast<double>(methods) * out.trial_work;
  return out;
}

HeadlandSearch find_min_headland(const scenario::Scenario& s, const std::optional<std::string>& method, bool all,
                                 std::optional<double> to_m, double bound) {
  std::vector<std::string> names;
  if (method) names.push_back(*method);
  else
    for (const auto* m : plan::methods()) names.emplace_back(m->name());
  HeadlandSearch out;
  static_cast<HeadlandRange&>(out) = headland_range(s, names.size(), to_m);
  out.all = all;
  if (const auto& p = out.problems; !p.empty())
    throw core::UsageError(p.front().key_path.empty() ? p.front().message : fmt::format("{}: {}", p.front().key_path, p.front().message));
  if (out.trial_work > bound)
    throw core::UsageError(fmt::format(
        "a plan of this field may take up to {:.3g} operations' work, more than the {:.3g} a whole search may do: a headland "
        "search cannot simulate even one width",
        out.trial_work, bound));
  const int lo = static_cast<int>(std::lround(out.from_m * 100));
  const auto width_m = [&](std::size_t i) { return (lo + static_cast<int>(i)) / 100.0; };
  const auto widths = static_cast<std::size_t>(out.widths);
  // Widths on every core, a batch at a time upward, each trial in its own slot. The bound holds the
  // work done: width after width in order, each counted as its plan took (one that leaves stops at
  // the first operation that does), a width is taken only while the work before it leaves room for
  // the most its plan may take. A batch may run past the answer or the bound; what it ran there is
  // dropped, so the answer is the same whichever thread ran which.
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t batch = (all ? 8 : 2) * cores;
  double used = 0.0;
  struct Search {
    std::vector<Trial> trials;
    std::optional<std::size_t> first;
    bool bounded = false;
  };
  std::vector<Search> searches(names.size());
  // Method k's widths upward from where it stopped, while the work done stays within `share`.
  auto search = [&](std::size_t k, double share) {
    Search& m = searches[k];
    m.bounded = false;
    while (m.trials.size() < widths && (all || !m.first) && !m.bounded) {
      const std::size_t from = m.trials.size(), n = std::min(batch, widths - from);
      m.trials.resize(from + n);
      core::for_each_index(n, 0, [&](std::size_t i) { m.trials[from + i] = trial(s, names[k], width_m(from + i)); });
      for (std::size_t i = from; i < from + n; ++i) {
        if (used + out.trial_work > share) {
          m.bounded = true;
          m.trials.resize(i);
          break;
        }
        used += m.trials[i].work;
        if (!m.first && m.trials[i].admitted && m.trials[i].fits) {
          m.first = i;
          if (!all) {
            m.trials.resize(i + 1);
            break;
          }
        }
      }
    }
  };
  // Each method an equal share of what the methods before it left; then the methods their share
  // stopped, in order, each an equal share of what is left.
  for (std::size_t k = 0; k < names.size(); ++k) search(k, used + (bound - used) / static_cast<double>(names.size() - k));
  std::vector<std::size_t> again;
  for (std::size_t k = 0; k < names.size(); ++k)
    if (searches[k].bounded) again.push_back(k);
  for (std::size_t a = 0; a < again.size(); ++a) search(again[a], used + (bound - used) / static_cast<double>(again.size() - a));
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::string& name = names[k];
    const auto& trials = searches[k].trials;
    const auto& first = searches[k].first;
    const bool bounded = searches[k].bounded;
    HeadlandAnswer a;
    a.method = name;
    a.simulated = static_cast<int>(trials.size());
    const double searched_to_m = trials.empty() ? out.from_m : width_m(trials.size() - 1);
    if (bounded)
      a.bounded = names.size() > 1 ? fmt::format("the search's bound on its work ({:.3g} operations' work, shared by the methods) "
                                                 "stopped it after {:.2f} m; search this method alone (--method) for more widths",
                                                 bound, searched_to_m)
                                   : fmt::format("the search's bound on its work ({:.3g} operations' work) stopped it after {:.2f} m",
                                                 bound, searched_to_m);
    if (first && all)
      for (std::size_t i = *first + 1; i < trials.size(); ++i)
        if (trials[i].admitted && !trials[i].fits) a.fails_again_at_m.push_back(width_m(i));
    if (first) {
      a.min_headland_m = width_m(*first);
      a.total_s_at_min = trials[*first].total_s;
      a.limiting_operation = *first > 0 ? trials[*first - 1].worst : out.bound_why;
    } else {
      std::optional<std::size_t> last;
      for (std::size_t i = 0; i < trials.size(); ++i)
        if (trials[i].admitted) last = i;
      const double to_m = bounded ? searched_to_m : out.to_m;
      a.reason = trials.empty() ? std::string("no width was simulated")
                 : !last          ? fmt::format("the method cannot plan this field at any headland from {:.2f} to {:.2f} m", out.from_m, to_m)
                       : fmt::format("some operation leaves at every headland from {:.2f} to {:.2f} m; at {:.2f} m: {}", out.from_m,
                                     to_m, width_m(*last), trials[*last].worst);
      if (bounded) a.reason += fmt::format(" ({})", a.bounded);
      if (last) a.limiting_operation = trials[*last].worst;
    }
    out.methods.push_back(std::move(a));
  }
  out.work_done = used;
  return out;
}

}  // namespace tillsim::run
