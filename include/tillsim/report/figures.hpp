#pragma once
/// The paper's figures, regenerated: Fig. 6 (turn time against interval), Fig. 16 (the method
/// map), Figs. 17 and 18 (time per 10 a against L/W and against area) and Fig. 19 (lines of equal
/// time). Closed-form lines from analytic/ with the engine's simulated points on them.

#include <string>
#include <vector>

#include "tillsim/report/svg_plot.hpp"

namespace tillsim::report {

struct Figure {
  std::string file;  ///< "fig06.svg", …
  Plot plot;
};

/// The five figures in the paper's setting (the paper's coefficients, l = w = 7 m, the engine in
/// discrete accounting with `best`). Series names are stable (tests look them up).
[[nodiscard]] std::vector<Figure> paper_figures();

}  // namespace tillsim::report
