// The SVG chart's axes and markers, read back from the SVG: ticks cover the data from a nice value
// at or below its start, each label is the value where it stands, and markers on the range's ends
// are drawn whole inside the clipped plot area. Expected values are by hand from the layout
// (a 1080 × 600 page, plot area x 70…730, y 50…540; markers inset the range by 3.5 + 2 px, rings
// by 6 + 2 px).
#include "tillsim/report/svg_plot.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <pugixml.hpp>

namespace tillsim::report {
namespace {

struct Tick {
  double value, at_px;  ///< the label read as a number, and its x (x-ticks) or y − 4 (y-ticks)
};

std::vector<Tick> ticks(const pugi::xml_document& doc, const char* axis) {
  std::vector<Tick> out;
  for (const auto& n : doc.select_nodes(("//text[@class='" + std::string(axis) + "']").c_str())) {
    const auto t = n.node();
    const double at = axis[0] == 'x' ? t.attribute("x").as_double() : t.attribute("y").as_double() - 4;
    out.push_back({std::stod(t.child_value()), at});
  }
  return out;
}

pugi::xml_document parse(const std::string& svg) {
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_string(svg.c_str()));
  return doc;
}

/// Every label sits where its value maps to: equally many px per unit between any two ticks.
void expect_labels_are_positions(const std::vector<Tick>& t) {
  ASSERT_GE(t.size(), 3u);
  const double per_unit = (t.back().at_px - t.front().at_px) / (t.back().value - t.front().value);
  for (const auto& k : t) EXPECT_NEAR(k.at_px, t.front().at_px + (k.value - t.front().value) * per_unit, 0.06) << k.value;
}

Plot grid_of_rings(bool fixed) {
  // Rings at L/W 1…10 × A 1000…10000 m², as Fig. 19's; the corners on the range's ends.
  Plot p;
  Series rings{"rings", "#000", Series::Style::rings, {}};
  for (int k = 1; k <= 10; ++k)
    for (int a = 1; a <= 10; ++a) rings.points.emplace_back(k, 1000.0 * a);
  p.series.push_back(rings);
  if (fixed) p.x_range = std::pair{1.0, 10.0}, p.y_range = std::pair{1000.0, 10000.0};
  return p;
}

TEST(SvgPlot, AnAxisFromOneIsTickedFromOneWithEachLabelWhereItsValueIs) {
  for (const bool fixed : {true, false}) {
    const auto doc = parse(render_svg(grid_of_rings(fixed)));
    const auto x = ticks(doc, "x-tick"), y = ticks(doc, "y-tick");
    // Step 1 on 1…10 and 1000 on 1000…10000 (ten ticks each), not 2 and 2000 from 0 or from 2.
    ASSERT_EQ(x.size(), 10u) << fixed;
    ASSERT_EQ(y.size(), 10u) << fixed;
    EXPECT_EQ(x.front().value, 1);
    EXPECT_EQ(x.back().value, 10);
    EXPECT_EQ(y.front().value, 1000);
    EXPECT_EQ(y.back().value, 10000);
    // Rings inset the range by 8 px: x = 1 at 70 + 8 = 78, x = 10 at 730 − 8 = 722; y = 1000 at
    // 540 − 8 = 532, y = 10000 at 50 + 8 = 58.
    EXPECT_NEAR(x.front().at_px, 78.0, 0.06);
    EXPECT_NEAR(x.back().at_px, 722.0, 0.06);
    EXPECT_NEAR(y.front().at_px, 532.0, 0.06);
    EXPECT_NEAR(y.back().at_px, 58.0, 0.06);
    expect_labels_are_positions(x);
    expect_labels_are_positions(y);
  }
}

TEST(SvgPlot, MarkersOnTheRangesEndsAreWholeInsideTheClippedPlotArea) {
  const auto doc = parse(render_svg(grid_of_rings(true)));
  const auto clip = doc.select_node("//clipPath[@id='plot-area']/rect").node();
  const double x0 = clip.attribute("x").as_double(), y0 = clip.attribute("y").as_double();
  const double x1 = x0 + clip.attribute("width").as_double(), y1 = y0 + clip.attribute("height").as_double();
  EXPECT_EQ(x0, 70);
  EXPECT_EQ(y1, 540);
  const auto series = doc.select_nodes("//g[@class='series']");
  ASSERT_EQ(series.size(), 1u);
  EXPECT_STREQ(series.first().node().attribute("clip-path").value(), "url(#plot-area)");
  int circles = 0;
  for (const auto& n : series.first().node().children("circle")) {
    const double cx = n.attribute("cx").as_double(), cy = n.attribute("cy").as_double(), r = n.attribute("r").as_double();
    const double stroke = n.attribute("stroke-width").as_double() / 2;
    EXPECT_GE(cx - r - stroke, x0);
    EXPECT_LE(cx + r + stroke, x1);
    EXPECT_GE(cy - r - stroke, y0);
    EXPECT_LE(cy + r + stroke, y1);
    ++circles;
  }
  EXPECT_EQ(circles, 100);
}

TEST(SvgPlot, DataRangesAreRoundedOutToNiceTicksNotToZero) {
  // By hand: 1013…9874 is ticked 1000…10000 by 1000; 15478…16185 by 100 from 15400 to 16200
  // (8 steps; 200 would give 4); 0.37…9.8 by 2 from 0 to 10 (0 is the nice tick below 0.37).
  struct Case {
    double lo, hi, first, last, step;
  };
  for (const auto& c : {Case{1013, 9874, 1000, 10000, 1000}, Case{15478, 16185, 15400, 16200, 100}, Case{0.37, 9.8, 0, 10, 2}}) {
    Plot p;
    p.series.push_back({"line", "#000", Series::Style::solid, {{c.lo, c.lo}, {c.hi, c.hi}}});
    const auto doc = parse(render_svg(p));
    for (const char* axis : {"x-tick", "y-tick"}) {
      const auto t = ticks(doc, axis);
      ASSERT_GE(t.size(), 2u);
      EXPECT_DOUBLE_EQ(t.front().value, c.first) << c.lo << " " << axis;
      EXPECT_DOUBLE_EQ(t.back().value, c.last) << c.lo << " " << axis;
      EXPECT_NEAR(t[1].value - t[0].value, c.step, 1e-9) << c.lo << " " << axis;
      expect_labels_are_positions(t);
    }
    // Lines alone: no inset, the first tick on the frame (x 70, y 540).
    EXPECT_NEAR(ticks(doc, "x-tick").front().at_px, 70.0, 0.06);
    EXPECT_NEAR(ticks(doc, "y-tick").front().at_px, 540.0, 0.06);
  }
}

TEST(SvgPlot, AChartWithNothingToDrawStillParsesWithItsAxesFromZeroToOne) {
  Plot p;
  p.series.push_back({"nothing", "#000", Series::Style::solid, {{std::nan(""), 1.0}}});
  const auto doc = parse(render_svg(p));
  EXPECT_EQ(ticks(doc, "x-tick").front().value, 0);
  EXPECT_EQ(ticks(doc, "x-tick").back().value, 1);
}

TEST(SvgPlot, ALineWithMarkersIsOneSeriesWithOneLegendEntry) {
  Plot p;
  p.series.push_back({"a", "#000", Series::Style::solid_markers, {{1, 2}, {2, 3}, {3, 5}}});
  p.series.push_back({"b", "#111", Series::Style::solid_markers, {{1, 1}, {2, 2}, {3, 2}}});
  const auto doc = parse(render_svg(p));
  const auto series = doc.select_nodes("//g[@class='series']");
  ASSERT_EQ(series.size(), 2u);
  for (const auto& s : series) {
    EXPECT_EQ(s.node().select_nodes("polyline").size(), 1u);
    EXPECT_EQ(s.node().select_nodes("circle").size(), 3u);
  }
  // The legend: the names once each, outside the series' groups.
  EXPECT_EQ(doc.select_nodes("/svg/text[.='a']").size(), 1u);
  EXPECT_EQ(doc.select_nodes("/svg/text[.='b']").size(), 1u);
}

TEST(SvgPlot, AHeatmapsColourBarIsLabelledAtNiceValuesWhereTheirColoursAre) {
  // z from 0.5397 to 0.8612 (the Table 1 grid's field efficiency): labels 0.55, 0.6, …, 0.85 by
  // hand (0.05 apart, the ends not being nice), each at 540 − 490 · (z − 0.5397) / 0.3215 px.
  Heatmap m{"t", "x", "y", "z", {1, 2}, {1, 2}, {0.5397, 0.7, 0.75, 0.8612}};
  const auto doc = parse(render_heatmap_svg(m));
  std::vector<Tick> t;
  for (const auto& n : doc.select_nodes("//text[@class='z-tick']"))
    t.push_back({std::stod(n.node().child_value()), n.node().attribute("y").as_double() - 4});
  ASSERT_EQ(t.size(), 7u);
  EXPECT_DOUBLE_EQ(t.front().value, 0.55);
  EXPECT_DOUBLE_EQ(t.back().value, 0.85);
  for (const auto& k : t) EXPECT_NEAR(k.at_px, 540 - 490 * (k.value - 0.5397) / 0.3215, 0.006) << k.value;
  EXPECT_EQ(doc.select_nodes("//rect[@class='colour-bar']").size(), 1u);
}

/// Every coordinate and size the document gives is a finite number (no "nan", no "inf").
void expect_every_position_finite(const std::string& svg) {
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
  const auto doc = parse(svg);
  int seen = 0;
  for (const auto& n : doc.select_nodes("//*[@cx or @x or @x1]")) {
    for (const char* a : {"cx", "cy", "x", "y", "x1", "y1", "x2", "y2", "width", "height"}) {
      const auto attr = n.node().attribute(a);
      if (attr.empty()) continue;
      char* end = nullptr;
      const double v = std::strtod(attr.value(), &end);
      EXPECT_TRUE(std::isfinite(v) && *end == '\0') << a << "=\"" << attr.value() << "\"";
      ++seen;
    }
  }
  EXPECT_GT(seen, 0);
}

TEST(SvgPlot, ValuesAtTheEndsOfTheDoubleRangeGetFiniteTickedAxes) {
  // y from −1e308 to 1e308: the span, 2e308, is beyond a double. By hand, the steps 1, 2, 5 × 10ᵏ
  // that give 3 to 12 intervals are 5e307 (4) and 2e307 (10); both waste nothing and are as far
  // from 7 intervals, so the first tried, 5e307: ticks −1e308, −5e307, 0, 5e307, 1e308.
  Plot p;
  p.series.push_back({"huge", "#000", Series::Style::solid_markers, {{1, 1e308}, {2, -1e308}, {3, 0}}});
  const std::string svg = render_svg(p);
  expect_every_position_finite(svg);
  const auto y = ticks(parse(svg), "y-tick");
  ASSERT_EQ(y.size(), 5u);
  // Each where its value is: the markers' inset leaves 479 px from 534.5 (−1e308) to 55.5 (1e308),
  // 119.75 px a tick.
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_NEAR(y[i].value / 1e308, -1 + 0.5 * static_cast<double>(i), 1e-5) << i;
    EXPECT_NEAR(y[i].at_px, 534.5 - 119.75 * static_cast<double>(i), 0.06) << i;
  }
  // The largest double on its own, and one point far from 0 (where ±1 changes nothing).
  for (const double v : {std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(), 1e20, 4.9e-324}) {
    Plot one;
    one.series.push_back({"one", "#000", Series::Style::solid_markers, {{v, v}}});
    expect_every_position_finite(render_svg(one));
  }
  Plot tiny;  // a span of one subnormal step
  tiny.series.push_back({"tiny", "#000", Series::Style::solid_markers, {{0, 0}, {1, 4.9e-324}}});
  expect_every_position_finite(render_svg(tiny));
}

TEST(SvgPlot, AHeatmapOverTheDoubleRangeHasFiniteCellsAndColours) {
  const double big = std::numeric_limits<double>::max();
  // And the other end: y values 0 and the least subnormal, whose half is 0 (found by the plot harness).
  for (const Heatmap& m : {Heatmap{"t", "x", "y", "z", {-big, big}, {-1e308, 1e308}, {-big, 0, 1, big}},
                           Heatmap{"t", "x", "y", "z", {1e20}, {-1e300}, {1e300}},
                           Heatmap{"t", "x", "y", "z", {3, 4}, {0, 4.9e-324}, {big, 0, 0, 1}}}) {
    const std::string svg = render_heatmap_svg(m);
    expect_every_position_finite(svg);
    EXPECT_EQ(parse(svg).select_nodes("//rect[@class='cell']").size(), m.z.size());
  }
}

/// The points of a polyline.
std::vector<std::pair<double, double>> points_of(const pugi::xml_node& polyline) {
  std::vector<std::pair<double, double>> out;
  const std::string text = polyline.attribute("points").value();
  const char* at = text.c_str();
  char* end = nullptr;
  while (true) {
    const double x = std::strtod(at, &end);
    if (end == at) break;
    const double y = std::strtod(end + 1, &end);  // past the comma
    out.emplace_back(x, y);
    at = end;
  }
  return out;
}

TEST(SvgPlot, ALineOfMorePointsThanPixelsIsDrawnThroughEachColumnsExtremesAndSaysSo) {
  // 100 000 points over x 0…1 (about 150 a pixel column), y a sawtooth from −1 to 1 with one spike
  // to 5 at x = 0.5: the line drawn keeps each column's first, lowest, highest and last point, so
  // at most 4 in each of the 650 columns of the 649 px inside the markers' 5.5 px inset (660 − 11),
  // and its y extent is the data's.
  Plot p;
  Series s{"saw", "#000", Series::Style::solid_markers, {}};
  constexpr int n = 100000;
  for (int i = 0; i < n; ++i) s.points.emplace_back(i / double(n - 1), i == n / 2 ? 5.0 : (i % 7) / 3.0 - 1.0);
  p.series.push_back(s);
  const auto doc = parse(render_svg(p));
  const auto lines = doc.select_nodes("//g[@class='series']/polyline");
  ASSERT_EQ(lines.size(), 1u);
  const auto pts = points_of(lines.first().node());
  EXPECT_GT(pts.size(), 650u);
  EXPECT_LE(pts.size(), 4u * 650);
  double top = 1e9, bottom = -1e9, prev_x = -1;
  for (const auto& [x, y] : pts) {
    top = std::min(top, y), bottom = std::max(bottom, y);
    EXPECT_GE(x, prev_x);  // still in x order
    prev_x = x;
  }
  // y −1…5 is ticked −1…5; with the markers' 5.5 px inset, 5 is at 55.5 px and −1 at 534.5 px.
  EXPECT_NEAR(top, 55.5, 0.006);
  EXPECT_NEAR(bottom, 534.5, 0.006);
  EXPECT_EQ(doc.select_nodes("//g[@class='series']/circle").size(), 0u);  // too many to mark
  EXPECT_EQ(doc.select_nodes(("/svg/text[.='saw: " + std::to_string(pts.size()) + " of 100000 points drawn']").c_str()).size(), 1u);
  // A line of fewer points than 4 a pixel column is drawn whole, each point marked, with no note.
  Plot small;
  small.series.push_back({"few", "#000", Series::Style::solid_markers, {}});
  for (int i = 0; i < 2000; ++i) small.series[0].points.emplace_back(i, i % 5);
  const auto whole = parse(render_svg(small));
  EXPECT_EQ(points_of(whole.select_node("//polyline").node()).size(), 2000u);
  EXPECT_EQ(whole.select_nodes("//g[@class='series']/circle").size(), 2000u);
  EXPECT_EQ(whole.select_nodes("/svg/text[@font-size='11']").size(), 0u);
  // Lines of 10 000 points in all are marked; of 11 000 (11 × 1000), drawn whole but unmarked.
  for (const int lines : {10, 11}) {
    Plot many;
    for (int k = 0; k < lines; ++k) {
      many.series.push_back({"l" + std::to_string(k), "#000", Series::Style::solid_markers, {}});
      for (int i = 0; i < 1000; ++i) many.series.back().points.emplace_back(i, k);
    }
    const auto doc = parse(render_svg(many));
    EXPECT_EQ(doc.select_nodes("//g[@class='series']/circle").size(), lines == 10 ? 10000u : 0u) << lines;
    EXPECT_EQ(doc.select_nodes("/svg/text[.='11000 points: too many to mark']").size(), lines == 10 ? 0u : 1u) << lines;
    EXPECT_EQ(doc.select_nodes("//g[@class='series']/polyline").size(), static_cast<std::size_t>(lines));
  }
}

}  // namespace
}  // namespace tillsim::report
