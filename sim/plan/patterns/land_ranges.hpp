#pragma once
// The lands of a block, in the order an inner pattern works them. Private to the plan module.

#include <algorithm>
#include <utility>
#include <vector>

namespace tillsim::plan::detail {

/// [lo, hi) of every land of `per_land` slots of a block of `passes`, in working order: from the
/// block's low edge up, or (downwards) from its high edge down, the partial land last either way.
inline std::vector<std::pair<int, int>> land_ranges(int passes, int per_land, bool upwards) {
  std::vector<std::pair<int, int>> out;
  for (int land = 0; land * per_land < passes; ++land) {
    const int lo = upwards ? land * per_land : std::max(0, passes - (land + 1) * per_land);
    const int hi = upwards ? std::min(passes, lo + per_land) : passes - land * per_land;
    out.emplace_back(lo, hi);
  }
  return out;
}

}  // namespace tillsim::plan::detail
