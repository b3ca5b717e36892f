#pragma once
/// The tractor, implement and measured-time constants of Ong & Lee (seed 000), as parameters.
/// Every default is the paper's value; change them to study another tractor.

#include "tillsim/core/linear_fit.hpp"

namespace tillsim::analytic {

using core::LinearFit;

/// x where two fitted lines meet (the Fig. 6 crossings). Lines must not be parallel.
[[nodiscard]] double crossing_m(const LinearFit& a, const LinearFit& b);

/// The paper's measured times (Appendices 1-4): one definition, which the closed forms and the
/// engine's paper time model (timing::TimeModelDef) both take their defaults from.
struct MeasuredTimes {
  LinearFit turn_u{1.1, 4.0};          ///< yU(x), Appendix 1
  LinearFit turn_omega{-0.6, 13.0};    ///< yΩ(x), Appendix 1
  LinearFit turn_figure8{0.78, 12.0};  ///< y8(x), Appendix 1
  LinearFit turn_v{0.32, 16.0};        ///< yV(x) (the ▽ turn with reversing), Appendix 1
  LinearFit reverse_run{1.8, 5.0};     ///< yback(x): one reverse-plowing run of length x, Appendix 2
  LinearFit corner{0.8, 8.0};          ///< yc(l): semi-continuous corner manoeuvre, Appendix 3
  double arc_speed_m_s = 0.8;          ///< V3, plowing speed on r1 (the text misprints 8.8, E15), Appendix 4
};

/// Measured and design constants of the paper (docs/formulas.md §1; its Appendices 1-4).
struct Coefficients : MeasuredTimes {
  double plow_width_m = 0.7;          ///< b, working width of the two-bottom 14" plow
  double work_speed_m_s = 1.0;        ///< V1, straight plowing speed
  double min_turn_radius_m = 2.65;    ///< r; never printed, implied by 2r = 5.3 m (the Ω/U switch)
  double arc_radius_m = 3.5;          ///< r1, plowing radius of the continuous method

  /// True when every constant that enters (13) and (14) has the paper's value (b, V1, r, the Ω and
  /// U lines, the reverse-run and corner lines), so their printed (rounded) coefficients apply.
  [[nodiscard]] bool matches_published_totals() const;
};

/// The paper's field layout around the inner block.
struct Layout {
  double width_m = 50.0;     ///< W, field width (across the passes)
  double length_m = 200.0;   ///< L, field length (the inner passes run along it)
  double headland_m = 7.0;   ///< l, headland width and ring width
  double section_m = 7.0;    ///< w, width of one unit turning section (a land)
};

}  // namespace tillsim::analytic
