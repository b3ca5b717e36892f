// Table 1 of seed 000: the transcription, its regeneration and the judgement of every printed cell.
// Expected values: Table 1 as printed, regenerated independently from (13)' and (14)' (docs/validation.md
// §1, docs/errata.md: E1, E9, E23 and the flagged cells).
#include "tillsim/analytic/table1.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tillsim/core/diagnostic.hpp"

namespace tillsim::analytic {
namespace {

using Key = std::pair<int, int>;  // (L/W, A in m²)

std::vector<Table1Row> rows() {
  return regenerate_table1(parse_table1_csv(builtin_table1_csv(), "table1_printed.csv"));
}

Key key(const Table1Row& r) { return {r.printed.l_over_w, static_cast<int>(r.printed.area_m2)}; }
bool blank(const Table1Row& r) { return !r.printed.total_s && !r.printed.unit_s_per_1000m2; }

TEST(Table1Data, HoldsTheWholeGridWithTwelveBlankCells) {
  const auto cells = parse_table1_csv(builtin_table1_csv(), "table1_printed.csv");
  ASSERT_EQ(cells.size(), 100u);
  int totals = 0, units = 0;
  for (const auto& c : cells) {
    totals += c.total_s.has_value();
    units += c.unit_s_per_1000m2.has_value();
  }
  EXPECT_EQ(totals, 88);
  EXPECT_EQ(units, 88);
  // Spot checks against the seed: first cell, the last cell, and the printed slips kept verbatim.
  EXPECT_EQ(*cells[0].total_s, 2243);
  EXPECT_EQ(*cells[99].total_s, 14875);
  EXPECT_EQ(*cells[99].unit_s_per_1000m2, 1488);
  EXPECT_EQ(*cells[86].total_s, 10625);             // (9, 7000), digits transposed (E23)
  EXPECT_EQ(*cells[66].unit_s_per_1000m2, 1521);    // (7, 7000) (E23)
}

TEST(Table1, PublishedFormulasReproduce83Of88TotalsAnd83Of88Units) {
  const auto n = count(rows());
  EXPECT_EQ(n.totals_matching, 83);
  EXPECT_EQ(n.totals_flagged, 5);
  EXPECT_EQ(n.units_matching, 83);
  EXPECT_EQ(n.units_flagged, 5);
  EXPECT_EQ(n.blank, 12);
  EXPECT_EQ(n.blank_infeasible, 7);
}

TEST(Table1, FlagsExactlyTheKnownSlipsWithTheirReasons) {
  // docs/errata.md, flagged cells: totals (3,5000), (3,10000), (4,8000) are rounding slips of under
  // 1 s; (4,4000) prints (14)' instead of the minimum (13)'; (9,7000) transposes digits. Units
  // (3,6000), (6,5000), (7,5000), (10,5000) are rounding slips under 0.7; (7,7000) prints 1521 for
  // 1525 (its total is 7 × 1525).
  const std::map<Key, Flag> totals{{{3, 5000}, Flag::rounding_slip},
                                   {{3, 10000}, Flag::rounding_slip},
                                   {{4, 8000}, Flag::rounding_slip},
                                   {{4, 4000}, Flag::other_method},
                                   {{9, 7000}, Flag::digits_transposed}};
  const std::map<Key, Flag> units{{{3, 6000}, Flag::rounding_slip},
                                  {{6, 5000}, Flag::rounding_slip},
                                  {{7, 5000}, Flag::rounding_slip},
                                  {{10, 5000}, Flag::rounding_slip},
                                  {{7, 7000}, Flag::unit_disagrees_with_total}};
  for (const auto& r : rows()) {
    const auto t = totals.find(key(r));
    const auto u = units.find(key(r));
    EXPECT_EQ(r.total_check.flag, t == totals.end() ? Flag::none : t->second) << key(r).first << "," << key(r).second;
    EXPECT_EQ(r.unit_check.flag, u == units.end() ? Flag::none : u->second) << key(r).first << "," << key(r).second;
    if (t != totals.end() && t->second == Flag::rounding_slip) {
      EXPECT_LT(std::abs(*r.printed.total_s - r.published.best_s()), 1.0);
    }
    if (u != units.end() && u->second == Flag::rounding_slip) {
      EXPECT_LT(std::abs(*r.printed.unit_s_per_1000m2 - r.published_unit_s_per_1000m2), 0.7);
    }
    EXPECT_EQ(r.total_check.reason.empty(), r.total_check.flag == Flag::none);
    EXPECT_EQ(r.unit_check.reason.empty(), r.unit_check.flag == Flag::none);
  }
}

TEST(Table1, FlaggedCellsCarryTheirFormulaValues) {
  for (const auto& r : rows()) {
    if (key(r) == Key{4, 4000}) {
      EXPECT_NEAR(r.published.mixed_s, 6475.2, 0.05);            // the minimum
      EXPECT_NEAR(r.published.semi_continuous_s, 6476.6, 0.05);  // what is printed (6477)
    }
    if (key(r) == Key{9, 7000}) {
      EXPECT_NEAR(r.published.best_s(), 10651.7, 0.05);
    }
    if (key(r) == Key{7, 7000}) {
      EXPECT_NEAR(r.published_unit_s_per_1000m2, 1525.0, 0.05);
    }
  }
}

TEST(Table1, BlankCellsAreExactlyTheFieldsNarrowerThan18m) {
  for (const auto& r : rows()) {
    EXPECT_EQ(blank(r), r.width_m < 18.0) << key(r).first << "," << key(r).second;
    EXPECT_EQ(r.feasible, r.width_m - 14.0 >= 0.7);
  }
}

TEST(Table1, MixedIsPickedIn58CellsAndSemiContinuousIn30) {
  int mixed = 0, semi = 0;
  for (const auto& r : rows()) {
    if (blank(r)) continue;
    ++(r.published.best == Method::mixed ? mixed : semi);
  }
  EXPECT_EQ(mixed, 58);
  EXPECT_EQ(semi, 30);
}

TEST(Table1, CorrectedJt1ConstantReproduces56Of58MixedUnits) {
  // E1: (13)'' with 676.27 matches 56 of the 58 mixed unit cells (not (3,6000) and (7,7000));
  // the printed 696.27 matches none.
  int correct = 0, printed = 0;
  std::vector<Key> misses;
  for (const auto& r : rows()) {
    if (blank(r) || r.published.best != Method::mixed) continue;
    auto unit = [&](double k) { return 1000.0 * mixed_total_unit_time_published_s_m2(r.width_m, r.length_m, k); };
    const double p = *r.printed.unit_s_per_1000m2;
    if (std::floor(unit(kJt1ConstantCorrect) + 0.5) == p) ++correct;
    else misses.push_back(key(r));
    if (std::floor(unit(kJt1ConstantPrinted) + 0.5) == p) ++printed;
  }
  EXPECT_EQ(correct, 56);
  EXPECT_EQ(printed, 0);
  EXPECT_EQ(misses, (std::vector<Key>{{3, 6000}, {7, 7000}}));
}

TEST(Table1, ExactAndRepairedVariantsSitAboveThePrintedTable) {
  // docs/validation.md §1: exact is 0.45-1.86 % above the published formula values; repaired picks
  // semi-continuous in all 88 cells and is 0.45-6.01 % above them (min over all four methods in both).
  double exact_lo = 1e9, exact_hi = -1e9, rep_lo = 1e9, rep_hi = -1e9;
  int changed = 0;
  for (const auto& r : rows()) {
    if (blank(r)) continue;
    ASSERT_TRUE(r.exact && r.repaired);
    // Against the formula value, so the printed slips do not enter.
    const double base = r.published.best_s();
    const double e = ((*r.exact)[r.exact->best] - base) / base * 100;
    const double p = ((*r.repaired)[r.repaired->best] - base) / base * 100;
    exact_lo = std::min(exact_lo, e), exact_hi = std::max(exact_hi, e);
    rep_lo = std::min(rep_lo, p), rep_hi = std::max(rep_hi, p);
    EXPECT_EQ(r.repaired->best, Method::semi_continuous);
    changed += r.exact->best != r.published.best;
  }
  EXPECT_EQ(changed, 20);  // docs/validation.md §1: exact arithmetic changes the chosen method in 20 cells
  EXPECT_NEAR(exact_lo, 0.45, 0.01);
  EXPECT_NEAR(exact_hi, 1.86, 0.01);
  EXPECT_NEAR(rep_lo, 0.45, 0.01);
  EXPECT_NEAR(rep_hi, 6.01, 0.01);
}

/// Every diagnostic of parsing `text`, in order (none when it parses).
std::vector<std::string> errors_of(const std::string& text) {
  std::vector<std::string> got;
  try {
    (void)parse_table1_csv(text, "t.csv");
  } catch (const core::InputError& e) {
    for (const auto& d : e.diagnostics()) got.push_back(d.str());
  }
  return got;
}

TEST(Table1Parse, ReportsEveryProblemWithLineAndColumn) {
  const std::string text =
      "# comment\n"
      "l_over_w,area_m2,unit_s_per_1000m2,total_s\n"
      "1,1000,2243,2243\n"
      "x,2000,1,1\n"
      "1,1000,,\n"
      "2,3000,-5,abc\n"
      "3,4000\n";
  EXPECT_EQ(errors_of(text), (std::vector<std::string>{
                                 "t.csv:4:1: l_over_w: must be a whole number from 1 to 1000 (got 'x')",
                                 "t.csv:5:1: duplicate cell (L/W = 1, A = 1000 m²)",
                                 "t.csv:6:8: unit_s_per_1000m2: must be empty or a number from 0.001 to 1e+09 (got '-5')",
                                 "t.csv:6:11: total_s: must be empty or a number from 0.001 to 1e+09 (got 'abc')",
                                 "t.csv:7:1: expected 4 comma-separated fields (l_over_w,area_m2,unit_s_per_1000m2,total_s), found 2",
                             }));
}

TEST(Table1Parse, ValuesThatMakeNoFiniteNumberAreRefusedAtTheirField) {
  // Reproduced: area 5e-324 gave W = 0, L = inf and a formula unit of -nan in the table and CSV; a
  // printed total of 1e-310 would make the relative deviation inf. The ends of each range pass.
  const std::string h = "l_over_w,area_m2,unit_s_per_1000m2,total_s\n";
  EXPECT_EQ(errors_of(h + "2,5e-324,,\n1,1000,,1e-310\n3,0.5,,\n4,1e9,,\n"),
            (std::vector<std::string>{
                "t.csv:2:3: area_m2: must be a number from 1 to 1e+08 (got '5e-324')",
                "t.csv:3:9: total_s: must be empty or a number from 0.001 to 1e+09 (got '1e-310')",  // "1,1000,," is 8 bytes
                "t.csv:4:3: area_m2: must be a number from 1 to 1e+08 (got '0.5')",
                "t.csv:5:3: area_m2: must be a number from 1 to 1e+08 (got '1e9')",
            }));
  EXPECT_EQ(parse_table1_csv(h + "1,1,0.001,1e9\n1000,1e8,,\n", "t.csv").size(), 2u);
}

TEST(Table1Parse, MoreCellsThanTheLimitAreRefusedBeforeAnySimulation) {
  // 1001 cells: the limit is 1000 (each is simulated three times); the error is at the 1001st cell,
  // line 1002 (the header is line 1).
  std::string text = "l_over_w,area_m2,unit_s_per_1000m2,total_s\n";
  for (int i = 0; i < 1001; ++i) text += fmt::format("1,{},,\n", 1000 + i);
  EXPECT_EQ(errors_of(text), (std::vector<std::string>{"t.csv:1002:1: more than 1000 data rows: every cell is simulated three times"}));
  text.resize(text.rfind("1,2000,,\n"));  // 1000 cells
  EXPECT_EQ(parse_table1_csv(text, "t.csv").size(), 1000u);
}

TEST(Table1Parse, RejectsAWrongHeaderAndAnEmptyFile) {
  EXPECT_EQ(errors_of("a,b,c,d\n1,1000,,\n"),
            (std::vector<std::string>{"t.csv:1:1: header must be 'l_over_w,area_m2,unit_s_per_1000m2,total_s'"}));
  // Located at line 1 (no line of the file has data), as every input error is.
  EXPECT_EQ(errors_of("# only a comment\n"),
            (std::vector<std::string>{"t.csv:1:1: no header 'l_over_w,area_m2,unit_s_per_1000m2,total_s' found: the file has no data"}));
  // A header without rows is an error at the header's line (2), not an empty table.
  EXPECT_EQ(errors_of("# a comment\nl_over_w,area_m2,unit_s_per_1000m2,total_s\n"),
            (std::vector<std::string>{"t.csv:2:1: no data rows after the header"}));
}

}  // namespace
}  // namespace tillsim::analytic
