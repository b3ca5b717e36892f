// The field map: valid XML (parsed with pugixml), one group per operation, the footprint at the
// worst pose, and arcs that bend into the headland, not into the field (the classic SVG mistake).
#include "tillsim/report/field_map.hpp"

#include <algorithm>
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

}  // namespace
}  // namespace tillsim
