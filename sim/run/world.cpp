// The world: each candidate method's plan driven through the event kernel by its agent, then
// accounted (time, area), set beside the paper's closed form, checked for clearance, and, for a
// rotary tiller, given its setting's kinematics and soil outcomes, so that the reports only format.
#include "tillsim/run/world.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <fmt/format.h>

#include "tillsim/analytic/formulas.hpp"
#include "tillsim/check/clearance.hpp"
#include "chain.hpp"
#include "tillsim/des/simulation.hpp"
#include "tillsim/plan/method.hpp"
#include "tillsim/run/driving_angle.hpp"
#include "tillsim/run/fleet.hpp"
#include "tillsim/run/replications.hpp"
#include "tillsim/scenario/load.hpp"
#include "tillsim/timing/time_model.hpp"

namespace tillsim::run {
namespace {

void account(MethodResult& r) {
  // Turns counted by type index first: the map by name is filled once, not looked up per turn.
  std::array<double, turn::kTurnTypes.size()> turns{};
  std::array<bool, turn::kTurnTypes.size()> turned{};
  for (std::size_t i = 0; i < r.plan.ops.size(); ++i) {
    const auto& op = r.plan.ops[i];
    const int k = static_cast<int>(op.kind);
    r.time_by_kind_s[k] += r.records[i].duration_s;
    r.count_by_kind[k] += op.weight;
    if (op.turn_type) {
      const auto t = static_cast<std::size_t>(*op.turn_type);
      turns[t] += op.weight, turned[t] = true;
    }
    r.area.worked_by_kind_m2[k] += op.worked_area_m2();
    r.area.worked_m2 += op.worked_area_m2();
  }
  for (std::size_t t = 0; t < turns.size(); ++t)
    if (turned[t]) r.turns_by_type[std::string(turn::name(static_cast<turn::TurnType>(t)))] += turns[t];
  r.area.field_m2 = r.plan.field_area_m2;
  r.area.unplowed = r.plan.unplowed;
  r.area.plowed_twice = r.plan.plowed_twice;
  for (const auto& n : r.area.unplowed) r.area.unplowed_m2 += n.area_m2;
  // What was worked beyond the plowed part of the field was worked twice.
  r.area.plowed_twice_m2 = std::max(0.0, r.area.worked_m2 - (r.area.field_m2 - r.area.unplowed_m2));
  double explained = 0.0;
  for (const auto& n : r.area.plowed_twice) explained += n.area_m2;
  const double rest = r.area.plowed_twice_m2 - explained;
  if (std::abs(rest) > 1e-6 * r.area.field_m2)
    r.area.plowed_twice.push_back({rest, "not explained by the plan (overlaps or gaps the planner does not know of)", {}});
}

/// Sweeps the footprint along every operation against the bunds.
void check_clearance(MethodResult& r, const scenario::Scenario& s, const check::ClearanceChecker& checker, bool first_only,
                     const std::vector<scenario::Machine>& machines) {
  auto& c = r.clearance;
  c.checked = true;
  c.margin_m = s.clearance.margin_m;
  c.by_op.assign(r.plan.ops.size(), std::nullopt);
  // Each operation swept with its own machine's footprint (a fleet's may differ).
  std::vector<vehicle::Footprint> fp{vehicle::make_footprint(s.tractor, s.implement)};
  if (!machines.empty()) {
    fp.clear();
    for (const auto& m : machines) fp.push_back(vehicle::make_footprint(m.tractor, m.implement));
  }
  const field::Boundary bunds = field::boundary(s.field);
  for (std::size_t e = 0; e < bunds.size(); ++e) c.bunds.push_back(bunds.edge_name(e));
  c.leaving_by_bund.assign(bunds.size(), 0);
  for (std::size_t i = 0; i < r.plan.ops.size(); ++i) {
    const auto& op = r.plan.ops[i];
    const auto& m = c.by_op[i] = checker.check(op.path, fp[std::min<std::size_t>(static_cast<std::size_t>(op.agent), fp.size() - 1)], bunds);
    ++c.checked_ops;
    if (c.leaves(*m)) ++c.leaving, ++c.leaving_by_bund[m->edge];
    if (!c.worst_op || m->min_clearance_m < c.worst().min_clearance_m) c.worst_op = i;
    if (first_only && c.leaving > 0) {
      c.worst_op = i;
      break;
    }
  }
}

analytic::Coefficients coefficients(const scenario::Scenario& s) {
  analytic::Coefficients c;
  static_cast<analytic::MeasuredTimes&>(c) = s.time_model;
  c.plow_width_m = s.implement.width_m;
  c.work_speed_m_s = s.implement.speed_m_s;
  c.min_turn_radius_m = s.tractor.min_turn_radius_m;
  c.arc_radius_m = s.plan.arc_radius_m;
  return c;
}

/// The paper's closed form for the plan's field and method, when the paper has one for the method.
std::optional<ClosedForm> closed_form(const scenario::Scenario& s, const plan::Plan& p) {
  const auto m = analytic::method_from_name(p.method_name());
  if (!m || field::is_polygon(s.field)) return std::nullopt;  // the paper's formulas are of its rectangle
  const auto c = coefficients(s);
  // The simulator works lands of n = round(w/b) passes, so the closed form gets w_eff = n·b.
  const analytic::Layout f{.width_m = s.field.width_m, .length_m = s.field.length_m,
                           .headland_m = s.field.headland_m, .section_m = p.passes_per_section * s.implement.width_m};
  ClosedForm cf;
  cf.exact_s = analytic::total_time_s(c, f, *m, analytic::Variant::exact);
  cf.repaired_s = analytic::total_time_s(c, f, *m, analytic::Variant::repaired);
  if (const auto pub = analytic::published_totals(c, f)) {
    if (*m == analytic::Method::mixed) cf.published_s = pub->mixed_s;
    if (*m == analytic::Method::semi_continuous) cf.published_s = pub->semi_continuous_s;
  }
  std::vector<std::string> differs;
  if (s.plan.turn_policy != "paper") differs.push_back("plan.turn_policy is " + s.plan.turn_policy);
  if (s.plan.corner_distance != plan::CornerDistance::headland && *m == analytic::Method::semi_continuous)
    differs.push_back("plan.corner_distance is physical");
  if (s.time_model.kind != "paper") differs.push_back("time_model.kind is " + s.time_model.kind);
  int n = 0;
  for (const auto& e : s.fleet) n += e.count;
  if (n > 1)
    differs.push_back(fmt::format("a fleet of {} machines shares the field, and the total is its makespan; the closed form is of one", n));
  for (const auto& d : differs) cf.note += (cf.note.empty() ? "the closed form assumes the paper's turn rule, time model "
                                                              "and corners at x = l; here " : ", ") + d;
  return cf;
}

/// A rotary tiller's setting (its scenario `s`: a lone tiller's, or a fleet machine's), and the
/// soil it loosened and the soil outcomes over the area it tilled: `tilled_m2` at least once, of
/// it `twice_m2` twice.
RotaryOutcome rotary_outcome(const scenario::Scenario& s, double tilled_m2, double twice_m2) {
  RotaryOutcome o{s.implement, vehicle::rotary_tiller(s.implement, scenario::given_key(s)), 0.0, {}};
  o.loosened_m3 = tilled_m2 * o.tiller.loosened_m3_per_m2();
  soil::PassSetting p;
  p.rotor = *soil::rotor_type_from_name(s.implement.rotor_type);  // the loader allows only these names
  p.soil = *soil::soil_from_name(s.field.soil);
  p.pitch_m = o.tiller.setting.pitch_m;
  p.depth_m = o.tiller.depth_m;
  p.area_twice_m2 = twice_m2;
  p.area_once_m2 = tilled_m2 - twice_m2;
  o.soil = soil::pass_outcomes(p);
  return o;
}

}  // namespace

std::tuple<bool, bool, double> choice_rank(const scenario::Scenario& s, const MethodResult& m, double total_s) {
  const bool must_stay_inside = s.clearance.mode == check::ClearanceMode::error;
  return {!m.plan.incomplete.empty(), must_stay_inside && (m.clearance.leaving > 0 || !m.plan.flags.empty()), total_s};
}

namespace {
const scenario::Scenario& settle(scenario::Scenario& s) {
  settle_driving_angle(s);
  return s;
}
}  // namespace

struct World::Impl {
  std::optional<scenario::Scenario> settled;  ///< the scenario at the angle `best` found
  const scenario::Scenario& s;
  std::unique_ptr<timing::TimeModel> model;
  plan::PlanInput in;
  std::unique_ptr<check::ClearanceChecker> checker;
  std::vector<const plan::PeripheralMethod*> candidates;
  std::size_t next = 0;  ///< the next candidate to plan
  RunResult out;
  bool active = false;   ///< out.methods.back() is being simulated
  bool finished = false;
  // The method being simulated: its result, its kernel, its durations and its agent.
  MethodResult* cur = nullptr;
  des::Simulation sim;
  std::vector<double> durations_s;
  std::optional<detail::Chain> chain;
  // A fleet: its machines with their models, and the method being simulated shared out among them.
  std::vector<scenario::Machine> machines;
  std::vector<std::unique_ptr<timing::TimeModel>> models;
  std::optional<FleetPlan> fleet;
  std::vector<std::vector<double>> fleet_durations_s;
  std::optional<FleetDriver> driver;

  Options options;

  Impl(const scenario::Scenario& scenario, const Options& options)
      : s(scenario.plan.driving_angle_best ? settle(settled.emplace(scenario)) : scenario), options(options) {
    model = timing::make_time_model(s.time_model, s.tractor, s.implement);
    in = plan_input(s);
    // A stochastic run floors every noisy time by its path.
    in.paths = !options.summary_only || model->needs_paths() || s.clearance.mode != check::ClearanceMode::off || replicates();
    in.transfer_lengths = in.paths || model->reads_transfer_length();
    in.note_texts = !options.summary_only;
    in.coverage = !options.totals_only;
    if (s.clearance.mode != check::ClearanceMode::off) checker = check::make_checker();
    if (options.first_leaving_only && checker && s.fleet.empty()) {
      // Whether the plan fits is all that is asked: it stops where the check would.
      ClearanceReport judge;
      judge.margin_m = s.clearance.margin_m;
      auto bunds = std::make_shared<const field::Boundary>(field::boundary(s.field));
      in.stop_if_leaves = [chk = checker.get(), fp = vehicle::make_footprint(s.tractor, s.implement), bunds,
                           judge](const route::Operation& op) { return judge.leaves(chk->check(op.path, fp, *bunds)); };
    }
    if (!s.fleet.empty()) {
      machines = scenario::machines(s);
      // Each machine priced as it would be alone (a tiller by the kinematic model its kind defaults to).
      for (const auto& m : machines) models.push_back(timing::make_time_model(m.time_model, m.tractor, m.implement));
      in.paths = in.transfer_lengths = true;  // the machines' separation is measured along their paths
    }
    if (s.plan.peripheral == plan::kBest) {
      candidates = plan::methods();
    } else if (const auto* m = plan::find_method(s.plan.peripheral)) {
      candidates = {m};
    }
    out.methods.reserve(candidates.size());
    activate();
    if (!active) {
      // The one method asked for says why itself; `best` names every reason in `reasons()`.
      const std::string why = candidates.empty()        ? fmt::format("unknown peripheral method '{}'", s.plan.peripheral)
                              : candidates.size() == 1 ? out.skipped.front().why.reason
                                                       : std::string("no peripheral method can work this field");
      throw Unworkable(why, out.skipped);
    }
  }

  /// Plans the next candidates until one can work the field, and starts it.
  void activate() {
    active = false;
    while (next < candidates.size()) {
      const plan::PeripheralMethod* m = candidates[next++];
      if (!machines.empty()) {
        if (!activate_fleet(*m)) continue;
        active = true;
        return;
      }
      plan::Outcome o = plan::build_plan(in, *m, *model);
      if (!o.ok()) {
        out.skipped.push_back({std::string(m->name()), o.why});
        continue;
      }
      MethodResult& r = out.methods.emplace_back();
      r.plan = std::move(*o.plan);
      r.records.assign(r.plan.ops.size(), {});
      cur = &r;
      start_kernel();
      active = true;
      return;
    }
  }

  /// The method shared out among the fleet's machines, and its kernel started; false (and the
  /// method skipped) when it cannot be.
  bool activate_fleet(const plan::PeripheralMethod& m) {
    auto shared = plan_fleet(s, in, m, machines, models);
    if (const auto* why = std::get_if<plan::Infeasible>(&shared)) {
      out.skipped.push_back({std::string(m.name()), *why});
      return false;
    }
    fleet = std::move(std::get<FleetPlan>(shared));
    MethodResult& r = out.methods.emplace_back();
    r.plan = fleet->base;
    cur = &r;
    fleet_durations_s.assign(fleet->ops.size(), {});
    for (std::size_t a = 0; a < fleet->ops.size(); ++a)
      for (const auto& op : fleet->ops[a]) fleet_durations_s[a].push_back(op.weight * models[a]->duration_s(op));
    sim = des::Simulation();
    driver.emplace(*fleet, fleet_durations_s);
    driver->start(sim);
    return true;
  }

  /// A fleet's run gathered into the method's result: every machine's operations in machine order,
  /// the waits, each machine's account and their separation.
  void finish_fleet(MethodResult& r) {
    r.plan.ops.clear();
    r.records.clear();
    std::vector<std::size_t> offset;
    for (std::size_t a = 0; a < fleet->ops.size(); ++a) {
      offset.push_back(r.plan.ops.size());
      r.plan.ops.insert(r.plan.ops.end(), fleet->ops[a].begin(), fleet->ops[a].end());
      r.records.insert(r.records.end(), driver->records()[a].begin(), driver->records()[a].end());
    }
    r.total_s = driver->end_s();
    r.events = driver->events();
    r.time_monotonic = driver->monotonic();
    for (const auto& [a, i] : driver->started()) r.firing_order.push_back(offset[a] + i);
    for (WaitRecord w : driver->waits()) {
      w.before_op += offset[w.agent];
      r.waits.push_back(std::move(w));
    }
    for (std::size_t a = 0; a < fleet->ops.size(); ++a) {
      AgentAccount acc;
      acc.agent = static_cast<int>(a);
      acc.entry = machines[a].entry;
      acc.name = machines[a].tractor.name;
      const auto& recs = driver->records()[a];
      if (!recs.empty()) acc.enter_s = recs.front().start_s, acc.leave_s = recs.back().end_s;
      for (std::size_t i = 0; i < recs.size(); ++i) {
        acc.busy_s += recs[i].duration_s;
        acc.worked_m2 += fleet->ops[a][i].worked_area_m2();
      }
      for (const auto& w : r.waits)
        if (w.agent == acc.agent) acc.waiting_s += w.end_s - w.start_s;
      acc.idle_s = r.total_s - acc.busy_s - acc.waiting_s;
      acc.lands = fleet->lands[a];
      acc.periphery = fleet->periphery_agent == acc.agent;
      r.agents.push_back(std::move(acc));
    }
    if (s.clearance.mode != check::ClearanceMode::off)
      r.separation = check_separation(*fleet, driver->records(), machines, s.clearance.step_m);
  }

  /// A fresh kernel for the current method, its agent driving the model's durations.
  void start_kernel() {
    sim = des::Simulation();
    durations_s.resize(cur->plan.ops.size());
    for (std::size_t i = 0; i < durations_s.size(); ++i) durations_s[i] = cur->plan.ops[i].weight * model->duration_s(cur->plan.ops[i]);
    chain.emplace(cur->plan.ops, durations_s, cur->records);
    chain->start(sim);
  }

  /// The current method has run: its totals, accounts and checks.
  void finish_method() {
    MethodResult& r = *cur;
    if (fleet) {
      finish_fleet(r);
    } else {
      r.total_s = chain->end_s();
      r.events = chain->events();
      r.time_monotonic = chain->monotonic();
    }
    account(r);
    r.closed_form = closed_form(s, r.plan);
    if (checker) check_clearance(r, s, *checker, options.first_leaving_only, machines);
    // A fleet's theoretical time is that of all its machines working at once.
    double capacity_m2_s = 0.0;
    for (const auto& m : machines) capacity_m2_s += m.implement.width_m * m.implement.speed_m_s;
    if (machines.empty()) capacity_m2_s = s.implement.width_m * s.implement.speed_m_s;
    r.theoretical_time_s = (r.area.field_m2 - r.area.unplowed_m2) / capacity_m2_s;
    if (fleet)
      fleet_rotary(r);
    else if (vehicle::is_rotary(s.implement))
      r.rotary = rotary_outcome(s, r.area.field_m2 - r.area.unplowed_m2, r.area.plowed_twice_m2);
  }

  /// A fleet's tillers: one tiller in every machine is the method's outcome over the field, as a
  /// lone tiller's; otherwise each tiller's is its own, over the jobs it worked.
  void fleet_rotary(MethodResult& r) {
    std::vector<scenario::Scenario> entries;
    for (std::size_t e = 0; e < s.fleet.size(); ++e) entries.push_back(scenario::machine_scenario(s, e));
    // Entries that give the same implement keys have the same implement.
    const auto implement_keys = [&](std::size_t e) {
      std::vector<std::pair<std::string, std::string>> keys;
      for (const auto& kv : s.fleet[e].keys)
        if (kv.first.rfind("implement.", 0) == 0) keys.push_back(kv);
      std::sort(keys.begin(), keys.end());
      return keys;
    };
    bool one_tiller = true;
    for (std::size_t e = 0; e < entries.size(); ++e)
      one_tiller = one_tiller && vehicle::is_rotary(entries[e].implement) && implement_keys(e) == implement_keys(0);
    if (one_tiller) {
      r.rotary = rotary_outcome(entries.front(), r.area.field_m2 - r.area.unplowed_m2, r.area.plowed_twice_m2);
      return;
    }
    for (auto& a : r.agents) {
      const auto i = static_cast<std::size_t>(a.agent);
      if (!vehicle::is_rotary(machines[i].implement)) continue;
      const double twice = fleet->plowed_twice_m2[i];
      a.rotary = rotary_outcome(entries[static_cast<std::size_t>(a.entry)], a.worked_m2 - twice, twice);
    }
  }

  /// `best` prefers plans that work the whole field (a plan that skips a strip by design, mixed
  /// with one headland strip, is reported but chosen only when nothing else is), then, with
  /// clearance.mode: error, plans whose footprint stays inside it, then the fastest.
  void choose() {
    auto rank = [&](std::size_t i) { return choice_rank(s, out.methods[i], out.methods[i].total_s); };
    out.chosen = 0;
    for (std::size_t i = 1; i < out.methods.size(); ++i)
      if (rank(i) < rank(out.chosen)) out.chosen = i;
    if (replicates()) replicate(s, *model, out, options.jobs);
    finished = true;
  }

  [[nodiscard]] bool replicates() const {
    return s.time_model.stochastic.on() && options.replicate && !options.totals_only && !options.first_leaving_only;
  }

  /// After the current method's last event: the next method, or the choice.
  bool next_method() {
    finish_method();
    activate();
    if (active) return true;
    choose();
    return false;
  }

  bool step() {
    if (finished) return false;
    return sim.step() || next_method();
  }

  void run() {
    if (finished) return;
    do sim.run();
    while (next_method());
  }
};

World::World(const scenario::Scenario& s, const Options& options) : impl_(std::make_unique<Impl>(s, options)) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

bool World::step() { return impl_->step(); }
void World::run() { impl_->run(); }
bool World::done() const { return impl_->finished; }
double World::now_s() const { return impl_->sim.now(); }
std::string_view World::method() const {
  const auto& o = impl_->out;
  return o.methods.empty() ? std::string_view() : (impl_->finished ? o.result() : o.methods.back()).plan.method_name();
}
const RunResult& World::result() const { return impl_->out; }
RunResult World::take_result() && { return std::move(impl_->out); }

}  // namespace tillsim::run
