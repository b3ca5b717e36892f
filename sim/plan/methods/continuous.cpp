// The continuous method (連續耕法, Fig. 14): l/b laps without stopping, each convex corner a plowing
// arc of radius r1; the unplowed corner pieces are reverse-plowed last (on the rectangle ⌈r1√2/b⌉
// diagonal runs of l√2; on a field of another shape ⌈2·r1·sin(θ/2)/b⌉ runs along each convex
// corner's bisector).
#include <memory>
#include <string>

#include <fmt/format.h>

#include "tillsim/plan/method.hpp"
#include "tillsim/plan/planner.hpp"

namespace tillsim::plan::detail {
namespace {

class Continuous final : public PeripheralMethod {
 public:
  std::string_view name() const override { return "continuous"; }
  InnerBlock inner_block() const override { return InnerBlock::inside_ring; }

  void plan_periphery(Planner& p) const override {
    const double r1 = p.input().plan.arc_radius_m;
    p.ring_with_arcs(r1, corner_reverse_rule(p.input()));
    check_arcs(p, r1);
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
