#pragma once
/// Which headland does my machine need? For each peripheral method, the narrowest headland (on a
/// 1 cm grid) at which no operation of the whole plan leaves the field or its margin, found by
/// simulating the plans at every width from a bound no plan can beat up to the widest the field
/// admits, since leaving need not be monotone in the width.

#include <optional>
#include <string>
#include <vector>

#include "tillsim/scenario/scenario.hpp"

namespace tillsim::run {

struct HeadlandAnswer {
  std::string method;
  std::optional<double> min_headland_m;  ///< empty: no width fits (reason says why)
  double total_s_at_min = 0.0;           ///< the plan's total at the answer
  /// At 1 cm below the answer (or, with no answer, at the widest width), the operation that comes
  /// closest to a bund, and by how much it leaves.
  std::string limiting_operation;
  std::vector<double> fails_again_at_m;  ///< wider widths than the answer at which something leaves again
  std::string reason;                    ///< when there is no answer
};

struct HeadlandSearch {
  double from_m = 0.0;   ///< the bound: no plan fits a narrower headland
  std::string bound_why;
  double to_m = 0.0;     ///< the widest headland the field admits
  int widths = 0;        ///< widths simulated per method
  std::vector<HeadlandAnswer> methods;
};

/// Searches every registered method (or `method`). The scenario's own headland is ignored;
/// clearance is measured whatever its mode (clearance.margin_m and step_m as given).
[[nodiscard]] HeadlandSearch find_min_headland(const scenario::Scenario& s, const std::optional<std::string>& method);

}  // namespace tillsim::run
