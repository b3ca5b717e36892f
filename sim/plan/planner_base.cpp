#include "planner_base.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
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
  // The paper's worked area: what placing the machine leaves unworked is noted apart.
  for (std::size_t i = mark; i < plan_.ops.size(); ++i) {
    const auto& op = plan_.ops[i];
    a += op.weight * op.worked_width_m * op.paper.length_m;
  }
  return a;
}

void Planner::infeasible(core::Subject subject, std::string reason) const {
  throw detail::PlanStop{{subject, std::move(reason)}};
}

namespace detail {

namespace {
constexpr double kPi = std::numbers::pi;
/// The order turns are tried in to keep the machine inside: forward-only ones first.
constexpr std::array kInOrder{turn::TurnType::u,        turn::TurnType::omega,  turn::TurnType::figure8,
                              turn::TurnType::fishtail, turn::TurnType::rs_ccc, turn::TurnType::v,
                              turn::TurnType::hook_away, turn::TurnType::hook_toward};

/// The machine's footprint and how wide it swings in a quarter arc of its radius, for the last
/// tractor and implement this thread planned with (a sweep plans field after field with one).
struct Machine {
  std::array<double, 9> key{};
  vehicle::Footprint footprint;
  std::vector<Vector2d> vertices;  ///< of every part
  double body_m = 0.0;             ///< the furthest vertex from the reference point
  double swing_right_m = 0.0, swing_left_m = 0.0, ends_m = 0.0;
};

const Machine& machine(const vehicle::TractorDef& t, const vehicle::ImplementDef& i) {
  thread_local Machine m;
  thread_local bool known = false;
  const std::array<double, 9> key{t.length_m,       t.width_m,   t.rear_overhang_m, t.min_turn_radius_m, i.hitch_offset_m,
                                  i.length_m,       i.body_width_m, i.lateral_offset_m, i.width_m};
  if (known && key == m.key) return m;
  m.key = key;
  m.footprint = vehicle::make_footprint(t, i);
  m.vertices.clear();
  for (const auto& part : m.footprint.parts) m.vertices.insert(m.vertices.end(), part.begin(), part.end());
  m.body_m = 0.0;
  for (const auto& v : m.vertices) m.body_m = std::max(m.body_m, v.norm());
  m.ends_m = 0.0;
  const double r = t.min_turn_radius_m;
  // The swing of a quarter arc turning left, on the right side; mirrored, on the left. A vertex at
  // d from the turn centre c = (0, r) is at c + R(θ)d: its y is c.y + dx sin θ + dy cos θ and its x
  // c.x + dx cos θ − dy sin θ, each extreme over [0, π/2] at an end or where its derivative is 0.
  for (const double mirror : {1.0, -1.0}) {
    double stand = 0.0, swing = 0.0;
    for (const auto& part : m.footprint.parts)
      for (const auto& v : part) stand = std::max(stand, -mirror * v.y()), m.ends_m = std::max(m.ends_m, std::abs(v.x()));
    for (const auto& part : m.footprint.parts)
      for (const auto& v : part) {
        const double dx = v.x(), dy = mirror * v.y() - r;
        for (const double a : {0.0, kPi / 2, std::atan2(dx, dy), std::atan2(-dx, -dy), std::atan2(-dy, dx), std::atan2(dy, -dx)}) {
          if (a < 0.0 || a > kPi / 2) continue;
          // Beyond the start line (to the right of it), and beyond the end line (past x = r).
          swing = std::max({swing, -(r + dx * std::sin(a) + dy * std::cos(a)) - stand, dx * std::cos(a) - dy * std::sin(a) - r - stand});
        }
      }
    (mirror > 0 ? m.swing_right_m : m.swing_left_m) = swing;
  }
  known = true;
  return m;
}
}  // namespace

PlannerBase::PlannerBase(const PlanInput& in, Plan& plan, const timing::TimeModel& model, const InnerPattern& pattern)
    : Planner(in, plan),
      model_(model),
      pattern_(pattern),
      pricer_{std::string(model.name()), [&model](turn::TurnType t, double x) { return model.turn_s(t, x); }},
      b_(in.implement.width_m),
      r_(in.tractor.min_turn_radius_m),
      n_(passes_per_section(in)),
      paths_(in.paths),
      reach_(vehicle::reach(in.tractor, in.implement)),
      margin_m_(in.margin_m),
      placing_(in.accounting == Accounting::discrete) {
  const auto policy = turn::TurnPolicy::from_name(in.plan.turn_policy);
  if (!policy) infeasible(core::Subject::of(&PlanDef::turn_policy), fmt::format("unknown turn policy '{}'", in.plan.turn_policy));
  policy_ = *policy;
  const auto& m = machine(in.tractor, in.implement);
  footprint_ = m.footprint;
  vertices_ = m.vertices;
  body_m_ = m.body_m;
  swing_right_m_ = m.swing_right_m, swing_left_m_ = m.swing_left_m, ends_m_ = m.ends_m;
  // One allocation for the whole plan: the bound that check_geometry holds discrete plans to (a
  // fractional plan is a few dozen weighted operations whatever the field).
  if (in.accounting == Accounting::discrete)
    plan.ops.reserve(static_cast<std::size_t>(std::min(estimated_operations(in), static_cast<double>(kMaxOperations))));
}



double PlannerBase::to_bund(Vector2d p, Vector2d d) const {
  if (poly_) return poly_->to_bund(p, d);
  double t = std::numeric_limits<double>::infinity();
  const double W = in_.field.width_m, L = in_.field.length_m;
  if (d.x() > 1e-12) t = std::min(t, (W - p.x()) / d.x());
  if (d.x() < -1e-12) t = std::min(t, -p.x() / d.x());
  if (d.y() > 1e-12) t = std::min(t, (L - p.y()) / d.y());
  if (d.y() < -1e-12) t = std::min(t, -p.y() / d.y());
  return t;
}

PlannerBase::Driven PlannerBase::place(Vector2d from, Vector2d to, double h, double width, double weight) {
  const double len = (to - from).norm();
  const Vector2d u = len > 0 ? Vector2d((to - from) / len) : Vector2d(std::cos(h), std::sin(h)), right(u.y(), -u.x());
  // Beside a bund: the machine reaches further from the cut's centre than half the cut, and swings
  // wider still when it turns at the pass's end, so the cut moves in until the machine keeps the
  // margin (a field too narrow for it either way stays put, and the clearance check says so). On a
  // rectangle a diagonal run is not moved: the stops ahead and behind keep it inside.
  double shift = 0.0;  // of the cut, to the right
  if (poly_ || std::abs(u.x()) < 1e-9 || std::abs(u.y()) < 1e-9) {  // along a rectangle's bund: the same distances at both ends
    double d_right = to_bund(from, right), d_left = to_bund(from, -right);
    if (poly_)  // the nearest bund beside the pass along it (every 2 m and at its ends)
      for (int i = 1, n = std::max(1, static_cast<int>(len / 2.0)); i <= n; ++i) {
        const Vector2d q = from + (to - from) * (static_cast<double>(i) / n);
        d_right = std::min(d_right, to_bund(q, right)), d_left = std::min(d_left, to_bund(q, -right));
      }
    const double need_r = room_m(true), need_l = room_m(false);
    if (d_right < need_r - 1e-12 && d_left - (need_r - d_right) >= need_l - 1e-12) shift = -(need_r - d_right);
    else if (d_left < need_l - 1e-12 && d_right - (need_l - d_left) >= need_r - 1e-12) shift = need_l - d_left;
  }
  if (shift != 0.0) beside_m2_ += std::abs(shift) * len * weight, beside_in_[land_] += std::abs(shift) * len * weight, ++beside_;
  from += shift * right, to += shift * right;
  // A line that reaches past the field (the paper's diagonal corner runs) is worked where it lies
  // in it.
  from = to - std::min(len, std::max(0.0, to_bund(to, -u))) * u;
  const double in_field = (to - from).norm();
  // Ahead: the implement lifts with its front on the end line, unless some part of the machine
  // would then come closer to a bund than the margin; behind: the implement's rear starts on the
  // start line, unless some part would. Each vertex against each bund is linear in the distance
  // driven, so the nearest allowed stops are found exactly.
  const Vector2d axle = -reach_.cut_offset_m * right;  // from the cut's centre to the axle
  const double W = in_.field.width_m, L = in_.field.length_m, m = margin_m_;
  std::array<std::pair<Vector2d, double>, 4> bunds{{{{-1, 0}, -m}, {{1, 0}, W - m}, {{0, -1}, -m}, {{0, 1}, L - m}}};
  if (poly_) {
    // The bunds a polygon has ahead of the pass's end and behind its start, each the line of the
    // edge the pass's line meets (none beside: the shift keeps those).
    bunds = {{{{0, 0}, 0}, {{0, 0}, 0}, {{0, 0}, 0}, {{0, 0}, 0}}};
    Vector2d n, at;
    if (poly_->bund_ahead(to, u, &n, &at)) bunds[0] = {n, n.dot(at) - m};
    if (poly_->bund_ahead(from, -u, &n, &at)) bunds[1] = {n, n.dot(at) - m};
  }
  double end_m = reach_.implement_front_m, start_m = reach_.implement_rear_m;
  const double end_wanted = end_m, start_wanted = start_m;
  for (const auto& [n, c] : bunds) {
    const double un = u.dot(n);
    if (std::abs(un) <= 1e-12) continue;  // a bund beside the pass: the shift above keeps it (or none)
    // The footprint's furthest reach towards this bund: its vertices against n turned into the
    // vehicle frame (straight ahead or behind: its front or its rear).
    const Vector2d towards(un, n.y() * u.x() - n.x() * u.y());
    double most = -std::numeric_limits<double>::infinity();
    if (std::abs(towards.y()) < 1e-12) {
      most = un > 0 ? reach_.front_m : reach_.rear_m;
    } else {
      for (const auto& part : footprint_.parts)
        for (const auto& v : part) most = std::max(most, v.dot(towards));
    }
    if (un > 0) end_m = std::min(end_m, (c - (to + axle).dot(n) - most) / un);
    else start_m = std::max(start_m, ((from + axle).dot(n) + most - c) / -un);
  }
  // Too short for the machine to drive it between those stops: it is not worked at all.
  const bool drives = in_field + end_m - start_m > 1e-12;
  const double short_m = drives ? std::max(0.0, end_wanted - end_m) : in_field, behind_m = drives ? std::max(0.0, start_m - start_wanted) : 0.0;
  if (short_m > 1e-12) short_m2_ += short_m * width * weight, short_in_[land_] += short_m * width * weight, ++short_;
  if (behind_m > 1e-12) behind_m2_ += behind_m * width * weight, behind_in_[land_] += behind_m * width * weight, ++behind_;
  // A run too short to drive stays where it lies (at its start, or where its start may be).
  Vector2d a = from + (drives ? start_m : std::clamp(start_m, 0.0, in_field)) * u + axle;
  Vector2d b = drives ? to + end_m * u + axle : a;
  if (poly_ && drives) {
    // A polygon's bund ahead or behind need not be straight where the footprint meets it: each end
    // pose is moved back along the pass (bisection, to a millimetre) until the machine there keeps
    // the margin.
    auto fits_at = [&](const Vector2d& q) { return fits(path::Path({q, h})); };
    for (Vector2d* end : {&b, &a}) {
      const Vector2d toward = end == &b ? Vector2d(-u) : u;
      const double room = (b - a).norm();
      if (room <= 0 || fits_at(*end)) continue;
      double lo = 0, hi = room;  // back along the pass: lo does not fit, hi (the other end) is taken as the limit
      while (hi - lo > 1e-3) {
        const double mid = (lo + hi) / 2;
        (fits_at(*end + mid * toward) ? hi : lo) = mid;
      }
      *end += hi * toward;
      const double lost = hi * width * weight;
      if (end == &b) short_m2_ += lost, short_in_[land_] += lost, ++short_;
      else behind_m2_ += lost, behind_in_[land_] += lost, ++behind_;
    }
  }
  return {{a, h}, {b, h}};
}

PlannerBase::Over PlannerBase::over(const path::Path& p, double stop_above_m) const {
  if (poly_) {
    const PolygonBunds::Over o = poly_->over(p, footprint_, body_m_, margin_m_, stop_above_m);
    return {o.beside_m, o.across_m};
  }
  // The footprint's parts are convex and the field a rectangle: how far its vertices reach toward
  // each bund decides. First a bound, the reference point's reach grown by the furthest vertex
  // from it; only toward the bunds the bound does not clear is the footprint followed.
  static const std::array<Vector2d, 4> kToward{Vector2d(-1, 0), Vector2d(1, 0), Vector2d(0, -1), Vector2d(0, 1)};
  const double m = margin_m_, W = in_.field.width_m, L = in_.field.length_m;
  const std::array<double, 4> limit{-m, W - m, -m, L - m};  // of n·q, toward each bund
  const turn::Extent e = turn::extent(p);
  std::array<double, 4> past{-e.min_x + body_m_ - limit[0], e.max_x + body_m_ - limit[1], -e.min_y + body_m_ - limit[2],
                             e.max_y + body_m_ - limit[3]};
  std::array<Vector2d, 4> toward;
  std::array<int, 4> which{};
  std::size_t n = 0;
  for (int i = 0; i < 4; ++i)
    if (past[i] > 1e-6) toward[n] = kToward[i], which[n++] = i;
  if (n > 0) {
    std::array<turn::Furthest, 4> f;
    turn::furthest(p, vertices_, std::span(toward.data(), n), std::span(f.data(), n));
    for (std::size_t j = 0; j < n; ++j) past[which[j]] = f[j].along_m - limit[which[j]];
  }
  return {std::max(past[0], past[1]), std::max(past[2], past[3])};
}

double PlannerBase::room_m(bool right) const {
  const double reach = right ? reach_.right_of_cut_m : reach_.left_of_cut_m;
  const double swing = right ? swing_right_m_ : swing_left_m_;
  return reach + swing + margin_m_;
}

double PlannerBase::driven_lap_m(double d, double lap_length_m, bool bund_on_right) {
  if (!placing_) return d;
  const double need = room_m(bund_on_right);
  if (d >= need - 1e-12) return d;
  beside_m2_ += (need - d) * lap_length_m, beside_in_[0] += (need - d) * lap_length_m, ++beside_;  // a lap: the periphery
  return need;
}

PlannerBase::Pass PlannerBase::work(Vector2d from, Vector2d to, double width, Part part, int section, int lap, double weight,
                                    bool placed) {
  Pass p{make(OpKind::work, part, from, to, direction_of(from, to), weight, section, lap), {}};
  Operation& w = p.op;
  w.paper.length_m = (to - from).norm();
  w.worked_width_m = width;
  if (placed && placing_) {
    const double lost_before = short_m2_ + behind_m2_;
    land_ = part == Part::inner ? section : 0;
    p.driven = place(from, to, w.heading_rad, width, weight);
    if (width > 0) w.unworked_m = (short_m2_ + behind_m2_ - lost_before) / (width * weight);
  } else {
    p.driven = {{from, w.heading_rad}, {to, w.heading_rad}};
  }
  if (paths_)
    w.path = path::Path(p.driven.start).straight((p.driven.end.p - p.driven.start.p).norm(), path::Drive::forward, true);
  return p;
}

PlannerBase::Driven PlannerBase::reverse_run(Vector2d at, double heading, double length, double width, Part part, int section,
                                             double weight, bool placed) {
  Operation r = make(OpKind::reverse, part, at, at, heading, weight, section);
  r.paper.length_m = length;
  r.worked_width_m = width;
  // Reverse to where the implement is lowered, lifted, then plow back out: the run starts and ends
  // where it is lifted.
  Driven d{{at, heading}, {at, heading}};
  Driven run{{at - length * Vector2d(std::cos(heading), std::sin(heading)), heading}, {at, heading}};
  double axle_m = length;
  if (placed && placing_) {
    const double lost_before = short_m2_ + behind_m2_;
    land_ = part == Part::inner ? section : 0;
    run = place(run.start.p, at, heading, width, weight);
    if (width > 0) r.unworked_m = (short_m2_ + behind_m2_ - lost_before) / (width * weight);
    d = {run.end, run.end};
    axle_m = (run.end.p - run.start.p).norm();
  }
  if (paths_) r.path = path::Path(d.start).straight(axle_m, path::Drive::reverse).straight(axle_m, path::Drive::forward, true);
  add(std::move(r), std::nullopt, d);
  return run;
}

void PlannerBase::add_corner(Vector2d from, Vector2d to, double heading, double reverse_m, int lap, double weight,
                             std::optional<path::Pose> entry) {
  Operation c = make(OpKind::corner, Part::ring_corner, from, to, heading, weight, 0, lap);
  c.paper.corner_reverse_m = reverse_m;
  // Lift, drive on (or back) to where a left quarter arc of r lands on the next side's line,
  // the arc, then reverse to where the next side starts; lower.
  const path::Pose exit = entry ? at_ : path::Pose{from, heading};
  const path::Pose next = entry.value_or(path::Pose{to, heading + kPi / 2});
  if (paths_) c.path = *path::quarter_turn(exit, next, r_);
  add(std::move(c), heading + kPi / 2, Driven{exit, next});
}

path::Path PlannerBase::driven_transfer(const path::Pose& from, const path::Pose& to) {
  bool fits = false;
  path::Path p = inside_path(from, to, &fits);
  if (!fits) ++transfers_leaving_;
  return p;
}

path::Path PlannerBase::inside_path(const path::Pose& from, const path::Pose& to, bool* fits) const {
  *fits = true;
  // The first of these that keeps the machine in the field: a quarter turn, a lane change
  // (whose arcs turn θ, swinging the machine's ends sideways by ends·sin θ: within half the lane
  // when sin θ ≤ s / (2·ends)); else the shortest forward path.
  // Each way tried that leaves is kept, to drive the one that leaves least where none stays in.
  std::vector<path::Path> leaving;
  auto inside = [&](const path::Path& p) {
    if (PlannerBase::fits(p)) return true;
    leaving.push_back(p);
    return false;
  };
  if (auto p = path::quarter_turn(from, to, r_); p && inside(*p)) return *std::move(p);
  const double side = std::abs((to.p - from.p).dot(Vector2d(-std::sin(from.heading_rad), std::cos(from.heading_rad))));
  if (auto p = path::lane_change(from, to, r_, std::asin(std::min(1.0, side / (2 * std::max(ends_m_, 1e-9)))));
      p && inside(*p))
    return *std::move(p);
  // Turning about: a quarter arc either way, then a quarter turn onto `to`; the shorter that stays.
  std::optional<path::Path> about;
  for (const double s : {1.0, -1.0}) {
    path::Path p(from);
    p.arc(r_, s * kPi / 2);
    if (auto rest = path::quarter_turn(p.end(), to, r_)) {
      p.append(*rest);
      if (inside(p) && (!about || p.length_m() < about->length_m())) about = std::move(p);
    }
  }
  if (about) return *std::move(about);
  if (auto p = backed_along_run(from, to); p && inside(*p)) return *std::move(p);
  auto shortest = path::transfer(from, to, r_);
  if (PlannerBase::fits(shortest)) return shortest;  // where it leaves, weighed first below
  if (join_driven_) {
    // On a field of another shape, runs side by side need not start level: shifted across by two
    // arcs, then straight along to the next; or, facing the other way, turned about by the
    // first of the turns (with the straight the offset needs) that keeps the machine in.
    // (Backing, the front swings over a bund beside; forward, the rear, by less; on arcs twice as
    // wide, by less again: each in turn.)
    for (const double radius_m : {r_, 2 * r_})
      for (const auto drive : {path::Drive::reverse, path::Drive::forward})
        if (auto p = path::shift(from, to, radius_m, drive); p && inside(*p)) return *std::move(p);
    if (std::abs(path::angle_diff(to.heading_rad, from.heading_rad)) > kPi - 1e-4) {
      const Vector2d left(-std::sin(from.heading_rad), std::cos(from.heading_rad));
      const double side = (to.p - from.p).dot(left) < 0 ? -1.0 : 1.0;
      for (const auto type : kInOrder)
        if (auto p = turn::offset_turn_path(type, r_, from, to, side); p && inside(*p)) return *std::move(p);
    }
  }
  // Round the field's inner corners; where no way keeps the machine in, the one that leaves least
  // (the shortest where several leave as little).
  path::Path least = shortest;
  double least_m = [&] { const Over o = over(shortest); return std::max(o.x_m, o.y_m); }();
  for (path::Path& p : leaving) {
    const Over o = over(p, least_m);
    if (const double by = std::max(o.x_m, o.y_m); by < least_m) least_m = by, least = std::move(p);
  }
  for (const InsideRouter& router : routers_)
    if (auto p = routed_transfer(router, from, to)) {
      const Over o = over(*p, least_m);
      const double by = std::max(o.x_m, o.y_m);
      if (by <= 1e-6) return *std::move(p);
      if (by < least_m) least_m = by, least = *std::move(p);
    }
  *fits = false;
  return least;
}

std::optional<path::Path> PlannerBase::backed_along_run(const path::Pose& from, const path::Pose& to) const {
  // Where the machine ends a run beside a bund facing where it cannot turn (a band's last strip
  // towards the corner), a driver backs along the run to where the next begins on its line.
  if (line_.size() < 2 || (line_.back() - from.p).norm() > 1e-6) return std::nullopt;
  const double s = field::nearest_s(line_, to.p), len = field::length_m(line_);
  const field::Tangent on = field::point_at(line_, s);
  if (len - s < 1e-6 || (on.point - to.p).norm() > 0.05 ||
      std::abs(path::angle_diff(to.heading_rad, std::atan2(on.dir.y(), on.dir.x()))) > 0.05)
    return std::nullopt;
  field::Polyline back = field::slice(line_, s, len);
  std::reverse(back.begin(), back.end());
  path::Path p = path::along(back, r_, path::Drive::reverse);
  if (p.segments().empty()) return std::nullopt;
  // Onto `to` from beside it on the line (millimetres to centimetres across, where the next run's
  // line was moved in from the bund by another amount): two arcs and a straight.
  const Vector2d u(std::cos(to.heading_rad), std::sin(to.heading_rad)), d = to.p - p.end().p;
  const double turned = std::abs(path::angle_diff(p.end().heading_rad, to.heading_rad));
  if (std::abs(d.dot(Vector2d(-u.y(), u.x()))) < 1e-9 && turned < 1e-9) {
    if (d.norm() > 1e-9) p.straight(std::abs(d.dot(u)), d.dot(u) >= 0 ? path::Drive::forward : path::Drive::reverse);
  } else {
    auto onto = path::shift(p.end(), to, r_);
    if (!onto) return std::nullopt;
    p.append(*onto);
  }
  return p;
}

std::optional<path::Path> PlannerBase::routed_transfer(const InsideRouter& router, const path::Pose& from,
                                                       const path::Pose& to) const {
  // Ends outside the router's region join it at its nearest point.
  auto onto = [&](const Vector2d& q) { return router.contains(q) ? q : router.nearest_on_boundary(q); };
  const Vector2d a = onto(from.p), b = onto(to.p);
  std::vector<Vector2d> way = router.way(a, b);
  if (way.empty()) return std::nullopt;
  if ((a - from.p).norm() > 1e-9) way.insert(way.begin(), from.p);
  if ((b - to.p).norm() > 1e-9) way.push_back(to.p);
  std::vector<path::Pose> poses{from};
  for (std::size_t i = 1; i + 1 < way.size(); ++i) {
    const Vector2d in = (way[i] - way[i - 1]).normalized(), out = (way[i + 1] - way[i]).normalized();
    const Vector2d mid = in + out;
    poses.push_back({way[i], mid.norm() > 1e-9 ? std::atan2(mid.y(), mid.x()) : std::atan2(out.y(), out.x())});
  }
  poses.push_back(to);
  // The middle legs forward; the first may start by backing a quarter arc either way (a machine at
  // a pass's end faces the bund), the last may end so (backing onto where the next begins). The
  // first that keeps the machine in, else the one that leaves least.
  auto starts = [&](int k) {
    if (k == 0) return path::Path(from);
    return path::Path(from).arc(r_, (k == 1 ? 1.0 : -1.0) * kPi / 2, path::Drive::reverse);
  };
  auto ends = [&](int k) {
    if (k == 0) return path::Path(to);
    return path::retraced(path::Path(to).arc(r_, (k == 1 ? 1.0 : -1.0) * kPi / 2, path::Drive::forward));
  };
  // Between the way's first and last bends: through each bend's point along its bisector, or along
  // the way with each bend rounded to r (which cuts the bend where the first swings wide).
  auto heading = [](const Vector2d& p, const Vector2d& q) { return std::atan2(q.y() - p.y(), q.x() - p.x()); };
  std::optional<path::Path> best;
  double least = std::numeric_limits<double>::infinity();
  for (const bool rounded : {false, true}) {
    if (rounded && way.size() < 4) break;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        path::Path p = starts(i);
        const path::Path tail = ends(j);
        if (!rounded) {
          std::vector<path::Pose> legs = poses;
          legs.front() = p.end();
          legs.back() = tail.start();
          for (std::size_t k = 0; k + 1 < legs.size(); ++k) p.append(path::dubins(legs[k], legs[k + 1], r_));
        } else {
          const path::Path mid = path::along({way.begin() + 1, way.end() - 1}, r_);
          p.append(path::dubins(p.end(), {way[1], heading(way[1], way[2])}, r_));
          p.append(path::replayed(mid, p.end()));
          p.append(path::dubins(p.end(), tail.start(), r_));
        }
        p.append(tail);
        const Over o = over(p, least);
        const double by = std::max(o.x_m, o.y_m);
        if (by < least) least = by, best = std::move(p);
        if (least <= 1e-6) return best;
      }
  }
  return best;
}

void PlannerBase::add(Operation&& op, std::optional<double> end_heading, std::optional<Driven> driven) {
  const path::Pose start{op.start, op.heading_rad};
  const Driven d = driven.value_or(Driven{start, {op.end, end_heading.value_or(op.heading_rad)}});
  const path::Pose& from = join_driven_ ? at_ : pos_;
  const path::Pose& to = join_driven_ ? d.start : start;
  if (has_pos_ && joined_ &&
      ((to.p - from.p).norm() > 1e-9 || std::abs(path::angle_diff(to.heading_rad, from.heading_rad)) > 1e-9)) {
    Operation t = make(OpKind::transfer, op.part, from.p, to.p, from.heading_rad);
    if (join_driven_) {
      // As driven, and measured as driven: the paper has no transfers on such a field.
      if (paths_ || in_.transfer_lengths) {
        t.path = driven_transfer(at_, d.start);
        t.paper.length_m = t.path.length_m();
      }
    } else if (paths_ || in_.transfer_lengths) {
      // The paper length is the nominal transfer's; the path is the one driven.
      t.path = path::transfer(pos_, start, r_);
      t.paper.length_m = t.path.length_m();
      if (paths_ && placing_) t.path = driven_transfer(at_, d.start);
    }
    plan_.ops.push_back(std::move(t));
    if (in_.stop_if_leaves && in_.stop_if_leaves(plan_.ops.back())) throw PlanLeaves{};
  }
  pos_ = {op.end, end_heading.value_or(op.heading_rad)};
  at_ = d.end;
  line_.clear();
  has_pos_ = true;
  // check_geometry's estimate keeps plans far below this; the cap is what bounds memory regardless.
  if (plan_.ops.size() + 1 >= kMaxOperations)
    infeasible(core::Subject::of(&vehicle::ImplementDef::width_m), fmt::format("the plan needs more than {} operations", kMaxOperations));
  plan_.ops.push_back(std::move(op));
  if (in_.stop_if_leaves && in_.stop_if_leaves(plan_.ops.back())) throw PlanLeaves{};
}

void PlannerBase::add_turn(Vector2d from, Vector2d to, double heading, double interval, Part part, int section, double weight,
                           std::optional<path::Pose> entry) {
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
  const path::Pose exit{from, heading}, nominal_entry{from + side * interval * left, heading + kPi};
  t.end = nominal_entry.p;
  if (!entry) {
    if (paths_) t.path = *turn::turn_path(*type, r_, exit, nominal_entry);  // the policy checked the domain
    add(std::move(t), nominal_entry.heading_rad);
    return;
  }
  // As driven: the turn begins where the implement was lifted and ends where it is lowered, the
  // implement's length and twice its offset behind the axle further back along the next pass:
  // the turn, then on to that point with the implement lifted.
  const path::Pose out = at_;
  if (paths_) {
    const Vector2d u(std::cos(out.heading_rad), std::sin(out.heading_rad));
    const double k = (out.p - entry->p).dot(u);
    const path::Pose back{entry->p + k * u, entry->heading_rad};
    const double x = std::abs((back.p - out.p).dot(Vector2d(-u.y(), u.x())));
    const path::Pose on{out.p - std::min(k, 0.0) * u, out.heading_rad};
    auto driven = [&](turn::TurnType ty) { return turn::offset_turn_path(ty, r_, out, *entry, side); };
    // The paper's type at the paper's interval; where the driven interval is outside its domain,
    // the policy's type for the driven one; where that swings the machine over a bund beside the
    // passes (an Ω beside a side bund does, whatever the headland), the first type that keeps it
    // in: forward-only ones first. One that leaves over the headland's bund alone stays: the
    // headland is too narrow for the policy's turn, which the clearance check and the search report.
    turn::TurnType p_type = *type;
    auto p = driven(p_type);
    if (!p)
      if (const auto driven_type = policy_.choose(x, r_, pricer_, &why)) p_type = *driven_type, p = driven(p_type);
    // Beside: over the bunds the passes run along (x = 0 and W for passes along y). A turn that no
    // type of the policy can make at the driven interval looks for one as well.
    const bool along_y = std::abs(u.x()) < std::abs(u.y());
    const std::optional<Over> o = p ? std::optional(over(*p)) : std::nullopt;
    bool for_bund = false;
    // On a field of another shape a headland strip's turn has no headland beyond it: over any bund
    // it looks for one that stays too.
    const bool any_bund = join_driven_ && part == Part::headland_strip;
    if (placing_ && (!o || (along_y ? o->x_m : o->y_m) > 1e-6 || (any_bund && !o->fits()))) {
      // The first that fits; where none does, the one that leaves least, if less.
      const std::optional<turn::TurnType> tried = p ? std::optional(p_type) : std::nullopt;
      double least = o ? std::max(o->x_m, o->y_m) : std::numeric_limits<double>::infinity();
      for (const auto alt : kInOrder) {
        if (alt == tried) continue;
        auto q = driven(alt);
        if (!q) continue;
        const Over oq = over(*q, least);
        const double by = std::max(oq.x_m, oq.y_m);
        if (by < least - 1e-9) {
          least = by, p_type = alt, p = std::move(q), for_bund = o.has_value();
          if (by <= 1e-6) break;
        }
      }
    }
    if (p && p_type != *type) {
      t.driven_type = p_type;
      ++driven_as_[for_bund][static_cast<int>(*type)][static_cast<int>(p_type)];
    }
    if (!p) {
      p = path::Path(out).straight(std::max(-k, 0.0), path::Drive::forward);
      p->append(path::transfer(on, k >= 0 ? back : *entry, r_));
      if (k > 0) p->straight(k, path::Drive::forward);
    }
    t.path = *std::move(p);
  }
  add(std::move(t), nominal_entry.heading_rad, Driven{out, *entry});
}

void PlannerBase::finish() {
  if (transfers_leaving_)
    plan_.driven.push_back(word([&] {
      return fmt::format(
          "{} transfer{} found no path that keeps the machine in the field (a quarter turn, a lane change, a turn-about{}): "
          "driven as the {}",
          transfers_leaving_, transfers_leaving_ == 1 ? "" : "s", routers_.empty() ? "" : ", a way round the field's inner corners",
          routers_.empty() ? "shortest path, which leaves it" : "one that leaves it least");
    }));
  for (const bool for_bund : {false, true})
    for (const auto from : turn::kTurnTypes)
      for (const auto to : turn::kTurnTypes)
        if (const int n = driven_as_[for_bund][static_cast<int>(from)][static_cast<int>(to)])
          plan_.driven.push_back(word([&] {
            return fmt::format(
                "{} {} turn{} driven as {}: {} (the paper's accounting prices {} as {})", n, turn::name(from),
                n == 1 ? " is" : "s are", turn::name(to),
                for_bund ? std::string("the policy's turn would take the machine over the bund beside the passes")
                         : fmt::format("the interval between the passes as driven is outside the {}'s domain", turn::name(from)),
                n == 1 ? "it" : "them", turn::name(from));
          }));
  if (beside_m2_ > 1e-9) {
    const std::string what = word([&] {
      return fmt::format(
          "{} passes beside a bund are moved in: the machine reaches {:.2f} m right and {:.2f} m left of the cut's centre, "
          "more than half the {:g} m cut (tractor wider than the cut on this side), and keeps clearance.margin_m = {:g} m",
          beside_, mirrored_ ? reach_.left_of_cut_m : reach_.right_of_cut_m,
          mirrored_ ? reach_.right_of_cut_m : reach_.left_of_cut_m, b_, margin_m_);
    });
    unplowed(beside_m2_, [&] { return what + ", so the strip between the cut and the bund is left unplowed"; });
    in_lands(plan_.unplowed, beside_in_);
    plowed_twice(beside_m2_, [&] { return what + ", so each overlaps the pass beside it"; });
    in_lands(plan_.plowed_twice, beside_in_);
  }
  if (short_m2_ > 1e-9) {
    unplowed(short_m2_, [&] {
      return fmt::format("{} passes end short of a bund: the tractor's front stops clearance.margin_m = {:g} m "
                         "from it, {:.2f} m ahead of the implement's working section",
                         short_, margin_m_, reach_.front_m + reach_.implement_front_m);
    });
    in_lands(plan_.unplowed, short_in_);
  }
  if (behind_m2_ > 1e-9) {
    unplowed(behind_m2_, [&] {
      return fmt::format("{} passes start short of the bund behind them: the machine's rear keeps "
                         "clearance.margin_m = {:g} m from it", behind_, margin_m_);
    });
    in_lands(plan_.unplowed, behind_in_);
  }
}

void PlannerBase::in_lands(std::vector<AreaNote>& notes, const std::map<int, double>& by_land) {
  for (const auto& [land, area_m2] : by_land)
    if (land > 0) notes.back().by_land_m2.emplace_back(land, area_m2);
}

double PlannerBase::note_gap(double extent, int strips, double along, std::string_view what) {
  const double gap = (extent - strips * b_) * along;
  if (gap <= 1e-9) return 0.0;
  unplowed(gap, [&] {
    return fmt::format("{}: {} passes of {:g} m leave {:.3f} m of {:g} m unplowed (plan.pass_rounding: nearest)", what,
                       strips, b_, extent - strips * b_, extent);
  });
  return gap;
}

std::unique_ptr<PlannerBase> make_discrete_planner(const PlanInput& in, Plan& plan, const timing::TimeModel& model,
                                                   const InnerPattern& pattern);
std::unique_ptr<PlannerBase> make_fractional_planner(const PlanInput& in, Plan& plan, const timing::TimeModel& model,
                                                     const InnerPattern& pattern);

std::unique_ptr<PlannerBase> make_region_planner(const PlanInput& in, Plan& plan, const timing::TimeModel& model,
                                                 const InnerPattern& pattern, const PeripheralMethod& method);

std::unique_ptr<PlannerBase> make_planner(const PlanInput& in, Plan& plan, const timing::TimeModel& model,
                                          const InnerPattern& pattern, const PeripheralMethod& method) {
  if (field::is_polygon(in.field)) return make_region_planner(in, plan, model, pattern, method);
  return in.accounting == Accounting::fractional ? make_fractional_planner(in, plan, model, pattern)
                                                 : make_discrete_planner(in, plan, model, pattern);
}

}  // namespace detail
}  // namespace tillsim::plan
