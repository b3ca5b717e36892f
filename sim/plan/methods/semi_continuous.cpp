// The semi-continuous method (半接續耕法, Fig. 12): l/b laps from the outside in, each of one run
// a side in a pinwheel (on the rectangle W − l, L − l, W − l, L − l, each from the bund to l short
// of the next bund), a corner manoeuvre before every run but the first.
#include <memory>

#include "tillsim/plan/method.hpp"
#include "tillsim/plan/planner.hpp"

namespace tillsim::plan::detail {
namespace {

class SemiContinuous final : public PeripheralMethod {
 public:
  std::string_view name() const override { return "semi_continuous"; }
  InnerBlock inner_block() const override { return InnerBlock::inside_ring; }
  void plan_periphery(Planner& p) const override { p.ring_with_corners(corner_reverse_rule(p.input())); }
};

}  // namespace

std::unique_ptr<PeripheralMethod> make_semi_continuous() { return std::make_unique<SemiContinuous>(); }

}  // namespace tillsim::plan::detail
