// Gathering (內返耕法): each land from its centre outwards, every turn clockwise.
#include <memory>

#include "../planner_base.hpp"
#include "land_ranges.hpp"

namespace tillsim::plan::detail {
namespace {

class Gathering final : public InnerPattern {
 public:
  std::string_view name() const override { return "gathering"; }
  std::vector<std::pair<int, int>> order(int passes, int n) const override {
    std::vector<std::pair<int, int>> out;
    out.reserve(static_cast<std::size_t>(passes));
    // Lands of even n end at their high edge, so the next land lies above; odd n end at the low
    // edge, so the block is swept downwards from its high end.
    const bool upwards = n % 2 == 0 || passes <= n;
    for (int l = 0; l * n < passes; ++l) {
      const auto [lo, hi] = land_range(l, passes, n, upwards);
      const int m = hi - lo, c = (m - 1) / 2;  // centre slot, then c+1, c−1, c+2, …
      out.emplace_back(lo + c, l);
      for (int k = 1; k < m; ++k) {
        if (c + k < m) out.emplace_back(lo + c + k, l);
        if (c - k >= 0) out.emplace_back(lo + c - k, l);
      }
    }
    return out;
  }
};

}  // namespace

std::unique_ptr<InnerPattern> make_gathering() { return std::make_unique<Gathering>(); }

}  // namespace tillsim::plan::detail
