#pragma once
/// Turns as the paper prices them (seed 000 §III.1; docs/formulas.md §2-§3): measured turn-time
/// regressions, the non-working distance S(x) of each turn, the Ω/U choice rule, the turn-time
/// integral C(w) and the optimum width of a unit turning section.

#include <optional>
#include <string_view>

#include "tillsim/analytic/coefficients.hpp"

namespace tillsim::analytic {

/// The four turn types the paper measured (Fig. 2-5).
enum class PaperTurn { figure8, omega, v, u };

/// Lower-case name used in output ("figure8", "omega", "v", "u").
[[nodiscard]] std::string_view name(PaperTurn turn);

/// Measured time y(x) of one turn at turning interval x (Appendix 1 regressions), s.
[[nodiscard]] double turn_time_s(const Coefficients& c, PaperTurn turn, double interval_m);

/// The paper's choice rule: Ω below 2r, U at or above it. A feasibility rule, not min(yΩ, yU)
/// (docs/formulas.md §2.2, E26).
[[nodiscard]] PaperTurn paper_turn_choice(const Coefficients& c, double interval_m);

/// y(x) under the paper's choice rule, s (docs/formulas.md §2.2).
[[nodiscard]] double paper_turn_time_s(const Coefficients& c, double interval_m);

/// Non-working distance S(x) of a minimum-radius turn, m; empty outside the turn's domain
/// (Ω: x ≤ 2r, figure-8: x ≤ 6r, U: x ≥ 2r, V: x ≥ 0): the geometric reconstruction of
/// docs/formulas.md §2.3.
[[nodiscard]] std::optional<double> turn_distance_m(PaperTurn turn, double radius_m, double interval_m);

/// The paper's "average" S of the figure-8 and Ω turns: (8/3)πr and (5/3)πr (endpoint means, E2);
/// empty for U and V, for which the paper gives none.
[[nodiscard]] std::optional<double> paper_average_distance_m(PaperTurn turn, double radius_m);

/// C(w) = ∫₀^w y(x) dx under the choice rule, s·m (A1 + A2 of the paper's III.1.나).
/// The paper's printed constant 23.9 is C's U-branch constant 23.8235 misadded (E4).
[[nodiscard]] double turn_time_integral_s_m(const Coefficients& c, double section_m);

/// Turn time of one section in the integral model, C(w)/b, s (the second term of (1)).
[[nodiscard]] double section_turn_time_s(const Coefficients& c, double section_m);

/// Width w that minimises the mean turn time C(w)/w, m (the paper's x = √43.5 ≒ 6.6 = 2.5r, E5).
[[nodiscard]] double optimum_section_integral_m(const Coefficients& c);

/// Discrete turn time per metre of field width of sections of n passes in gathering order
/// (internal turns at b…(n−1)b, transition into the next section at ⌈n/2⌉·b), s/m (docs/formulas.md §3.3).
[[nodiscard]] double discrete_turn_time_s_per_m(const Coefficients& c, int passes_per_section);

/// Passes per section (2…max_passes) that minimise discrete_turn_time_s_per_m.
[[nodiscard]] int optimum_section_discrete_passes(const Coefficients& c, int max_passes = 40);

}  // namespace tillsim::analytic
