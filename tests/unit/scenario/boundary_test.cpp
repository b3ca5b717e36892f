// A field given by its boundary: the rectangle as a polygon equals the rectangle by its sides,
// boundary files are read and projected, and every bad boundary is a located error.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#ifdef TILLSIM_TEST_GDAL
#include <gdal_priv.h>
#include <ogrsf_frmts.h>
#endif

#include "diagnostics_of.hpp"
#include "tillsim/field/boundary_file.hpp"
#include "tillsim/field/shape.hpp"
#include "tillsim/report/path_geojson.hpp"
#include "tillsim/run/run.hpp"
#include "tillsim/scenario/load.hpp"

namespace tillsim::scenario {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The paper's setting (scenarios/paper/default.yaml) with the field left to `field`.
std::string paper(const std::string& field) {
  return "schema_version: 1\nfield: {headland_m: 7, " + field +
         "}\ntractor: {min_turn_radius_m: 2.65}\nimplement: {kind: moldboard_plow, width_m: 0.7, speed_m_s: 1.0}\n"
         "plan: {peripheral: best}\n";
}

/// A W × L rectangle turned by `deg` about the origin and moved by (x0, y0), its vertices from
/// `first` on, clockwise if asked; printed to 17 digits so that YAML keeps every double.
std::string rectangle_boundary(double w, double l, double deg, int first, bool clockwise, double x0 = 0, double y0 = 0) {
  const double a = deg * kPi / 180;
  std::vector<Eigen::Vector2d> v{{0, 0}, {w, 0}, {w, l}, {0, l}};
  if (clockwise) std::reverse(v.begin(), v.end());
  std::string out = "boundary_m: [";
  for (int k = 0; k < 4; ++k) {
    const auto& p = v[static_cast<std::size_t>((first + k) % 4)];
    const double x = x0 + p.x() * std::cos(a) - p.y() * std::sin(a), y = y0 + p.x() * std::sin(a) + p.y() * std::cos(a);
    out += fmt::format("{}[{:.17g}, {:.17g}]", k ? ", " : "", deg == 0 ? x0 + p.x() : x, deg == 0 ? y0 + p.y() : y);
  }
  return out + "]";
}

TEST(Boundary, TheRectangleAsAPolygonIsTheRectangleInAnyOrientationAndFromAnyVertex) {
  // Expected: the same plans as the 50 m × 200 m field by its sides, whose totals Table 1 and the
  // golden tests pin down: the same operations, and each method's total to 1e-6 s.
  const auto sides = run::simulate(load_string(paper("length_m: 200, width_m: 50"), "sides.yaml"));
  for (const double deg : {0.0, 30.0, 90.0, 137.5, 200.0, 333.0})
    for (const int first : {0, 1, 2, 3})
      for (const bool clockwise : {false, true}) {
        const std::string yaml = paper(rectangle_boundary(50, 200, deg, first, clockwise, 3e5, 4.1e6));
        const auto polygon = run::simulate(load_string(yaml, "polygon.yaml"));
        SCOPED_TRACE(yaml);
        ASSERT_EQ(polygon.methods.size(), sides.methods.size());
        for (std::size_t m = 0; m < sides.methods.size(); ++m) {
          EXPECT_NEAR(polygon.methods[m].total_s, sides.methods[m].total_s, 1e-6);
          ASSERT_EQ(polygon.methods[m].plan.ops.size(), sides.methods[m].plan.ops.size());
          for (std::size_t i = 0; i < sides.methods[m].plan.ops.size(); ++i) {
            EXPECT_EQ(polygon.methods[m].plan.ops[i].kind, sides.methods[m].plan.ops[i].kind);
            EXPECT_NEAR(polygon.methods[m].records[i].duration_s, sides.methods[m].records[i].duration_s, 1e-9);
          }
        }
        EXPECT_EQ(polygon.result().plan.ops.size(), sides.result().plan.ops.size());
      }
}

TEST(Boundary, AnAxisParallelRectangleGivesTheSameTimesToTheBit) {
  // Expected: nothing is rotated, so every start and end time is the same double.
  const auto sides = run::simulate(load_string(paper("length_m: 200, width_m: 50"), "sides.yaml"));
  const auto polygon = run::simulate(load_string(paper("boundary_m: [[50, 200], [0, 200], [0, 0], [50, 0]]"), "p.yaml"));
  for (std::size_t m = 0; m < sides.methods.size(); ++m) {
    ASSERT_EQ(polygon.methods[m].records.size(), sides.methods[m].records.size());
    for (std::size_t i = 0; i < sides.methods[m].records.size(); ++i)
      EXPECT_EQ(polygon.methods[m].records[i].end_s, sides.methods[m].records[i].end_s);
  }
}

TEST(Boundary, TheFrameAndTheSidesAreNamedByTheGivenEdges) {
  // Hand-worked: the rectangle turned 30° runs its passes along its long edges, at 120°; the
  // given edge 0 runs from (0,0) along (cos 30°, sin 30°), the frame's south side (it faces
  // 30° - 90° = -60°, south-east).
  const Scenario s = load_string(paper(rectangle_boundary(50, 200, 30, 0, false)), "p.yaml");
  EXPECT_NEAR(s.field.frame.driving_angle_deg, 120.0, 1e-9);
  EXPECT_NEAR(s.field.width_m, 50.0, 1e-9);
  EXPECT_NEAR(s.field.length_m, 200.0, 1e-9);
  EXPECT_EQ(s.field.side_names, (std::vector<std::string>{"edge 0 (SE)", "edge 1 (NE)", "edge 2 (NW)", "edge 3 (SW)"}));
  const Eigen::Vector2d corner = s.field.frame.from_frame({50, 200});  // the far corner: (0,0) + W·u + L·v
  EXPECT_NEAR((corner - Eigen::Vector2d(50 * std::cos(kPi / 6) - 200 * std::sin(kPi / 6), 50 * std::sin(kPi / 6) + 200 * std::cos(kPi / 6)))
                  .norm(),
              0.0, 1e-9);
}

TEST(Boundary, EveryBadBoundaryIsALocatedError) {
  // Each field (in the paper's scenario) and the one diagnostic it must give.
  const std::vector<std::pair<std::string, std::string>> cases{
      // A crossing (a bow tie): GEOS finds it, where edge 0 ((0,0)-(50,200)) and edge 2 ((50,0)-(0,200)) cross.
      {"boundary_m: [[0, 0], [50, 200], [50, 0], [0, 200]]",
       "s.yaml:2:37: field.boundary_m[0]: the boundary is not a simple polygon: Self-intersection at (25, 100), where edges 0 and 2 meet"},
      {"boundary_m: [[0, 0], [50, 0], [50, 0], [0, 200]]",
       "s.yaml:2:54: field.boundary_m[2]: the boundary vertex 2 repeats vertex 1"},
      // No boundary at all is not the default rectangle (a fuzzer found `boundary_m:` loading as one).
      {"boundary_m: []",
       "s.yaml:2:24: field.boundary_m: must be a list of 1 to 10000 points [x, y], finite numbers of at most 10000000 m in size (got 0 points)"},
      {"boundary_file: ",
       "s.yaml:2:24: field.boundary_file: must be a file's path, of at most 1000 bytes (got no value)"},
      {"boundary_m: [[0, 0], [50, 0]]",
       "s.yaml:2:24: field.boundary_m: the boundary needs at least 3 vertices (got 2)"},
      {"boundary_m: [[0, 0], [50, 0], [50, x], [0, 200]]",
       "s.yaml:2:54: field.boundary_m[2]: must be a point [x, y] of two numbers (got a sequence)"},
      {"boundary_m: [[0, 0], [0.5, 0], [0, 0.5]]",
       "s.yaml:2:24: field.boundary_m: the boundary encloses 0.125 m²; a field must have at least 1 m² (are its vertices on one line?)"},
      {"width_m: 50, boundary_m: [[0, 0], [50, 0], [50, 200], [0, 200]]",
       "s.yaml:2:24: field.width_m: is given with a boundary: give either the rectangle (length_m and width_m) or the boundary"},
      // A parametric shape is of length_m and width_m, not of a boundary; its own keys need it.
      {"shape: trapezoid, boundary_m: [[0, 0], [60, 0], [50, 200], [0, 200]]",
       "s.yaml:2:24: field.shape: is given with a boundary: give either a shape of length_m and width_m or the boundary"},
      {"length_m: 200, width_m: 50, skew_deg: 10",
       "s.yaml:2:52: field.skew_deg: is the lean of a parallelogram's sides: give it with field.shape: parallelogram"},
      {"length_m: 200, width_m: 50, shape: parallelogram, taper: 0.5",
       "s.yaml:2:74: field.taper: is the ratio of a trapezoid's ends: give it with field.shape: trapezoid"},
  };
  for (const auto& [field, expected] : cases) EXPECT_EQ(testing::diagnostics(paper(field)), std::vector<std::string>{expected}) << field;
}

TEST(Boundary, ADrivingAngleAcrossARectangleGivenByItsSidesIsRefused) {
  const std::string yaml = "schema_version: 1\nfield: {length_m: 200, width_m: 50}\nplan: {driving_angle_deg: 0}\n";
  EXPECT_EQ(testing::diagnostics(yaml),
            (std::vector<std::string>{"s.yaml:3:8: plan.driving_angle_deg: is 0°, but a field given by length_m and width_m runs its "
                                      "passes along length_m (90°): for passes along width_m swap the two, or give the field as "
                                      "field.boundary_m"}));
  EXPECT_NO_THROW((void)load_string("schema_version: 1\nfield: {length_m: 200, width_m: 50}\nplan: {driving_angle_deg: 270}\n", "s.yaml"));
}

TEST(Boundary, ASweepCannotVaryWhatIsReadWithTheScenario) {
  // A boundary file is read and projected once, as the base loads: a sweep that set it would run
  // every point on the base's boundary. Refused at the key, each value of an axis located.
  if (!field::reads_boundary_files()) GTEST_SKIP() << "built without GDAL";
  const std::string base = std::string(TILLSIM_SOURCE_DIR) + "/scenarios/examples/boundary_file.yaml";
  try {
    (void)load_sweep_string("schema_version: 1\nscenario: " + base + "\nset: {field.crs: EPSG:5186}\naxes:\n  plan.section_m: [7, 14]\n",
                            "w.yaml");
    ADD_FAILURE() << "no InputError";
  } catch (const core::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].str(), "w.yaml:3:7: set.field.crs: is read with the scenario (its file read and projected once) and "
                                        "cannot be set by a sweep: give it in the scenario, one sweep per boundary file");
  }
}

class BoundaryFile : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!field::reads_boundary_files()) GTEST_SKIP() << "built without GDAL";
    // A directory of this test's own: ctest runs each test in a process of its own, in parallel.
    dir_ = std::filesystem::temp_directory_path() /
           fmt::format("tillsim_boundary_{}_{}", ::getpid(), ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  std::filesystem::path dir_;
};

std::string geojson(const std::string& ring, const std::string& name = "plot", const std::string& crs = "") {
  return R"({"type": "FeatureCollection", )" + crs + R"("features": [{"type": "Feature", "properties": {"name": ")" + name +
         R"("}, "geometry": {"type": "Polygon", "coordinates": [)" + ring + "]}}]}";
}

TEST_F(BoundaryFile, ALongitudeLatitudePolygonIsProjectedToItsUtmZone) {
  // 0.001° × 0.001° at 127.0°E, 37.5°N (UTM zone 52N, central meridian 129°E). By hand, on the
  // WGS 84 ellipsoid (a = 6378137 m, e² = 0.00669438): W = √(1 − e² sin²φ) = 0.9987584,
  // N = a/W = 6 386 066 m, M = a(1 − e²)/W³ = 6 359 656 m; the cell is N cosφ Δλ = 88.428 m wide
  // and M Δφ = 110.998 m long, 9815.3 m² on the ground. UTM's scale there, k = 0.9996 (1 +
  // (Δλ₀ cosφ)²/2) with Δλ₀ = 2° = 0.034907 rad, is 0.999983, so the projected area is
  // 9815.3 · k² = 9814.97 m².
  const std::string path = write("f.geojson", geojson("[[127.0, 37.5], [127.001, 37.5], [127.001, 37.501], [127.0, 37.501], [127.0, 37.5]]"));
  const auto b = field::read_boundary_file(path, "", "");
  EXPECT_EQ(b.crs, "EPSG:32652");
  ASSERT_EQ(b.vertices_m.size(), 4u);
  double twice = 0;
  for (std::size_t k = 0; k < 4; ++k) twice += b.vertices_m[k].x() * b.vertices_m[(k + 1) % 4].y() - b.vertices_m[(k + 1) % 4].x() * b.vertices_m[k].y();
  EXPECT_NEAR(twice / 2, 9814.97, 9814.97 * 1e-3);
  EXPECT_EQ(b.feature, path + ": feature 'plot'");
  // Local metres start at the whole metre below the south-west corner.
  for (const auto& p : b.vertices_m) EXPECT_GE(p.minCoeff(), 0.0);
}

TEST_F(BoundaryFile, AProjectedRectangleRunsAsTheRectangle) {
  // A 50 m × 200 m rectangle in UTM 52N coordinates, named by the file's (old-style) crs member.
  const std::string crs = R"("crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32652"}}, )";
  write("utm.geojson",
        geojson("[[300000, 4150000], [300050, 4150000], [300050, 4150200], [300000, 4150200], [300000, 4150000]]", "north plot", crs));
  write("s.yaml", paper("boundary_file: utm.geojson, boundary_feature: north plot"));
  const Scenario s = load_file((dir_ / "s.yaml").string());
  EXPECT_EQ(s.field.boundary_crs, "EPSG:32652");
  EXPECT_NEAR(s.field.width_m, 50, 1e-6);
  EXPECT_NEAR(s.field.length_m, 200, 1e-6);
  EXPECT_EQ(s.field.boundary_origin_m, Eigen::Vector2d(300000, 4150000));
  const auto sides = run::simulate(load_string(paper("length_m: 200, width_m: 50"), "sides.yaml"));
  EXPECT_NEAR(run::simulate(s).result().total_s, sides.result().total_s, 1e-6);
}

TEST_F(BoundaryFile, AnOverrideOfTheCrsOrTheFeatureReadsTheFileAgain) {
  // The shipped GeoJSON example (UTM 52N) projected to the Korean central belt (EPSG:5186)
  // instead: the CRS as run is the override's, and its corners move to that CRS's metres.
  const std::string src = std::string(TILLSIM_SOURCE_DIR) + "/scenarios/examples/boundary_file.yaml";
  const Scenario utm = load_file(src);
  const Scenario korea = load_file(src, {parse_override("field.crs=EPSG:5186")});
  EXPECT_EQ(utm.field.boundary_crs, "EPSG:32652");
  EXPECT_EQ(korea.field.boundary_crs, "EPSG:5186");
  EXPECT_GT((korea.field.boundary_origin_m - utm.field.boundary_origin_m).norm(), 1000.0);
  EXPECT_NEAR(korea.field.length_m, 250, 0.5);  // the same plot, to the scale of another projection
  // A feature the file does not hold is the override's error.
  try {
    (void)load_file(src, {parse_override("field.boundary_feature=south plot")});
    ADD_FAILURE() << "no UsageError";
  } catch (const core::UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--set field.boundary_feature=south plot: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no feature has the name 'south plot'"), std::string::npos) << e.what();
  }
}

TEST_F(BoundaryFile, EveryFileProblemNamesTheFileAndTheFeature) {
  const std::string hole = R"({"type": "Feature", "properties": {"name": "pond"}, "geometry": {"type": "Polygon", "coordinates": [)"
                           R"([[0, 0], [100, 0], [100, 100], [0, 100], [0, 0]], [[40, 40], [60, 40], [60, 60], [40, 40]]]}})";
  write("hole.geojson", R"({"type": "FeatureCollection", "features": [)" + hole + "]}");
  write("bow.geojson", geojson("[[127.0, 37.5], [127.001, 37.501], [127.001, 37.5], [127.0, 37.501], [127.0, 37.5]]"));
  write("none.txt", "not a vector file");
  const auto error_of = [&](const std::string& field) {
    write("s.yaml", paper(field));
    try {
      (void)load_file((dir_ / "s.yaml").string());
    } catch (const core::InputError& e) {
      std::string all;
      for (const auto& x : e.diagnostics()) all += x.str() + "\n";
      return all;
    }
    return std::string("no error");
  };
  const std::string s = (dir_ / "s.yaml").string(), d = dir_.string();
  EXPECT_EQ(error_of("boundary_file: hole.geojson"),
            fmt::format("{}:2:24: field.boundary_file: {}/hole.geojson: feature 'pond': has 1 hole (obstacles inside the field); "
                        "tillsim does not plan around obstacles: give the outer boundary only, without its inner rings\n",
                        s, d));
  const std::string bow = error_of("boundary_file: bow.geojson");
  EXPECT_EQ(bow.rfind(fmt::format("{}:2:24: field.boundary_file: {}/bow.geojson: feature 'plot': vertex ", s, d), 0), 0u) << bow;
  EXPECT_NE(bow.find("): the boundary is not a simple polygon: Self-intersection at ("), std::string::npos) << bow;
  EXPECT_EQ(error_of("boundary_file: hole.geojson, boundary_feature: field 9"),
            fmt::format("{}:2:24: field.boundary_file: {}/hole.geojson: no feature has the name 'field 9'\n", s, d));
  EXPECT_NE(error_of("boundary_file: none.txt").find("none.txt: GDAL cannot read it as a vector file"), std::string::npos);
  EXPECT_NE(error_of("boundary_file: missing.geojson").find("missing.geojson: GDAL cannot read it"), std::string::npos);
}

}  // namespace
}  // namespace tillsim::scenario

#ifdef TILLSIM_TEST_GDAL
namespace tillsim::scenario {
namespace {

TEST_F(BoundaryFile, PathGeoJsonReadsBackWithGdalOntoTheFieldItCameFrom) {
  // The shipped GeoJSON example: a 35 m × 250 m plot at (331200, 4152400) in UTM 52N. Its
  // path.geojson is in longitude/latitude; read back with GDAL and projected to the same zone, the
  // boundary is the file's corners again (to the 1e-9° of the output, about 0.1 mm), and it holds
  // one feature per operation after the boundary.
  const std::string src = std::string(TILLSIM_SOURCE_DIR) + "/scenarios/examples/boundary_file.yaml";
  const Scenario s = load_file(src);
  const auto r = run::simulate(s);
  const std::string path = write("path.geojson", report::path_geojson(s.field, r.result()));
  const auto back = field::read_boundary_file(path, "", "EPSG:32652");
  ASSERT_EQ(back.vertices_m.size(), 4u);
  const std::vector<Eigen::Vector2d> corners{{331200, 4152400}, {331235, 4152400}, {331235, 4152650}, {331200, 4152650}};
  for (std::size_t k = 0; k < 4; ++k) EXPECT_LT((back.vertices_m[k] + back.origin_m - corners[k]).norm(), 1e-3) << k;

  GDALAllRegister();
  std::unique_ptr<GDALDataset> ds(GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr));
  ASSERT_TRUE(ds);
  OGRLayer* layer = ds->GetLayer(0);
  EXPECT_EQ(layer->GetFeatureCount(), static_cast<GIntBig>(r.result().plan.ops.size() + 1));
  layer->ResetReading();
  std::unique_ptr<OGRFeature> boundary(layer->GetNextFeature());
  EXPECT_STREQ(boundary->GetFieldAsString("kind"), "boundary");
  std::unique_ptr<OGRFeature> first(layer->GetNextFeature());
  EXPECT_STREQ(first->GetFieldAsString("kind"), "work");
  EXPECT_EQ(wkbFlatten(first->GetGeometryRef()->getGeometryType()), wkbLineString);
  // Arcs are drawn by points at most 0.25 m apart: a turn's line has many more than its ends.
  std::unique_ptr<OGRFeature> turn(layer->GetNextFeature());
  EXPECT_STREQ(turn->GetFieldAsString("kind"), "turn");
  EXPECT_GT(turn->GetGeometryRef()->toLineString()->getNumPoints(), 20);
}

}  // namespace
}  // namespace tillsim::scenario
#endif
