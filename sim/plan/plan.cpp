// Plans are built from the field's geometry: the inner block in lands by the inner pattern, then
// the periphery by the peripheral method, through the planner of the accounting. The closed forms
// are what plans are checked against, never what they are built from.
#include "tillsim/plan/plan.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include <fmt/format.h>

#include "planner_base.hpp"
#include "tillsim/plan/method.hpp"
#include "tillsim/timing/time_model.hpp"

namespace tillsim::plan {

using core::Subject;
using route::OpKind;
using route::Operation;

std::string_view Plan::method_name() const { return method ? method->name() : std::string_view("?"); }

namespace {

/// What a rotary tiller cannot do: work with reverse-plowing runs. It is lifted for every
/// manoeuvre and never driven backwards engaged, so plans that finish pieces with reverse runs are
/// a plow's (docs/design.md, the rotary tiller).
std::optional<Infeasible> rotary_rule(const PlanInput& in, const Plan& p) {
  if (!vehicle::is_rotary(in.implement)) return std::nullopt;
  const auto it = std::find_if(p.ops.begin(), p.ops.end(), [](const Operation& op) { return op.kind == OpKind::reverse; });
  if (it == p.ops.end()) return std::nullopt;
  const char* where = it->part == route::Part::ring_corner ? "the ring's corners"
                      : it->part == route::Part::back_half ? "the headland halves"
                                                           : "the headland corners";
  return Infeasible{Subject::of(&PlanDef::peripheral),
                    fmt::format("the {} method works {} with reverse-plowing runs, which tillsim refuses for a rotary "
                                "tiller (a rotary works forward only); semi_continuous has none",
                                p.method_name(), where)};
}

/// A member of the time-model section (some come from its base, analytic::MeasuredTimes).
template <class Base, class T>
Subject time_model(T Base::*m) {
  return Subject::member<timing::TimeModelDef>(m);
}

/// The setting whose value sets an operation's time under the paper model.
Subject duration_subject(const Operation& op) {
  using timing::TimeModelDef;
  switch (op.kind) {
    case OpKind::work: return Subject::of(&vehicle::ImplementDef::speed_m_s);
    case OpKind::turn:
      switch (op.turn_type.value_or(turn::TurnType::u)) {
        case turn::TurnType::u: return time_model(&TimeModelDef::turn_u);
        case turn::TurnType::omega: return time_model(&TimeModelDef::turn_omega);
        case turn::TurnType::figure8: return time_model(&TimeModelDef::turn_figure8);
        case turn::TurnType::v: return time_model(&TimeModelDef::turn_v);
        default: return Subject::of(&PlanDef::turn_policy);  // a type the paper never measured
      }
    case OpKind::reverse: return time_model(&TimeModelDef::reverse_run);
    case OpKind::corner: return time_model(&TimeModelDef::corner);
    case OpKind::arc: return time_model(&TimeModelDef::arc_speed_m_s);
    case OpKind::transfer: return time_model(&TimeModelDef::transfer_speed_m_s);
  }
  return time_model(&TimeModelDef::kind);
}

/// An operation's mirror image in the line x = W/2: headings h → π − h, every turn the other way.
void mirror_x(Operation& op, double W) {
  auto heading = [](double h) { return std::remainder(std::numbers::pi - h, 2 * std::numbers::pi); };
  auto point = [W](Eigen::Vector2d p) { return Eigen::Vector2d(W - p.x(), p.y()); };
  op.start = point(op.start);
  op.end = point(op.end);
  op.heading_rad = heading(op.heading_rad);
  const path::Pose s = op.path.start();
  op.path = path::replayed(op.path, {point(s.p), heading(s.heading_rad)}, true);
}

}  // namespace

Outcome build_plan(const PlanInput& in, const PeripheralMethod& method, const timing::TimeModel& model) {
  Outcome out;
  const InnerPattern* pattern = find_inner_pattern(in.plan.inner_pattern);
  if (!pattern) {
    out.why = {Subject::of(&PlanDef::inner_pattern), fmt::format("unknown inner pattern '{}'", in.plan.inner_pattern)};
    return out;
  }
  // A cut offset to the left is the mirror image of one offset to the right: the mirrored machine
  // is planned (its ring worked with the bund on the cut's side, so that the implement reaches
  // it, and the tractor's wider side away from it) and its plan mirrored back in x = W/2.
  const bool mirror = in.accounting == Accounting::discrete && in.implement.lateral_offset_m < 0 && !field::is_polygon(in.field);
  PlanInput mirrored_in;
  if (mirror) mirrored_in = in, mirrored_in.implement.lateral_offset_m = -in.implement.lateral_offset_m;
  const PlanInput& use = mirror ? mirrored_in : in;
  Plan plan;
  plan.method = &method;
  plan.accounting = in.accounting;
  plan.field_area_m2 = field::area_m2(in.field);
  plan.passes_per_section = passes_per_section(in);
  if (field::is_polygon(in.field)) {
    if (auto why = detail::plan_shape(in, plan, model, *pattern, method)) {
      out.why = std::move(*why);
      return out;
    }
  } else try {
    const auto planner = detail::make_planner(use, plan, model, *pattern);
    if (mirror) planner->plan_mirrored();
    const double W = in.field.width_m, L = in.field.length_m, l = in.field.headland_m;
    const bool ring = method.inner_block() == InnerBlock::inside_ring;
    planner->inner_block(ring ? field::Rect{l, l, W - l, L - l} : field::Rect{0, l, W, L - l});
    method.plan_periphery(*planner);
    planner->finish();
  } catch (const detail::PlanStop& stop) {
    out.why = stop.why;
    return out;
  }
  if (mirror)
    for (Operation& op : plan.ops) mirror_x(op, in.field.width_m);
  if (auto why = rotary_rule(in, plan)) {
    out.why = std::move(*why);
    return out;
  }
  out.plan = std::move(plan);
  return out;
}

double estimated_operations(const PlanInput& in) {
  const double b = in.implement.width_m;
  // Inner passes and their turns across the field; each headland strip of every method is worked by
  // at most 4 passes, 4 corners or turns and their reverse runs and transfers in a lap.
  if (!field::is_polygon(in.field)) return 2 * std::ceil(in.field.width_m / b) + 16 * std::ceil(in.field.headland_m / b) + 16;
  // A polygon: a transfer too where a line of passes is cut in pieces, and every side's run,
  // corner and reverse runs at its ends in each lap.
  const double across = field::extent(in.field).width(), sides = static_cast<double>(in.field.framed_m.size());
  return 3 * std::ceil(across / b) + (4 * sides + 16) * std::ceil(in.field.headland_m / b) + 16;
}

int passes_per_section(const PlanInput& in) {
  return std::max(1, static_cast<int>(std::lround(in.plan.section_m / in.implement.width_m)));
}

std::vector<int> pass_order(int passes, int per_section, std::string_view pattern) {
  std::vector<int> out;
  const InnerPattern* p = find_inner_pattern(pattern);
  if (!p) return out;
  for (const auto& [slot, land] : p->order(passes, per_section)) out.push_back(slot);
  return out;
}

std::vector<core::Problem> check_geometry(const PlanInput& in) {
  using field::FieldDef;
  std::vector<core::Problem> out;
  const double b = in.implement.width_m, l = in.field.headland_m;
  if (l < b)
    out.push_back({Subject::of(&FieldDef::headland_m), fmt::format("must be ≥ implement.width_m = {:g} m (got {:g})", b, l)});
  // (A polygon's planner says where its headlands leave no room.)
  for (const auto& [subject, side] : {std::pair{Subject::of(&FieldDef::width_m), in.field.width_m},
                                      std::pair{Subject::of(&FieldDef::length_m), in.field.length_m}})
    if (!field::is_polygon(in.field) && side - 2 * l < b - 1e-9)
      out.push_back({subject, fmt::format("must be ≥ 2·field.headland_m + implement.width_m = {:g} m (got {:g})", 2 * l + b, side)});
  if (in.plan.section_m < b - 1e-9)
    out.push_back({Subject::of(&PlanDef::section_m), fmt::format("must be ≥ implement.width_m = {:g} m (got {:g})", b, in.plan.section_m)});
  if (in.plan.mixed_headland_strips != 1 && in.plan.mixed_headland_strips != 2)
    out.push_back({Subject::of(&PlanDef::mixed_headland_strips), fmt::format("must be 1 or 2 (got {})", in.plan.mixed_headland_strips)});
  // A bound on the plan's size (memory, time), before any plan is built.
  if (const double n = estimated_operations(in); n > static_cast<double>(kMaxOperations))
    out.push_back({Subject::of(&vehicle::ImplementDef::width_m),
                   fmt::format("gives about {:.3g} operations per plan ({:g} m passes across a {:g} m × {:g} m field with {:g} m "
                               "headlands); a plan holds at most {}: use a wider implement or a smaller field",
                               n, b, in.field.width_m, in.field.length_m, l, kMaxOperations)});
  if (in.tractor.rear_overhang_m >= in.tractor.length_m)
    out.push_back({Subject::of(&vehicle::TractorDef::rear_overhang_m),
                   fmt::format("must be less than tractor.length_m ({:g} m), got {:g} m", in.tractor.length_m, in.tractor.rear_overhang_m)});
  return out;
}

std::vector<core::Problem> check(const PlanInput& in, const timing::TimeModel& model) {
  std::vector<core::Problem> out = check_geometry(in);
  return out.empty() ? check_methods(in, model) : out;
}

std::vector<core::Problem> check_methods(const PlanInput& given, const timing::TimeModel& model) {
  std::vector<core::Problem> out;
  for (auto& p : check_methods(std::vector<PlanInput>{given}, {&model})) out.push_back(std::move(p.problem));
  return out;
}

std::vector<MachineProblem> check_methods(const std::vector<PlanInput>& machines, const std::vector<const timing::TimeModel*>& models) {
  // Whatever stops a plan from being built or timed: try it, keeping of the plan only what its
  // times need (the paths when the model reads them), as a sweep does, and not its coverage.
  std::vector<PlanInput> ins = machines;
  for (std::size_t i = 0; i < ins.size(); ++i) {
    ins[i].paths = models[i]->needs_paths();
    ins[i].transfer_lengths = ins[i].paths || models[i]->reads_transfer_length();
    ins[i].note_texts = false;
    ins[i].coverage = false;
  }
  const PlanDef& plan = ins.front().plan;
  const bool best = plan.peripheral == kBest;
  std::vector<const PeripheralMethod*> candidates;
  if (best) {
    candidates = methods();
  } else if (const PeripheralMethod* m = find_method(plan.peripheral)) {
    candidates = {m};
  } else {
    return {{0, {Subject::of(&PlanDef::peripheral), fmt::format("unknown peripheral method '{}'", plan.peripheral)}}};
  }
  std::vector<MachineProblem> failures, bad_times;
  for (const PeripheralMethod* m : candidates) {
    std::optional<std::vector<int>> lands;
    for (std::size_t i = 0; i < ins.size(); ++i) {
      const Outcome o = build_plan(ins[i], *m, *models[i]);
      if (!o.ok()) {
        failures.push_back({i, {o.why.subject, candidates.size() > 1 ? fmt::format("{}: {}", m->name(), o.why.reason) : o.why.reason}});
        break;
      }
      // Every operation must take a finite, non-negative time under the model (a fitted line can go
      // negative at large intervals). Unlike an infeasible method, `best` cannot skip this.
      for (const Operation& op : o.plan->ops) {
        const double d = models[i]->duration_s(op);
        if (std::isfinite(d) && d >= 0.0) continue;
        const std::string what = op.kind == OpKind::turn || op.kind == OpKind::corner
                                     ? fmt::format("{} at x = {:g} m", name(op.kind), op.paper.interval_or_length(op.kind))
                                     : fmt::format("{} of {:g} m", name(op.kind), op.paper.length_m);
        const MachineProblem problem{i, {duration_subject(op), fmt::format("gives {:.4g} s for a {}; every time must be finite and ≥ 0", d, what)}};
        if (std::none_of(bad_times.begin(), bad_times.end(),
                         [&](const auto& b2) { return b2.machine == i && b2.problem.subject == problem.problem.subject; }))
          bad_times.push_back(problem);
      }
      auto these = inner_lands(*o.plan);
      if (lands && these != *lands) {
        const std::string why = "its plan has other inner lands than the first machine's (a turning radius or a speed that "
                                "changes the plan's layout): give the machines the same";
        failures.push_back({i, {{}, candidates.size() > 1 ? fmt::format("{}: {}", m->name(), why) : why}});
        break;
      }
      lands = std::move(these);
    }
  }
  if (!bad_times.empty()) return bad_times;
  if (failures.size() == candidates.size()) return failures;  // `best` needs one method that works
  return {};
}

std::vector<int> inner_lands(const Plan& p) {
  std::vector<int> lands;
  for (const Operation& op : p.ops) {
    if (op.part != route::Part::inner) break;
    if (lands.empty() || lands.back() != op.section) lands.push_back(op.section);
  }
  return lands;
}

}  // namespace tillsim::plan
