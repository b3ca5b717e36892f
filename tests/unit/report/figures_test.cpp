// The regenerated figures: their data reproduce the paper's known points (docs/formulas.md §2.1,
// §6.3, docs/validation.md §1, §6-§7) and every SVG parses as XML.
#include "tillsim/report/figures.hpp"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <pugixml.hpp>

#include "tillsim/analytic/table1.hpp"

namespace tillsim::report {
namespace {

const std::vector<Figure>& figures() {
  static const auto f = paper_figures();
  return f;
}

const Plot& plot(const std::string& file) {
  for (const auto& f : figures())
    if (f.file == file) return f.plot;
  throw std::runtime_error("no figure " + file);
}

/// The finite points of the lines whose name starts with `prefix` (or is `prefix`, when exact).
std::vector<std::pair<double, double>> points(const Plot& p, const std::string& prefix, bool exact = false) {
  std::vector<std::pair<double, double>> out;
  for (const auto& s : p.series)
    if ((exact ? s.name == prefix : s.name.rfind(prefix, 0) == 0) && s.style != Series::Style::markers &&
        s.style != Series::Style::rings)
      for (const auto& pt : s.points)
        if (std::isfinite(pt.second)) out.push_back(pt);
  std::sort(out.begin(), out.end());
  return out;
}

/// Where two straight series cross, from two of their points each.
double crossing(const Plot& p, const std::string& a, const std::string& b) {
  const auto pa = points(p, a), pb = points(p, b);
  const double sa = (pa.back().second - pa.front().second) / (pa.back().first - pa.front().first);
  const double sb = (pb.back().second - pb.front().second) / (pb.back().first - pb.front().first);
  const double ia = pa.front().second - sa * pa.front().first, ib = pb.front().second - sb * pb.front().first;
  return (ib - ia) / (sa - sb);
}

TEST(Figures, Fig6LinesCrossAtTheHandComputedIntervals) {
  // By hand from the lines (docs/formulas.md §2.1): y8 = yΩ at 0.725 m, yΩ = yU at 9/1.7 = 5.294 m,
  // y8 = yV at 8.70 m, yV = yU at 15.4 m.
  const Plot& p = plot("fig06.svg");
  EXPECT_NEAR(crossing(p, "y_figure8", "y_omega") , 1.0 / 1.38, 1e-9);  // 0.7246
  EXPECT_NEAR(crossing(p, "y_omega", "y_u"), 9.0 / 1.7, 1e-9);
  EXPECT_NEAR(crossing(p, "y_figure8", "y_v"), 4.0 / 0.46, 1e-9);       // 8.696
  EXPECT_NEAR(crossing(p, "y_v", "y_u"), 12.0 / 0.78, 1e-9);            // 15.38
  int measured = 0;
  for (const auto& s : p.series)
    if (s.style == Series::Style::markers) measured += static_cast<int>(s.points.size());
  EXPECT_GE(measured, 30);  // Appendix 1's points
}

TEST(Figures, Fig16PublishedLineIsEquation15) {
  for (const auto& [len, w] : points(plot("fig16.svg"), "(15) published")) EXPECT_NEAR(w, 35.84 - 0.0345 * len, 1e-9) << len;
  // The exact line has no L term (docs/formulas.md §6.3).
  for (const auto& [len, w] : points(plot("fig16.svg"), "exact arithmetic")) EXPECT_NEAR(w, 35.76, 0.01) << len;
}

TEST(Figures, Table1CellsSitOnTheFig17And18Curves) {
  // Each printed Table 1 unit time (s/10 a) lies on its curve: the curve at x = L/W (Fig. 17) or
  // x = A (Fig. 18) is the regenerated cell, which matches the printed value after rounding in
  // 83 of 88 cells (docs/validation.md §1).
  const auto rows = analytic::regenerate_table1(analytic::parse_table1_csv(analytic::builtin_table1_csv(), "t"));
  int on17 = 0, on18 = 0, printed = 0;
  for (const auto& r : rows) {
    if (!r.printed.unit_s_per_1000m2) continue;
    ++printed;
    const double want = *r.printed.unit_s_per_1000m2;
    auto value_at = [](const std::vector<std::pair<double, double>>& pts, double x) {
      for (const auto& [px, py] : pts)
        if (std::abs(px - x) < 1e-9) return py;
      return std::nan("");
    };
    const double u17 = value_at(points(plot("fig17.svg"), "A = " + std::to_string(static_cast<int>(r.printed.area_m2)) + " m²", true), r.printed.l_over_w);
    const double u18 = value_at(points(plot("fig18.svg"), "L/W = " + std::to_string(r.printed.l_over_w), true), r.printed.area_m2);
    EXPECT_NEAR(u17, r.published.best_s() / (r.printed.area_m2 / 1000), 1e-9);
    EXPECT_NEAR(u18, u17, 1e-9);
    on17 += std::floor(u17 + 0.5) == want;
    on18 += std::floor(u18 + 0.5) == want;
  }
  EXPECT_EQ(printed, 88);
  EXPECT_EQ(on17, 83);
  EXPECT_EQ(on18, 83);
}

TEST(Figures, PublishedTimeFallsStrictlyWithLOverWAndWithArea) {
  // Summary 2.1–2.2 (docs/validation.md §7): the formula T per 10 a decreases strictly in L/W and in A.
  for (const char* file : {"fig17.svg", "fig18.svg"})
    for (const auto& s : plot(file).series) {
      if (s.style != Series::Style::solid) continue;
      double last = std::numeric_limits<double>::infinity();
      for (const auto& [x, y] : s.points) {
        if (!std::isfinite(y)) continue;
        EXPECT_LT(y, last) << file << " " << s.name << " at " << x;
        last = y;
      }
    }
}

TEST(Figures, EverySvgParsesAndNamesItsSeries) {
  ASSERT_EQ(figures().size(), 5u);
  for (const auto& f : figures()) {
    const std::string svg = render_svg(f.plot);
    pugi::xml_document doc;
    const auto parsed = doc.load_string(svg.c_str());
    ASSERT_TRUE(parsed) << f.file << ": " << parsed.description();
    EXPECT_EQ(doc.select_nodes("/svg/g[@class='series']").size(), f.plot.series.size()) << f.file;
    EXPECT_NE(svg.find("Fig. "), std::string::npos) << f.file;  // the title names the paper's figure
  }
}

}  // namespace
}  // namespace tillsim::report
