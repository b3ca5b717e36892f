// The continuous method (連續耕法, Fig. 14): l/b laps without stopping, each corner a plowing arc
// of radius r1; the unplowed corner pieces are reverse-plowed last in ⌈r1√2/b⌉ diagonal runs of l√2
// (on a field of another shape: ⌈2·r1·sin(θ/2)/b⌉ runs along each convex corner's bisector).
#include <algorithm>
#include <array>
#include <memory>
#include <numbers>
#include <vector>

#include <fmt/format.h>

#include "tillsim/plan/method.hpp"
#include "tillsim/plan/planner.hpp"

namespace tillsim::plan::detail {
namespace {

using Eigen::Vector2d;
constexpr double kPi = std::numbers::pi;

class Continuous final : public PeripheralMethod {
 public:
  std::string_view name() const override { return "continuous"; }
  InnerBlock inner_block() const override { return InnerBlock::inside_ring; }

  void plan_periphery(Planner& p) const override {
    const double W = p.width_m(), L = p.length_m(), l = p.headland_m(), b = p.implement_width_m();
    const double r1 = p.input().plan.arc_radius_m;
    const double d_max = p.innermost_lap_m(l);
    if (std::min(W, L) - 2 * d_max - 2 * r1 < -1e-9)
      p.infeasible(core::Subject::of(&PlanDef::arc_radius_m),
                   fmt::format("continuous laps need 2·r1 + 2·(l − b/2) ≤ min(W, L) = {:g} m; r1 = {:g} m is too large",
                               std::min(W, L), r1));
    check_arcs(p, r1);
    const std::size_t first_op = p.mark();
    Ring ring;
    ring.band_m = l;
    ring.gap_along_m = 2 * (W + L - 2 * l);
    ring.gap_what = "continuous ring";
    ring.lap = [=](double d, std::vector<RingPiece>& pieces) {
      const std::array<Vector2d, 8> q{Vector2d{d + r1, d},         Vector2d{W - d - r1, d}, Vector2d{W - d, d + r1},
                                      Vector2d{W - d, L - d - r1}, Vector2d{W - d - r1, L - d},
                                      Vector2d{d + r1, L - d},     Vector2d{d, L - d - r1}, Vector2d{d, d + r1}};
      pieces.clear();
      for (int side = 0; side < 4; ++side) {
        pieces.push_back({false, q[2 * side], q[2 * side + 1]});
        pieces.push_back({true, q[2 * side + 1], q[(2 * side + 2) % 8], side * kPi / 2, r1});
      }
    };
    const double ring_gap = p.ring(ring);
    // The corner squares, each by runs across its diagonal, facing into the field.
    const std::array<std::pair<Vector2d, double>, 4> corners{
        {{{l, l}, -3 * kPi / 4}, {{W - l, l}, -kPi / 4}, {{W - l, L - l}, kPi / 4}, {{l, L - l}, 3 * kPi / 4}}};
    double runs = 0;
    for (int c = 0; c < 4; ++c)
      runs = p.centred_runs({{corners[c].first, corners[c].second + kPi},
                             r1 * std::numbers::sqrt2 / b,
                             l * std::numbers::sqrt2,
                             route::Part::ring_corner,
                             c + 1});
    const double ring_area = 2 * l * (W + L - 2 * l) - ring_gap;  // what the laps should cover
    const double excess = p.worked_since(first_op) - ring_area;
    if (excess > 1e-6)
      p.plowed_twice(excess, [&] {
        return fmt::format("continuous ring: the arcs plow into the corner squares that the {:g} reverse runs "
                           "of {:.2f} m per corner plow again",
                           runs, l * std::numbers::sqrt2);
      });
    else if (excess < -1e-6)
      p.unplowed(-excess, "continuous ring: corner pieces the arcs and reverse runs do not reach");
  }

  // Corners of any angle: an arc at each convex one, the corner manoeuvre at a reflex one; the
  // coverage is measured on the strips (the shape planner's), so no area is counted here.
  void plan_shape_periphery(ShapePlanner& p) const override {
    const double r1 = p.shape_input().plan.arc_radius_m;
    check_arcs(p.as_planner(), r1);
    p.ring_with_arcs(r1, corner_reverse_rule(p.shape_input()));
  }

 private:
  /// The arcs are driven at r1: one tighter than the tractor can turn is priced by the paper's
  /// regressions all the same (its accounting), but no model of the driven path can price it.
  static void check_arcs(Planner& p, double r1) {
    if (const double r = p.turn_radius_m(); r1 < r - 1e-9) {
      const std::string why = fmt::format("arc tighter than the tractor can turn: plan.arc_radius_m = {:g} m < "
                                          "tractor.min_turn_radius_m = {:g} m", r1, r);
      if (p.model_prices_paths())
        p.infeasible(core::Subject::of(&PlanDef::arc_radius_m),
                     fmt::format("{}; the {} time model prices the arcs as driven", why, p.model_name()));
      p.flag(why);
    }
  }
};

}  // namespace

std::unique_ptr<PeripheralMethod> make_continuous() { return std::make_unique<Continuous>(); }

}  // namespace tillsim::plan::detail
