// Charts of a sweep's CSV: the columns found by name, one line per y column and group, the rows
// that are not ok, not numbers or not asked for left out, and the axis titles read from the names.
#include "tillsim/report/table_plot.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <pugixml.hpp>

#include "tillsim/core/diagnostic.hpp"

namespace tillsim::report {
namespace {

// A sweep's result in small: two tapers × two methods, one point failed (hand-made).
constexpr const char* kCsv =
    "point,field.taper,plan.peripheral,status,reason,total_s,area_m2\n"
    "0,1,mixed,ok,,15810,10000\n"
    "1,0.5,mixed,ok,,15478,10000\n"
    "2,1,back,ok,,16185,10000\n"
    "3,0.5,back,ok,,15823,10000\n"
    "4,0.25,back,infeasible,too narrow,,10000\n";

/// `csv` read as a chart reads it (the columns `read`, every one when empty), from a file named `name`.
TextTable table_of(const std::string& csv, const std::vector<std::string>& read = {}, const TableLimits& limits = {},
                   const std::string& name = "t.csv") {
  const auto dir = std::filesystem::temp_directory_path() / ("tillsim_table_plot_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << csv;
  struct Remove {
    std::filesystem::path dir;
    ~Remove() { std::filesystem::remove_all(dir); }
  } remove{dir};
  return read_text_table(path.string(), read, limits);
}

TextTable table() { return table_of(kCsv); }

/// The chart and the heatmap, expecting no warning (every cell of the small table is a number or empty).
Plot plot_of(const TextTable& t, const TablePlotSpec& spec) {
  std::vector<std::string> warnings;
  Plot p = table_plot(t, spec, warnings);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  return p;
}
Heatmap heatmap_of(const TextTable& t, const TableHeatmapSpec& spec) {
  std::vector<std::string> warnings;
  Heatmap m = table_heatmap(t, spec, warnings);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  return m;
}

std::size_t legend_lines(const Plot& p) {
  std::size_t n = 0;
  for (const auto& s : p.series) n += s.in_legend;
  return n;
}

TEST(TablePlot, OneLinePerGroupItsPointsSortedAndTheFailedRowLeftOut) {
  const TextTable t = table();
  ASSERT_EQ(t.columns.size(), 7u);
  ASSERT_EQ(t.rows(), 5u);
  const Plot p = plot_of(t, {"field.taper", {"total_s"}, "plan.peripheral", {}, ""});
  ASSERT_EQ(legend_lines(p), 2u);  // mixed, back: each a line with its points marked
  ASSERT_EQ(p.series.size(), 2u);
  EXPECT_EQ(p.series[0].name, "plan.peripheral = mixed");
  EXPECT_EQ(p.series[1].name, "plan.peripheral = back");
  EXPECT_EQ(p.series[1].style, Series::Style::solid_markers);
  // The back line has its two ok points (the infeasible 0.25 is left out), sorted by x.
  ASSERT_EQ(p.series[1].points.size(), 2u);
  EXPECT_EQ(p.series[1].points[0], std::make_pair(0.5, 15823.0));
  EXPECT_EQ(p.series[1].points[1], std::make_pair(1.0, 16185.0));
  EXPECT_EQ(p.x_label, "field.taper");
  EXPECT_EQ(p.y_label, "total (s)");
  // The SVG parses and holds one legend entry per line.
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(render_svg(p).c_str()));
  EXPECT_EQ(doc.select_nodes("//*[@class='series']").size(), p.series.size());
}

TEST(TablePlot, WhereKeepsTheRowsAskedForAndSeveralColumnsShareTheirUnitOnlyWhenTheyHaveOne) {
  const TextTable t = table();
  const Plot p = plot_of(t, {"field.taper", {"total_s", "area_m2"}, "", {{"plan.peripheral", "mixed"}}, ""});
  ASSERT_EQ(legend_lines(p), 2u);
  EXPECT_EQ(p.series[0].name, "total_s");
  EXPECT_EQ(p.series[1].name, "area_m2");
  EXPECT_EQ(p.series[0].points.size(), 2u);
  EXPECT_EQ(p.y_label, "total, area");  // s and m²: no shared unit
  EXPECT_EQ(axis_title("capacity_ha_h"), "capacity (ha/h)");
  EXPECT_EQ(axis_title("speed_m_s"), "speed (m/s)");
  EXPECT_EQ(axis_title("field.skew_deg"), "field.skew (°)");
  EXPECT_EQ(axis_title("worked_m2"), "worked (m²)");
  EXPECT_EQ(axis_title("turns"), "turns");
  EXPECT_EQ(axis_title("field_efficiency"), "field efficiency");
  EXPECT_EQ(axis_title("semi_continuous_s"), "semi continuous (s)");
  EXPECT_EQ(axis_title("area_m2"), "area (m²)");
  EXPECT_EQ(axis_title("ratio"), "L/W");
}

TEST(TablePlot, AColumnTheFileLacksIsNamedWithTheColumnsItHas) {
  const TextTable t = table();
  try {
    (void)plot_of(t, {"field.taper", {"total_h"}, "", {}, ""});
    FAIL();
  } catch (const core::UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--y total_h:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("has no column 'total_h' (its columns: point, field.taper,"), std::string::npos)
        << e.what();
  }
  // Nothing to draw where nothing is asked for.
  EXPECT_THROW((void)plot_of(t, {"field.taper", {"total_s"}, "", {{"plan.peripheral", "spiral"}}, ""}), core::UsageError);
}

TEST(TablePlot, AHeatmapHasACellPerValuePairTheFailedOneEmptyAndRefusesACellFilledTwice) {
  const TextTable t = table();
  // One method: a grid of the three tapers × one area, 0.25 without a total (infeasible).
  const Heatmap m = heatmap_of(t, {"field.taper", "area_m2", "total_s", {{"plan.peripheral", "back"}}, ""});
  ASSERT_EQ(m.xs, (std::vector<double>{0.5, 1.0}));  // the infeasible row is not ok: left out
  ASSERT_EQ(m.ys, (std::vector<double>{10000.0}));
  EXPECT_EQ(m.z, (std::vector<double>{15823.0, 16185.0}));
  EXPECT_EQ(m.z_label, "total (s)");
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(render_heatmap_svg(m).c_str()));
  ASSERT_EQ(doc.select_nodes("//*[@class='cell']").size(), 2u);
  EXPECT_STREQ(doc.select_node("//*[@class='cell']").node().attribute("data-z").value(), "15823");
  // Both methods fill each cell: the lines that clash are named (the header is line 1).
  try {
    (void)heatmap_of(t, {"field.taper", "area_m2", "total_s", {}, ""});
    FAIL();
  } catch (const core::UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("lines 2 and 4 both hold field.taper = 1, area_m2 = 10000: choose one with --where"),
              std::string::npos)
        << e.what();
  }
}

/// The message of the core::InputError `f` throws (its first diagnostic, as printed), or "" when none is thrown.
template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.diagnostics().front().str();
  }
  return "";
}

template <class F>
std::string usage_error(F&& f) {
  try {
    f();
  } catch (const core::UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(TablePlot, CellsThatAreNotNumbersAreLeftOutCountedInAWarningAndANote) {
  // By hand: x is text on line 3 and "nan" on line 7 (2 rows left out); y is text on line 4 and
  // beyond a double on line 6 (2 points left out); the empty y on line 5 is left out silently, as
  // a failed point's empty total is. Drawn: (1, 10), (7, 70), (8, 80).
  const TextTable t = table_of("x,y\n1,10\nabc,20\n3,oops\n4,\n5,1e999\nnan,30\n7,70\n8,80\n");
  std::vector<std::string> warnings;
  const Plot p = table_plot(t, {"x", {"y"}, "", {}, ""}, warnings);
  ASSERT_EQ(p.series.size(), 1u);
  EXPECT_EQ(p.series[0].points, (std::vector<std::pair<double, double>>{{1, 10}, {7, 70}, {8, 80}}));
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("t.csv: 2 rows whose x is not a number are left out (the first at line 3)"), std::string::npos)
      << warnings[0];
  EXPECT_NE(warnings[1].find("t.csv: 2 rows whose y is not a number have no point of y (the first at line 4)"), std::string::npos)
      << warnings[1];
  EXPECT_EQ(p.notes, (std::vector<std::string>{"left out: 2 rows, x not a number", "left out: 2 points, y not a number"}));
  // A heatmap counts its x, y and z alike; a z that is not a number leaves its cell empty.
  std::vector<std::string> map_warnings;
  const Heatmap m = table_heatmap(table_of("x,y,z\n1,1,5\n2,1,five\n1,2,x\nno,2,3\n"), {"x", "y", "z", {}, ""}, map_warnings);
  EXPECT_EQ(m.xs, (std::vector<double>{1, 2}));
  ASSERT_EQ(map_warnings.size(), 2u);
  EXPECT_NE(map_warnings[0].find("1 row whose x is not a number is left out (line 5)"), std::string::npos) << map_warnings[0];
  EXPECT_NE(map_warnings[1].find("2 rows whose z is not a number have an empty cell (the first at line 3)"), std::string::npos)
      << map_warnings[1];
}

TEST(TablePlot, AColumnNameTwiceIsRefusedWhereTheChartReadsItAndAWarningWhereItDoesNot) {
  // By hand: "x,y,y,z,z": y starts at byte 3 and again at byte 5 of line 1, z at 7 and 9.
  const std::string csv = "x,y,y,z,z\n1,2,3,4,5\n2,3,4,5,6\n";
  EXPECT_EQ(input_error([&] {
              std::vector<std::string> w;
              (void)table_plot(table_of(csv, {"x", "y"}), {"x", {"y"}, "", {}, ""}, w);
            }),
            table_of(csv).file + ":1:5: columns 2 and 3 are both named 'y', which --y names: rename one");
  EXPECT_EQ(input_error([&] {
              std::vector<std::string> w;
              (void)table_plot(table_of(csv), {"x", {"y"}, "z", {}, ""}, w);
            }),
            table_of(csv).file + ":1:5: columns 2 and 3 are both named 'y', which --y names: rename one");
  const std::string unused = "x,y,z,z\n1,2,3,4\n2,3,4,5\n";
  std::vector<std::string> warnings;
  const Plot p = table_plot(table_of(unused, {"x", "y"}), {"x", {"y"}, "", {}, ""}, warnings);
  EXPECT_EQ(p.series.at(0).points.size(), 2u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find(":1:7: columns 3 and 4 are both named 'z' (neither is drawn)"), std::string::npos) << warnings[0];
}

TEST(TablePlot, OnlyTheColumnsAChartReadsAreKeptAndTheRowsAndCellsReadAreLimitedAsTheyAreRead) {
  const std::string csv = "x,y,name\n1,2,\xff\n2,3,b\n3,4,c\n4,5,d\n";
  // The byte 0xFF that is not UTF-8 is in a column the chart does not read: nothing of it is kept.
  const TextTable t = table_of(csv, {"x", "y"});
  ASSERT_EQ(t.rows(), 4u);
  EXPECT_EQ(t.width, 2u);
  EXPECT_EQ(t.slot[2], TextTable::kNotRead);
  EXPECT_EQ(t.cell(3, 1), "5");
  EXPECT_NE(input_error([&] { (void)table_of(csv); }).find(":2:5: name: byte 0xFF is not UTF-8"), std::string::npos);
  // Three rows at most: the fourth, on line 5, is refused; two columns read and 5 cells at most
  // allow two rows, so the third (line 4) is.
  EXPECT_NE(input_error([&] { (void)table_of(csv, {"x", "y"}, {3, 100}); }).find(":5:1: more than 3 data rows: a chart reads at most 3 rows"),
            std::string::npos);
  EXPECT_NE(input_error([&] { (void)table_of(csv, {"x", "y"}, {100, 5}); })
                .find(":4:1: more than 2 data rows: a chart reads at most 5 cells of the columns it reads (here 2 a row)"),
            std::string::npos);
  // Their text: 2 bytes a row, so 6 bytes at most take three rows and refuse the fourth.
  EXPECT_NE(input_error([&] { (void)table_of(csv, {"x", "y"}, {100, 100, 6}); })
                .find(":5:1: the columns a chart reads hold more than 6 bytes of text by this row: a chart reads at most that"),
            std::string::npos);
}

TEST(TablePlot, AQuotedHeaderIsReadAsItsNamesAndANameWithACommaIsRefused) {
  // As a spreadsheet writes it: every name quoted, one with a doubled quote, CRLF line ends.
  const TextTable t = table_of("\"x\",\"y \"\"2\"\"\",z\r\n1,2,3\r\n");
  EXPECT_EQ(t.columns, (std::vector<std::string>{"x", "y \"2\"", "z"}));
  EXPECT_EQ(t.header_cols, (std::vector<int>{1, 5, 15}));  // z after the 14 bytes of `"x","y ""2""",`
  EXPECT_EQ(t.cell(0, 1), "2");
  // "a,b" names column 1 (from byte 1); a chart could not be told which columns it means.
  EXPECT_NE(input_error([&] { (void)table_of("\"a,b\",c\n1,2\n"); }).find(":1:1: column 1's name 'a,b' holds a comma: rename it"),
            std::string::npos);
}

TEST(TablePlot, MoreLinesThanAChartDrawsOrMoreCellsThanAHeatmapDrawsAreRefused) {
  // 25 groups, one row each: 25 lines (by hand), one more than kMaxChartLines.
  std::string csv = "x,y,g\n";
  for (int i = 0; i <= 24; ++i) csv += std::to_string(i) + "," + std::to_string(i) + "," + std::to_string(i) + "\n";
  std::vector<std::string> w;
  EXPECT_NE(usage_error([&] { (void)table_plot(table_of(csv), {"x", {"y"}, "g", {}, ""}, w); })
                .find("--by g: 25 lines (1 --y column × its values in g): a chart draws at most 24; choose some with --where"),
            std::string::npos);
  // 317 distinct x and y values: a grid of 100 489 cells, more than kMaxHeatmapCells.
  std::string grid = "x,y,z\n";
  for (int i = 0; i <= 316; ++i) grid += std::to_string(i) + "," + std::to_string(i) + ",1\n";
  EXPECT_NE(usage_error([&] { (void)table_heatmap(table_of(grid), {"x", "y", "z", {}, ""}, w); })
                .find("--heatmap: 317 values of x × 317 of y = 100489 cells: a heatmap draws at most 100000"),
            std::string::npos);
}

}  // namespace
}  // namespace tillsim::report
