// Back plowing (後退耕法, Fig. 11): each end headland split at its middle, each half reverse-plowed
// in l/b runs.
#include <memory>

#include "tillsim/plan/method.hpp"
#include "tillsim/plan/planner.hpp"

namespace tillsim::plan::detail {
namespace {

class Back final : public PeripheralMethod {
 public:
  std::string_view name() const override { return "back"; }
  InnerBlock inner_block() const override { return InnerBlock::between_end_headlands; }

  void plan_periphery(Planner& p) const override {
    // Both halves of each strip start at its middle, each run facing the end it plows towards.
    for (std::size_t k = 0; k < p.end_bands(); ++k) p.band_reverse_runs(k, 0.0, route::Part::back_half, static_cast<int>(k) + 1);
  }
};

}  // namespace

std::unique_ptr<PeripheralMethod> make_back() { return std::make_unique<Back>(); }

}  // namespace tillsim::plan::detail
