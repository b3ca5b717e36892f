// The mixed method (混合耕法, Fig. 9): each W × l headland's middle strip as one land of l/b passes
// with its turns in the corners, then its two l × l corners reverse-plowed.
#include <array>
#include <memory>
#include <numbers>

#include <fmt/format.h>

#include "tillsim/plan/method.hpp"
#include "tillsim/plan/planner.hpp"

namespace tillsim::plan::detail {
namespace {

using route::Part;

class Mixed final : public PeripheralMethod {
 public:
  std::string_view name() const override { return "mixed"; }
  InnerBlock inner_block() const override { return InnerBlock::between_end_headlands; }

  void plan_periphery(Planner& p) const override {
    const double W = p.width_m(), L = p.length_m(), l = p.headland_m();
    const int strips = p.input().plan.mixed_headland_strips;
    const std::array<field::Rect, 2> headlands{field::Rect{l, 0, W - l, l}, field::Rect{l, L - l, W - l, L}};
    for (int h = 0; h < 2; ++h) {
      const field::Rect& s = headlands[h];
      if (h < strips) {
        p.pass_block({s, false, p.strips(l), l, Part::headland_strip, h + 1, true});
      } else {
        p.unplowed(s.area(), [&] {
          return fmt::format("middle strip of headland {} ({:g} m × {:g} m) left unplowed: "
                             "plan.mixed_headland_strips = 1 is the paper's accounting (E9)",
                             h + 1, s.width(), s.height());
        });
        p.incomplete("plan.mixed_headland_strips = 1 leaves one headland strip unplowed");
      }
      // The two corners of this headland, strips stacked from its bund, each run facing away from
      // the side bund it backs up to.
      p.reverse_strips({{{{l, s.y0}, 0.0}, {{W - l, s.y0}, std::numbers::pi}},
                        {0, 1},
                        l,
                        l,
                        Part::headland_corner,
                        h + 1,
                        "headland corners"});
    }
  }

  void plan_shape_periphery(ShapePlanner& p) const override {
    const double l = p.shape_input().field.headland_m;
    if (p.shape_input().plan.mixed_headland_strips != 2)
      p.refuse(core::Subject::of(&PlanDef::mixed_headland_strips),
               "is 1, the paper's accounting of its rectangle; a field of another shape is worked whole (2)");
    // Each band as the rectangle's headland: its middle by passes along its side, the l at each end
    // (where those passes turn) reverse-plowed.
    for (std::size_t k = 0; k < p.end_bands(); ++k) {
      p.band_strips(k, l, static_cast<int>(k) + 1);
      p.band_reverse_runs(k, l, Part::headland_corner, static_cast<int>(k) + 1);
    }
  }
};

}  // namespace

std::unique_ptr<PeripheralMethod> make_mixed() { return std::make_unique<Mixed>(); }

}  // namespace tillsim::plan::detail
