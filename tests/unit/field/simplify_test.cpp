// The inside-only simplification (field::simplify): what it removes, by hand, and that nothing of
// the result ever lies outside the given polygon.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "tillsim/field/field.hpp"
#include "tillsim/field/region.hpp"
#include "tillsim/field/sides.hpp"
#include "traces.hpp"

namespace tillsim::field {
namespace {

using Eigen::Vector2d;
using test::Turtle;

/// Every vertex of the result inside or on the given polygon (winding number), the area of the
/// result outside it nothing (GEOS), the result a valid boundary, and each vertex a given one.
void expect_inside(const Polygon& given, const Simplified& s) {
  const Boundary b(given);
  for (const auto& p : s.polygon) EXPECT_TRUE(b.contains(p)) << p.transpose();
  EXPECT_LE(Region(s.polygon).minus(Region(given)).area_m2(), 1e-9);
  EXPECT_TRUE(check_boundary(s.polygon).empty());
  ASSERT_EQ(s.kept.size(), s.polygon.size());
  EXPECT_TRUE(std::is_sorted(s.kept.begin(), s.kept.end()));
  for (std::size_t i = 0; i < s.kept.size(); ++i) EXPECT_EQ(s.polygon[i], given[s.kept[i]]);
  EXPECT_EQ(s.vertices_removed, given.size() - s.polygon.size());
  EXPECT_NEAR(s.area_removed_m2, std::abs(signed_area_m2(given)) - std::abs(signed_area_m2(s.polygon)), 1e-9);
  EXPECT_GE(s.area_removed_m2, 0.0);
}

// A 100 m square traced every 0.3–3 m with ±5 cm of noise (about 240 vertices). At 0.15 m, each
// side keeps the vertices of its noise's inner edge (the hull of its points seen from inside,
// a handful a side) and the four corners: far under a quarter of the vertices. Everything moves
// inwards by at most the noise's 10 cm range, so at most 0.1 m × 400 m = 40 m² goes.
TEST(Simplify, NoisySquareLosesMostVerticesAndLittleArea) {
  std::mt19937 rng(21);
  Turtle t(0, 0, 0);
  for (int k = 0; k < 4; ++k) t.straight(100).turn(90);
  const Polygon v = t.trace(rng, 0.3, 3.0, 0.05);
  const Simplified s = simplify(v, 0.15);
  expect_inside(v, s);
  EXPECT_LT(s.polygon.size(), v.size() / 4);
  EXPECT_GT(s.area_removed_m2, 0.0);
  EXPECT_LT(s.area_removed_m2, 40.0);
  // Its corners are still the square's: the noise is gone, the bends are not.
  EXPECT_EQ(outline(s.polygon, 9.0).corners.size(), 4u);
  // Clockwise it is the same simplification, clockwise.
  Polygon cw = v;
  std::reverse(cw.begin(), cw.end());
  const Simplified r = simplify(cw, 0.15);
  expect_inside(cw, r);
  EXPECT_LT(signed_area_m2(r.polygon), 0.0);
  EXPECT_NEAR(r.area_removed_m2, s.area_removed_m2, 5.0);
}

// Vertices on the straight sides of a square go at any tolerance, and no area with them.
TEST(Simplify, VerticesOnStraightSidesGoAndTheAreaStays) {
  const Polygon v{{0, 0}, {50, 0}, {100, 0}, {100, 30}, {100, 100}, {25, 100}, {0, 100}, {0, 50}};
  const Simplified s = simplify(v, 1e-3);
  expect_inside(v, s);
  EXPECT_EQ(s.kept, (std::vector<std::size_t>{0, 2, 4, 6}));
  EXPECT_EQ(s.vertices_removed, 4u);
  EXPECT_EQ(s.area_removed_m2, 0.0);
  EXPECT_EQ(signed_area_m2(s.polygon), 10000.0);
}

// A square whose south side dips 8 cm inwards at x = 50: (49, 0) (50, 0.08) (51, 0). At 0.1 m a
// plain Douglas–Peucker puts the side back on y = 0, outside the dip. Here the chord (0,0)–(100,0)
// would leave the polygon at the dip, so the dip's vertex stays, and the chords from it to the
// corners take (49, 0) and (51, 0) (7.8 cm off them, outside them): 2 vertices and the two slivers
// ½·49·0.08 + ½·49·0.08 = 3.92 m² go.
TEST(Simplify, NeverMovesOutwards) {
  const Polygon v{{0, 0}, {49, 0}, {50, 0.08}, {51, 0}, {100, 0}, {100, 100}, {0, 100}};
  const Simplified s = simplify(v, 0.1);
  expect_inside(v, s);
  EXPECT_EQ(s.kept, (std::vector<std::size_t>{0, 2, 4, 5, 6}));
  EXPECT_NEAR(s.area_removed_m2, 3.92, 1e-9);
}

// A bump 8 cm outwards on the north side at x = 5, and a slit from the south side, 2 cm wide,
// whose end (y = 10.02) is above the line y = 10 but 6 cm below the bump. Without the slit the
// bump's vertex goes (the chord y = 10 is inside the polygon, 8 cm from it); with it the chord
// would cross the slit, so the bump stays, and the result is still one simple polygon.
TEST(Simplify, NoChordCrossesAnotherPartOfTheBoundary) {
  const Polygon plain{{0, 0}, {10, 0}, {10, 10}, {5, 10.08}, {0, 10}};
  EXPECT_EQ(simplify(plain, 0.1).kept, (std::vector<std::size_t>{0, 1, 2, 4}));
  const Polygon slit{{0, 0}, {4.99, 0}, {4.99, 10.02}, {5.01, 10.02}, {5.01, 0}, {10, 0}, {10, 10}, {5, 10.08}, {0, 10}};
  ASSERT_TRUE(check_boundary(slit).empty());
  const Simplified s = simplify(slit, 0.1);
  expect_inside(slit, s);
  EXPECT_NE(std::find(s.kept.begin(), s.kept.end(), 7u), s.kept.end());
}

TEST(Simplify, ZeroToleranceOrATriangleIsUnchanged) {
  const Polygon v{{0, 0}, {50, 0}, {100, 0}, {100, 100}, {0, 100}};
  for (const double tol : {0.0, -1.0, std::nan("")}) {
    const Simplified s = simplify(v, tol);
    EXPECT_EQ(s.polygon, v);
    EXPECT_EQ(s.vertices_removed, 0u);
    EXPECT_EQ(s.area_removed_m2, 0.0);
    EXPECT_EQ(s.kept, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  }
  const Polygon triangle{{0, 0}, {10, 0}, {0, 10}};
  EXPECT_EQ(simplify(triangle, 100.0).polygon, triangle);
  // A tolerance wider than the field: still a polygon inside it, or the field itself.
  const Simplified wide = simplify(v, 1e6);
  expect_inside(v, wide);
  EXPECT_GE(wide.polygon.size(), 3u);
}

// Seeded random traced fields at random tolerances: always inside, valid, and never more area.
TEST(Simplify, RandomFieldsStayInside) {
  std::mt19937 rng(2025);
  for (int trial = 0; trial < 40; ++trial) {
    const int k = 3 + static_cast<int>(rng() % 7);
    Polygon corners;
    for (int i = 0; i < k; ++i) {
      const double bearing = 2 * 3.141592653589793 * (i + test::uniform(rng, 0.1, 0.9)) / k;
      const double r = test::uniform(rng, 20, 100);
      corners.emplace_back(r * std::cos(bearing), r * std::sin(bearing));
    }
    std::vector<int> counts;
    for (int i = 0; i < k; ++i) counts.push_back(1 + static_cast<int>((corners[(i + 1) % k] - corners[i]).norm() / 1.65));
    const Polygon v = test::densified(corners, counts, rng, 0.05);
    if (!check_boundary(v).empty()) continue;
    SCOPED_TRACE(trial);
    const Simplified s = simplify(v, test::uniform(rng, 0.01, 2.0));
    expect_inside(v, s);
  }
}

}  // namespace
}  // namespace tillsim::field
