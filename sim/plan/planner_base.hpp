#pragma once
// What both planners share: making operations, adding them to the plan in order, turns chosen by
// the turn policy, the area notes. Private to the plan module.

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <string>

#include "tillsim/plan/method.hpp"
#include "tillsim/plan/planner.hpp"
#include "tillsim/path/path.hpp"
#include "tillsim/timing/time_model.hpp"
#include "tillsim/turn/turn_type.hpp"

namespace tillsim::timing {
class TimeModel;
}

namespace tillsim::plan::detail {

/// Thrown by Planner::infeasible, caught by build_plan alone.
struct PlanStop {
  Infeasible why;
};

class PlannerBase : public Planner {
 public:
  PlannerBase(const PlanInput& in, Plan& plan, const timing::TimeModel& model, const InnerPattern& pattern);

  /// The inner block: `area` in lands of n = round(w/b) passes (plan.section_m).
  virtual void inner_block(const field::Rect& area) = 0;
  [[nodiscard]] bool model_prices_paths() const override { return model_.needs_paths(); }
  [[nodiscard]] std::string_view model_name() const override { return model_.name(); }

 protected:
  /// An operation with the fields every kind has.
  static route::Operation make(route::OpKind kind, route::Part part, Eigen::Vector2d from, Eigen::Vector2d to, double heading,
                               double weight = 1.0, int section = 0, int lap = 0);
  static double direction_of(Eigen::Vector2d from, Eigen::Vector2d to);

  /// Appends an operation; when `joined` (the discrete planner), a transfer (the shortest forward
  /// path, plow lifted) first joins it to where the tractor is, in position and heading. The
  /// tractor is tracked by the operations' nominal poses (start and heading, end and
  /// `end_heading`, by default the heading), not by their paths, so a plan without paths is the
  /// same plan.
  void add(route::Operation op, std::optional<double> end_heading = std::nullopt);
  void add_turn(Eigen::Vector2d from, Eigen::Vector2d to, double heading, double interval, route::Part part, int section,
                double weight);
  route::Operation work(Eigen::Vector2d from, Eigen::Vector2d to, double width, route::Part part, int section, int lap,
                        double weight = 1.0) const;
  /// A reverse-plowing run at `at`, facing `heading` away from the bund: reverse `length`, plow back.
  void reverse_run(Eigen::Vector2d at, double heading, double length, double width, route::Part part, int section,
                   double weight);
  /// A semi-continuous corner from `from` (heading `heading`) to `to`, reversing `reverse_m`.
  void add_corner(Eigen::Vector2d from, Eigen::Vector2d to, double heading, double reverse_m, int lap, double weight);
  /// A working arc of radius r turning left by 90° from `from` at `heading`.
  void add_arc(Eigen::Vector2d from, Eigen::Vector2d to, double heading, double radius_m, double width, int lap,
               double weight);

  /// Centre of strip j (0-based) of a band `extent` wide cut in strips of b from its outer edge:
  /// (j + ½)b, or the middle of the last strip where it is clipped to the band.
  [[nodiscard]] double strip_centre(int j, double extent) const;
  /// Records (and returns) the area that `strips` passes of b leave of a band `extent` wide.
  double note_gap(double extent, int strips, double along, std::string_view what);

  const timing::TimeModel& model_;
  const InnerPattern& pattern_;
  turn::TurnPricer pricer_;
  turn::TurnPolicy policy_;
  double b_, r_;
  int n_;
  bool paths_;
  bool joined_ = true;  ///< transfers join consecutive operations
  path::Pose pos_;
  bool has_pos_ = false;
};

// The small builders, here so that both planners inline them.

inline route::Operation PlannerBase::make(route::OpKind kind, route::Part part, Eigen::Vector2d from, Eigen::Vector2d to, double heading, double weight, int section,
                            int lap) {
  route::Operation op;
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

inline double PlannerBase::direction_of(Eigen::Vector2d from, Eigen::Vector2d to) { return std::atan2(to.y() - from.y(), to.x() - from.x()); }


inline route::Operation PlannerBase::work(Eigen::Vector2d from, Eigen::Vector2d to, double width, route::Part part, int section, int lap, double weight) const {
  route::Operation w = make(route::OpKind::work, part, from, to, direction_of(from, to), weight, section, lap);
  w.paper.length_m = (to - from).norm();
  w.worked_width_m = width;
  if (paths_) w.path = path::Path({from, w.heading_rad}).straight(w.paper.length_m, path::Drive::forward, true);
  return w;
}

inline void PlannerBase::reverse_run(Eigen::Vector2d at, double heading, double length, double width, route::Part part, int section, double weight) {
  route::Operation r = make(route::OpKind::reverse, part, at, at, heading, weight, section);
  r.paper.length_m = length;
  r.worked_width_m = width;
  if (paths_)
    r.path = path::Path({at, heading}).straight(length, path::Drive::reverse).straight(length, path::Drive::forward, true);
  add(std::move(r));
}

inline void PlannerBase::add_corner(Eigen::Vector2d from, Eigen::Vector2d to, double heading, double reverse_m, int lap, double weight) {
  route::Operation c = make(route::OpKind::corner, route::Part::ring_corner, from, to, heading, weight, 0, lap);
  c.paper.corner_reverse_m = reverse_m;
  // Lift, drive on (or back) to where a left quarter arc of r lands on the next side's line,
  // the arc, then reverse to the bund where the next side starts; lower.
  const Eigen::Vector2d u(std::cos(heading), std::sin(heading)), v(-std::sin(heading), std::cos(heading));
  const double ahead = (to - from).dot(u) - r_, back = r_ - (to - from).dot(v);
  if (paths_)
    c.path = path::Path({from, heading})
                 .straight(std::abs(ahead), ahead >= 0 ? path::Drive::forward : path::Drive::reverse)
                 .arc(r_, std::numbers::pi / 2)
                 .straight(std::abs(back), back >= 0 ? path::Drive::reverse : path::Drive::forward);
  add(std::move(c), heading + std::numbers::pi / 2);
}

inline void PlannerBase::add_arc(Eigen::Vector2d from, Eigen::Vector2d to, double heading, double radius_m, double width, int lap, double weight) {
  route::Operation a = make(route::OpKind::arc, route::Part::ring, from, to, heading, weight, 0, lap);
  a.paper.length_m = std::numbers::pi * radius_m / 2;
  a.worked_width_m = width;
  if (paths_) a.path = path::Path({a.start, a.heading_rad}).arc(radius_m, std::numbers::pi / 2, path::Drive::forward, true);
  add(std::move(a), heading + std::numbers::pi / 2);
}

inline double PlannerBase::strip_centre(int j, double extent) const {
  const double lo = j * b_;
  return lo + std::min(b_, std::max(0.0, extent - lo)) / 2;
}

/// The planner of the plan's accounting.
[[nodiscard]] std::unique_ptr<PlannerBase> make_planner(const PlanInput& in, Plan& plan, const timing::TimeModel& model,
                                                        const InnerPattern& pattern);

}  // namespace tillsim::plan::detail
