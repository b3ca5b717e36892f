// The mixed method (混合耕法, Fig. 9): each end headland's middle strip as one land of l/b passes
// with its turns in the corners, then its two l × l corners reverse-plowed. On a field of any shape
// each end headland follows its side, its ends reverse-plowed the same way.
#include <memory>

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
    const double l = p.headland_m();
    // plan.mixed_headland_strips: 2 works every end headland (the physical field), 1 leaves the
    // second's middle strip (the paper's accounting of its rectangle, E9; refused on other shapes).
    const bool all = p.input().plan.mixed_headland_strips == 2;
    for (std::size_t k = 0; k < p.end_bands(); ++k) {
      const int section = static_cast<int>(k) + 1;
      if (all || k == 0) {
        p.band_strips(k, l, section);
      } else {
        const BandMiddle m = p.band_middle(k, l);
        p.unplowed(m.area_m2, [&] {
          return fmt::format("middle strip of headland {} ({:g} m × {:g} m) left unplowed: "
                             "plan.mixed_headland_strips = 1 is the paper's accounting (E9)",
                             section, m.length_m, m.width_m);
        });
        p.incomplete("plan.mixed_headland_strips = 1 leaves one headland strip unplowed");
      }
      // The headland's two ends, strips stacked from its bund, each run facing away from the side
      // bund it backs up to.
      p.band_reverse_runs(k, l, Part::headland_corner, section);
    }
  }
};

}  // namespace

std::unique_ptr<PeripheralMethod> make_mixed() { return std::make_unique<Mixed>(); }

}  // namespace tillsim::plan::detail
