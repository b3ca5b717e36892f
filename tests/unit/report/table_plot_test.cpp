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

TextTable table() {
  const auto path = std::filesystem::temp_directory_path() / ("tillsim_table_plot_" + std::to_string(::getpid()) + ".csv");
  std::ofstream(path) << kCsv;
  TextTable t = read_text_table(path.string());
  std::filesystem::remove(path);
  return t;
}

std::size_t legend_lines(const Plot& p) {
  std::size_t n = 0;
  for (const auto& s : p.series) n += s.in_legend;
  return n;
}

TEST(TablePlot, OneLinePerGroupItsPointsSortedAndTheFailedRowLeftOut) {
  const TextTable t = table();
  ASSERT_EQ(t.columns.size(), 7u);
  ASSERT_EQ(t.rows.size(), 5u);
  const Plot p = table_plot(t, {"field.taper", {"total_s"}, "plan.peripheral", {}, ""});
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
  const Plot p = table_plot(t, {"field.taper", {"total_s", "area_m2"}, "", {{"plan.peripheral", "mixed"}}, ""});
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
    (void)table_plot(t, {"field.taper", {"total_h"}, "", {}, ""});
    FAIL();
  } catch (const core::UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--y total_h:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("has no column 'total_h' (its columns: point, field.taper,"), std::string::npos)
        << e.what();
  }
  // Nothing to draw where nothing is asked for.
  EXPECT_THROW((void)table_plot(t, {"field.taper", {"total_s"}, "", {{"plan.peripheral", "spiral"}}, ""}), core::UsageError);
}

TEST(TablePlot, AHeatmapHasACellPerValuePairTheFailedOneEmptyAndRefusesACellFilledTwice) {
  const TextTable t = table();
  // One method: a grid of the three tapers × one area, 0.25 without a total (infeasible).
  const Heatmap m = table_heatmap(t, {"field.taper", "area_m2", "total_s", {{"plan.peripheral", "back"}}, ""});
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
    (void)table_heatmap(t, {"field.taper", "area_m2", "total_s", {}, ""});
    FAIL();
  } catch (const core::UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("lines 2 and 4 both hold field.taper = 1, area_m2 = 10000: choose one with --where"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace tillsim::report
