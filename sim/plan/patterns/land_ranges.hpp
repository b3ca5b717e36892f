#pragma once
// The lands of a block, in the order an inner pattern works them. Private to the plan module.

#include <algorithm>
#include <utility>

namespace tillsim::plan::detail {

/// Land `land` (0-based, in working order) of a block of `passes` slots in lands of `per_land`:
/// [lo, hi), from the block's low edge up, or (downwards) from its high edge down, the partial land
/// last either way. There are ⌈passes/per_land⌉ lands.
inline std::pair<int, int> land_range(int land, int passes, int per_land, bool upwards) {
  const int lo = upwards ? land * per_land : std::max(0, passes - (land + 1) * per_land);
  const int hi = upwards ? std::min(passes, lo + per_land) : passes - land * per_land;
  return {lo, hi};
}

}  // namespace tillsim::plan::detail
