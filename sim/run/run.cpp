#include "tillsim/run/run.hpp"

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "tillsim/analytic/formulas.hpp"
#include "tillsim/check/clearance.hpp"
#include "tillsim/des/simulation.hpp"
#include "tillsim/timing/time_model.hpp"

namespace tillsim::run {
namespace {

using plan::Peripheral;

constexpr int kTractor = 0;  // the one agent of this engine; fleets get more ids

/// Drives the plan through the event kernel: each operation starts when the previous one ends and
/// lasts what the time model says. Actions capture only (this, i), which des::Action stores
/// inline, without allocating.
class Driver {
 public:
  Driver(MethodResult& r, const timing::TimeModel& model) : r_(r), model_(model), ops_(r.plan.ops) {}

  void run() {
    r_.records.assign(ops_.size(), {});
    des::Simulation sim;
    sim.observe([this](const des::EventInfo& e) {
      if (e.time_s < last_s_) r_.time_monotonic = false;
      last_s_ = e.time_s;
      ++r_.events;
    });
    if (!ops_.empty()) sim.schedule_at(0.0, kTractor, "op_start", 0, [this](des::Simulation& s) { start(s, 0); });
    sim.run();
    r_.total_s = ops_.empty() ? 0.0 : r_.records.back().end_s;
  }

 private:
  void start(des::Simulation& s, std::size_t i) {
    OperationRecord& rec = r_.records[i];
    rec.start_s = s.now();
    rec.duration_s = ops_[i].weight * model_.duration_s(ops_[i]);
    s.schedule(rec.duration_s, kTractor, "op_end", static_cast<std::int64_t>(i), [this, i](des::Simulation& s2) { end(s2, i); });
  }

  void end(des::Simulation& s, std::size_t i) {
    r_.records[i].end_s = s.now();
    if (i + 1 < ops_.size())
      s.schedule(0.0, kTractor, "op_start", static_cast<std::int64_t>(i + 1),
                 [this, i](des::Simulation& s2) { start(s2, i + 1); });
  }

  MethodResult& r_;
  const timing::TimeModel& model_;
  const std::vector<plan::Operation>& ops_;
  double last_s_ = 0.0;
};

void account(MethodResult& r) {
  for (std::size_t i = 0; i < r.plan.ops.size(); ++i) {
    const auto& op = r.plan.ops[i];
    const int k = static_cast<int>(op.kind);
    r.time_by_kind_s[k] += r.records[i].duration_s;
    r.count_by_kind[k] += op.weight;
    if (op.turn_type) r.turns_by_type[std::string(turn::name(*op.turn_type))] += op.weight;
    r.area.worked_by_kind_m2[k] += op.worked_area_m2();
    r.area.worked_m2 += op.worked_area_m2();
  }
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
    r.area.plowed_twice.push_back({rest, "not explained by the plan (overlaps or gaps the planner does not know of)"});
}

/// Sweeps the footprint along every manoeuvre against the bunds.
void check_clearance(MethodResult& r, const scenario::Scenario& s, const check::ClearanceChecker& checker) {
  auto& c = r.clearance;
  c.checked = true;
  c.by_op.assign(r.plan.ops.size(), std::nullopt);
  const auto fp = vehicle::make_footprint(s.tractor, s.implement);
  const auto bunds = field::bunds(s.field);
  for (std::size_t i = 0; i < r.plan.ops.size(); ++i) {
    const auto& op = r.plan.ops[i];
    if (op.kind == plan::OpKind::work) continue;
    const auto& m = c.by_op[i] = checker.check(op.path, fp, bunds);
    ++c.manoeuvres;
    if (m->crosses) ++c.leaving, ++c.leaving_by_bund[m->edge];
    if (!c.worst_op || m->min_clearance_m < c.worst().min_clearance_m) c.worst_op = i;
  }
}

analytic::Coefficients coefficients(const scenario::Scenario& s) {
  analytic::Coefficients c;
  c.plow_width_m = s.implement.width_m;
  c.work_speed_m_s = s.implement.speed_m_s;
  c.min_turn_radius_m = s.tractor.min_turn_radius_m;
  c.arc_radius_m = s.plan.arc_radius_m;
  c.arc_speed_m_s = s.time_model.arc_speed_m_s;
  c.figure8 = s.time_model.turn_figure8;
  c.omega = s.time_model.turn_omega;
  c.v = s.time_model.turn_v;
  c.u = s.time_model.turn_u;
  c.reverse_run = s.time_model.reverse_run;
  c.corner = s.time_model.corner;
  return c;
}

ClosedForm closed_form(const scenario::Scenario& s, const plan::Plan& p) {
  const auto c = coefficients(s);
  // The simulator works lands of n = round(w/b) passes, so the closed form gets w_eff = n·b.
  const analytic::Layout f{.width_m = s.field.width_m, .length_m = s.field.length_m,
                           .headland_m = s.field.headland_m, .section_m = p.passes_per_section * s.implement.width_m};
  const analytic::Method m = p.method == Peripheral::mixed             ? analytic::Method::mixed
                             : p.method == Peripheral::back            ? analytic::Method::back
                             : p.method == Peripheral::semi_continuous ? analytic::Method::semi_continuous
                                                                       : analytic::Method::continuous;
  ClosedForm cf;
  cf.exact_s = analytic::total_time_s(c, f, m, analytic::Variant::exact);
  cf.repaired_s = analytic::total_time_s(c, f, m, analytic::Variant::repaired);
  if (const auto pub = analytic::published_totals(c, f)) {
    if (m == analytic::Method::mixed) cf.published_s = pub->mixed_s;
    if (m == analytic::Method::semi_continuous) cf.published_s = pub->semi_continuous_s;
  }
  std::vector<std::string> differs;
  if (s.plan.turn_policy != "paper") differs.push_back("plan.turn_policy is " + s.plan.turn_policy);
  if (s.plan.corner_distance != plan::CornerDistance::headland && m == analytic::Method::semi_continuous)
    differs.push_back("plan.corner_distance is physical");
  if (s.time_model.kind != "paper") differs.push_back("time_model.kind is " + s.time_model.kind);
  for (const auto& d : differs) cf.note += (cf.note.empty() ? "the closed form assumes the paper's turn rule, time model "
                                                              "and corners at x = l; here " : ", ") + d;
  return cf;
}

}  // namespace

plan::PlanInput plan_input(const scenario::Scenario& s) {
  return {s.field, s.tractor, s.implement, s.plan, s.accounting};
}

RunResult simulate(const scenario::Scenario& s, const Options& options) {
  const auto model = timing::make_time_model(s.time_model, s.tractor, s.implement);
  auto in = plan_input(s);
  in.paths = !options.summary_only || model->needs_paths() || s.clearance.mode != check::ClearanceMode::off;
  in.transfer_lengths = in.paths || model->reads_transfer_length();
  const auto checker = check::make_box2d_checker(s.clearance.step_m);
  const std::vector<Peripheral> methods =
      s.plan.peripheral == Peripheral::best
          ? std::vector<Peripheral>{Peripheral::mixed, Peripheral::back, Peripheral::semi_continuous, Peripheral::continuous}
          : std::vector<Peripheral>{s.plan.peripheral};
  RunResult out;
  for (Peripheral m : methods) {
    MethodResult r;
    try {
      r.plan = plan::build_plan(in, m, *model);
    } catch (const std::invalid_argument& e) {
      if (methods.size() == 1) throw;
      out.skipped.push_back({m, e.what()});
      continue;
    }
    Driver(r, *model).run();
    account(r);
    r.closed_form = closed_form(s, r.plan);
    if (s.clearance.mode != check::ClearanceMode::off) check_clearance(r, s, *checker);
    r.theoretical_time_s = (r.area.field_m2 - r.area.unplowed_m2) / (s.implement.width_m * s.implement.speed_m_s);
    out.methods.push_back(std::move(r));
  }
  if (out.methods.empty()) throw std::invalid_argument("no peripheral method can work this field");
  // `best` prefers plans that work the whole field (a plan that skips a strip by design, mixed
  // with one headland strip, is reported but chosen only when nothing else is), then, with
  // clearance.mode: error, plans whose footprint stays inside it, then the fastest.
  const bool must_stay_inside = s.clearance.mode == check::ClearanceMode::error;
  auto rank = [&](std::size_t i) {
    const auto& m = out.methods[i];
    return std::tuple(!m.plan.incomplete.empty(), must_stay_inside && m.clearance.leaving > 0, m.total_s);
  };
  for (std::size_t i = 1; i < out.methods.size(); ++i)
    if (rank(i) < rank(out.chosen)) out.chosen = i;
  return out;
}

}  // namespace tillsim::run
