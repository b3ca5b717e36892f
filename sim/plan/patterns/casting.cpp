// Casting (外返耕法): each land from its edges inwards; lands follow one another upwards.
#include <memory>

#include "../planner_base.hpp"
#include "land_ranges.hpp"

namespace tillsim::plan::detail {
namespace {

class Casting final : public InnerPattern {
 public:
  std::string_view name() const override { return "casting"; }
  std::vector<std::pair<int, int>> order(int passes, int n) const override {
    std::vector<std::pair<int, int>> out;
    out.reserve(static_cast<std::size_t>(passes));
    for (int land = 0; land * n < passes; ++land) {
      const auto [lo, hi] = land_range(land, passes, n, true);
      for (int i = 0, j = hi - lo - 1; i <= j; ++i, --j) {  // 0, m−1, 1, m−2, …
        out.emplace_back(lo + i, land);
        if (i != j) out.emplace_back(lo + j, land);
      }
    }
    return out;
  }
};

}  // namespace

std::unique_ptr<InnerPattern> make_casting() { return std::make_unique<Casting>(); }

}  // namespace tillsim::plan::detail
