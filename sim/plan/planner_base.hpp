#pragma once
// What both planners share: making operations, adding them to the plan in order, turns chosen by
// the turn policy, the area notes. Private to the plan module.

#include <memory>
#include <optional>
#include <string>

#include "tillsim/plan/method.hpp"
#include "tillsim/plan/planner.hpp"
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
  double note_gap(double extent, int strips, double along, const std::string& what);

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

/// The planner of the plan's accounting.
[[nodiscard]] std::unique_ptr<PlannerBase> make_planner(const PlanInput& in, Plan& plan, const timing::TimeModel& model,
                                                        const InnerPattern& pattern);

}  // namespace tillsim::plan::detail
