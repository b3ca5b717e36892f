// The semi-continuous method (半接續耕法, Fig. 12): l/b laps from the outside in, each of four runs
// in a pinwheel (W − l, L − l, W − l, L − l, each from the bund to l short of the next bund), a
// corner manoeuvre before every run but the first.
#include <memory>
#include <vector>

#include "tillsim/plan/method.hpp"
#include "tillsim/plan/planner.hpp"

namespace tillsim::plan::detail {
namespace {

class SemiContinuous final : public PeripheralMethod {
 public:
  std::string_view name() const override { return "semi_continuous"; }
  InnerBlock inner_block() const override { return InnerBlock::inside_ring; }

  void plan_periphery(Planner& p) const override {
    const double W = p.width_m(), L = p.length_m(), l = p.headland_m();
    Ring ring;
    ring.band_m = l;
    ring.gap_along_m = 2 * (W + L - 2 * l);
    ring.gap_what = "semi-continuous ring";
    ring.lap = [=](double d, std::vector<RingPiece>& pieces) {
      pieces = {{false, {0, d}, {W - l, d}}, {false, {W - d, 0}, {W - d, L - l}}, {false, {W, L - d}, {l, L - d}}, {false, {d, L}, {d, l}}};
    };
    ring.corner_reverse_m = corner_reverse_rule(p.input());
    p.ring(ring);
  }

  void plan_shape_periphery(ShapePlanner& p) const override { p.ring_with_corners(corner_reverse_rule(p.shape_input())); }
};

}  // namespace

std::unique_ptr<PeripheralMethod> make_semi_continuous() { return std::make_unique<SemiContinuous>(); }

}  // namespace tillsim::plan::detail
