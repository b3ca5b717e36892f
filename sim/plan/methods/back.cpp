// Back plowing (後退耕法, Fig. 11): each headland split at W/2, each half reverse-plowed in l/b runs.
#include <memory>
#include <numbers>

#include "tillsim/plan/method.hpp"
#include "tillsim/plan/planner.hpp"

namespace tillsim::plan::detail {
namespace {

class Back final : public PeripheralMethod {
 public:
  std::string_view name() const override { return "back"; }
  InnerBlock inner_block() const override { return InnerBlock::between_end_headlands; }

  void plan_periphery(Planner& p) const override {
    const double W = p.width_m(), L = p.length_m(), l = p.headland_m();
    for (int h = 0; h < 2; ++h) {
      const double y0 = h == 0 ? 0.0 : L - l;
      // Both halves start at the middle: the west half's runs face west, the east half's east; one
      // run facing east stands for both where one run stands for all.
      p.reverse_strips({{{{W / 2, y0}, std::numbers::pi}, {{W / 2, y0}, 0.0}},
                        {0, 1},
                        l,
                        W / 2,
                        route::Part::back_half,
                        h + 1,
                        "back-plowed headland",
                        1});
    }
  }

  void plan_shape_periphery(ShapePlanner& p) const override {
    // Each band split at the middle of each strip, each half reverse-plowed from there.
    for (std::size_t k = 0; k < p.end_bands(); ++k) p.band_reverse_runs(k, 0.0, route::Part::back_half, static_cast<int>(k) + 1);
  }
};

}  // namespace

std::unique_ptr<PeripheralMethod> make_back() { return std::make_unique<Back>(); }

}  // namespace tillsim::plan::detail
