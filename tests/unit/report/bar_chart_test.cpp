// The report's stacked bars: well-formed SVG, each part as long as its value, parts of no value
// left out of the bars and the legend, and text escaped.
#include "tillsim/report/bar_chart.hpp"

#include <string>

#include <gtest/gtest.h>
#include <pugixml.hpp>

namespace tillsim::report {
namespace {

// Two bars of hand-picked values: 300 + 100 and 200 (+ 0), so the axis ends at 400.
BarChart chart() {
  BarChart c;
  c.title = "times <per> method";
  c.value_label = "time (s)";
  c.bars = {"a & b", "c"};
  c.parts = {"work", "turn", "arc"};
  c.colours = {"#111111", "#222222", "#333333"};
  c.values = {{300.0, 100.0, 0.0}, {200.0, 0.0, 0.0}};
  c.marked = 1;
  return c;
}

TEST(BarChart, PartsAreAsLongAsTheirValues) {
  const std::string svg = stacked_bars_svg(chart());
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(svg.c_str())) << svg;
  const auto parts = doc.select_nodes("//rect[@class='part']");
  ASSERT_EQ(parts.size(), 3u);  // the zero turn and arcs drawn nowhere
  const double w300 = parts[0].node().attribute("width").as_double();
  EXPECT_GT(w300, 0.0);
  EXPECT_NEAR(parts[1].node().attribute("width").as_double(), w300 / 3, 0.01);
  EXPECT_NEAR(parts[2].node().attribute("width").as_double(), w300 * 2 / 3, 0.01);
  // The second part starts where the first ends.
  EXPECT_NEAR(parts[1].node().attribute("x").as_double(), parts[0].node().attribute("x").as_double() + w300, 0.01);
  EXPECT_STREQ(parts[0].node().attribute("data-bar").value(), "a & b");
  EXPECT_STREQ(parts[2].node().attribute("data-value").value(), "200.00");
}

TEST(BarChart, LegendHasOnlyThePartsDrawnAndTextIsEscaped) {
  const std::string svg = stacked_bars_svg(chart());
  EXPECT_NE(svg.find(">work</text>"), std::string::npos);
  EXPECT_NE(svg.find(">turn</text>"), std::string::npos);
  EXPECT_EQ(svg.find(">arc</text>"), std::string::npos);
  EXPECT_NE(svg.find("times &lt;per&gt; method"), std::string::npos);
  EXPECT_NE(svg.find(" font-weight=\"bold\">c</text>"), std::string::npos);
  EXPECT_EQ(svg.rfind("<svg ", 0), 0u);  // no XML prologue: it sits inline in HTML
  EXPECT_EQ(markup_escape("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
}

TEST(BarChart, NoBarsIsStillAChart) {
  BarChart c = chart();
  c.bars.clear();
  c.values.clear();
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_string(stacked_bars_svg(c).c_str()));
}

}  // namespace
}  // namespace tillsim::report
