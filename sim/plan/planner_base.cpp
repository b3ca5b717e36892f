#include "planner_base.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "tillsim/timing/time_model.hpp"
#include "tillsim/turn/turn_path.hpp"

namespace tillsim::plan {

using Eigen::Vector2d;
using route::OpKind;
using route::Operation;
using route::Part;

int Planner::strips(double extent_m) const {
  return field::strip_count(extent_m, in_.implement.width_m, in_.plan.pass_rounding == PassRounding::ceil);
}

double Planner::worked_since(std::size_t mark) const {
  double a = 0.0;
  for (std::size_t i = mark; i < plan_.ops.size(); ++i) a += plan_.ops[i].worked_area_m2();
  return a;
}

void Planner::infeasible(core::Subject subject, std::string reason) const {
  throw detail::PlanStop{{subject, std::move(reason)}};
}

namespace detail {

namespace {
constexpr double kPi = std::numbers::pi;
}

PlannerBase::PlannerBase(const PlanInput& in, Plan& plan, const timing::TimeModel& model, const InnerPattern& pattern)
    : Planner(in, plan),
      model_(model),
      pattern_(pattern),
      pricer_{std::string(model.name()), [&model](turn::TurnType t, double x) { return model.turn_s(t, x); }},
      b_(in.implement.width_m),
      r_(in.tractor.min_turn_radius_m),
      n_(passes_per_section(in)),
      paths_(in.paths) {
  const auto policy = turn::TurnPolicy::from_name(in.plan.turn_policy);
  if (!policy) infeasible(core::Subject::of(&PlanDef::turn_policy), fmt::format("unknown turn policy '{}'", in.plan.turn_policy));
  policy_ = *policy;
  // One allocation for the whole plan: the bound that check_geometry holds discrete plans to (a
  // fractional plan is a few dozen weighted operations whatever the field).
  if (in.accounting == Accounting::discrete)
    plan.ops.reserve(static_cast<std::size_t>(std::min(estimated_operations(in), static_cast<double>(kMaxOperations))));
}



void PlannerBase::add(Operation op, std::optional<double> end_heading) {
  const path::Pose start{op.start, op.heading_rad};
  if (has_pos_ && joined_ &&
      ((start.p - pos_.p).norm() > 1e-9 || std::abs(path::angle_diff(start.heading_rad, pos_.heading_rad)) > 1e-9)) {
    Operation t = make(OpKind::transfer, op.part, pos_.p, start.p, pos_.heading_rad);
    if (paths_ || in_.transfer_lengths) {
      t.path = path::transfer(pos_, start, r_);
      t.paper.length_m = t.path.length_m();
    }
    plan_.ops.push_back(std::move(t));
  }
  pos_ = {op.end, end_heading.value_or(op.heading_rad)};
  has_pos_ = true;
  // check_geometry's estimate keeps plans far below this; the cap is what bounds memory regardless.
  if (plan_.ops.size() + 1 >= kMaxOperations)
    infeasible(core::Subject::of(&vehicle::ImplementDef::width_m), fmt::format("the plan needs more than {} operations", kMaxOperations));
  plan_.ops.push_back(std::move(op));
}

void PlannerBase::add_turn(Vector2d from, Vector2d to, double heading, double interval, Part part, int section, double weight) {
  std::string why;
  const auto type = policy_.choose(interval, r_, pricer_, &why);
  if (!type)
    infeasible(core::Subject::of(&PlanDef::turn_policy),
               fmt::format("turn policy '{}' cannot turn here: {}", policy_.name(), why));
  Operation t = make(OpKind::turn, part, from, to, heading, weight, section);
  t.paper.turn_interval_m = interval;
  t.turn_type = type;
  // The next pass starts `interval` to the side where `to` lies (a fractional plan's nodes sit in place).
  const Vector2d left(-std::sin(heading), std::cos(heading));
  const double side = (to - from).dot(left) < 0 ? -1.0 : 1.0;
  const path::Pose exit{from, heading}, entry{from + side * interval * left, heading + kPi};
  if (paths_) t.path = *turn::turn_path(*type, r_, exit, entry);  // the policy checked the domain
  t.end = entry.p;
  add(std::move(t), entry.heading_rad);
}






double PlannerBase::note_gap(double extent, int strips, double along, std::string_view what) {
  const double gap = (extent - strips * b_) * along;
  if (gap <= 1e-9) return 0.0;
  unplowed(gap, fmt::format("{}: {} passes of {:g} m leave {:.3f} m of {:g} m unplowed (plan.pass_rounding: nearest)", what,
                            strips, b_, extent - strips * b_, extent));
  return gap;
}

std::unique_ptr<PlannerBase> make_discrete_planner(const PlanInput& in, Plan& plan, const timing::TimeModel& model,
                                                   const InnerPattern& pattern);
std::unique_ptr<PlannerBase> make_fractional_planner(const PlanInput& in, Plan& plan, const timing::TimeModel& model,
                                                     const InnerPattern& pattern);

std::unique_ptr<PlannerBase> make_planner(const PlanInput& in, Plan& plan, const timing::TimeModel& model,
                                          const InnerPattern& pattern) {
  return in.accounting == Accounting::fractional ? make_fractional_planner(in, plan, model, pattern)
                                                 : make_discrete_planner(in, plan, model, pattern);
}

}  // namespace detail
}  // namespace tillsim::plan
