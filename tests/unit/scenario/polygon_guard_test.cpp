// The guards of a field given as a polygon, checked as the scenario is read (a scenario in, its
// diagnostics out), so that they hold for any planner: a slit, notch or spike narrower than the
// implement is a located error while fields of every ordinary shape load; a boundary's problem
// names the boundary's key; one vertex limit, and work limits that name the vertex count; the
// driving-angle search bounded before it starts.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "diagnostics_of.hpp"
#include "tillsim/scenario/load.hpp"

namespace tillsim::scenario {
namespace {

/// `text` holds `part` (the message printed when it does not).
::testing::AssertionResult holds(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not hold '" << part << "'";
}

constexpr double kPi = 3.14159265358979323846;

// The paper's machine (scenarios/paper/default.yaml) on the field `field`.
std::string paper(const std::string& field, const std::string& plan = "peripheral: best") {
  return "schema_version: 1\nfield: {headland_m: 7, " + field +
         "}\ntractor: {min_turn_radius_m: 2.65}\nimplement: {kind: moldboard_plow, width_m: 0.7, speed_m_s: 1.0}\n"
         "plan: {" + plan + "}\n";
}

std::string boundary(const std::vector<Eigen::Vector2d>& v) {
  std::string out = "boundary_m: [";
  for (std::size_t k = 0; k < v.size(); ++k) out += fmt::format("{}[{:.17g}, {:.17g}]", k ? ", " : "", v[k].x(), v[k].y());
  return out + "]";
}

std::vector<Eigen::Vector2d> circle(int n, double r) {
  std::vector<Eigen::Vector2d> v;
  for (int k = 0; k < n; ++k) v.emplace_back(r + r * std::cos(2 * kPi * k / n), r + r * std::sin(2 * kPi * k / n));
  return v;
}

/// `v`'s edges cut every `step_m`, each new vertex moved by up to ±`noise_m` in x and y (a GPS
/// trace of it): uniform from the raw bits of a seeded mt19937, the same on every platform.
std::vector<Eigen::Vector2d> traced(const std::vector<Eigen::Vector2d>& v, double step_m, double noise_m, std::uint32_t seed) {
  std::mt19937 rng(seed);
  const auto jitter = [&] { return noise_m * (2.0 * static_cast<double>(rng()) / 4294967295.0 - 1.0); };
  std::vector<Eigen::Vector2d> out;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Eigen::Vector2d a = v[k], b = v[(k + 1) % v.size()];
    const int m = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step_m)));
    for (int j = 0; j < m; ++j)
      out.push_back(a + (b - a) * j / m + (j ? Eigen::Vector2d(jitter(), jitter()) : Eigen::Vector2d::Zero()));
  }
  return out;
}

/// The one diagnostic of `field` in the paper's scenario.
std::string only_diagnostic(const std::string& field) {
  const auto d = testing::diagnostics(paper(field));
  EXPECT_EQ(d.size(), 1u) << ::testing::PrintToString(d);
  return d.empty() ? std::string() : d.front();
}

TEST(PolygonGuard, ASlitNotchOrSpikeNarrowerThanTheImplementIsALocatedError) {
  // A 1 ha square with a slit 10 cm wide and 80 m deep into it from its south side: its two sides
  // 0.1 m apart at the mouth, 80 + 0.1 + 80 = 160.1 m apart along the boundary (hand).
  EXPECT_EQ(only_diagnostic("boundary_m: [[0, 0], [49.95, 0], [49.95, 80], [50.05, 80], [50.05, 0], [100, 0], [100, 100], [0, 100]]"),
            "s.yaml:2:24: field.boundary_m: the boundary is narrower than the implement (implement.width_m = 0.7 m) between "
            "vertex 1 (49.950, 0.000) and vertex 4 (50.050, 0.000): 0.1 m apart, and 160.1 m apart along the boundary: a slit, "
            "notch or spike that the implement cannot enter or work and that no plan can be laid round; widen it to the "
            "implement's width or leave it out of the boundary");
  // The same slit as a wedge, 10 cm at its mouth: its sides meet at 2·atan(0.05/80) = 0.0716° (hand).
  EXPECT_EQ(only_diagnostic("boundary_m: [[0, 0], [49.95, 0], [50, 80], [50.05, 0], [100, 0], [100, 100], [0, 100]]"),
            "s.yaml:2:24: field.boundary_m: the boundary has a corner of 0.0716° at vertex 2 (50.000, 80.000): a notch sharper than "
            "11.5° that the implement cannot enter or work and that no plan can be laid round; give it a wider corner or leave it "
            "out of the boundary");
  // 0.2 µm and 1 mm wedges: 2·atan(1e-7/80) = 1.43e-7°, 2·atan(5e-4/80) = 7.16e-4° (hand).
  EXPECT_TRUE(holds(only_diagnostic("boundary_m: [[0, 0], [49.9999999, 0], [50, 80], [50.0000001, 0], [100, 0], [100, 100], "
                                    "[0, 100]]"),
                    "field.boundary_m: the boundary has a corner of 1.43e-07° at vertex 2 (50.000, 80.000): a notch"));
  EXPECT_TRUE(holds(only_diagnostic("boundary_m: [[0, 0], [49.9995, 0], [50, 80], [50.0005, 0], [100, 0], [100, 100], [0, 100]]"),
                    "has a corner of 0.000716° at vertex 2 (50.000, 80.000): a notch"));
  // A sharp notch only 3 m deep: 2·atan(0.05/3) = 1.91° (hand).
  EXPECT_TRUE(holds(only_diagnostic("boundary_m: [[0, 0], [49.95, 0], [50, 3], [50.05, 0], [100, 0], [100, 100], [0, 100]]"),
                    "has a corner of 1.91° at vertex 2 (50.000, 3.000): a notch sharper than 11.5°"));
  // A spike out of the north side, 2 m long and 7 cm wide at its foot: 2·atan(0.035/2) = 2.01°.
  EXPECT_TRUE(holds(only_diagnostic("boundary_m: [[0, 0], [100, 0], [100, 100], [50.035, 100], [50, 102], [49.965, 100], [0, 100]]"),
                    "has a corner of 2.01° at vertex 4 (50.000, 102.000): a spike"));
  // A spike 0.5 m wide and 50 m long with square corners: its sides 0.5 m apart, 100.5 m along.
  EXPECT_TRUE(holds(only_diagnostic("boundary_m: [[0, 0], [100, 0], [100, 100], [50.25, 100], [50.25, 150], [49.75, 150], "
                                    "[49.75, 100], [0, 100]]"),
                    "field.boundary_m: the boundary is narrower than the implement (implement.width_m = 0.7 m) between vertex 3 "
                    "(50.250, 100.000) and vertex 6 (49.750, 100.000): 0.5 m apart, and 100.5 m apart along the boundary"));
  // A triangle's 10° corner: sharper than the 2·asin(1/10) = 11.5° at which points of its sides
  // nearer than a width lie 10 widths apart along them.
  const double a = 10 * kPi / 180;
  EXPECT_TRUE(holds(only_diagnostic(boundary({{0, 0}, {100, 0}, {100 * std::cos(a), 100 * std::sin(a)}})),
                    "field.boundary_m: the boundary has a corner of 10° at vertex 0 (0.000, 0.000): a spike sharper than 11.5°"));
}

TEST(PolygonGuard, FieldsOfEveryOrdinaryShapeLoad) {
  std::vector<std::pair<std::string, std::vector<Eigen::Vector2d>>> fields{
      {"rectangle turned 30°", {{0, 0}, {43.30127018922, 25}, {-56.69872981078, 198.20508075689}, {-100, 173.20508075689}}},
      {"L", {{0, 0}, {100, 0}, {100, 60}, {40, 60}, {40, 150}, {0, 150}}},
      {"U, its arms 2 m apart", {{0, 0}, {100, 0}, {100, 100}, {51, 100}, {51, 20}, {49, 20}, {49, 100}, {0, 100}}},
      {"trapezoid", {{0, 0}, {100, 0}, {70, 100}, {30, 100}}},
      {"circle of 200 vertices", circle(200, 60)},
      {"parcel traced every metre to ±10 cm", traced({{0, 0}, {120, -5}, {130, 80}, {60, 95}, {-10, 70}}, 1.0, 0.1, 3)},
      {"parcel traced every 0.5 m to ±5 cm", traced({{0, 0}, {90, 10}, {100, 70}, {-5, 60}}, 0.5, 0.05, 5)},
  };
  for (const double deg : {12.0, 15.0, 20.0, 30.0}) {
    const double a = deg * kPi / 180;
    fields.push_back(
        {fmt::format("triangle with a {:g}° corner", deg), {{0, 0}, {250, 0}, {250 * std::cos(a), 250 * std::sin(a)}}});
  }
  const double a = 20 * kPi / 180;
  fields.push_back({"triangle with a 20° corner traced every 0.5 m to ±5 cm",
                    traced({{0, 0}, {250, 0}, {250 * std::cos(a), 250 * std::sin(a)}}, 0.5, 0.05, 7)});
  for (const auto& [name, v] : fields) {
    SCOPED_TRACE(name);
    try {
      const Scenario s = load_string(paper(boundary(v)), "s.yaml");
      EXPECT_EQ(s.field.boundary_m.size(), v.size());
    } catch (const core::InputError& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

TEST(PolygonGuard, ABoundaryThatIsARectangleIsBlamedAtItsOwnKeyNotAtWidthOrLength) {
  // A 1 m × 1 m square: too small for 7 m headlands and a 0.7 m plow (2·7 + 0.7 = 14.7 m, hand);
  // its passes run along its first longest edge (0°).
  EXPECT_EQ(testing::diagnostics(paper("boundary_m: [[0, 0], [1, 0], [1, 1], [0, 1]]")),
            (std::vector<std::string>{"s.yaml:2:24: field.boundary_m: the boundary is a 1 m × 1 m rectangle (passes along 0°): both "
                                      "sides must be ≥ 2·field.headland_m + implement.width_m = 14.7 m"}));
  // scenarios/examples/boundary_rotated.yaml (the paper's field turned 30°) with a 49 m implement:
  // 2·7 + 49 = 63 m > 50 m; the file has no width_m or length_m to blame.
  std::ifstream in(std::string(TILLSIM_SOURCE_DIR) + "/scenarios/examples/boundary_rotated.yaml");
  std::string yaml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  yaml.replace(yaml.find("width_m: 0.7"), 12, "width_m: 49");
  const auto d = testing::diagnostics(yaml, {}, "boundary_rotated.yaml");
  EXPECT_NE(std::find(d.begin(), d.end(),
                      "boundary_rotated.yaml:9:3: field.boundary_m: the boundary is a 50 m × 200 m rectangle (passes along 120°): "
                      "both sides must be ≥ 2·field.headland_m + implement.width_m = 63 m"),
            d.end())
      << ::testing::PrintToString(d);
  for (const auto& line : d) EXPECT_FALSE(holds(line, "field.width_m") || holds(line, "field.length_m")) << line;
}

#ifdef TILLSIM_TEST_GDAL
TEST(PolygonGuard, AFilesBoundaryIsBlamedAtFieldBoundaryFile) {
  // A CSV of WKT polygons in metres (no CRS: taken as it stands), holding the 10 cm slit.
  const auto dir = std::filesystem::temp_directory_path() / ("tillsim_polygon_guard_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "slit.csv") << "id,WKT\n1,\"POLYGON((0 0,49.95 0,49.95 80,50.05 80,50.05 0,100 0,100 100,0 100,0 0))\"\n";
  std::ofstream(dir / "tiny.csv") << "id,WKT\n1,\"POLYGON((0 0,1 0,1 1,0 1,0 0))\"\n";
  const auto slit = testing::diagnostics(paper("boundary_file: " + (dir / "slit.csv").string()));
  const auto tiny = testing::diagnostics(paper("boundary_file: " + (dir / "tiny.csv").string()));
  std::filesystem::remove_all(dir);
  ASSERT_EQ(slit.size(), 1u);
  EXPECT_TRUE(holds(slit[0], "s.yaml:2:24: field.boundary_file: the boundary is narrower than the implement"));
  ASSERT_EQ(tiny.size(), 1u);
  EXPECT_TRUE(holds(tiny[0], "s.yaml:2:24: field.boundary_file: the boundary is a 1 m × 1 m rectangle"));
}
#endif

TEST(PolygonGuard, OneVertexLimitAndWorkLimitsThatNameTheVertexCount) {
  // Beyond the one limit of boundary vertices, refused as read, naming the count.
  EXPECT_TRUE(holds(only_diagnostic(boundary(circle(20000, 100))), "field.boundary_m: must be a list of 1 to 10000 points"));
  EXPECT_TRUE(holds(only_diagnostic(boundary(circle(20000, 100))), "(got 20000 points)"));
  // 9000 vertices and 10 laps of 7 m headlands in 0.7 m strips: 3·⌈200/0.7⌉ + (4·9000 + 16)·10 + 16
  // = 361 034 operations; at most (250 000 − 3·286 − 160 − 16)/40 = 6224 vertices fit (hand).
  EXPECT_EQ(only_diagnostic(boundary(circle(9000, 100))),
            "s.yaml:2:24: field.boundary_m: has 9000 vertices: 10 laps of the headland (field.headland_m = 7 m in 0.7 m strips) "
            "along every side give about 3.61e+05 operations per plan; a plan holds at most 250000: simplify the boundary to at "
            "most 6224 vertices, or use a wider implement or a narrower headland");
  // 5000 vertices round a circle 4 km across: ⌈4000/0.7⌉ = 5715 lines, each cut against every
  // vertex: 3·5715 + 20 016·10 + 16 + 5715·5000/25 = 1.36e6 operations' work, and at most
  // (500 000 − 217 321)·25/5715 = 1236 vertices (hand).
  EXPECT_TRUE(holds(only_diagnostic(boundary(circle(5000, 2000))),
                    "field.boundary_m: has 5000 vertices, and 5715 lines of passes (4000 m across in 0.7 m passes) are cut against "
                    "all of them: planning the field is about 1.36e+06 operations' work per method, more than the 5e+05 a plan may "
                    "take; simplify the boundary to at most 1236 vertices"));
}

TEST(PolygonGuard, TheDrivingAngleSearchIsBoundedBeforeItStarts) {
  // A 200-vertex circle 200 m across (4 KB): at any angle at most its box's diagonal, 282.8 m, is
  // across, ⌈282.8/0.7⌉ = 405 lines; 3·405 + (4·200 + 16)·10 + 16 + 405·200/25 = 12 631 operations'
  // work a plan, 4 methods twice at 192 angles: 1.94e7 (hand), more than the 1e7 allowed.
  EXPECT_EQ(testing::diagnostics(paper(boundary(circle(200, 100)), "peripheral: best, driving_angle_deg: best")),
            (std::vector<std::string>{"s.yaml:5:26: plan.driving_angle_deg: is best, which plans the field at up to 192 angles, 4 "
                                      "methods twice at each: about 1.94e+07 operations' work for this boundary of 200 vertices (its "
                                      "planner cuts every line of passes against every vertex), more than the 1e+07 the search may "
                                      "take; give plan.driving_angle_deg an angle (left out, the passes run along the longest edge), "
                                      "or simplify the boundary to fewer vertices"}));
  // scenarios/examples/l_shaped.yaml's L searched so (its 8 s search, docs/scenario-schema.md) loads.
  EXPECT_NO_THROW((void)load_string(paper("boundary_m: [[0, 0], [100, 0], [100, 60], [40, 60], [40, 150], [0, 150]]",
                                          "peripheral: best, driving_angle_deg: best"),
                                    "s.yaml"));
}

}  // namespace
}  // namespace tillsim::scenario
