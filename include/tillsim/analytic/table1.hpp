#pragma once
/// Table 1 of Ong & Lee: the printed grid (L/W = 1…10 × A = 1000…10000 m²), its regeneration
/// from the closed forms, and a judgement of every printed value (docs/formulas.md §9, docs/errata.md).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tillsim/analytic/formulas.hpp"

namespace tillsim::analytic {

/// One printed cell; both values are empty where the paper leaves the cell blank.
struct PrintedCell {
  int l_over_w = 0;
  double area_m2 = 0.0;
  std::optional<double> unit_s_per_1000m2;  ///< 單位耕起時間, s per 10 a
  std::optional<double> total_s;            ///< 總耕起時間, s
};

/// The verbatim transcription shipped with tillsim (scenarios/paper/table1_printed.csv, built in).
[[nodiscard]] std::string_view builtin_table1_csv();

/// The most cells a transcription may have (each is simulated three times), and the areas a cell
/// may have, m²: 1 m² (an area of 5e-324 m² made W = √(A/K) zero and the formulas inf and nan) to
/// 100 km².
inline constexpr std::size_t kMaxTable1Cells = 1000;
inline constexpr double kMinTable1AreaM2 = 1, kMaxTable1AreaM2 = 1e8;
/// The printed values a cell may give (s, or s per 10 a): the comparisons divide by them.
inline constexpr double kMinPrintedS = 0.001, kMaxPrintedS = 1e9;

/// Parses a transcription (core::read_csv): the header `l_over_w,area_m2,unit_s_per_1000m2,total_s`,
/// then one row a cell, at most kMaxTable1Cells. Throws core::InputError with every problem
/// (FILE:LINE:COL) at once.
[[nodiscard]] std::vector<PrintedCell> parse_table1_csv(std::string_view text, const std::string& file_name);

/// Why a printed value differs from the published formula by more than rounding (|Δ| > 0.5).
enum class Flag {
  none,                       ///< matches after rounding
  rounding_slip,              ///< off by less than 1: a slip in the last digit
  other_method,               ///< the printed total is the other method's, not the minimum (E23)
  digits_transposed,          ///< the printed digits are the formula's, reordered (E23)
  unit_disagrees_with_total,  ///< the unit is not the printed total / (A/1000) (E23)
  unexplained,
};
/// "rounding_slip", "other_method", ...
[[nodiscard]] std::string_view name(Flag flag);

/// A judgement of one printed value against the published formula.
struct Check {
  Flag flag = Flag::none;
  std::string reason;  ///< empty when flag is none
};

/// One regenerated cell: W = √(A/K), L = A/W, with every variant.
struct Table1Row {
  PrintedCell printed;
  double width_m = 0.0;
  double length_m = 0.0;
  bool feasible = true;        ///< W − 2l ≥ b and L − 2l ≥ b: the ring methods fit at all
  PublishedTotals published;   ///< (13)' and (14)' and the smaller
  double published_unit_s_per_1000m2 = 0.0;
  std::optional<MethodTotals> exact;     ///< all four methods; empty when infeasible
  std::optional<MethodTotals> repaired;  ///< all four methods; empty when infeasible
  Check total_check;
  Check unit_check;
};

/// Regenerates every printed cell with the paper's coefficients and l = w = 7 m.
[[nodiscard]] std::vector<Table1Row> regenerate_table1(const std::vector<PrintedCell>& printed);

/// Judges one printed value (total or unit, `is_unit`) of a row against the published formula.
[[nodiscard]] Check judge(const Table1Row& row, bool is_unit);

/// Counts for the closing line of `tillsim table1`.
struct Table1Counts {
  int totals_matching = 0, totals_flagged = 0;
  int units_matching = 0, units_flagged = 0;
  int blank = 0, blank_infeasible = 0;
};
[[nodiscard]] Table1Counts count(const std::vector<Table1Row>& rows);

}  // namespace tillsim::analytic
