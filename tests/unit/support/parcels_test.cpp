// The seeded parcels of tests/support/parcels.hpp: what they promise the tests that run on them.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/parcels.hpp"
#include "tillsim/field/boundary_file.hpp"
#include "tillsim/field/field.hpp"
#include "tillsim/field/region.hpp"

namespace parcels {
// A kind by its name in test names and messages (gtest prints the bytes otherwise).
void PrintTo(Kind kind, std::ostream* os) { *os << name(kind); }
}  // namespace parcels

namespace {

namespace field = tillsim::field;
using Eigen::Vector2d;
using parcels::Kind;
using parcels::ObstacleKind;
using parcels::Polygon;

constexpr int kSeeds = 200;
constexpr double kPi = 3.14159265358979323846;

double ring_distance(const Polygon& a, const Polygon& b) {
  double d = INFINITY;
  for (int pass = 0; pass < 2; ++pass) {
    const Polygon& p = pass ? b : a;
    const Polygon& q = pass ? a : b;
    for (const auto& v : p)
      for (std::size_t k = 0; k < q.size(); ++k) d = std::min(d, field::point_segment(v, q[k], q[(k + 1) % q.size()]));
  }
  return d;
}

/// Interior angle at vertex k, degrees, of a ring of either orientation.
double interior_deg(const Polygon& v, std::size_t k) {
  const std::size_t n = v.size();
  const Vector2d e1 = v[k] - v[(k + n - 1) % n], e2 = v[(k + 1) % n] - v[k];
  const double turn = std::atan2(e1.x() * e2.y() - e1.y() * e2.x(), e1.dot(e2)) * 180.0 / kPi;
  return 180.0 - (field::signed_area_m2(v) > 0 ? turn : -turn);
}

/// The convex hull (Andrew's monotone chain), counter-clockwise.
Polygon hull(Polygon p) {
  std::sort(p.begin(), p.end(), [](const Vector2d& a, const Vector2d& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  Polygon h(2 * p.size());
  std::size_t k = 0;
  const auto turn = [](const Vector2d& o, const Vector2d& a, const Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && turn(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && turn(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

std::string text_of(const parcels::Parcel& p) {
  std::string s;
  for (const auto& v : p.outer) s += fmt::format("{:a} {:a}\n", v.x(), v.y());
  for (const auto& ob : p.obstacles)
    for (const auto& v : ob.ring) s += fmt::format("o {:a} {:a}\n", v.x(), v.y());
  return s;
}

TEST(Parcels, TheSameSeedGivesTheSameParcelAndTheSameFileToTheBit) {
  for (const Kind kind : parcels::kinds())
    for (std::uint64_t seed : {0ULL, 7ULL, 123456789ULL}) {
      const auto a = parcels::generate(seed, kind), b = parcels::generate(seed, kind);
      EXPECT_EQ(text_of(a), text_of(b)) << parcels::name(kind) << " seed " << seed;
      if (!field::reads_boundary_files()) continue;
      EXPECT_EQ(parcels::geojson(a).text, parcels::geojson(b).text) << parcels::name(kind) << " seed " << seed;
      EXPECT_NE(text_of(a), text_of(parcels::generate(seed + 1, kind))) << parcels::name(kind) << " seed " << seed;
    }
}

TEST(Parcels, AnyIsTheKindItPicksWithTheSameSeed) {
  std::set<Kind> seen;
  for (int seed = 0; seed < kSeeds; ++seed) {
    const auto a = parcels::generate(seed, Kind::any);
    ASSERT_NE(a.kind, Kind::any);
    seen.insert(a.kind);
    EXPECT_EQ(text_of(a), text_of(parcels::generate(seed, a.kind))) << "seed " << seed;
  }
  EXPECT_EQ(seen.size(), parcels::kinds().size());
}

TEST(Parcels, NoObstaclesLeavesTheOuterRingAsItWas) {
  parcels::Options none;
  none.obstacles = false;
  int with = 0;
  for (int seed = 0; seed < 40; ++seed) {
    const auto a = parcels::generate(seed, Kind::rectangle), b = parcels::generate(seed, Kind::rectangle, none);
    EXPECT_TRUE(b.obstacles.empty());
    EXPECT_EQ(a.outer, b.outer) << "seed " << seed;
    with += !a.obstacles.empty();
  }
  EXPECT_GT(with, 0);  // the comparison compared parcels that had obstacles
}

class EveryKind : public ::testing::TestWithParam<Kind> {};

// Every promise of parcels.hpp on 200 seeds of each kind.
TEST_P(EveryKind, PassesTillsimsBoundaryCheckWithinItsBoundsOn200Seeds) {
  const Kind kind = GetParam();
  const parcels::Options o;
  int clockwise = 0, with_obstacles = 0, with_snapped = 0;
  for (int seed = 0; seed < kSeeds; ++seed) {
    const auto p = parcels::generate(seed, kind);
    const std::string at = fmt::format("{} seed {}", parcels::name(kind), seed);
    ASSERT_EQ(p.kind, kind);
    // Simple and valid, as tillsim takes a field.
    const auto problems = field::check_boundary(p.outer);
    ASSERT_TRUE(problems.empty()) << at << ": " << problems.front().message;
    const double area = std::abs(field::signed_area_m2(p.outer));
    EXPECT_GE(area, o.min_area_m2 * 0.999) << at;
    EXPECT_LE(area, o.max_area_m2 * 1.001) << at;
    clockwise += field::signed_area_m2(p.outer) < 0;

    // Spacing along the boundary, before the noise, within the parcel's range and 0.3–3 m: a chord
    // is shorter than its arc by s²/(24 r²), 1.5e-4 of 0.3 m on a 5 m fillet (by hand).
    ASSERT_EQ(p.exact.size(), p.outer.size());
    EXPECT_GE(p.spacing_min_m, 0.3);
    EXPECT_LE(p.spacing_max_m, 3.0);
    EXPECT_GE(p.spacing_max_m, 2 * p.spacing_min_m);
    double largest_noise = 0;
    bool snapped = false;
    for (std::size_t k = 0; k < p.exact.size(); ++k) {
      const double gap = (p.exact[(k + 1) % p.exact.size()] - p.exact[k]).norm();
      EXPECT_GE(gap, p.spacing_min_m * (1 - 2e-4)) << at << " vertex " << k;
      EXPECT_LE(gap, p.spacing_max_m * (1 + 1e-9)) << at << " vertex " << k;
      const Vector2d noise = p.outer[k] - p.exact[k];
      EXPECT_LE(noise.cwiseAbs().maxCoeff(), o.noise_m) << at << " vertex " << k;
      largest_noise = std::max(largest_noise, noise.cwiseAbs().maxCoeff());
      snapped |= noise.x() == 0 && noise.y() == 0;
    }
    // Uniform ±5 cm on each of 2 × 100 coordinates or more: the largest below 4.5 cm has chance 0.9^200.
    EXPECT_GT(largest_noise, 0.045) << at;
    with_snapped += snapped;

    // No corner sharper than 35°; no part narrower than 20 m (10 m off all round leaves one piece).
    for (std::size_t k = 0; k < p.exact.size(); ++k) ASSERT_GE(interior_deg(p.exact, k), 35.0) << at << " vertex " << k;
    const auto core = field::Region(p.outer).inset(9.9).polygons();
    EXPECT_EQ(core.size(), 1u) << at;

    // The kind's own shape.
    double most_reflex = 0;
    for (std::size_t k = 0; k < p.exact.size(); ++k) most_reflex = std::max(most_reflex, interior_deg(p.exact, k));
    switch (kind) {
      case Kind::rectangle:
      case Kind::trapezoid:
      case Kind::rounded_corner:
        EXPECT_EQ(p.corners, 4) << at;
        EXPECT_LT(most_reflex, 180.0 + 1e-6) << at;  // convex
        break;
      case Kind::curved_side: EXPECT_EQ(p.corners, 4) << at; break;
      case Kind::l_shape:
        EXPECT_EQ(p.corners, 6) << at;
        EXPECT_NEAR(most_reflex, 270.0, 1e-6) << at;
        break;
      case Kind::u_shape: {
        EXPECT_EQ(p.corners, 8) << at;
        EXPECT_NEAR(most_reflex, 270.0, 1e-6) << at;
        // The gap, the hull less the parcel, holds a disc of three implement widths.
        const auto gap = field::Region(hull(p.exact)).minus(field::Region(p.exact)).inset(1.5 * o.implement_width_m - 0.01);
        EXPECT_FALSE(gap.empty()) << at;
        break;
      }
      case Kind::reflex_corner:
        EXPECT_EQ(p.corners, 5) << at;
        EXPECT_GE(most_reflex, 195.0) << at;
        EXPECT_LE(most_reflex, 240.0) << at;
        break;
      case Kind::irregular:
        EXPECT_GE(p.corners, 5) << at;
        EXPECT_LE(p.corners, 8) << at;
        break;
      case Kind::any: FAIL();
    }

    // Obstacles: inside, 25 m from the boundary and from each other, each ring valid.
    EXPECT_LE(p.obstacles.size(), 3u) << at;
    with_obstacles += !p.obstacles.empty();
    const field::Boundary outer(p.outer);
    for (std::size_t i = 0; i < p.obstacles.size(); ++i) {
      const auto& ob = p.obstacles[i];
      EXPECT_TRUE(field::check_boundary(ob.ring).empty()) << at << " obstacle " << i;
      for (const auto& v : ob.ring) EXPECT_TRUE(outer.contains(v)) << at << " obstacle " << i;
      EXPECT_GE(ring_distance(ob.ring, p.outer), o.obstacle_margin_m) << at << " obstacle " << i;
      for (std::size_t j = 0; j < i; ++j)
        EXPECT_GE(ring_distance(ob.ring, p.obstacles[j].ring), o.obstacle_margin_m) << at << " obstacles " << j << ", " << i;
    }
  }
  // Both orientations, and sometimes obstacles and snapped vertices (each a chance per parcel).
  EXPECT_GT(clockwise, kSeeds / 4);
  EXPECT_LT(clockwise, 3 * kSeeds / 4);
  EXPECT_GT(with_obstacles, 0);
  EXPECT_GT(with_snapped, 0);
}

INSTANTIATE_TEST_SUITE_P(Parcels, EveryKind, ::testing::ValuesIn(parcels::kinds()),
                         [](const auto& info) { return std::string(parcels::name(info.param)); });

TEST(Parcels, TheObstaclesAskedForAreTheOnesGivenOfTheirSizes) {
  parcels::Options o;
  o.min_area_m2 = o.max_area_m2 = 30000;
  o.obstacle_kinds = {ObstacleKind::pond, ObstacleKind::pylon, ObstacleKind::well};
  for (int seed = 0; seed < 20; ++seed) {
    const auto p = parcels::generate(seed, Kind::rectangle, o);
    ASSERT_EQ(p.obstacles.size(), 3u);
    const auto& pond = p.obstacles[0];
    EXPECT_EQ(pond.kind, ObstacleKind::pond);
    EXPECT_GE(pond.ring.size(), 16u);
    EXPECT_LE(pond.ring.size(), 32u);
    EXPECT_GE(pond.radius_m, 5.0);
    EXPECT_LE(pond.radius_m, 15.0);
    for (const auto& v : pond.exact) EXPECT_GE((v - pond.centre_m).norm(), 5.0 - 1e-9);  // each semi-axis 5–15 m
    // A 2 m square (4 m², sides 2 m), an octagon 1.5 m across (2√2 · 0.75² = 1.591 m²), by hand.
    const auto& pylon = p.obstacles[1];
    EXPECT_EQ(pylon.kind, ObstacleKind::pylon);
    ASSERT_EQ(pylon.exact.size(), 4u);
    EXPECT_NEAR(std::abs(field::signed_area_m2(pylon.exact)), 4.0, 1e-9);
    EXPECT_NEAR((pylon.exact[1] - pylon.exact[0]).norm(), 2.0, 1e-9);
    const auto& well = p.obstacles[2];
    EXPECT_EQ(well.kind, ObstacleKind::well);
    ASSERT_EQ(well.exact.size(), 8u);
    EXPECT_NEAR(std::abs(field::signed_area_m2(well.exact)), 2 * std::sqrt(2.0) * 0.75 * 0.75, 1e-9);
  }
}

TEST(Parcels, WhatCannotBeMadeIsRefusedNotBent) {
  parcels::Options crowded;
  crowded.min_area_m2 = crowded.max_area_m2 = 3000;  // a 0.3 ha rectangle is at most 55 m wide
  crowded.obstacle_kinds = {ObstacleKind::pond};
  EXPECT_THROW((void)parcels::generate(1, Kind::rectangle, crowded), std::runtime_error);
  parcels::Options small_u;
  small_u.min_area_m2 = small_u.max_area_m2 = 1000;  // arms of 25 m, a base of 25 m and a gap of 9 m need more
  EXPECT_THROW((void)parcels::generate(1, Kind::u_shape, small_u), std::runtime_error);
  for (const auto& change : std::vector<void (*)(parcels::Options&)>{
           [](parcels::Options& o) { o.min_area_m2 = 0; },
           [](parcels::Options& o) { o.max_area_m2 = o.min_area_m2 / 2; },
           [](parcels::Options& o) { o.max_spacing_m = 0.5; },  // below twice the smallest
           [](parcels::Options& o) { o.noise_m = -1; },
           [](parcels::Options& o) { o.corners = 4; },  // irregular: 5–8
           [](parcels::Options& o) { o.obstacle_kinds.assign(4, ObstacleKind::well); },
       }) {
    parcels::Options o;
    change(o);
    EXPECT_THROW((void)parcels::generate(1, Kind::irregular, o), std::invalid_argument);
  }
}

TEST(Parcels, CornersAndAreaAsAsked) {
  parcels::Options o;
  o.min_area_m2 = o.max_area_m2 = 7000;
  for (int corners = 4; corners <= 8; ++corners) {
    o.corners = corners;
    const auto p = parcels::generate(3, Kind::curved_side, o);
    EXPECT_EQ(p.corners, corners);
    // The area with its curve, before the noise (the noise moves it by about perimeter · 2.5 cm).
    EXPECT_NEAR(std::abs(field::signed_area_m2(p.exact)), 7000.0, 7000.0 * 1e-3) << corners;
  }
}

class GeoJsonFile : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!field::reads_boundary_files()) GTEST_SKIP() << "built without GDAL";
    dir_ = std::filesystem::temp_directory_path() /
           fmt::format("tillsim_parcels_{}_{}", ::getpid(), ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  std::string write(const std::string& text) {
    const auto path = dir_ / "parcel.geojson";
    std::ofstream(path) << text;
    return path.string();
  }
  /// Writes the parcel, reads it with tillsim's reader, and compares.
  void round_trip(const parcels::Parcel& p, const parcels::GeoOrigin& origin, const std::string& at) {
    const auto g = parcels::geojson(p, origin);
    const auto read = field::read_boundary_file(write(g.text), p.name, "");
    EXPECT_EQ(read.crs, g.crs) << at;
    ASSERT_EQ(read.vertices_m.size(), p.outer.size()) << at;
    // The same vertices, in the same order, to 1 mm (9 decimals of a degree are 0.1 mm or less).
    double worst = 0;
    for (std::size_t k = 0; k < p.outer.size(); ++k)
      worst = std::max(worst, (read.vertices_m[k] + read.origin_m - g.origin_m - p.outer[k]).norm());
    EXPECT_LT(worst, 1e-3) << at;
    const double area = std::abs(field::signed_area_m2(p.outer));
    EXPECT_NEAR(std::abs(field::signed_area_m2(read.vertices_m)), area, 1e-3 * area) << at;
  }
  std::filesystem::path dir_;
};

TEST_F(GeoJsonFile, EveryKindReadsBackThroughTillsimsReaderOntoItsOwnMetres) {
  parcels::Options o;
  o.obstacles = false;  // tillsim's reader refuses holes today
  for (const Kind kind : parcels::kinds())
    for (int seed = 0; seed < 10; ++seed)
      round_trip(parcels::generate(seed, kind, o), {}, fmt::format("{} seed {}", parcels::name(kind), seed));
}

TEST_F(GeoJsonFile, AnywhereOnEarthAndAcrossAZonesEdge) {
  parcels::Options o;
  o.obstacles = false;
  const auto p = parcels::generate(5, Kind::l_shape, o);
  // South and west of Greenwich, far from a central meridian, and 30 m west of the edge between
  // zones 51 and 52 at 126° E (so that the parcel's centroid lies in 52, the zone the file must be
  // written from).
  for (const parcels::GeoOrigin origin : {parcels::GeoOrigin{-58.38, -34.60}, parcels::GeoOrigin{8.999, 52.0},
                                          parcels::GeoOrigin{126.0 - 30.0 / 88300.0, 37.5}})
    round_trip(p, origin, fmt::format("({}, {})", origin.lon_deg, origin.lat_deg));
  EXPECT_EQ(parcels::geojson(p, {126.0 - 30.0 / 88300.0, 37.5}).crs, "EPSG:32652");
  EXPECT_EQ(parcels::geojson(p, {-58.38, -34.60}).crs, "EPSG:32721");
}

TEST_F(GeoJsonFile, TheFileIsClosedRingsWithTheObstaclesAsHolesAndItsProperties) {
  parcels::Options o;
  o.min_area_m2 = o.max_area_m2 = 25000;
  o.obstacle_kinds = {ObstacleKind::pond, ObstacleKind::pylon};
  o.name = "pond \"field\"";
  const auto p = parcels::generate(11, Kind::trapezoid, o);
  const auto g = parcels::geojson(p, {}, "make_parcels --seed 11");
  const auto j = nlohmann::json::parse(g.text);
  ASSERT_EQ(j["features"].size(), 1u);
  const auto& f = j["features"][0];
  EXPECT_EQ(f["properties"]["name"], "pond \"field\"");
  EXPECT_EQ(f["properties"]["kind"], "trapezoid");
  EXPECT_EQ(f["properties"]["seed"], 11);
  EXPECT_EQ(f["properties"]["holes"], nlohmann::json::array({"pond", "pylon"}));
  EXPECT_EQ(f["properties"]["generator"], "make_parcels --seed 11");
  EXPECT_EQ(f["geometry"]["type"], "Polygon");
  const auto& rings = f["geometry"]["coordinates"];
  ASSERT_EQ(rings.size(), 3u);
  const std::vector<std::size_t> sizes = {p.outer.size(), p.obstacles[0].ring.size(), p.obstacles[1].ring.size()};
  for (std::size_t r = 0; r < 3; ++r) {
    EXPECT_EQ(rings[r].size(), sizes[r] + 1) << r;
    EXPECT_EQ(rings[r].front(), rings[r].back()) << r;
  }
  // GDAL reads the obstacles as the polygon's holes (tillsim's reader refuses them by name today).
  try {
    (void)field::read_boundary_file(write(g.text), "", "");
    ADD_FAILURE() << "the holes were not seen";
  } catch (const field::BoundaryFileError& e) {
    EXPECT_NE(std::string(e.what()).find("has 2 holes"), std::string::npos) << e.what();
  }
}

TEST_F(GeoJsonFile, ThePondParcelReadsAsItsOuterRingAndTwoHoles) {
  // Its outer ring alone (the same seed without obstacles) is what tillsim reads today.
  parcels::Options o;
  o.min_area_m2 = o.max_area_m2 = 25000;
  o.obstacle_kinds = {ObstacleKind::pond, ObstacleKind::pylon};
  const auto with = parcels::generate(11, Kind::trapezoid, o);
  o.obstacles = false;
  const auto without = parcels::generate(11, Kind::trapezoid, o);
  EXPECT_EQ(with.outer, without.outer);
  round_trip(without, {}, "seed 11 without obstacles");
}

#ifdef MAKE_PARCELS_EXE
// The shipped parcels are what their `generator` command writes, byte for byte.
TEST_F(GeoJsonFile, TheShippedParcelsAreWhatTheirCommandWrites) {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(TILLSIM_SOURCE_DIR) / "scenarios" / "examples")) {
    const std::string file = entry.path().filename().string();
    if (file.rfind("parcel_", 0) != 0 || entry.path().extension() != ".geojson") continue;
    std::ifstream in(entry.path());
    std::stringstream shipped;
    shipped << in.rdbuf();
    const auto j = nlohmann::json::parse(shipped.str());
    const std::string command = j["features"][0]["properties"]["generator"];
    const std::string out_arg = "--out " + file;
    const auto at = command.find(out_arg);
    ASSERT_NE(at, std::string::npos) << file << ": " << command;
    std::filesystem::create_directories(dir_ / "again");
    const std::string again = (dir_ / "again" / file).string();
    const std::string run = std::string(MAKE_PARCELS_EXE) + command.substr(std::string("make_parcels").size(), at - 12) + "--out " +
                            again + command.substr(at + out_arg.size()) + " > /dev/null";
    ASSERT_EQ(std::system(run.c_str()), 0) << run;
    std::ifstream in2(again);
    std::stringstream written;
    written << in2.rdbuf();
    EXPECT_EQ(written.str(), shipped.str()) << file;
    ++checked;
  }
  EXPECT_GE(checked, 4);
}
#endif

}  // namespace
