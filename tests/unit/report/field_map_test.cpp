// The field map: valid XML (parsed with pugixml), one group per operation, the footprint at the
// worst pose, arcs that bend into the headland, not into the field (the classic SVG mistake), a
// legend whose entries differ, a long field drawn along the page, an inset at the map's line
// widths, and the start and the order of the lands marked.
#include "tillsim/report/field_map.hpp"

#include <algorithm>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <pugixml.hpp>

namespace tillsim {
namespace {

using route::OpKind;

std::vector<double> ys_of(const char* points) {
  std::vector<double> ys;
  std::istringstream in(points);
  std::string xy;
  while (in >> xy) ys.push_back(std::stod(xy.substr(xy.find(',') + 1)));
  return ys;
}

TEST(FieldMap, ParsesAsXmlWithOneGroupPerPassAndPerManoeuvre) {
  for (std::string m : {"mixed", "back", "semi_continuous",
                 "continuous"}) {
    scenario::Scenario s;
    s.plan.peripheral = m;
    const auto r = run::simulate(s).result();
    const std::string svg = report::field_map_svg(s.field, r, vehicle::make_footprint(s.tractor, s.implement),
                                               vehicle::reach(s.tractor, s.implement), "t");
    pugi::xml_document doc;
    const auto parsed = doc.load_string(svg.c_str());
    ASSERT_TRUE(parsed) << parsed.description() << " at offset " << parsed.offset;
    std::size_t passes = 0, manoeuvres = 0, want_passes = 0, want_manoeuvres = 0;
    for (const auto& op : r.plan.ops) (op.kind == OpKind::work ? want_passes : want_manoeuvres)++;
    for (const auto& x : doc.select_nodes("/svg/g[@id='map']/g[@class='op']"))
      (std::string(x.node().attribute("data-kind").value()) == "work" ? passes : manoeuvres)++;
    EXPECT_EQ(passes, want_passes) << m;
    EXPECT_EQ(manoeuvres, want_manoeuvres) << m;
    EXPECT_EQ(doc.select_nodes("/svg/g[@id='map']/path[@class='leaves']").size(), r.clearance.leaving) << m;
    const auto worst = doc.select_node("/svg/g[@id='map']/g[@class='worst']").node();
    ASSERT_TRUE(worst) << m;
    EXPECT_EQ(std::distance(worst.children("polygon").begin(), worst.children("polygon").end()), 2);  // tractor, plow
  }
}

TEST(FieldMap, TitleWithMarkupCharactersStaysText) {
  // A scenario's name is the user's text: "&", "<" and quotes must not break the XML.
  scenario::Scenario s;
  s.plan.peripheral = "mixed";
  const auto r = run::simulate(s).result();
  const std::string title = "Kim & Lee <north> \"plot 3\"";
  const std::string svg = report::field_map_svg(s.field, r, vehicle::make_footprint(s.tractor, s.implement),
                                                vehicle::reach(s.tractor, s.implement), title);
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(svg.c_str()));
  EXPECT_EQ(std::string(doc.select_node("/svg/text").node().child_value()), title);
}

TEST(FieldMap, TurnsBulgeIntoTheHeadlandTheyTurnIn) {
  // SVG y points down: a turn at the north end (field y = L − l) must reach above its start
  // (smaller SVG y), one at the south end below it (it then drives back into the block to lower
  // the implement, so it reaches the other way too).
  scenario::Scenario s;
  s.plan.peripheral = "semi_continuous";
  const auto r = run::simulate(s).result();
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(
      report::field_map_svg(s.field, r, vehicle::make_footprint(s.tractor, s.implement),
                                               vehicle::reach(s.tractor, s.implement), "t").c_str()));
  int checked = 0;
  for (const auto& x : doc.select_nodes("/svg/g[@id='map']/g[@class='op'][@data-kind='turn']")) {
    const auto g = x.node();
    const auto& op = r.plan.ops[g.attribute("data-seq").as_ullong()];
    std::vector<double> ys;
    for (const auto& line : g.children("polyline"))
      for (double y : ys_of(line.attribute("points").value())) ys.push_back(y);
    ASSERT_FALSE(ys.empty());
    const double y0 = ys.front();
    const bool north = op.start.y() > s.field.length_m / 2;
    const auto [lo, hi] = std::minmax_element(ys.begin(), ys.end());
    EXPECT_GT(north ? y0 - *lo : *hi - y0, 1.0) << "turn " << g.attribute("data-seq").value();
    ++checked;
  }
  EXPECT_GT(checked, 40);
}

// Runs the scenario and parses its map into doc.
run::MethodResult drawn(const scenario::Scenario& s, pugi::xml_document& doc) {
  auto r = run::simulate(s).result();
  const auto parsed = doc.load_string(report::field_map_svg(s.field, r, vehicle::make_footprint(s.tractor, s.implement),
                                                            vehicle::reach(s.tractor, s.implement), "t")
                                          .c_str());
  EXPECT_TRUE(parsed) << parsed.description();
  return r;
}

scenario::Scenario with_method(const std::string& peripheral) {
  scenario::Scenario s;
  s.plan.peripheral = peripheral;
  return s;
}

TEST(FieldMap, LegendEntriesDifferInColourAndInColourWithDash) {
  std::vector<scenario::Scenario> cases;
  for (std::string m : {"mixed", "back", "semi_continuous", "continuous"}) cases.push_back(with_method(m));
  cases.push_back(with_method("mixed"));  // turns beside the side bunds driven as other types
  cases.back().field.headland_m = 9.44;
  {
    auto& s = cases.emplace_back();  // a fleet: a colour per machine
    s.field.width_m = 100;
    s.fleet = {scenario::FleetEntry{2, {}}};
  }
  for (const auto& s : cases) {
    pugi::xml_document doc;
    (void)drawn(s, doc);
    std::set<std::string> colours, styles;
    std::size_t n = 0, machines = 0;
    for (const auto& x : doc.select_nodes("/svg/g[@class='legend']/g[@class='entry'][@data-colour]")) {
      const auto g = x.node();
      machines += std::string(g.child("text").text().get()).rfind("working pass, machine ", 0) == 0;
      const std::string colour = g.attribute("data-colour").value();
      // The swatch is drawn in the colour the entry names (a line's stroke, a patch's or dot's fill).
      const auto sw = g.find_child_by_attribute("class", "swatch");
      ASSERT_TRUE(sw) << s.plan.peripheral;
      EXPECT_EQ(std::string(sw.attribute(sw.attribute("fill") ? "fill" : "stroke").value()), colour) << g.child("text").text().get();
      colours.insert(colour);
      styles.insert(colour + "/" + g.attribute("data-dash").value());
      ++n;
    }
    EXPECT_GE(n, 5u) << s.plan.peripheral;
    EXPECT_EQ(colours.size(), n) << s.plan.peripheral << ": two legend entries share a colour";
    EXPECT_EQ(styles.size(), n) << s.plan.peripheral;
    EXPECT_EQ(machines, s.fleet.empty() ? 0u : 2u);
  }
}

// The bounding box, in px, of an SVG path of M/L commands.
struct Box {
  double x0 = std::numeric_limits<double>::max(), y0 = x0, x1 = -x0, y1 = -x0;
};
Box box_of(const char* d) {
  Box b;
  std::istringstream in(d);
  std::string xy;
  while (in >> xy) {
    if (xy == "Z") continue;
    const double x = std::stod(xy.substr(1)), y = std::stod(xy.substr(xy.find(',') + 1));
    b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x), b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
  }
  return b;
}

TEST(FieldMap, LongNarrowFieldIsDrawnAlongThePage) {
  // 20 m × 600 m: drawn upright it was 30 px wide in a 419 px wide drawing. Turned, its 600 m run
  // left to right over at most 1100 px for the whole extent (the field and the turns beyond it,
  // under 30 m): at least 1100 · 600 / 630 = 1048 px of a drawing 70 + 1100 + 30 = 1200 px wide
  // (hand calculation), so more than 80 % of it, and 30 times as wide as tall.
  scenario::Scenario s;
  s.field.width_m = 20;
  s.field.length_m = 600;
  pugi::xml_document doc;
  (void)drawn(s, doc);
  const double W = doc.child("svg").attribute("width").as_double();
  const auto field = doc.select_node("/svg/g[@id='map']/path[@class='field']").node();
  ASSERT_TRUE(field);
  const Box b = box_of(field.attribute("d").value());
  EXPECT_GE(b.x1 - b.x0, 0.8 * W);
  EXPECT_NEAR((b.x1 - b.x0) / (b.y1 - b.y0), 30.0, 0.05);  // the field's own 600 / 20 (corners rounded to 0.01 px)
  // The default field, 4:1, stays upright.
  const scenario::Scenario d;
  pugi::xml_document upright;
  (void)drawn(d, upright);
  const Box u = box_of(upright.select_node("/svg/g[@id='map']/path[@class='field']").node().attribute("d").value());
  EXPECT_NEAR((u.y1 - u.y0) / (u.x1 - u.x0), d.field.length_m / d.field.width_m, 1e-3);
}

TEST(FieldMap, InsetDrawsLinesAndMarkersAtTheMapsScreenWidths) {
  pugi::xml_document doc;
  (void)drawn(with_method("semi_continuous"), doc);
  const auto inset = doc.select_node("/svg/g[@class='inset']").node();
  ASSERT_TRUE(inset);
  EXPECT_FALSE(inset.attribute("transform"));  // drawn again at its own scale, not a scaled copy
  std::size_t compared = 0;
  for (const auto& g : inset.children("g")) {
    if (std::string(g.attribute("class").value()) != "op-copy") continue;
    const auto seq = std::string(g.attribute("data-seq").value());
    const auto main = doc.select_node(("/svg/g[@id='map']/g[@class='op'][@data-seq='" + seq + "']").c_str()).node();
    ASSERT_TRUE(main) << seq;
    auto a = g.children("polyline").begin();
    for (const auto& m : main.children("polyline")) {
      ASSERT_NE(a, g.children("polyline").end());
      EXPECT_STREQ(a->attribute("stroke-width").value(), m.attribute("stroke-width").value()) << seq;
      EXPECT_STREQ(a->attribute("stroke-dasharray").value(), m.attribute("stroke-dasharray").value()) << seq;
      ++a, ++compared;
    }
  }
  EXPECT_GT(compared, 10u);
  // The crosses are 7 px wide in both.
  std::size_t crosses = 0;
  for (const auto& p : inset.children("path"))
    if (std::string(p.attribute("class").value()) == "leaves") {
      EXPECT_NE(std::string(p.attribute("d").value()).find("l7,7m0,-7l-7,7"), std::string::npos);
      ++crosses;
    }
  EXPECT_GT(crosses, 0u);
}

TEST(FieldMap, MarksTheStartAndTheOrderOfTheLands) {
  pugi::xml_document doc;
  const auto r = drawn(with_method("back"), doc);
  const auto start = doc.select_node("/svg/g[@id='map']/circle[@class='start']").node();
  ASSERT_TRUE(start);
  const auto lands = doc.select_nodes("/svg/g[@id='map']/g[@class='land']");
  // One label per inner land and per headland strip (corners belong to their strip), numbered
  // 1, 2, … in the order of their first pass; the first on the plan's first pass.
  std::set<std::pair<int, int>> groups;
  for (const auto& op : r.plan.ops)
    if (op.kind == OpKind::work)
      groups.emplace(static_cast<int>(op.part == route::Part::headland_corner ? route::Part::headland_strip : op.part), op.section);
  ASSERT_EQ(lands.size(), groups.size());
  EXPECT_GT(lands.size(), 3u);
  int want = 1;
  for (const auto& x : lands) {
    EXPECT_EQ(x.node().attribute("data-order").as_int(), want++);
    EXPECT_TRUE(x.node().child("path"));  // the arrow
  }
  std::size_t first_work = 0;
  while (r.plan.ops[first_work].kind != OpKind::work) ++first_work;
  EXPECT_EQ(lands.first().node().attribute("data-seq").as_ullong(), first_work);
  // The worst clearance in words: the default field's Ω turns reach over the end bunds.
  bool said = false;
  for (const auto& x : doc.select_nodes("/svg/text[@class='note']"))
    said = said || std::string(x.node().text().get()).rfind("Worst clearance: the machine reaches ", 0) == 0;
  EXPECT_TRUE(said);
}

}  // namespace
}  // namespace tillsim
