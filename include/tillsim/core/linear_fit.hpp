#pragma once

namespace tillsim::core {

/// A fitted straight line y = slope·x + intercept (measured times: x in m, y in s).
struct LinearFit {
  double slope = 0.0;
  double intercept = 0.0;
  /// y at x.
  [[nodiscard]] constexpr double operator()(double x) const { return slope * x + intercept; }
  friend constexpr bool operator==(const LinearFit&, const LinearFit&) = default;
};

}  // namespace tillsim::core
