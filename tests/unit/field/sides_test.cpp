// Corners and sides of traced boundaries (field::outline): the expected counts, turns and
// lengths are the shapes' own, worked out by hand in the comments; the windowed turn of a steady
// curve of radius R is (2/3)·w / R (sides.hpp), which the curved cases check.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tillsim/field/polyline.hpp"
#include "tillsim/field/shape.hpp"
#include "tillsim/field/sides.hpp"
#include "traces.hpp"

namespace tillsim::field {
namespace {

using Eigen::Vector2d;
using test::rad;
using test::Turtle;

constexpr double kWindowM = 9.0;  // a turning radius of 4.5 m

double deg(double r) { return r * 180.0 / std::numbers::pi; }

double perimeter(const Polygon& v) {
  double l = 0;
  for (std::size_t k = 0; k < v.size(); ++k) l += (v[(k + 1) % v.size()] - v[k]).norm();
  return l;
}

/// The partition the header promises: the bends and the sides' own vertices take every vertex
/// once, the corners' and sides' edges every edge once; side i runs from corner i's last bend
/// vertex to corner i + 1's first; the lengths add up to the perimeter; the corners in order.
void expect_partition(const Polygon& v, const Outline& o, const std::string& what) {
  SCOPED_TRACE(what);
  const std::size_t n = v.size();
  std::vector<int> owners(n, 0);
  std::size_t edges = 0;
  double length = 0;
  for (const Corner& c : o.corners) {
    for (std::size_t k = 0; k <= c.edges && k < n; ++k) ++owners[(c.first_vertex + k) % n];
    if (c.edges < n) {
      EXPECT_EQ((c.first_vertex + c.edges) % n, c.last_vertex);
    }
    edges += c.edges, length += c.length_m;
  }
  for (const Side& s : o.sides) {
    if (s.closed) {
      for (auto& x : owners) ++x;
    } else {
      for (std::size_t k = 1; k < s.edges; ++k) ++owners[(s.first_edge + k) % n];
    }
    EXPECT_EQ(s.points.size(), s.edges + 1);
    for (std::size_t k = 0; k < s.points.size(); ++k) EXPECT_EQ(s.points[k], v[(s.first_edge + k) % n]);
    edges += s.edges, length += s.length_m;
  }
  for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(owners[k], 1) << "vertex " << k;
  EXPECT_EQ(edges, n);
  EXPECT_NEAR(length, perimeter(v), 1e-9 * perimeter(v));
  if (!o.corners.empty() && !o.sides.empty()) {
    ASSERT_EQ(o.corners.size(), o.sides.size());
    for (std::size_t i = 0; i < o.sides.size(); ++i) {
      const Corner& next = o.corners[(i + 1) % o.corners.size()];
      EXPECT_EQ(o.sides[i].first_edge, o.corners[i].last_vertex);
      EXPECT_EQ((o.sides[i].first_edge + o.sides[i].edges) % n, next.first_vertex);
      if (i > 0) {
        EXPECT_LT(o.corners[i - 1].first_vertex, o.corners[i].first_vertex);
      }
    }
  }
}

/// The corner whose apex is nearest p.
const Corner& nearest(const Outline& o, const Vector2d& p) {
  return *std::min_element(o.corners.begin(), o.corners.end(),
                           [&](const Corner& a, const Corner& b) { return (a.apex - p).norm() < (b.apex - p).norm(); });
}

//// The corners of the lap d_m inside the boundary as a planner would find them: each side moved
/// d_m left (inwards), extended 5 m along its ends, and crossed with the next one nearest the
/// corner between them.
std::vector<Vector2d> lap_corners(const Outline& o, double d_m) {
  std::vector<Vector2d> out;
  for (std::size_t i = 0; i < o.corners.size(); ++i) {
    const Side& before = o.sides[(i + o.sides.size() - 1) % o.sides.size()];
    const Side& after = o.sides[i];
    const auto x = intersections(offset(before.points, d_m, 5.0, kWindowM / 2), offset(after.points, d_m, 5.0, kWindowM / 2));
    if (x.empty()) return {};
    out.push_back(std::min_element(x.begin(), x.end(), [&](const Crossing& a, const Crossing& b) {
                    return (a.point - o.corners[i].apex).norm() < (b.point - o.corners[i].apex).norm();
                  })->point);
  }
  return out;
}

// A 100 m square with its corners rounded to radius_m (0: sharp), traced (traces.hpp).
Polygon square(double radius_m, unsigned seed) {
  std::mt19937 rng(seed);
  Turtle t(radius_m, 0, 0);
  for (int k = 0; k < 4; ++k) {
    t.straight(100 - 2 * radius_m);
    if (radius_m > 0) {
      t.arc(radius_m, 90);
    } else {
      t.turn(90);
    }
  }
  return t.trace(rng, 0.3, 3.0, 0.05);
}

/// How far p is from the nearest corner of the square (0,0)–(100,100).
double from_square_corner(const Vector2d& p) {
  double nearest = 1e9;
  for (const Vector2d& q : {Vector2d(0, 0), Vector2d(100, 0), Vector2d(100, 100), Vector2d(0, 100)}) nearest = std::min(nearest, (p - q).norm());
  return nearest;
}

Polygon reversed(Polygon v) {
  std::reverse(v.begin(), v.end());
  return v;
}

// A 100 m square, every side sampled every 0.3–3 m, each vertex off by up to ±5 cm: four sharp
// corners of +90°, each at one vertex (the next vertex, 0.3 m or more along the next side, lies
// 0.3 m or more off the side's line, past the 0.15 m tolerance), and four sides of 100 m less
// nothing at the corners, plus what the zigzag adds (under 1 m: at most ~0.02 m an edge).
TEST(Outline, NoisySquareHasFourCornersOfNinetyDegrees) {
  const Polygon v = square(0, 11);
  ASSERT_GT(v.size(), 200u);  // 400 m at 1.65 m on average: about 240
  const Outline o = outline(v, kWindowM);
  expect_partition(v, o, "noisy square");
  ASSERT_EQ(o.corners.size(), 4u);
  ASSERT_EQ(o.sides.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const Corner& c = o.corners[i];
    EXPECT_NEAR(deg(c.turn_rad), 90.0, 3.0) << i;
    EXPECT_GE(deg(c.peak_turn_rad), 30.0);
    EXPECT_LE(c.length_m, 3.0) << i;  // a vertex or two of the noise beside the corner
    EXPECT_TRUE(c.apex_meets);
    // The apex against the true corner: lines fitted over 4.5 m of ±5 cm noise are good to about
    // a degree, extrapolated over the ~5 m to the corner: a few centimetres to a decimetre.
    EXPECT_LT(from_square_corner(c.apex), 0.3) << i;
    const Side& s = o.sides[i];
    EXPECT_GT(s.length_m, 97.0) << i;
    EXPECT_LT(s.length_m, 101.5) << i;
    EXPECT_FALSE(s.closed);
    EXPECT_LT(std::abs(deg(s.turn_rad)), 10.0) << i;  // noise only
    EXPECT_NEAR(s.start.dir.dot(s.end.dir), 1.0, 1e-3) << i;  // a straight side: both ends agree
  }
  // Consecutive apexes 100 m apart.
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR((o.corners[(i + 1) % 4].apex - o.corners[i].apex).norm(), 100.0, 0.4);
  // The lap 3 m inside: its corners 3 m in from the square's, (3, 3) … (97, 97), to the noise's
  // few centimetres (the offsets follow every vertex; the crossing is of two noisy lines).
  const std::vector<Vector2d> lap = lap_corners(o, 3.0);
  ASSERT_EQ(lap.size(), 4u);
  for (const auto& p : lap) EXPECT_NEAR(from_square_corner(p), 3 * std::sqrt(2.0), 0.2) << p.transpose();
}

// The same square with its corners rounded to 2 m (90° over 3.1 m, well inside the window): four
// corners of +90° whose apex is the square's own corner (the straights' lines meet there).
TEST(Outline, CornersRoundedToTwoMetresAreFourCorners) {
  const Polygon v = square(2, 12);
  const Outline o = outline(v, kWindowM);
  expect_partition(v, o, "rounded 2 m");
  ASSERT_EQ(o.corners.size(), 4u);
  for (const Corner& c : o.corners) {
    EXPECT_NEAR(deg(c.turn_rad), 90.0, 3.0);
    EXPECT_LT(from_square_corner(c.apex), 0.3);
  }
}

// Rounded to 20 m: 90° over 31.4 m, 25.8° within any 9 m, and the windowed turn (2/3 of the
// window's turn on a steady curve) at most 6 m / 20 m = 0.3 rad = 17.2°: above half the corner
// angle, never at it. No corner: one closed side, its largest turn about 17°.
TEST(Outline, CornersRoundedToTwentyMetresAreNoCorners) {
  const Polygon v = square(20, 13);
  const Outline o = outline(v, kWindowM);
  expect_partition(v, o, "rounded 20 m");
  EXPECT_TRUE(o.corners.empty());
  ASSERT_EQ(o.sides.size(), 1u);
  EXPECT_TRUE(o.sides[0].closed);
  // The noise moves a window's turn by up to about ±4° (±0.1 m over each 3 m third), and the
  // side's turn is the largest of its windows': above 17.2°, by no more than that.
  EXPECT_GT(deg(o.sides[0].turn_rad), 16.0);
  EXPECT_LT(deg(o.sides[0].turn_rad), 22.0);
  EXPECT_EQ(o.sides[0].points.front(), o.sides[0].points.back());
}

// A circle of 50 m: 10.3° within 9 m, a windowed turn of 6/50 rad = 6.9°; one closed side of
// 2π·50 = 314.2 m (chords of at most 3 m are shorter by under 0.04 %, the zigzag adds under 1 m).
TEST(Outline, CircleIsOneClosedSide) {
  std::mt19937 rng(14);
  const Polygon v = Turtle(0, -50, 0).arc(50, 360).trace(rng, 0.3, 3.0, 0.05);
  const Outline o = outline(v, kWindowM);
  expect_partition(v, o, "circle");
  EXPECT_TRUE(o.corners.empty());
  ASSERT_EQ(o.sides.size(), 1u);
  const Side& s = o.sides[0];
  EXPECT_TRUE(s.closed);
  EXPECT_EQ(s.first_edge, 0u);
  EXPECT_EQ(s.edges, v.size());
  EXPECT_NEAR(s.length_m, 2 * std::numbers::pi * 50, 1.5);
  EXPECT_GT(deg(s.turn_rad), 5.9);  // 6.9° and the noise, as for the 20 m corners above
  EXPECT_LT(deg(s.turn_rad), 11.0);
  // Its ends at vertex 0, (0, −50) within the noise, heading east.
  EXPECT_LT((s.start.point - Vector2d(0, -50)).norm(), 0.1);
  EXPECT_NEAR(s.start.dir.x(), 1.0, 1e-2);
}

// An L: (0,0) (100,0) (100,40) (40,40) (40,100) (0,100). At (40,40) the boundary turns right:
// heading west, then north, −90°; the other five turn left, +90°. Sum 5·90 − 90 = 360°.
TEST(Outline, LShapeHasFiveConvexCornersAndOneReflex) {
  std::mt19937 rng(15);
  Turtle t(0, 0, 0);
  t.straight(100).turn(90).straight(40).turn(90).straight(60).turn(-90).straight(60).turn(90).straight(40).turn(90).straight(100);
  ASSERT_LT(t.at().norm(), 1e-9);
  const Polygon v = t.trace(rng, 0.3, 3.0, 0.05);
  const Outline o = outline(v, kWindowM);
  expect_partition(v, o, "L");
  ASSERT_EQ(o.corners.size(), 6u);
  int convex = 0, reflex = 0;
  for (const Corner& c : o.corners) {
    if (c.turn_rad > 0) {
      ++convex;
      EXPECT_NEAR(deg(c.turn_rad), 90.0, 3.0);
    } else {
      ++reflex;
      EXPECT_NEAR(deg(c.turn_rad), -90.0, 3.0);
      EXPECT_LT((c.apex - Vector2d(40, 40)).norm(), 0.3);
      EXPECT_LT(c.peak_turn_rad, 0.0);
    }
  }
  EXPECT_EQ(convex, 5);
  EXPECT_EQ(reflex, 1);
  // The lap 3 m inside turns at (37, 37) there: the side along y = 40 heading west moved south to
  // y = 37, the one along x = 40 heading north moved west to x = 37; they do not reach each other
  // unextended, which is what the extension is for.
  const std::vector<Vector2d> lap = lap_corners(o, 3.0);
  ASSERT_EQ(lap.size(), 6u);
  EXPECT_EQ(std::count_if(lap.begin(), lap.end(), [](const Vector2d& p) { return (p - Vector2d(37, 37)).norm() < 0.2; }), 1);
}

// A bend of 98° spread over 8 m (an arc of radius 8 m / 1.710 rad = 4.68 m) between two straights
// of 60 m, closed by sharp corners of 82°, 90° and 90° (98 + 82 + 90 + 90 = 360): four corners,
// the bend one of them, not several. The straights' lines meet at R·tan 49° = 5.38 m past the
// arc's start, (65.38, 0). The sides run on into the arc while it stays within 0.15 m of their
// lines, √(2·4.68·0.15) = 1.18 m at each end, so the bend is the arc's middle 5.6 m or so (the
// vertices 0.3–3 m apart make it coarser).
TEST(Outline, NinetyEightDegreesOverEightMetresIsOneCorner) {
  std::mt19937 rng(16);
  const double r = 8.0 / rad(98);
  Turtle t(0, 0, 0);
  t.straight(60).arc(r, 98).straight(60);
  const Vector2d c = t.at();
  t.turn(82).straight(c.x()).turn(90).straight(c.y()).turn(90);
  ASSERT_LT(t.at().norm(), 1e-9);
  const Polygon v = t.trace(rng, 0.3, 3.0, 0.05);
  const Outline o = outline(v, kWindowM);
  expect_partition(v, o, "98° bend");
  ASSERT_EQ(o.corners.size(), 4u);
  const Vector2d apex(60 + r * std::tan(rad(49)), 0);
  const Corner& bend = nearest(o, apex);
  EXPECT_NEAR(deg(bend.turn_rad), 98.0, 3.0);
  EXPECT_TRUE(bend.apex_meets);
  EXPECT_LT((bend.apex - apex).norm(), 0.3);
  EXPECT_GT(bend.length_m, 2.0);
  EXPECT_LT(bend.length_m, 8.5);
  // Every vertex of the bend on the arc (within the noise and one spacing of its ends).
  for (std::size_t k = bend.first_vertex; k <= bend.last_vertex; ++k) EXPECT_GT(v[k].x(), 57.0);
  EXPECT_NEAR(deg(nearest(o, c).turn_rad), 82.0, 3.0);
}

// A parcel of 5 true corners, (0,0) (120,0) (120,90) (70,50) (0,90), traced with 273 vertices
// (74 + 55 + 39 + 50 + 55, about 1.6 m apart): turns +90°, +90°, +128.7° (north to the heading
// of (−50, −40), 218.7°), −68.4° (to (−70, 40), 150.3°), +119.7° (to south): sum 360°.
Polygon parcel() {
  std::mt19937 rng(17);
  return test::densified({{0, 0}, {120, 0}, {120, 90}, {70, 50}, {0, 90}}, {74, 55, 39, 50, 55}, rng, 0.05);
}

TEST(Outline, NoisyParcelOf273VerticesHasItsFiveCorners) {
  const Polygon v = parcel();
  ASSERT_EQ(v.size(), 273u);
  ASSERT_TRUE(check_boundary(v).empty());
  const Outline o = outline(v, kWindowM);
  expect_partition(v, o, "parcel");
  ASSERT_EQ(o.corners.size(), 5u);
  const double turns[5] = {90.0, 90.0, 128.66, -68.39, 119.74};
  const Vector2d corners[5] = {{0, 0}, {120, 0}, {120, 90}, {70, 50}, {0, 90}};
  const std::size_t at[5] = {0, 74, 129, 168, 218};  // the corners' vertices: sums of the counts
  for (std::size_t i = 0; i < 5; ++i) {
    const Corner& c = nearest(o, corners[i]);
    EXPECT_NEAR(deg(c.turn_rad), turns[i], 3.0) << i;
    EXPECT_LT((c.apex - corners[i]).norm(), 0.3) << i;
    // The bend holds the true corner's vertex, or ends within two vertices of it.
    std::size_t off = v.size();
    for (std::size_t k = 0; k <= c.edges; ++k) {
      const std::size_t d = (c.first_vertex + k + v.size() - at[i]) % v.size();
      off = std::min({off, d, v.size() - d});
    }
    EXPECT_LE(off, 2u) << i;
    EXPECT_TRUE(c.apex_meets) << i;
  }
  // The side from (120, 0) to (120, 90): 90 m.
  const auto& east = *std::find_if(o.sides.begin(), o.sides.end(), [](const Side& x) { return x.start.dir.y() > 0.99; });
  EXPECT_NEAR(east.length_m, 90.0, 1.5);
}

// The same parcel listed clockwise: refused, saying why; turned, it is the parcel again.
TEST(Outline, ClockwiseParcelIsRefusedWithTheReason) {
  const Polygon cw = reversed(parcel());
  try {
    (void)outline(cw, kWindowM);
    FAIL() << "a clockwise polygon was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("counter-clockwise"), std::string::npos) << e.what();
  }
  EXPECT_EQ(outline(reversed(cw), kWindowM).corners.size(), 5u);
}

// A right triangle (0,0) (80,0) (0,60), its three vertices only: corners at the vertices, turns
// 90°, 180° − atan(60/80) = 143.13° and 180° − atan(80/60) = 126.87°; sides 80, 100, 60 m, one
// edge each, their tangents the edges themselves and the apexes the vertices.
TEST(Outline, TriangleIsItsThreeVertices) {
  const Polygon v{{0, 0}, {80, 0}, {0, 60}};
  const Outline o = outline(v, kWindowM);
  expect_partition(v, o, "triangle");
  ASSERT_EQ(o.corners.size(), 3u);
  const double turns[3] = {90.0, 180.0 - deg(std::atan2(60, 80)), 180.0 - deg(std::atan2(80, 60))};
  const double lengths[3] = {80, 100, 60};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(o.corners[i].first_vertex, i);
    EXPECT_EQ(o.corners[i].last_vertex, i);
    EXPECT_EQ(o.corners[i].edges, 0u);
    EXPECT_NEAR(deg(o.corners[i].turn_rad), turns[i], 1e-9);
    EXPECT_LT((o.corners[i].apex - v[i]).norm(), 1e-9);
    EXPECT_NEAR(o.sides[i].length_m, lengths[i], 1e-9);
    EXPECT_EQ(o.sides[i].edges, 1u);
    const Vector2d along = (v[(i + 1) % 3] - v[i]).normalized();
    EXPECT_NEAR(o.sides[i].start.dir.dot(along), 1.0, 1e-12);
    EXPECT_LT((o.sides[i].start.point - v[i]).norm(), 1e-9);
    EXPECT_LT((o.sides[i].end.point - v[(i + 1) % 3]).norm(), 1e-9);
  }
}

// A field of 3 m × 3 m against a window of 9 m: every window turns far more than 15° (each holds
// most of the ring), so the whole ring is one corner of 2π and there is no side.
TEST(Outline, FieldSmallerThanTheWindowIsOneCorner) {
  const Polygon v{{0, 0}, {3, 0}, {3, 3}, {0, 3}};
  const Outline o = outline(v, kWindowM);
  expect_partition(v, o, "small");
  ASSERT_EQ(o.corners.size(), 1u);
  EXPECT_TRUE(o.sides.empty());
  EXPECT_EQ(o.corners[0].edges, 4u);
  EXPECT_NEAR(o.corners[0].turn_rad, 2 * std::numbers::pi, 1e-9);
  EXPECT_FALSE(o.corners[0].apex_meets);
}

// Two vertices at one point (an edge of no length, which check_boundary refuses): still the
// square's four corners.
TEST(Outline, RepeatedVertexIsNoCorner) {
  const Polygon v{{0, 0}, {50, 0}, {50, 0}, {100, 0}, {100, 100}, {0, 100}};
  const Outline o = outline(v, kWindowM);
  expect_partition(v, o, "repeated");
  ASSERT_EQ(o.corners.size(), 4u);
  for (const Corner& c : o.corners) EXPECT_NEAR(deg(c.turn_rad), 90.0, 1e-9);
}

TEST(Outline, RefusesWhatItCannotTake) {
  const Polygon square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  EXPECT_THROW((void)outline({{0, 0}, {1, 0}}, kWindowM), std::invalid_argument);
  EXPECT_THROW((void)outline(square, 0.0), std::invalid_argument);
  EXPECT_THROW((void)outline(square, std::nan("")), std::invalid_argument);
  EXPECT_THROW((void)outline(square, kWindowM, 0.0), std::invalid_argument);
  EXPECT_THROW((void)outline(square, kWindowM, 181.0), std::invalid_argument);
  EXPECT_THROW((void)outline({{0, 0}, {10, 0}, {10, std::nan("")}}, kWindowM), std::invalid_argument);
  // A bow tie: its area is 0, so it is not counter-clockwise either.
  EXPECT_THROW((void)outline({{0, 0}, {10, 10}, {10, 0}, {0, 10}}, kWindowM), std::invalid_argument);
}

// Seeded random fields (star-shaped: 3 to 9 corners at sorted bearings, 30 to 120 m out, traced
// with noise) at random windows and corner angles: the partition holds, corners reach the corner
// angle, and the same input gives the same outline.
TEST(Outline, RandomFieldsArePartitioned) {
  std::mt19937 rng(2024);
  int cases = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int k = 3 + static_cast<int>(rng() % 7);
    Polygon corners;
    for (int i = 0; i < k; ++i) {
      const double bearing = 2 * std::numbers::pi * (i + test::uniform(rng, 0.1, 0.9)) / k;
      const double r = test::uniform(rng, 30, 120);
      corners.emplace_back(r * std::cos(bearing), r * std::sin(bearing));
    }
    std::vector<int> counts;
    for (int i = 0; i < k; ++i) counts.push_back(1 + static_cast<int>((corners[(i + 1) % k] - corners[i]).norm() / 1.65));
    Polygon v = test::densified(corners, counts, rng, 0.05);
    if (!check_boundary(v).empty()) continue;  // noise made it touch itself (not seen, but then not a field)
    if (signed_area_m2(v) < 0) std::reverse(v.begin(), v.end());  // three bearings within 180° run clockwise
    ++cases;
    const double window = test::uniform(rng, 3, 16), corner = test::uniform(rng, 20, 60);
    const Outline o = outline(v, window, corner);
    expect_partition(v, o, fmt::format("trial {} ({} corners, window {:.2f} m, {:.1f}°)", trial, k, window, corner));
    for (const Corner& c : o.corners) EXPECT_GE(std::abs(deg(c.peak_turn_rad)), corner - 1e-9);
    const Outline again = outline(v, window, corner);
    ASSERT_EQ(again.corners.size(), o.corners.size());
    for (std::size_t i = 0; i < o.corners.size(); ++i) {
      EXPECT_EQ(again.corners[i].first_vertex, o.corners[i].first_vertex);
      EXPECT_EQ(again.corners[i].turn_rad, o.corners[i].turn_rad);
      EXPECT_EQ(again.corners[i].apex, o.corners[i].apex);
    }
  }
  EXPECT_GE(cases, 55);
}

}  // namespace
}  // namespace tillsim::field
