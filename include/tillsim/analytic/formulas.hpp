#pragma once
/// The closed-form plowing-time model of Ong & Lee (seed 000, formulas (1)-(15)) as pure functions.
///
/// Three accounting variants (docs/formulas.md §7):
///  - published: the printed formulas with their rounded coefficients (1.4 for 1/b, 23.9, ...);
///    they build in b = 0.7 m, V1 = 1 m/s and w = 7 m. Functions suffixed `_published`.
///  - exact: the same model in exact arithmetic from Coefficients, for any l and w.
///  - repaired: exact, with both middle strips of the mixed-method headlands counted (E9).
/// All times in s, unit times in s/m², lengths in m.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tillsim/analytic/coefficients.hpp"

namespace tillsim::analytic {

/// How the periphery (headlands) is plowed (the paper's III.2; docs/formulas.md §5).
enum class Method { mixed, back, semi_continuous, continuous };
inline constexpr std::array<Method, 4> kAllMethods{Method::mixed, Method::back,
                                                   Method::semi_continuous, Method::continuous};
/// Scenario/output name: "mixed", "back", "semi_continuous", "continuous".
[[nodiscard]] std::string_view name(Method method);
/// The method of that name ("mixed", ...), or nothing: the paper has formulas for its four only.
[[nodiscard]] std::optional<Method> method_from_name(std::string_view name);

enum class Variant { published, exact, repaired };
/// "published", "exact", "repaired".
[[nodiscard]] std::string_view name(Variant variant);

// ---- Inner field, exact (1)-(4) -------------------------------------------------------------

/// (1) t1: one section of width w with passes of length L − 2l and its turns, s.
[[nodiscard]] double section_time_s(const Coefficients& c, const Layout& f);
/// (2) t1 / (w(L − 2l)), s/m² (the first term is 1/(b·V1), E12).
[[nodiscard]] double section_unit_time_s_m2(const Coefficients& c, const Layout& f);
/// (3) Tc: inner block of width block_width_m (W − 2l for ring methods, W for headland-only
/// ones, (3)'') with (block width)/w sections taken as a real number, s.
[[nodiscard]] double inner_block_time_s(const Coefficients& c, const Layout& f, double block_width_m);
/// (4) Jc = Tc / ((L − 2l)(W − 2l)), s/m²; independent of W.
[[nodiscard]] double inner_unit_time_s_m2(const Coefficients& c, const Layout& f);

// ---- Peripheral methods, exact (5)-(12) -----------------------------------------------------

/// (5) Ta1, mixed method: 4 corners of l/b reverse runs of length l (factor l restored, E10) plus
/// `strips` middle strips (W − 2l) × l plowed as a land with C(l)/b of turns. The paper counts
/// strips = 1; a field has 2 (E9, the repaired variant).
[[nodiscard]] double mixed_headlands_time_s(const Coefficients& c, const Layout& f, int strips);
/// (6) Ja1 = Ta1(1 strip) / (W·l), s/m² (4/(Wb), not 4/(wb), E11).
[[nodiscard]] double mixed_headlands_unit_time_s_m2(const Coefficients& c, const Layout& f);
/// (7) Ta2, back plowing: 4 half-headlands of l/b reverse runs of length W/2, s.
[[nodiscard]] double back_headlands_time_s(const Coefficients& c, const Layout& f);
/// (8) Ja2 = Ta2 / (W·l), s/m² (as printed, normalised by one headland).
[[nodiscard]] double back_headlands_unit_time_s_m2(const Coefficients& c, const Layout& f);
/// (9) Ta3, semi-continuous ring: l/b laps of runs W − l, L − l, W − l, L − l and 4·l/b corners yc(l), s.
[[nodiscard]] double semi_continuous_ring_time_s(const Coefficients& c, const Layout& f);
/// (10) Ja3 = Ta3 / ring area (2Wl + 2Ll − 4l²), s/m².
[[nodiscard]] double semi_continuous_ring_unit_time_s_m2(const Coefficients& c, const Layout& f);
/// (11) Ta4, continuous ring: straights at V1, 4 plowing quarter arcs of r1 per lap at V3, and
/// 4 corners of r1√2/b reverse runs of length l√2 (cosec 45° = √2 exactly, E16), s.
[[nodiscard]] double continuous_ring_time_s(const Coefficients& c, const Layout& f);
/// (12) Ja4 = Ta4 / ring area, s/m².
[[nodiscard]] double continuous_ring_unit_time_s_m2(const Coefficients& c, const Layout& f);

// ---- Totals, exact and repaired (13)-(15) ---------------------------------------------------

/// Whole-field time of one method: inner block + periphery (docs/formulas.md §6.2). Throws
/// std::invalid_argument for Variant::published (use published_totals); repaired differs from
/// exact only for mixed.
[[nodiscard]] double total_time_s(const Coefficients& c, const Layout& f, Method method, Variant variant);

/// Totals of all four methods in one variant (exact or repaired) and the fastest.
struct MethodTotals {
  std::array<double, 4> total_s{};  ///< indexed by static_cast<int>(Method)
  Method best = Method::semi_continuous;
  [[nodiscard]] double operator[](Method m) const { return total_s[static_cast<int>(m)]; }
};
[[nodiscard]] MethodTotals method_totals(const Coefficients& c, const Layout& f, Variant variant);

/// (15) in exact arithmetic: the field width at which mixed and semi-continuous take equal time,
/// for this length, m; empty where the two never cross (repaired: mixed is always 330.1 s slower).
/// With the paper's constants W* = 35.76 m for every L (E8).
[[nodiscard]] std::optional<double> crossover_width_m(const Coefficients& c, const Layout& f, Variant variant);

// ---- Published forms (printed coefficients; b = 0.7, V1 = 1, w = 7 built in) ----------------

/// (1)' t1' = 10(L − 2l) + 112.64.
[[nodiscard]] double section_time_published_s(double length_m, double headland_m);
/// (3)' Tc' = 1.4(W − 2l)(L − 2l) + 16.09(W − 2l).
[[nodiscard]] double inner_block_time_published_s(double width_m, double length_m, double headland_m);
/// (3)'' Tc'w = 1.4W(L − 2l) + 16.09W (inner block of full width W).
[[nodiscard]] double inner_block_full_width_published_s(double width_m, double length_m, double headland_m);
/// (4)' Jc' = 1.4 + 16.09/(L − 2l).
[[nodiscard]] double inner_unit_time_published_s_m2(double length_m, double headland_m);
/// (5)' as factored: 5.71l(1.8l + 5) + 1.4l(W − 2l) + 1.4(0.55l² + 4l + 23.9).
[[nodiscard]] double mixed_headlands_factored_published_s(double width_m, double headland_m);
/// (5)' as expanded and printed: 8.24l² + 34.15l + 1.4Wl + 33.46 (8.248 truncated, E3).
[[nodiscard]] double mixed_headlands_published_s(double width_m, double headland_m);
/// (6)' Ja1' = 8.24l/W + 34.15/W + 1.4 + 33.46/(Wl).
[[nodiscard]] double mixed_headlands_unit_time_published_s_m2(double width_m, double headland_m);
/// (7)' Ta2' = 5.139Wl + 28.55l.
[[nodiscard]] double back_headlands_published_s(double width_m, double headland_m);
/// (8)' Ja2' = 5.139 + 28.55/W.
[[nodiscard]] double back_headlands_unit_time_published_s_m2(double width_m);
/// (9)' Ta3' = 2.85l(W + L − 2l) + 5.7l(0.8l + 8).
[[nodiscard]] double semi_continuous_ring_published_s(double width_m, double length_m, double headland_m);
/// (10)' Ja3' = 1.42 + 2.28l/(W + L − 2l) + 22.8/(W + L − 2l).
[[nodiscard]] double semi_continuous_ring_unit_time_published_s_m2(double width_m, double length_m, double headland_m);
/// (11)' Ta4' = 2.85l(W + L − 2l) + 69.86l + 140 (r1 = 3.5 built in).
[[nodiscard]] double continuous_ring_published_s(double width_m, double length_m, double headland_m);
/// (12) Ja4' = 1.42 + (35l + 70)/(l(W + L − 2l)).
[[nodiscard]] double continuous_ring_unit_time_published_s_m2(double width_m, double length_m, double headland_m);
/// (13) Tt1 = 1.4WL − 1.4Wl + 16.09W + 8.24l² + 34.15l + 33.46; at l = 7 this is (13)'
/// 1.4WL + 6.29W + 676.27.
[[nodiscard]] double mixed_total_published_s(double width_m, double length_m, double headland_m);
/// (14) Tt2 = 1.4WL + 0.05Wl + 0.05Ll + 16.09W + 4.46l² + 13.42l; at l = 7 this is (14)'
/// 1.4WL + 16.44W + 0.35L + 312.48 (printed with the label Jt2', E19).
[[nodiscard]] double semi_continuous_total_published_s(double width_m, double length_m, double headland_m);
/// (13)'' Jt1 = 1.4 + 6.29/L + k/(WL), s/m², where the paper prints k = 696.27 but (13)' gives
/// k = 676.27 (E1). Defaults to the correct constant.
inline constexpr double kJt1ConstantPrinted = 696.27;
inline constexpr double kJt1ConstantCorrect = 676.27;
[[nodiscard]] double mixed_total_unit_time_published_s_m2(double width_m, double length_m,
                                                    double constant = kJt1ConstantCorrect);
/// (14)'' Jt2 = 1.4 + 16.44/L + 0.35/W + 312.48/(WL), s/m².
[[nodiscard]] double semi_continuous_total_unit_time_published_s_m2(double width_m, double length_m);
/// (15) the printed method line W = −0.0345L + 35.84, m. Mixed wins above it.
[[nodiscard]] double crossover_width_published_m(double length_m);
/// (15) before rounding: (13)' − (14)' = −10.15W − 0.35L + 363.79 = 0, solved for W, m.
[[nodiscard]] double crossover_width_published_unrounded_m(double length_m);

/// Published totals of the two methods the paper totals, and the smaller (Table 1's rule).
struct PublishedTotals {
  double mixed_s = 0.0;            ///< (13)
  double semi_continuous_s = 0.0;  ///< (14)
  Method best = Method::mixed;     ///< mixed or semi_continuous
  [[nodiscard]] double best_s() const { return best == Method::mixed ? mixed_s : semi_continuous_s; }
};
/// The published totals, or empty (with the reason in *why) when the printed coefficients do not
/// apply: they build in w = 7 m and the paper's b, V1 and regressions.
[[nodiscard]] std::optional<PublishedTotals> published_totals(const Coefficients& c, const Layout& f,
                                                              std::string* why = nullptr);

// ---- Validity ---------------------------------------------------------------------------------

/// One reason a layout cannot be evaluated.
struct LayoutProblem {
  std::string_view member;  ///< the Layout member at fault: "width_m", "length_m", "headland_m", "section_m"
  std::string message;      ///< what is wrong and the allowed range, e.g. "must be ≥ 14.7 m (2·headland + plow width)"
};
/// Every problem of a layout, empty when it can be evaluated: every size positive and finite,
/// l ≥ b, w ≥ b, W − 2l ≥ b and L − 2l ≥ b (the ring needs an inner block at least one pass wide).
[[nodiscard]] std::vector<LayoutProblem> layout_problems(const Coefficients& c, const Layout& f);

}  // namespace tillsim::analytic
