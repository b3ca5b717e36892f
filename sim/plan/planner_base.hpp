#pragma once
// What both planners share: making operations, adding them to the plan in order, turns chosen by
// the turn policy, the area notes. Private to the plan module.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <string>

#include "inside_route.hpp"
#include "polygon_bunds.hpp"
#include "tillsim/field/polyline.hpp"
#include "tillsim/plan/method.hpp"
#include "tillsim/plan/planner.hpp"
#include "tillsim/path/path.hpp"
#include "tillsim/timing/time_model.hpp"
#include "tillsim/turn/turn_type.hpp"
#include "tillsim/vehicle/footprint.hpp"

namespace tillsim::timing {
class TimeModel;
}

namespace tillsim::plan::detail {

/// Thrown where PlanInput::stop_if_leaves says an operation made leaves the field.
struct PlanLeaves {};

/// Thrown by Planner::infeasible, caught by build_plan alone.
struct PlanStop {
  Infeasible why;
};

/// Parallel passes across a rectangle with a turn between consecutive ones, in lands.
struct PassBlock {
  field::Rect area;
  bool along_y = true;        ///< passes parallel to y (across x), else parallel to x
  int passes_per_land = 1;    ///< discrete: whole passes in a land
  double land_m = 0.0;        ///< fractional: the width of a land, whose turns are priced on average
  route::Part part = route::Part::inner;
  int first_section = 1;      ///< the first land's number; the next ones count up
  /// Every pass is in section `first_section` (a headland's number), rather than numbered by land
  /// (where a fractional plan's one row, standing for all lands, is in none: 0).
  bool one_section = false;
};

/// Where a run starts, and the way it faces.
struct Placement {
  Eigen::Vector2d at{0, 0};
  double heading_rad = 0.0;
};

/// A band of strips of the implement's width, stacked from an edge, each worked by a reverse run at
/// every placement (the same strip of each), the strips' centres offset along `stack`.
struct ReverseStrips {
  std::vector<Placement> places;
  Eigen::Vector2d stack{0, 1};  ///< unit vector: the way the strips stack from the band's edge
  double band_m = 0.0;          ///< the band's width across the strips
  double run_m = 0.0;           ///< each run's length
  route::Part part = route::Part::headland_corner;
  int section = 0;
  std::string gap_what;         ///< names the band when whole strips leave part of it unplowed
  std::size_t representative = 0;  ///< the placement where one run stands for them all (fractional)
};

/// `count` reverse runs side by side, the implement's width apart, centred on a placement
/// (discrete: ⌈count⌉ whole runs; fractional: count).
struct CentredRuns {
  Placement centre;
  double count = 0.0;
  double run_m = 0.0;
  route::Part part = route::Part::ring_corner;
  int section = 0;
};

/// One piece of a ring lap: a working straight, or a working arc of `radius_m` turning left.
struct RingPiece {
  bool arc = false;
  Eigen::Vector2d from{0, 0}, to{0, 0};
  double heading_rad = 0.0;  ///< an arc's heading at `from` (a straight's is from → to)
  double radius_m = 0.0;
};

/// Laps of a band around the field from the outside in, each lap's pieces at distance d from the
/// bunds; consecutive straights joined by corner manoeuvres when `corner_reverse_m` is given
/// (discrete: one between each two runs; fractional: one per run, the closed form's count).
struct Ring {
  double band_m = 0.0;
  double gap_along_m = 0.0;   ///< the ring's length, for the area whole laps leave unplowed
  std::string gap_what;
  /// Fills `pieces` with one lap's pieces at distance d (the vector is reused from lap to lap).
  std::function<void(double d, std::vector<RingPiece>& pieces)> lap;
  std::function<double(double d)> corner_reverse_m;  ///< empty: pieces join without corners
};

class PlannerBase : public Planner {
 public:
  PlannerBase(const PlanInput& in, Plan& plan, const timing::TimeModel& model, const InnerPattern& pattern);

  /// The inner block, in lands of n = round(w/b) passes (plan.section_m): between the end headlands,
  /// or inside the ring.
  virtual void inner_block(InnerBlock where) = 0;
  [[nodiscard]] bool model_prices_paths() const override { return model_.needs_paths(); }
  [[nodiscard]] std::string_view model_name() const override { return model_.name(); }
  /// Emits the area notes of placing the machine (called once the method is planned).
  virtual void finish();
  /// The plan is of the machine's mirror image, to be mirrored back: the notes name its sides as
  /// the real machine has them.
  void plan_mirrored() { mirrored_ = true; }
  /// The field's bunds are this polygon's edges, not the rectangle W × L's (a field of another
  /// shape): the same placement rule, each bund where the polygon has it.
  void place_in(std::shared_ptr<const PolygonBunds> bunds) { poly_ = std::move(bunds); }
  /// Transfers that no simple manoeuvre keeps inside are driven along the shortest way through
  /// these regions of the reference point, tried in order (the field shrunk by the machine's
  /// reach sideways, then by its reach in any direction).
  void route_in(std::vector<InsideRouter> routers) { routers_ = std::move(routers); }

 protected:
  /// An operation with the fields every kind has.
  static route::Operation make(route::OpKind kind, route::Part part, Eigen::Vector2d from, Eigen::Vector2d to, double heading,
                               double weight = 1.0, int section = 0, int lap = 0);
  static double direction_of(Eigen::Vector2d from, Eigen::Vector2d to);

  /// Where the reference point starts and ends an operation as driven.
  struct Driven {
    path::Pose start, end;
  };

  /// Appends an operation; when `joined` (the discrete planner), a transfer (the shortest forward
  /// path, plow lifted) first joins it to where the tractor is. Whether there is a transfer, and
  /// its paper length, follow the operations' nominal poses (start and heading, end and
  /// `end_heading`, by default the heading), so the paper's count is kept; its path joins the
  /// poses as driven (`driven`, by default the nominal ones).
  void add(route::Operation&& op, std::optional<double> end_heading = std::nullopt, std::optional<Driven> driven = std::nullopt);
  /// A 180° turn from where the tractor is to `entry` (the next pass as driven); `to` is the next
  /// pass's nominal start and `interval` the paper's x, which chooses the type.
  void add_turn(Eigen::Vector2d from, Eigen::Vector2d to, double heading, double interval, route::Part part, int section,
                double weight, std::optional<path::Pose> entry = std::nullopt);
  /// A working straight along the cut's centre line from `from` to `to`, and the poses it is driven
  /// between (placed by the vehicle's reach when `placed`; nominal, the axle on the line, when not).
  struct Pass {
    route::Operation op;
    Driven driven;
    /// A run along a line's: the line its reference point followed to `driven.end` (working), on
    /// straight behind where it was lowered, which the machine may back along to leave it (after
    /// the run is added: `line_`).
    field::Polyline line;
  };
  Pass work(Eigen::Vector2d from, Eigen::Vector2d to, double width, route::Part part, int section, int lap,
            double weight = 1.0, bool placed = true);
  void add(Pass&& p) { add(std::move(p.op), std::nullopt, p.driven); }
  /// A reverse-plowing run at `at`, facing `heading` away from the bund: reverse `length`, plow back
  /// (placed by the vehicle's reach when `placed`). Returns the reference point's working run.
  Driven reverse_run(Eigen::Vector2d at, double heading, double length, double width, route::Part part, int section,
                     double weight, bool placed = true);
  /// The stretch of the cut's centre line that the implement works while the reference point drives
  /// `run` straight with it lowered (empty when the run has no length).
  [[nodiscard]] std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> worked_cut(const Driven& run) const {
    const Eigen::Vector2d u(std::cos(run.start.heading_rad), std::sin(run.start.heading_rad)), right(u.y(), -u.x());
    if ((run.end.p - run.start.p).norm() < 1e-9) return std::nullopt;
    return std::pair{run.start.p + reach_.cut_offset_m * right - reach_.implement_rear_m * u,
                     run.end.p + reach_.cut_offset_m * right - reach_.implement_front_m * u};
  }
  /// Consecutive operations are joined by a transfer where they do not meet as driven (a field of
  /// another shape), rather than where their nominal poses differ (the rectangle, whose count the
  /// paper's accounting keeps).
  void join_as_driven() { join_driven_ = true; }
  /// A semi-continuous corner from `from` (heading `heading`) to `to`, reversing `reverse_m`; driven
  /// from where the tractor is to `entry`.
  void add_corner(Eigen::Vector2d from, Eigen::Vector2d to, double heading, double reverse_m, int lap, double weight,
                  std::optional<path::Pose> entry = std::nullopt);
  /// A working arc of radius r turning left by `turn_rad` (90° on a rectangle) from `from` at
  /// `heading`; driven, when given, with the cut on the arc from `driven_from` (the reference point
  /// on the arc the offset inside it).
  void add_arc(Eigen::Vector2d from, Eigen::Vector2d to, double heading, double radius_m, double width, int lap,
               double weight, std::optional<Eigen::Vector2d> driven_from = std::nullopt,
               double turn_rad = std::numbers::pi / 2);
  /// Reverse runs side by side across the placement's line, b apart, centred on it; their number.
  double reverse_runs_centred(const CentredRuns& r);
  /// The distance from the bunds at which to drive a lap whose cut is `d` from them, bund on the
  /// right (or on the left), so that the machine keeps its reach, its swing and the margin; the
  /// strip it leaves (lap_length_m long) is noted. `d` itself when placing is off or it fits.
  double driven_lap_m(double d, double lap_length_m, bool bund_on_right = true);
  /// How far from a bund, on its right or left, the cut's centre of a pass must keep: the machine's
  /// reach beyond the cut, its swing in a quarter arc at the pass's ends, and the margin.
  [[nodiscard]] double room_m(bool right) const;
  /// Notes what a pass's stops leave unworked: `short_m2` ahead of its end, `behind_m2` behind its start.
  void note_stops(double short_m2, double behind_m2) {
    if (short_m2 > 1e-12) short_m2_ += short_m2, ++short_;
    if (behind_m2 > 1e-12) behind_m2_ += behind_m2, ++behind_;
  }
  /// The reference point's pose when the cut's centre is at `cut` heading `heading`.
  [[nodiscard]] path::Pose axle_at(Eigen::Vector2d cut, double heading) const;
  /// Whether the machine is placed against the bunds (the discrete planners).
  [[nodiscard]] bool placing() const { return placing_; }
  /// Centre of strip j (0-based) of a band `extent` wide cut in strips of b from its outer edge:
  /// (j + ½)b, or the middle of the last strip where it is clipped to the band.
  [[nodiscard]] double strip_centre(int j, double extent) const;
  /// Centre of slot j's pass across a block `across` wide, from its low edge: (j + ½)b, but a last
  /// slot narrower than b is worked with the implement's edge on the block's edge (the implement
  /// overlaps the slot before it), and a block narrower than b centred.
  [[nodiscard]] double pass_centre(int j, double across) const {
    return (j + 1) * b_ <= across + 1e-9 ? (j + 0.5) * b_ : std::max(across - b_ / 2, across / 2);
  }
  /// The paper's x of a turn between slots i and j of a block `across` wide, centres c_i and c_j:
  /// whole slots are |i − j|·b exactly (the turn-type rule compares intervals with 2r).
  [[nodiscard]] double turn_interval(int i, int j, double c_i, double c_j, double across) const {
    return (std::max(i, j) + 1) * b_ <= across + 1e-9 ? std::abs(j - i) * b_ : std::abs(c_j - c_i);
  }
  /// Records (and returns) the area that `strips` passes of b leave of a band `extent` wide.
  double note_gap(double extent, int strips, double along, std::string_view what);
  /// The last note made lies in the inner lands as `by_land` says (land 0, the periphery, left out).
  static void in_lands(std::vector<AreaNote>& notes, const std::map<int, double>& by_land);
  /// The last note made lies in inner land `land` (AreaNote::by_land_m2); 0: in the periphery.
  static void lies_in(std::vector<AreaNote>& notes, int land) {
    if (land > 0 && !notes.empty()) notes.back().by_land_m2 = {{land, notes.back().area_m2}};
  }

  const timing::TimeModel& model_;
  const InnerPattern& pattern_;
  turn::TurnPricer pricer_;
  turn::TurnPolicy policy_;
  double b_, r_;
  int n_;
  bool paths_;
  bool joined_ = true;  ///< transfers join consecutive operations
  bool join_driven_ = false;
  vehicle::Reach reach_;
  vehicle::Footprint footprint_;
  std::vector<Eigen::Vector2d> vertices_;  ///< every part's
  double body_m_ = 0.0;                     ///< the furthest vertex from the reference point
  path::Pose pos_;      ///< where the tractor is, nominally
  path::Pose at_;       ///< where it is as driven
  field::Polyline line_;  ///< the line the last operation, a run, followed to at_ (Pass::line); add() empties it
  bool has_pos_ = false;
  std::shared_ptr<const PolygonBunds> poly_;  ///< a polygon's bunds; null: the rectangle's
  std::vector<InsideRouter> routers_;

  /// The distance from `p` along unit `d` to the field's boundary.
  [[nodiscard]] double to_bund(Eigen::Vector2d p, Eigen::Vector2d d) const;
  /// How far the machine driven along `p` comes past clearance.margin_m from the bunds along the
  /// passes' y (x = 0 or W on the rectangle) and across it (y = 0 or L), m: positive where it does
  /// (exact then; where it does not, a bound at or above the exact value).
  static constexpr double kFitsWithin_m = 1e-6;
  struct Over {
    double x_m, y_m;
    [[nodiscard]] bool fits() const { return x_m <= kFitsWithin_m && y_m <= kFitsWithin_m; }
  };
  /// On a polygon it may return as soon as it finds the machine further over than `stop_above_m`.
  [[nodiscard]] Over over(const path::Path& p, double stop_above_m = std::numeric_limits<double>::infinity()) const;
  /// Whether the machine driven along `p` keeps the margin (over(p).fits(), found sooner where not).
  [[nodiscard]] bool fits(const path::Path& p) const { return over(p, kFitsWithin_m).fits(); }
  /// Backing along the run just driven (line_) from its end to where `to` lies on its line, then
  /// onto `to`: empty where `from` is not that run's end or `to` is not on its line.
  [[nodiscard]] std::optional<path::Path> backed_along_run(const path::Pose& from, const path::Pose& to) const;
  /// The path driven_transfer drives, and whether it keeps the machine in (`fits`), uncounted.
  [[nodiscard]] path::Path inside_path(const path::Pose& from, const path::Pose& to, bool* fits) const;
  [[nodiscard]] double margin_m() const { return margin_m_; }

 private:
  /// Places a pass: the machine keeps the margin from the bunds beside it (the cut moves in and
  /// leaves the strip beside the bund) and ahead (the front stops there and the implement short of
  /// the end), and the implement's rear keeps it behind. Sums what that leaves unworked. Beside a
  /// bund it also keeps the room the machine swings into: passes and reverse runs alike are left
  /// and joined by turns or transfers that turn onto and off their line.
  Driven place(Eigen::Vector2d from, Eigen::Vector2d to, double heading_rad, double width, double weight);
  /// A transfer between two poses as driven inside the field: a quarter turn where the heading
  /// changes by 90°, a lane change that swings no wider than its lane where it stays, else the
  /// shortest forward path.
  /// One that cannot stay inside is counted, and the plan says so.
  [[nodiscard]] path::Path driven_transfer(const path::Pose& from, const path::Pose& to);
  /// The transfer along the shortest way a router gives: forward paths of curvature ≤ 1/r through
  /// its points, each point passed heading along the bisector of the way's bend there.
  [[nodiscard]] std::optional<path::Path> routed_transfer(const InsideRouter& router, const path::Pose& from,
                                                          const path::Pose& to) const;

  /// How much wider than it stands the machine swings, on its right and its left, in a quarter arc
  /// of r turning away from that side (the rear swings out), m; a pass beside a bund keeps this room.
  double swing_right_m_ = 0.0, swing_left_m_ = 0.0;
  double ends_m_ = 0.0;  ///< the farthest a footprint vertex lies ahead of or behind the axle
  double margin_m_;
  bool mirrored_ = false;
  int transfers_leaving_ = 0;
  bool placing_;  ///< the discrete planner places the machine; the fractional one counts as the paper does
  // Areas the placing leaves unworked (beside a bund, short of one) and works twice, and of each
  // the part in each inner land (0: the periphery), where the operation placed lies.
  double beside_m2_ = 0.0, short_m2_ = 0.0, behind_m2_ = 0.0;
  int beside_ = 0, short_ = 0, behind_ = 0;
  std::map<int, double> beside_in_, short_in_, behind_in_;
  int land_ = 0;  ///< the inner land of the operation being placed; 0: the periphery
  /// Turns driven as another type than the paper's, by [to keep inside the bund beside the passes,
  /// else for the driven interval][paper's type][type driven].
  std::array<std::array<std::array<int, turn::kTurnTypes.size()>, turn::kTurnTypes.size()>, 2> driven_as_{};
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


inline void PlannerBase::add_arc(Eigen::Vector2d from, Eigen::Vector2d to, double heading, double radius_m, double width, int lap, double weight,
                                  std::optional<Eigen::Vector2d> driven_from, double turn_rad) {
  route::Operation a = make(route::OpKind::arc, route::Part::ring, from, to, heading, weight, 0, lap);
  a.paper.length_m = turn_rad * radius_m;
  a.worked_width_m = width;
  // The cut is offset to the right, outside a left arc: the reference point runs on the radius less it.
  const path::Pose start = driven_from ? axle_at(*driven_from, heading) : path::Pose{from, heading};
  const double axle_radius_m = driven_from ? radius_m - reach_.cut_offset_m : radius_m;
  path::Path p(start);
  p.arc(axle_radius_m, turn_rad, path::Drive::forward, true);
  const Driven d{start, p.end()};
  if (paths_) a.path = std::move(p);
  add(std::move(a), heading + turn_rad, d);
}

inline double PlannerBase::reverse_runs_centred(const CentredRuns& r) {
  const double runs = std::ceil(r.count - 1e-9);
  const double h = r.centre.heading_rad;
  const Eigen::Vector2d across(-std::sin(h), std::cos(h));
  for (int j = 0; j < static_cast<int>(runs); ++j)
    reverse_run(r.centre.at + (j - (runs - 1) / 2.0) * b_ * across, h, r.run_m, b_, r.part, r.section, 1.0);
  return runs;
}

inline path::Pose PlannerBase::axle_at(Eigen::Vector2d cut, double heading) const {
  return {cut - reach_.cut_offset_m * Eigen::Vector2d(std::sin(heading), -std::cos(heading)), heading};
}

inline double PlannerBase::strip_centre(int j, double extent) const {
  const double lo = j * b_;
  return lo + std::min(b_, std::max(0.0, extent - lo)) / 2;
}

/// The requests of a method on the rectangle W × L, in the closed form of its geometry: each is
/// the rectangle's blocks of passes, reverse strips and rings, which the discrete planner works as
/// a tractor drives and the fractional one counts as the paper does.
class RectanglePlanner : public PlannerBase {
 public:
  using PlannerBase::PlannerBase;
  void inner_block(InnerBlock where) override;
  [[nodiscard]] std::size_t end_bands() const override { return 2; }
  [[nodiscard]] BandMiddle band_middle(std::size_t k, double corner_m) const override;
  void band_strips(std::size_t k, double corner_m, int section) override;
  void band_reverse_runs(std::size_t k, double corner_m, route::Part part, int section) override;
  void ring_with_corners(const std::function<double(double d)>& corner_reverse_m) override;
  void ring_with_arcs(double arc_radius_m, const std::function<double(double d)>& corner_reverse_m) override;

 protected:
  [[nodiscard]] double width_m() const { return in_.field.width_m; }
  [[nodiscard]] double length_m() const { return in_.field.length_m; }
  virtual void pass_block(const PassBlock& b) = 0;
  virtual void reverse_strips(const ReverseStrips& r) = 0;
  /// Returns the number of runs planned (whole when discrete).
  virtual double centred_runs(const CentredRuns& r) = 0;
  /// Returns the area the laps leave unplowed (noted in the plan).
  virtual double ring(const Ring& r) = 0;
  /// The distance from the bunds of the innermost lap of a band `band_m` wide.
  [[nodiscard]] virtual double innermost_lap_m(double band_m) const = 0;
};

/// The planner of the field and the plan's accounting: the rectangle's (discrete or fractional),
/// or the region planner of a field of any other shape (discrete).
[[nodiscard]] std::unique_ptr<PlannerBase> make_planner(const PlanInput& in, Plan& plan, const timing::TimeModel& model,
                                                        const InnerPattern& pattern, const PeripheralMethod& method);

}  // namespace tillsim::plan::detail
