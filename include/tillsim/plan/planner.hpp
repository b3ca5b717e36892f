#pragma once
/// What a peripheral method asks of the planner: its end headlands' strips and reverse runs, and
/// rings of laps, in the field's own terms on a field of any shape. The planner turns each into
/// operations under the plan's accounting, so a method never asks which accounting it is planned
/// under, nor the field's shape: the discrete planner (whole passes, strips and laps, as a tractor
/// drives; transfers join the operations) and the fractional one (the closed form's real counts on
/// the paper's rectangle, one weighted operation standing for many) read the same requests.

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

/// The band of a field's end headland that lies between its ends (`corner_m` from each), as a
/// method that leaves it unplowed words it.
struct BandMiddle {
  double area_m2 = 0.0;
  double length_m = 0.0;  ///< along its side
  double width_m = 0.0;   ///< across it (the headland's width)
};

/// The planner a method works through, on a field of any shape: the rectangle L × W is the
/// four-sided case. A method asks for the work of its periphery in the field's own terms (the end
/// headlands along the sides the passes end on, the ring of laps all round); the planner makes the
/// operations under the plan's accounting, places the machine, chooses the turns that keep it in the
/// field and joins the operations by transfers. It also keeps the plan's area notes.
class Planner {
 public:
  virtual ~Planner() = default;
  [[nodiscard]] const PlanInput& input() const { return in_; }
  [[nodiscard]] double headland_m() const { return in_.field.headland_m; }
  [[nodiscard]] double implement_width_m() const { return in_.implement.width_m; }
  [[nodiscard]] double turn_radius_m() const { return in_.tractor.min_turn_radius_m; }
  /// Strips of the implement's width that cover `extent_m` (plan.pass_rounding).
  [[nodiscard]] int strips(double extent_m) const;

  /// The end headlands: bands `field.headland_m` wide along the sides the passes end on, in the
  /// boundary's order (a rectangle's: south, then north).
  [[nodiscard]] virtual std::size_t end_bands() const = 0;
  /// End band k without the `corner_m` at each of its ends, as a note words it.
  [[nodiscard]] virtual BandMiddle band_middle(std::size_t k, double corner_m) const = 0;
  /// Works end band k's strips by passes along its side, as one land of the inner pattern with its
  /// turns, each strip short of its two ends by `corner_m` (0: to the sides beside it).
  virtual void band_strips(std::size_t k, double corner_m, int section) = 0;
  /// Reverse runs on each of band k's strips, facing away from the strip's ends: over the
  /// `corner_m` at each end (what band_strips left), or, with corner_m = 0, over each half from the
  /// middle (back plowing).
  virtual void band_reverse_runs(std::size_t k, double corner_m, route::Part part, int section) = 0;
  /// Laps of the headland all round from the outside in, counter-clockwise, the bund on the right:
  /// each side's run from the bund behind it to the headland's inner line ahead at a convex corner
  /// (the pinwheel), or to the lap's own corner at a reflex one; a corner manoeuvre between runs,
  /// reversing `corner_reverse_m(d)` for the lap d from the bund.
  virtual void ring_with_corners(const std::function<double(double d)>& corner_reverse_m) = 0;
  /// The continuous method's laps: each convex corner a working arc of `arc_radius_m` tangent to the
  /// lap's two lines (a reflex corner keeps the corner manoeuvre), then the corner pieces outside
  /// the arcs reverse-plowed along each convex corner's bisector.
  virtual void ring_with_arcs(double arc_radius_m, const std::function<double(double d)>& corner_reverse_m) = 0;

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

/// A ring corner's reverse distance for the lap d from the bund (plan.corner_distance): the
/// paper's x = l for every lap, or the physical d + r.
[[nodiscard]] inline std::function<double(double d)> corner_reverse_rule(const PlanInput& in) {
  const double l = in.field.headland_m, r = in.tractor.min_turn_radius_m;
  const bool physical = in.plan.corner_distance == CornerDistance::physical;
  return [=](double d) { return physical ? d + r : l; };
}

}  // namespace tillsim::plan
