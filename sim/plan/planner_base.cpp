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
      pattern_(pattern),
      pricer_{std::string(model.name()), [&model](turn::TurnType t, double x) { return model.turn_s(t, x); }},
      b_(in.implement.width_m),
      r_(in.tractor.min_turn_radius_m),
      n_(passes_per_section(in)),
      paths_(in.paths) {
  const auto policy = turn::TurnPolicy::from_name(in.plan.turn_policy);
  if (!policy) infeasible(core::Subject::of(&PlanDef::turn_policy), fmt::format("unknown turn policy '{}'", in.plan.turn_policy));
  policy_ = *policy;
}

Operation PlannerBase::make(OpKind kind, Part part, Vector2d from, Vector2d to, double heading, double weight, int section,
                            int lap) {
  Operation op;
  op.kind = kind;
  op.part = part;
  op.start = from;
  op.end = to;
  op.heading_rad = heading;
  op.weight = weight;
  op.section = section;
  op.lap = lap;
  return op;
}

double PlannerBase::direction_of(Vector2d from, Vector2d to) { return std::atan2(to.y() - from.y(), to.x() - from.x()); }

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

Operation PlannerBase::work(Vector2d from, Vector2d to, double width, Part part, int section, int lap, double weight) const {
  Operation w = make(OpKind::work, part, from, to, direction_of(from, to), weight, section, lap);
  w.paper.length_m = (to - from).norm();
  w.worked_width_m = width;
  if (paths_) w.path = path::Path({from, w.heading_rad}).straight(w.paper.length_m, path::Drive::forward, true);
  return w;
}

void PlannerBase::reverse_run(Vector2d at, double heading, double length, double width, Part part, int section, double weight) {
  Operation r = make(OpKind::reverse, part, at, at, heading, weight, section);
  r.paper.length_m = length;
  r.worked_width_m = width;
  if (paths_)
    r.path = path::Path({at, heading}).straight(length, path::Drive::reverse).straight(length, path::Drive::forward, true);
  add(std::move(r));
}

void PlannerBase::add_corner(Vector2d from, Vector2d to, double heading, double reverse_m, int lap, double weight) {
  Operation c = make(OpKind::corner, Part::ring_corner, from, to, heading, weight, 0, lap);
  c.paper.corner_reverse_m = reverse_m;
  // Lift, drive on (or back) to where a left quarter arc of r lands on the next side's line,
  // the arc, then reverse to the bund where the next side starts; lower.
  const Vector2d u(std::cos(heading), std::sin(heading)), v(-std::sin(heading), std::cos(heading));
  const double ahead = (to - from).dot(u) - r_, back = r_ - (to - from).dot(v);
  if (paths_)
    c.path = path::Path({from, heading})
                 .straight(std::abs(ahead), ahead >= 0 ? path::Drive::forward : path::Drive::reverse)
                 .arc(r_, kPi / 2)
                 .straight(std::abs(back), back >= 0 ? path::Drive::reverse : path::Drive::forward);
  add(std::move(c), heading + kPi / 2);
}

void PlannerBase::add_arc(Vector2d from, Vector2d to, double heading, double radius_m, double width, int lap, double weight) {
  Operation a = make(OpKind::arc, Part::ring, from, to, heading, weight, 0, lap);
  a.paper.length_m = kPi * radius_m / 2;
  a.worked_width_m = width;
  if (paths_) a.path = path::Path({a.start, a.heading_rad}).arc(radius_m, kPi / 2, path::Drive::forward, true);
  add(std::move(a), heading + kPi / 2);
}

double PlannerBase::strip_centre(int j, double extent) const {
  const double lo = j * b_;
  return lo + std::min(b_, std::max(0.0, extent - lo)) / 2;
}

double PlannerBase::note_gap(double extent, int strips, double along, const std::string& what) {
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
