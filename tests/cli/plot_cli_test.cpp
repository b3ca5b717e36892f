// `tillsim plot` and `tillsim figures` as a user runs them: one series per --by group counted in
// the SVG, a heatmap's cells and colour bar, and PNG output read back (signature and IHDR).
// Expected values by hand, as each comment says.
#include <cstdint>
#include <string>

#include <gtest/gtest.h>
#include <pugixml.hpp>

#include "cli_helpers.hpp"

namespace {

using namespace tillsim_test;

/// A sweep's result in small (hand-made): L/W 1, 2, 4 × two methods, each at two areas.
fs::path sweep_csv() {
  const fs::path p = scratch() / "plot_sweep.csv";
  std::ofstream(p) << "point,ratio,area_m2,status,method,total_s,field_efficiency\n"
                      "0,1,5000,ok,mixed,9000,0.71\n"
                      "1,2,5000,ok,mixed,8600,0.74\n"
                      "2,4,5000,ok,mixed,8400,0.76\n"
                      "3,1,5000,ok,back,9300,0.69\n"
                      "4,2,5000,ok,back,8800,0.72\n"
                      "5,4,5000,ok,back,8500,0.75\n"
                      "6,1,10000,ok,mixed,17000,0.75\n"
                      "7,2,10000,ok,mixed,16500,0.78\n"
                      "8,4,10000,ok,mixed,16000,0.80\n";
  return p;
}

pugi::xml_document svg_of(const fs::path& p) {
  pugi::xml_document doc;
  const auto parsed = doc.load_file(p.c_str());
  EXPECT_TRUE(parsed) << p << ": " << parsed.description();
  return doc;
}

/// `tillsim plot` of the small sweep with `args`, its SVG parsed.
pugi::xml_document plotted(const std::string& args, const char* name) {
  const fs::path svg = scratch() / name;
  const auto r = tillsim("plot " + sweep_csv().string() + " " + args + " --out " + svg.string());
  EXPECT_EQ(r.rc, 0) << r.err;
  return svg_of(svg);
}

/// `tillsim plot --out FILE` refused: exit 2, the message, no file.
void expect_refused(const char* file, const std::string& message) {
  const auto r = tillsim("plot " + sweep_csv().string() + " --x ratio --y total_s --out " + (scratch() / file).string());
  EXPECT_EQ(r.rc, 2) << file;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(scratch() / file));
}


TEST(PlotCli, OneSeriesPerByGroupWithItsNameAndTheAxisTitlesFromTheColumns) {
  const auto doc = plotted("--x ratio --y total_s --by method --where area_m2=5000", "by.svg");
  // Two methods at 5000 m²: two series of three points each.
  const auto series = doc.select_nodes("//g[@class='series']");
  ASSERT_EQ(series.size(), 2u);
  EXPECT_STREQ(series[0].node().attribute("data-name").value(), "method = mixed");
  EXPECT_STREQ(series[1].node().attribute("data-name").value(), "method = back");
  for (const auto& s : series) EXPECT_EQ(s.node().select_nodes("circle").size(), 3u);
  EXPECT_EQ(doc.select_nodes("/svg/text[.='method = mixed']").size(), 1u);  // the legend
  EXPECT_EQ(doc.select_nodes("/svg/text[.='total (s)']").size(), 1u);
  EXPECT_EQ(doc.select_nodes("/svg/text[.='L/W']").size(), 1u);  // a sweep's ratio
  // L/W 1…4: ticked from 1 (by 0.5), not from 0.
  EXPECT_STREQ(doc.select_node("//text[@class='x-tick']").node().child_value(), "1");
}

TEST(PlotCli, AHeatmapHasACellPerPairAndAColourBarTitledByItsColumn) {
  const auto doc = plotted("--heatmap --x ratio --y area_m2 --z field_efficiency --where method=mixed", "map.svg");
  EXPECT_EQ(doc.select_nodes("//*[@class='cell']").size(), 6u);  // 3 ratios × 2 areas
  EXPECT_EQ(doc.select_nodes("//rect[@class='colour-bar']").size(), 1u);
  EXPECT_EQ(doc.select_nodes("/svg/text[.='field efficiency']").size(), 1u);
  EXPECT_EQ(doc.select_nodes("/svg/text[.='area (m²)']").size(), 1u);
}

TEST(PlotCli, TheShippedLOverWSweepByMethodIsOneLineOfNineteenPointsPerMethod) {
  // docs/cli.md's chart: L/W 1…10 by 0.5 (19 values) × the four methods, every field wide enough.
  const fs::path csv = scratch() / "ratio.csv", svg = scratch() / "ratio.svg";
  ASSERT_EQ(tillsim("sweep " + std::string(TILLSIM_SOURCE_DIR) + "/scenarios/sweeps/ratio-methods.yaml -q --out " + csv.string()).rc, 0);
  const auto r = tillsim("plot " + csv.string() + " --x ratio --y total_s --by method --out " + svg.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto doc = svg_of(svg);  // kept: the node set points into it
  const auto series = doc.select_nodes("//g[@class='series']");
  ASSERT_EQ(series.size(), 4u);
  for (const auto& s : series) EXPECT_EQ(s.node().select_nodes("circle").size(), 19u) << s.node().attribute("data-name").value();
}

#if TILLSIM_TEST_PNG
std::uint32_t big_endian(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(s[at + i]);
  return v;
}

TEST(PlotCli, APngPathWritesAPngOfTheAskedWidth) {
  const fs::path dir = scratch() / "png";
  fs::create_directories(dir);
  const fs::path png = dir / "by.png";
  const auto r = tillsim("plot " + sweep_csv().string() + " --x ratio --y total_s --by method --width 640 --out " + png.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::string bytes = slurp(png);
  ASSERT_GT(bytes.size(), 33u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  // 640 px wide; the 1080 × 600 page in proportion: 600 · 640 / 1080 = 355.6, so 356 px high.
  EXPECT_EQ(big_endian(bytes, 16), 640u);
  EXPECT_EQ(big_endian(bytes, 20), 356u);
  // Written whole: nothing but the PNG is left in its folder (no temporary).
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
  // The default width is the SVG's own, 1080 px.
  ASSERT_EQ(tillsim("plot " + sweep_csv().string() + " --x ratio --y total_s --out " + png.string()).rc, 0);
  EXPECT_EQ(big_endian(slurp(png), 16), 1080u);
}

#else
TEST(PlotCli, APngPathIsAUsageErrorInABuildWithoutLibrsvg) {
  expect_refused("chart.png", "this tillsim was built without librsvg; write .svg");
}
#endif

TEST(PlotCli, AnOutputThatIsNeitherSvgNorPngIsAUsageErrorNamingItsExtension) {
  expect_refused("chart.pdf", "a chart is .svg or .png, not .pdf");
  expect_refused("chart", "a chart is .svg or .png: the path has no extension");
}

#if TILLSIM_TEST_PNG
TEST(PlotCli, ThePaperFiguresAreWrittenAsPngToo) {
  const fs::path dir = scratch() / "figures_png";
  const auto r = tillsim("figures --png --width 540 --out " + dir.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  for (const char* f : {"fig06", "fig16", "fig17", "fig18", "fig19"}) {
    EXPECT_TRUE(fs::exists(dir / (std::string(f) + ".svg"))) << f;
    const std::string png = slurp(dir / (std::string(f) + ".png"));
    ASSERT_GT(png.size(), 24u) << f;
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << f;
    EXPECT_EQ(big_endian(png, 16), 540u) << f;
    EXPECT_EQ(big_endian(png, 20), 300u) << f;  // 600 · 540 / 1080
  }
}
#endif

}  // namespace
