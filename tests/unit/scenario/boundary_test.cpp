// A field given by its boundary: the rectangle as a polygon equals the rectangle by its sides,
// boundary files are read and projected, and every bad boundary is a located error.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/stat.h>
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
       "s.yaml:2:54: field.boundary_m[2]: must be a point [x, y] of two finite numbers of at most 10000000 m in size (got [50, x])"},
      // A coordinate out of range or not a number is its vertex's error (it was the whole list's, "got 4 points").
      {"boundary_m: [[0, 0], [1e8, 0], [50, 200], [0, 200]]",
       "s.yaml:2:45: field.boundary_m[1]: must be a point [x, y] of two finite numbers of at most 10000000 m in size (got [1e8, 0])"},
      {"boundary_m: [[0, 0], [.nan, 0], [50, 200], [0, 200]]",
       "s.yaml:2:45: field.boundary_m[1]: must be a point [x, y] of two finite numbers of at most 10000000 m in size (got [.nan, 0])"},
      // Vertices on one line: GEOS called it a self-intersection "where edges 0 and 1 meet", which every ring's neighbours do.
      {"boundary_m: [[0, 0], [50, 0], [100, 0]]",
       "s.yaml:2:24: field.boundary_m: the boundary encloses 0 m²: its vertices all lie on one line"},
      // Vertex 3, (50, 0), lies on edge 0 from (0, 0) to (100, 0).
      {"boundary_m: [[0, 0], [100, 0], [100, 100], [50, 0], [0, 100]]",
       "s.yaml:2:67: field.boundary_m[3]: the boundary is not a simple polygon: Ring Self-intersection at (50, 0), where vertex 3 "
       "touches edge 0"},
      // A spike: edge 1 runs back from (100, 0) to (50, 0) along edge 0.
      {"boundary_m: [[0, 0], [100, 0], [50, 0], [50, 50]]",
       "s.yaml:2:45: field.boundary_m[1]: the boundary is not a simple polygon: Self-intersection at (100, 0), where edges 0 and 1 "
       "overlap"},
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
  /// Every diagnostic of the paper's scenario with `field` (written as s.yaml here), one a line.
  std::string error_of(const std::string& field) {
    write("s.yaml", paper(field));
    try {
      (void)load_file((dir_ / "s.yaml").string());
    } catch (const core::InputError& e) {
      std::string all;
      for (const auto& x : e.diagnostics()) all += x.str() + "\n";
      return all;
    }
    return "no error";
  }
  /// The start of a diagnostic at field.boundary_file (2:24) naming the file `name` of this folder.
  std::string at_file(const std::string& name) const {
    return fmt::format("{}:2:24: field.boundary_file: {}: ", (dir_ / "s.yaml").string(), (dir_ / name).string());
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
  EXPECT_EQ(error_of("boundary_file: none.txt"), at_file("none.txt") + "is not a vector file of a format tillsim reads (GeoJSON, "
                                                                          "Shapefile, GeoPackage, KML, CSV with a WKT column, FlatGeobuf, GPX)\n");
}

TEST_F(BoundaryFile, AFileThatCannotBeOpenedGivesTheSystemsReason) {
  // It was "GDAL cannot read it as a vector file (no reason given)" for each; now tillsim opens it
  // by the rule of every input file (core::input_file_problem) and says what the system says.
  std::filesystem::create_directories(dir_ / "folder");
  std::filesystem::create_symlink(dir_ / "loop_b", dir_ / "loop_a");
  std::filesystem::create_symlink(dir_ / "loop_a", dir_ / "loop_b");
  ASSERT_EQ(::mkfifo((dir_ / "fifo.geojson").c_str(), 0600), 0);
  EXPECT_EQ(error_of("boundary_file: missing.geojson"), at_file("missing.geojson") + "cannot open: No such file or directory\n");
  EXPECT_EQ(error_of("boundary_file: folder"), at_file("folder") + "cannot open: is a directory, not a file\n");
  EXPECT_EQ(error_of("boundary_file: loop_a"), at_file("loop_a") + "cannot open: Too many levels of symbolic links\n");
  EXPECT_EQ(error_of("boundary_file: fifo.geojson"), at_file("fifo.geojson") + "cannot open: is a FIFO (named pipe), not a regular file\n");
  // URLs and GDAL's virtual file systems are not local files (they made requests, or read standard input).
  const std::string s = (dir_ / "s.yaml").string();
  EXPECT_EQ(error_of("boundary_file: /vsistdin/"),
            s + ":2:24: field.boundary_file: /vsistdin/: names one of GDAL's virtual file systems; tillsim reads local files only "
                "(give the file's path)\n");
  EXPECT_EQ(error_of("boundary_file: /vsicurl/http://127.0.0.1:9/f.geojson"),
            s + ":2:24: field.boundary_file: /vsicurl/http://127.0.0.1:9/f.geojson: names one of GDAL's virtual file systems; tillsim "
                "reads local files only (give the file's path)\n");
  try {
    (void)field::read_boundary_file("http://127.0.0.1:9/f.geojson", "", "");
    ADD_FAILURE() << "a URL read";
  } catch (const field::BoundaryFileError& e) {
    EXPECT_STREQ(e.what(), "http://127.0.0.1:9/f.geojson: is a URL; tillsim reads local files only (download it and give its path)");
  }
}

TEST_F(BoundaryFile, ALongitudeOutOfRangeIsItsVertexsError) {
  // 400.03° is 40.03° again to PROJ, but the UTM zone was taken from the number as written
  // (zone 97 clamped to 60): the area came out 17 494 m² for 12 358 m².
  const auto ring = [](double lon) {
    return fmt::format("[[{0}, 37.5], [{1}, 37.5], [{1}, 37.501], [{0}, 37.501], [{0}, 37.5]]", lon, lon + 0.0015);
  };
  write("f.geojson", geojson(ring(40.03)));
  EXPECT_EQ(error_of("boundary_file: f.geojson"), "no error");
  write("f.geojson", geojson(ring(400.03)));
  EXPECT_EQ(error_of("boundary_file: f.geojson"),
            at_file("f.geojson") + "feature 'plot': vertex 0 (400.03, 37.5) is not a longitude and latitude: a longitude lies within "
                                   "[-180°, 180°] and a latitude within [-90°, 90°]\n");
  write("f.geojson", geojson("[[40.03, 37.5], [40.04, 37.5], [40.04, 97.5], [40.03, 37.5]]"));
  EXPECT_EQ(error_of("boundary_file: f.geojson"),
            at_file("f.geojson") + "feature 'plot': vertex 2 (40.04, 97.5) is not a longitude and latitude: a longitude lies within "
                                   "[-180°, 180°] and a latitude within [-90°, 90°]\n");
}

TEST_F(BoundaryFile, ARingThatIsNotClosedIsRefusedNamingItsEnds) {
  // GDAL accepts it with a warning to no one; the message was "has no centroid".
  write("f.geojson", geojson("[[127.0, 37.5], [127.001, 37.5], [127.001, 37.501], [127.0, 37.501]]"));
  EXPECT_EQ(error_of("boundary_file: f.geojson"),
            at_file("f.geojson") + "feature 'plot': its outer ring is not closed: its last vertex 3 (127, 37.501) is not its first "
                                   "(127, 37.5) again (a ring ends where it starts)\n");
}

TEST_F(BoundaryFile, WhatIsNoPolygonIsNamedFeatureByFeature) {
  // All three were "holds no polygon".
  write("wkt.csv", "id,WKT\n1,\"POLYGON ((0 0, 50 0, 50\"\n");
  write("gc.csv", "id,WKT\n1,\"GEOMETRYCOLLECTION (POLYGON ((0 0, 50 0, 50 200, 0 200, 0 0)))\"\n");
  write("points.geojson", R"({"type": "FeatureCollection", "features": [)"
                          R"({"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [1, 2]}}, )"
                          R"({"type": "Feature", "properties": {}, "geometry": null}]})");
  write("empty.geojson", R"({"type": "FeatureCollection", "features": []})");
  EXPECT_EQ(error_of("boundary_file: wkt.csv"), at_file("wkt.csv") + "holds no polygon: feature 0 of layer 'wkt' has a geometry GDAL "
                                                                     "cannot read (Unsupported WKB type 0)\n");
  EXPECT_EQ(error_of("boundary_file: gc.csv"), at_file("gc.csv") + "holds no polygon: feature 0 of layer 'gc' is a geometry collection "
                                                                   "of 1 geometry; a field is one polygon (give the polygon itself)\n");
  EXPECT_EQ(error_of("boundary_file: points.geojson"),
            at_file("points.geojson") + "holds no polygon: feature 0 of layer 'points' is a Point, not a polygon; feature 1 of layer "
                                        "'points' has no geometry\n");
  EXPECT_EQ(error_of("boundary_file: empty.geojson"), at_file("empty.geojson") + "holds no feature\n");
  // A triangle is the polygon it is: 50 m × 200 m / 2 = 5000 m² (the file has no CRS: metres).
  write("tri.csv", "id,WKT\n1,\"TRIANGLE ((0 0, 50 0, 50 200, 0 0))\"\n");
  const auto tri = field::read_boundary_file((dir_ / "tri.csv").string(), "", "");
  EXPECT_EQ(tri.vertices_m.size(), 3u);
  EXPECT_EQ(field::signed_area_m2(tri.vertices_m), 5000.0);
}

TEST_F(BoundaryFile, TwoFeaturesOfTheNameAskedForAreAnErrorAndAnEmptyNameIsNoName) {
  // The first was used silently; an empty boundary_feature took the file's first polygon.
  const std::string plot = R"({"type": "Feature", "properties": {"name": "a"}, "geometry": {"type": "Polygon", "coordinates": )"
                           R"([[[127.0, 37.5], [127.001, 37.5], [127.001, 37.501], [127.0, 37.5]]]}})";
  write("two.geojson", R"({"type": "FeatureCollection", "features": [)" + plot + ", " + plot + "]}");
  EXPECT_EQ(error_of("boundary_file: two.geojson, boundary_feature: a"),
            at_file("two.geojson") + "feature 0 of layer 'two' and feature 1 of layer 'two' both have the name 'a' "
                                     "(field.boundary_feature): give each feature a name of its own\n");
  // Without a name asked for, the first polygon is the field, as documented.
  EXPECT_EQ(error_of("boundary_file: two.geojson"), "no error");
  EXPECT_EQ(error_of("boundary_file: two.geojson, boundary_feature: ''"),
            fmt::format("{}:2:52: field.boundary_feature: must be the name of a feature of the boundary file, of at most 1000 bytes "
                        "(got no value)\n",
                        (dir_ / "s.yaml").string()));
  // So is an empty field.crs, which stood for the centroid's UTM zone.
  EXPECT_EQ(error_of("boundary_file: two.geojson, crs: ''"),
            fmt::format("{}:2:52: field.crs: must be a projected CRS GDAL knows (EPSG:5186, WKT, PROJ), of at most 1000 bytes (got no "
                        "value)\n",
                        (dir_ / "s.yaml").string()));
}

TEST_F(BoundaryFile, ACrsMemberGdalCannotReadIsAnError) {
  // GDAL took an unknown crs as WGS 84: coordinates in metres came out at "latitude 4.5e+06°".
  const auto with_crs = [](const std::string& crs) {
    return geojson("[[331200, 4152400], [331235, 4152400], [331235, 4152650], [331200, 4152650], [331200, 4152400]]", "plot",
                   R"("crs": )" + crs + ", ");
  };
  write("f.geojson", with_crs(R"({"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::999999"}})"));
  EXPECT_EQ(error_of("boundary_file: f.geojson"),
            at_file("f.geojson") + "its crs member names 'urn:ogc:def:crs:EPSG::999999', which is not a CRS GDAL knows (GDAL would take "
                                   "the coordinates as WGS 84 longitude/latitude)\n");
  write("f.geojson", with_crs(R"({"type": "EPSG", "properties": {"code": 32652}})"));
  EXPECT_EQ(error_of("boundary_file: f.geojson"), "no error");
}

/// A TCP port on the loopback that listens and never answers: whether anything connected to it.
class Listener {
 public:
  Listener() {
    fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&a), len) != 0 || ::listen(fd_, 8) != 0 ||
        ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0)
      ADD_FAILURE() << "no listening socket";
    port_ = ntohs(a.sin_port);
  }
  ~Listener() { ::close(fd_); }
  [[nodiscard]] int port() const { return port_; }
  /// Whether a connection is waiting (accept on a non-blocking socket: no waiting here).
  [[nodiscard]] bool connected() const {
    const int c = ::accept(fd_, nullptr, nullptr);
    if (c >= 0) ::close(c);
    return c >= 0;
  }

 private:
  int fd_ = -1;
  int port_ = 0;
};

TEST_F(BoundaryFile, NothingIsFetchedFromTheNetwork) {
  // A GeoJSON crs of type link made GDAL fetch its href (and, answered, accept the file as WGS 84).
  // A short GDAL timeout keeps a return of that bug from hanging the test: it fails on the connection.
  ::setenv("GDAL_HTTP_TIMEOUT", "2", 1);
  const Listener server;
  const std::string url = fmt::format("http://127.0.0.1:{}/crs", server.port());
  write("f.geojson", geojson("[[127.0, 37.5], [127.001, 37.5], [127.001, 37.501], [127.0, 37.501], [127.0, 37.5]]", "plot",
                             R"("crs": {"type": "link", "properties": {"href": ")" + url + R"(", "type": "ogcwkt"}}, )"));
  EXPECT_EQ(error_of("boundary_file: f.geojson"),
            at_file("f.geojson") + "its crs member is of type 'link'; tillsim reads a crs of type 'name' "
                                   "(\"urn:ogc:def:crs:EPSG::32652\") or 'epsg' (a link would be fetched from the network)\n");
  // field.crs as a URL, and a file, are no CRS given as text.
  write("g.geojson", geojson("[[127.0, 37.5], [127.001, 37.5], [127.001, 37.501], [127.0, 37.501], [127.0, 37.5]]"));
  EXPECT_EQ(error_of("boundary_file: g.geojson, crs: '" + url + "'"),
            at_file("g.geojson") + "field.crs '" + url + "' is not a CRS GDAL knows\n");
  EXPECT_FALSE(server.connected());
}

TEST_F(BoundaryFile, AProjectionThatScalesTheAreaIsWarnedOf) {
  // 0.0015° × 0.001° at 40.03°E, 37.5°N. Web Mercator (EPSG:3857) puts ellipsoidal latitudes on
  // a sphere of radius a: its area scale is k_x k_y = (1 − e² sin²φ)² / ((1 − e²) cos²φ), at
  // φ = 37.5005° (e² = 0.00669438) 1.5916: +59.2 %. The field's own UTM zone, 37N (EPSG:32637),
  // 1.03° east of its central meridian, scales it by k² = (0.9996 (1 + (Δλ cosφ)²/2))² = 0.9994:
  // no warning.
  write("f.geojson", geojson("[[40.03, 37.5], [40.0315, 37.5], [40.0315, 37.501], [40.03, 37.501], [40.03, 37.5]]"));
  write("s.yaml", paper("boundary_file: f.geojson"));
  const Scenario own = load_file((dir_ / "s.yaml").string());
  EXPECT_EQ(own.field.boundary_crs, "EPSG:32637");
  EXPECT_TRUE(warnings(own).empty());
  // By hand (as in the test above, at φ = 37.5005°): N cosφ Δλ = 132.637 m by M Δφ = 110.987 m, 14 721 m².
  EXPECT_NEAR(own.field.boundary_ground_area_m2, 14721, 15);
  write("s.yaml", paper("boundary_file: f.geojson, crs: 'EPSG:3857'"));
  const Scenario mercator = load_file((dir_ / "s.yaml").string());
  EXPECT_NEAR(mercator.field.boundary_area_ratio, 1.5916, 1e-3);
  ASSERT_EQ(warnings(mercator).size(), 1u);
  EXPECT_EQ(warnings(mercator)[0].rfind("warning: field.crs: EPSG:3857 scales the field's area by +59.2% where it lies (", 0), 0u)
      << warnings(mercator)[0];
  // A UTM zone 12 zones (72°) away.
  write("s.yaml", paper("boundary_file: f.geojson, crs: 'EPSG:32652'"));
  EXPECT_EQ(warnings(load_file((dir_ / "s.yaml").string())).size(), 1u);
  write("s.yaml", paper("boundary_file: f.geojson, crs: 'EPSG:32637'"));
  EXPECT_TRUE(warnings(load_file((dir_ / "s.yaml").string())).empty());
  // A CRS in feet gave feet as metres (an area 10.76 times too small): refused.
  EXPECT_EQ(error_of("boundary_file: f.geojson, crs: 'EPSG:2227'"),
            at_file("f.geojson") + "field.crs 'EPSG:2227' measures in US survey foot (0.30480061 m), not in metres\n");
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

TEST_F(BoundaryFile, AShapefilesPrjThatGdalCannotReadIsAnError) {
  // A 35 m × 250 m rectangle in UTM 52N, written by GDAL with its .prj.
  GDALAllRegister();
  const std::string shp = (dir_ / "plot.shp").string();
  {
    std::unique_ptr<GDALDataset> ds(
        GetGDALDriverManager()->GetDriverByName("ESRI Shapefile")->Create(shp.c_str(), 0, 0, 0, GDT_Unknown, nullptr));
    ASSERT_TRUE(ds);
    OGRSpatialReference utm;
    utm.importFromEPSG(32652);
    OGRLayer* layer = ds->CreateLayer("plot", &utm, wkbPolygon, nullptr);
    OGRFieldDefn name("name", OFTString);
    ASSERT_EQ(layer->CreateField(&name), OGRERR_NONE);
    std::unique_ptr<OGRFeature> f(OGRFeature::CreateFeature(layer->GetLayerDefn()));
    f->SetField("name", "plot");
    OGRGeometry* g = nullptr;
    OGRGeometryFactory::createFromWkt("POLYGON ((331200 4152400, 331235 4152400, 331235 4152650, 331200 4152650, 331200 4152400))",
                                      nullptr, &g);
    f->SetGeometryDirectly(g);
    ASSERT_EQ(layer->CreateFeature(f.get()), OGRERR_NONE);
  }
  EXPECT_EQ(field::read_boundary_file(shp, "", "").crs, "EPSG:32652");
  // A .prj GDAL cannot read left the layer without a CRS: the UTM metres were taken as local
  // metres, silently (here they happen to be metres; longitudes would not be).
  std::ofstream(dir_ / "plot.prj") << "this is no coordinate reference system";
  EXPECT_EQ(error_of("boundary_file: plot.shp"),
            fmt::format("{}:2:24: field.boundary_file: {}: is not a coordinate reference system GDAL can read (without it the "
                        "boundary's coordinates would be taken as metres as they stand): give the .prj its data source wrote, or "
                        "remove it\n",
                        (dir_ / "s.yaml").string(), (dir_ / "plot.prj").string()));
  // A sidecar that is no regular file is refused before GDAL opens anything (a FIFO blocked it).
  std::filesystem::remove(dir_ / "plot.prj");
  ASSERT_EQ(::mkfifo((dir_ / "plot.prj").c_str(), 0600), 0);
  EXPECT_EQ(error_of("boundary_file: plot.shp"),
            fmt::format("{}:2:24: field.boundary_file: {}: cannot open: is a FIFO (named pipe), not a regular file (GDAL reads the files "
                        "beside {} that share its name)\n",
                        (dir_ / "s.yaml").string(), (dir_ / "plot.prj").string(), shp));
}

}  // namespace
}  // namespace tillsim::scenario
#endif
