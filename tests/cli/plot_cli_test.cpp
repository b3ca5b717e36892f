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

TEST(PlotCli, ValuesAtTheEndsOfTheDoubleRangeAreDrawnOnFiniteTickedAxes) {
  const fs::path csv = scratch() / "huge.csv", svg = scratch() / "huge.svg";
  std::ofstream(csv) << "x,y\n1,1e308\n2,-1e308\n3,0\n";
  const auto r = tillsim("plot " + csv.string() + " --x x --y y --out " + svg.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::string text = slurp(svg);
  EXPECT_EQ(text.find("nan"), std::string::npos);
  EXPECT_EQ(text.find("inf"), std::string::npos);
  // −1e308 … 1e308 by 5e307 (by hand, as in the chart's unit test): five ticks.
  const auto doc = svg_of(svg);
  EXPECT_EQ(doc.select_nodes("//text[@class='y-tick']").size(), 5u);
  EXPECT_EQ(doc.select_nodes("//g[@class='series']/circle").size(), 3u);
}

TEST(PlotCli, AMillionRowsAreDrawnDecimatedAndTheRowBeyondIsRefusedAsItIsRead) {
  // A 10⁶-point sweep in two columns (13 MB); y a sawtooth, so every pixel column has its extremes.
  const fs::path csv = scratch() / "million.csv", svg = scratch() / "million.svg";
  {
    std::ofstream out(csv);
    out << "point,total_s\n";
    for (int i = 0; i < 1000000; ++i) out << i << ',' << 15000 + i % 1000 << '\n';
  }
  const auto r = tillsim("plot " + csv.string() + " --x point --y total_s --out " + svg.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto doc = svg_of(svg);
  // Drawn through at most 4 points in each of the 650 pixel columns (the markers' inset), unmarked,
  // and said so: a chart of a few hundred kB, not the 70 MB of a million points.
  EXPECT_LT(fs::file_size(svg), 200u * 1024);
  EXPECT_EQ(doc.select_nodes("//g[@class='series']/circle").size(), 0u);
  const auto note = doc.select_node("/svg/text[contains(., 'of 1000000 points drawn')]");
  ASSERT_TRUE(note) << "no decimation note";
  EXPECT_EQ(std::string(note.node().child_value()).rfind("total_s: ", 0), 0u);
#if TILLSIM_TEST_PNG
  const fs::path png = scratch() / "million.png";
  const auto p = tillsim("plot " + csv.string() + " --x point --y total_s --out " + png.string());
  ASSERT_EQ(p.rc, 0) << p.err;
  EXPECT_EQ(slurp(png).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
#endif
  // One row more than a chart reads: refused at that row (the header is line 1), nothing written.
  std::ofstream(csv, std::ios::app) << "1000000,15000\n";
  fs::remove(svg);
  const auto over = tillsim("plot " + csv.string() + " --x point --y total_s --out " + svg.string());
  EXPECT_EQ(over.rc, 3);
  EXPECT_EQ(over.err, csv.string() + ":1000002:1: more than 1000000 data rows: a chart reads at most 1000000 rows\n");
  EXPECT_FALSE(fs::exists(svg));
}

TEST(PlotCli, CellsThatAreNotNumbersAreWarnedOfWithTheirCountAndRepeatedNamesRefused) {
  const fs::path csv = scratch() / "text.csv", svg = scratch() / "text.svg";
  // By hand: total_s is text on lines 3 and 5: two rows without a point, the first at line 3.
  std::ofstream(csv) << "ratio,total_s\n1,100\n2,n/a\n3,300\n4,error\n";
  const auto r = tillsim("plot " + csv.string() + " --x ratio --y total_s --out " + svg.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.err, "tillsim plot: warning: " + csv.string() +
                       ": 2 rows whose total_s is not a number have no point of total_s (the first at line 3)\n");
  EXPECT_EQ(svg_of(svg).select_nodes("//g[@class='series']/circle").size(), 2u);
  EXPECT_TRUE(svg_of(svg).select_node("/svg/text[.='left out: 2 points, total_s not a number']"));
  // Two columns named total_s (the 2nd and 3rd, at bytes 7 and 15 of the header): which would be drawn?
  const fs::path twice = scratch() / "twice.csv";
  std::ofstream(twice) << "ratio,total_s,total_s\n1,100,200\n";
  const auto dup = tillsim("plot " + twice.string() + " --x ratio --y total_s --out " + svg.string());
  EXPECT_EQ(dup.rc, 3);
  EXPECT_EQ(dup.err, twice.string() + ":1:15: columns 2 and 3 are both named 'total_s', which --y names: rename one\n");
  // A repeated name the chart does not read is a warning.
  std::ofstream(twice) << "ratio,total_s,reason,reason\n1,100,,\n2,200,,\n";
  const auto unread = tillsim("plot " + twice.string() + " --x ratio --y total_s --out " + svg.string());
  EXPECT_EQ(unread.rc, 0) << unread.err;
  EXPECT_EQ(unread.err, "tillsim plot: warning: " + twice.string() + ":1:22: columns 3 and 4 are both named 'reason' (neither is drawn)\n");
}

}  // namespace
