#pragma once
/// What a peripheral method asks of the planner: blocks of passes, reverse runs and rings, in the
/// field frame. The planner turns each into operations under the plan's accounting, so a method
/// never asks which accounting it is planned under: the discrete planner (whole passes, strips and
/// laps, as a tractor drives; transfers join the operations) and the fractional one (the closed
/// form's real counts, one weighted operation standing for many) read the same requests.

#include <functional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "tillsim/core/subject.hpp"
#include "tillsim/field/field.hpp"
#include "tillsim/plan/plan.hpp"
#include "tillsim/route/operation.hpp"

namespace tillsim::plan {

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

/// The planner a method works through. It also keeps the plan's area notes.
class Planner {
 public:
  virtual ~Planner() = default;
  [[nodiscard]] const PlanInput& input() const { return in_; }
  [[nodiscard]] double width_m() const { return in_.field.width_m; }
  [[nodiscard]] double length_m() const { return in_.field.length_m; }
  [[nodiscard]] double headland_m() const { return in_.field.headland_m; }
  [[nodiscard]] double implement_width_m() const { return in_.implement.width_m; }
  [[nodiscard]] double turn_radius_m() const { return in_.tractor.min_turn_radius_m; }
  /// Strips of the implement's width that cover `extent_m` (plan.pass_rounding).
  [[nodiscard]] int strips(double extent_m) const;

  virtual void pass_block(const PassBlock& b) = 0;
  virtual void reverse_strips(const ReverseStrips& r) = 0;
  /// Returns the number of runs planned (whole when discrete).
  virtual double centred_runs(const CentredRuns& r) = 0;
  /// Returns the area the laps leave unplowed (noted in the plan).
  virtual double ring(const Ring& r) = 0;
  /// The distance from the bunds of the innermost lap of a band `band_m` wide.
  [[nodiscard]] virtual double innermost_lap_m(double band_m) const = 0;

  /// Operations planned so far; worked area of the operations from `mark` on.
  [[nodiscard]] std::size_t mark() const { return plan_.ops.size(); }
  [[nodiscard]] double worked_since(std::size_t mark) const;
  /// Notes an area the plan leaves unplowed, or plows twice. `reason` is a string or a callable
  /// that makes one, called only when the plan words its notes (PlanInput::note_texts).
  template <class Reason>
  void unplowed(double area_m2, Reason&& reason) { plan_.unplowed.push_back({area_m2, word(std::forward<Reason>(reason)), {}}); }
  template <class Reason>
  void plowed_twice(double area_m2, Reason&& reason) {
    plan_.plowed_twice.push_back({area_m2, word(std::forward<Reason>(reason)), {}});
  }
  /// The plan leaves part of the field by design (`best` does not choose it).
  void incomplete(std::string why) { plan_.incomplete = std::move(why); }
  /// The plan asks what the machine cannot do as planned (Plan::flags).
  void flag(std::string why) { plan_.flags.push_back(std::move(why)); }
  /// Whether the time model prices operations by their paths (so a path the machine cannot drive
  /// cannot be priced), and its name.
  [[nodiscard]] virtual bool model_prices_paths() const = 0;
  [[nodiscard]] virtual std::string_view model_name() const = 0;
  /// The method cannot work this field: planning stops, and build_plan says why.
  [[noreturn]] void infeasible(core::Subject subject, std::string reason) const;

 protected:
  Planner(const PlanInput& in, Plan& plan) : in_(in), plan_(plan) {}
  /// A note's words: the string, or what the callable makes; empty without note texts.
  template <class Reason>
  [[nodiscard]] std::string word(Reason&& reason) const {
    if (!in_.note_texts) return {};
    if constexpr (std::is_invocable_v<Reason&>) return std::string(reason());
    else return std::string(std::forward<Reason>(reason));
  }
  const PlanInput& in_;
  Plan& plan_;
};

/// What a peripheral method asks of the planner on a field that is not a rectangle (a polygon in
/// its frame, the passes along y). Its sides are its runs of edges that turn by less than 1e-6
/// rad; its end bands are `field.headland_m` wide inside each side within 45° of across the passes
/// (the sides the passes end on), in the boundary's order. Strips of a band are stacked from its
/// side, the implement's width apart; a band's strip may be cut in pieces by the shape.
class ShapePlanner {
 public:
  virtual ~ShapePlanner() = default;
  [[nodiscard]] virtual const PlanInput& shape_input() const = 0;
  [[nodiscard]] virtual std::size_t end_bands() const = 0;
  /// Works end band k's strips by passes along its side, one land with turns between them, each
  /// piece short of its two ends by `corner_m`; a piece no longer than 2·corner_m is left to
  /// band_reverse_runs.
  virtual void band_strips(std::size_t k, double corner_m, int section) = 0;
  /// Reverse runs on every piece of band k's strips, facing away from the piece's ends: the
  /// `corner_m` at each end (what band_strips left), or with corner_m = 0 each half from the
  /// middle (back plowing).
  virtual void band_reverse_runs(std::size_t k, double corner_m, route::Part part, int section) = 0;
  /// Laps of the headland all round from the outside in, counter-clockwise: each side's run from
  /// the bund behind it to the headland's inner line ahead at a convex corner (the pinwheel), or to
  /// the lap's own corner at a reflex one; a corner manoeuvre between runs, its reverse distance
  /// `corner_reverse_m(d)` for the lap d from the bund.
  virtual void ring_with_corners(const std::function<double(double d)>& corner_reverse_m) = 0;
  /// The continuous method's laps: as ring_with_corners, but each convex corner a working arc of
  /// `arc_radius_m` tangent to the lap's two lines (a reflex corner keeps the corner manoeuvre);
  /// then the pieces outside the arcs reverse-plowed along each convex corner's bisector.
  virtual void ring_with_arcs(double arc_radius_m, const std::function<double(double d)>& corner_reverse_m) = 0;
  /// The method cannot work this field: planning stops, and build_plan says why.
  [[noreturn]] virtual void refuse(core::Subject subject, std::string reason) const = 0;
  /// The same planner as a rectangle's sees it: its checks and flags.
  [[nodiscard]] virtual Planner& as_planner() = 0;
};

/// A ring corner's reverse distance for the lap d from the bund (plan.corner_distance): the
/// paper's x = l for every lap, or the physical d + r.
[[nodiscard]] inline std::function<double(double d)> corner_reverse_rule(const PlanInput& in) {
  const double l = in.field.headland_m, r = in.tractor.min_turn_radius_m;
  const bool physical = in.plan.corner_distance == CornerDistance::physical;
  return [=](double d) { return physical ? d + r : l; };
}

}  // namespace tillsim::plan
