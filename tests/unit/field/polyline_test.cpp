// Polylines (field/polyline.hpp): lengths, points, fitted directions, offsets and crossings, each
// against a hand-computed value.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "tillsim/field/polyline.hpp"
#include "tillsim/field/shape.hpp"
#include "traces.hpp"

namespace tillsim::field {
namespace {

using Eigen::Vector2d;

void expect_point(const Vector2d& got, const Vector2d& want, double tol = 1e-12) {
  EXPECT_NEAR(got.x(), want.x(), tol);
  EXPECT_NEAR(got.y(), want.y(), tol);
}

/// Two segments of the polyline that are not neighbours cross or touch.
bool crosses_itself(const Polyline& l) {
  const auto orient = [](const Vector2d& a, const Vector2d& b, const Vector2d& c) {
    const double x = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    return (x > 0) - (x < 0);
  };
  for (std::size_t i = 0; i + 1 < l.size(); ++i)
    for (std::size_t j = i + 2; j + 1 < l.size(); ++j) {
      if (i == 0 && j + 2 == l.size() && l.front() == l.back()) continue;  // a ring's ends meet
      if (orient(l[i], l[i + 1], l[j]) * orient(l[i], l[i + 1], l[j + 1]) <= 0 &&
          orient(l[j], l[j + 1], l[i]) * orient(l[j], l[j + 1], l[i + 1]) <= 0)
        return true;
    }
  return false;
}

double distance_to(const Polyline& l, const Vector2d& p) {
  double d = 1e300;
  for (std::size_t k = 0; k + 1 < l.size(); ++k) d = std::min(d, point_segment(p, l[k], l[k + 1]));
  return d;
}

/// A straight side of 100 m heading east, traced every 0.3–3 m with ±5 cm of noise.
Polyline noisy_side(unsigned seed) {
  std::mt19937 rng(seed);
  Polyline out;
  for (double x = 0; x < 100; x += test::uniform(rng, 0.3, 3.0))
    out.emplace_back(x + test::uniform(rng, -0.05, 0.05), test::uniform(rng, -0.05, 0.05));
  out.emplace_back(100, 0);
  return out;
}

// The L (0,0) → (10,0) → (10,5): 15 m; at 5 m (5, 0) heading east; at its vertex the segment
// after it, north; clamped at both ends.
TEST(Polyline, PointAndDirectionAtAnArcLength) {
  const Polyline l{{0, 0}, {10, 0}, {10, 5}};
  EXPECT_EQ(length_m(l), 15.0);
  expect_point(point_at(l, 5).point, {5, 0});
  expect_point(point_at(l, 5).dir, {1, 0});
  expect_point(point_at(l, 10).point, {10, 0});
  expect_point(point_at(l, 10).dir, {0, 1});
  expect_point(point_at(l, 12).point, {10, 2});
  expect_point(point_at(l, -3).point, {0, 0});
  expect_point(point_at(l, 99).point, {10, 5});
  expect_point(point_at(l, 99).dir, {0, 1});
  // A fitted direction over 2 m about the vertex: 1 m east and 1 m north, the principal axis of
  // that symmetric corner at 45°.
  expect_point(point_at(l, 10, 2.0).dir, Vector2d(1, 1).normalized(), 1e-12);
  EXPECT_EQ(length_m({{1, 1}}), 0.0);
}

// The L (0,0) → (10,0) → (10,5) from 4 m to 12 m: (4,0), its vertex (10,0), (10,2); clamped, and
// nothing when the ends are the wrong way round.
TEST(Polyline, SliceBetweenArcLengths) {
  const Polyline l{{0, 0}, {10, 0}, {10, 5}};
  EXPECT_EQ(slice(l, 4, 12), (Polyline{{4, 0}, {10, 0}, {10, 2}}));
  EXPECT_EQ(slice(l, -5, 50), l);
  EXPECT_EQ(slice(l, 3, 3), (Polyline{{3, 0}}));
  EXPECT_TRUE(slice(l, 5, 4).empty());
  EXPECT_NEAR(length_m(slice(l, 2.5, 14)), 11.5, 1e-12);
}

// The L (0,0) → (10,0) → (10,10) fitted whole: the centroid of its two equal legs (7.5, 2.5);
// covariance xx = yy = (100/3 + 100)/2 − 56.25 = 10.42, xy = (0 + 50)/2 − 18.75 = 6.25 > 0, so the
// axis is at 45°, directed from the first point to the last. More vertices on the first leg do
// not change it: the curve is weighted by length, not by vertices.
TEST(Polyline, FitLineWeighsByLength) {
  const Polyline l{{0, 0}, {10, 0}, {10, 10}};
  const Tangent t = fit_line(l, 0, 20);
  expect_point(t.point, {7.5, 2.5}, 1e-12);
  expect_point(t.dir, Vector2d(1, 1).normalized(), 1e-12);
  Polyline dense{{0, 0}};
  for (int k = 1; k <= 10; ++k) dense.emplace_back(k, 0);
  dense.emplace_back(10, 10);
  const Tangent d = fit_line(dense, 0, 20);
  expect_point(d.point, {7.5, 2.5}, 1e-12);
  expect_point(d.dir, Vector2d(1, 1).normalized(), 1e-12);
  // A stretch of no length: the segment it is on.
  expect_point(fit_line(l, 3, 3).dir, {1, 0});
  // Backwards along the polyline: still directed along it.
  expect_point(fit_line(l, 12, 18).dir, {0, 1}, 1e-12);
}

// A noisy straight side: ±5 cm over 4.5 m give the direction to about a degree (the bound used in
// sides.hpp's tolerance); the whole side to a small fraction of one.
TEST(Polyline, FitLineOfNoisySideIsAlongIt) {
  const Polyline l = noisy_side(31);
  EXPECT_LT(std::abs(std::atan2(fit_line(l, 0, 4.5).dir.y(), fit_line(l, 0, 4.5).dir.x())), 2.0 * std::numbers::pi / 180);
  EXPECT_LT(std::abs(fit_line(l, 0, 100).dir.y()), 1e-3);
  EXPECT_GT(fit_line(l, 0, 100).dir.x(), 0.0);
}

// East along y = 0: left is north, right south; the L's mitred offsets are the hand ones.
TEST(Polyline, OffsetLeftAndRightWithMitres) {
  const Polyline s{{0, 0}, {10, 0}};
  EXPECT_EQ(offset(s, 2), (Polyline{{0, 2}, {10, 2}}));
  EXPECT_EQ(offset(s, -2), (Polyline{{0, -2}, {10, -2}}));
  // Extended 3 m at both ends along the segment.
  const Polyline e = offset(s, 2, 3);
  ASSERT_EQ(e.size(), 4u);
  expect_point(e.front(), {-3, 2});
  expect_point(e.back(), {13, 2});
  EXPECT_NEAR(length_m(e), 16.0, 1e-12);
  // Turning left at (10, 0): inside the turn (left) the mitre is at (9, 1), outside (11, −1).
  const Polyline l{{0, 0}, {10, 0}, {10, 10}};
  const Polyline in = offset(l, 1), out = offset(l, -1);
  ASSERT_EQ(in.size(), 3u);
  expect_point(in[1], {9, 1}, 1e-9);
  ASSERT_EQ(out.size(), 3u);
  expect_point(out[1], {11, -1}, 1e-9);
  expect_point(out.front(), {0, -1}, 1e-9);  // its direction is the polyline's
  EXPECT_TRUE(offset({{1, 1}}, 1).empty());
  EXPECT_TRUE(offset({{1, 1}, {1, 1}}, 1).empty());
}

// A noisy side moved 3.5 m either way: no loop or crossing of its own (a naive per-segment
// offset loops wherever the noise bends towards the offset side), every vertex at 3.5 m from the
// side or, at a mitre, further (up to 5·3.5 m), and the ends extended along the fitted direction.
TEST(Polyline, OffsetOfNoisySideHasNoLoops) {
  const Polyline l = noisy_side(32);
  for (const double d : {3.5, -3.5}) {
    SCOPED_TRACE(d);
    const Polyline o = offset(l, d, 10.0, 4.5);
    ASSERT_GE(o.size(), 4u);
    EXPECT_FALSE(crosses_itself(o));
    for (std::size_t k = 1; k + 1 < o.size(); ++k) {
      const double at = distance_to(l, o[k]);
      EXPECT_GE(at, 3.5 - 1e-6);
      EXPECT_LE(at, 5 * 3.5);
    }
    EXPECT_NEAR(o[1].y(), d, 0.1);
    // The extensions: 10 m long, within 2° of east.
    const Vector2d first = o[1] - o[0], last = o.back() - o[o.size() - 2];
    EXPECT_NEAR(first.norm(), 10.0, 1e-9);
    EXPECT_NEAR(last.norm(), 10.0, 1e-9);
    EXPECT_LT(std::abs(first.y()), 10 * std::sin(2.0 * std::numbers::pi / 180));
    EXPECT_GT(first.x(), 0.0);
  }
}

// A closed square ring (counter-clockwise) moved 1 m left is the ring 1 m inside, 8 × 4 = 32 m,
// and not extended.
TEST(Polyline, ClosedPolylineIsOffsetAsARing) {
  const Polyline ring{{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 0}};
  const Polyline o = offset(ring, 1, 5);
  EXPECT_NEAR(length_m(o), 32.0, 1e-9);
  EXPECT_EQ(o.front(), o.back());
  for (const auto& p : o) EXPECT_NEAR(distance_to(ring, p), 1.0, 1e-9);
}

// Crossings, each by hand: the diagonals of a 10 m square meet at (5, 5), 7.07 m along each.
TEST(Polyline, IntersectionsWithTheirArcLengths) {
  const auto x = intersections({{0, 0}, {10, 10}}, {{0, 10}, {10, 0}});
  ASSERT_EQ(x.size(), 1u);
  expect_point(x[0].point, {5, 5});
  EXPECT_NEAR(x[0].s_a_m, std::sqrt(50.0), 1e-12);
  EXPECT_NEAR(x[0].s_b_m, std::sqrt(50.0), 1e-12);
  // Through a vertex of a (where two of its segments end): once.
  const auto v = intersections({{0, 0}, {5, 0}, {10, 0}}, {{5, -5}, {5, 5}});
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NEAR(v[0].s_a_m, 5.0, 1e-12);
  EXPECT_NEAR(v[0].s_b_m, 5.0, 1e-12);
  // Overlapping along y = 0 from x = 5 to 10: both ends.
  const auto o = intersections({{0, 0}, {10, 0}}, {{5, 0}, {15, 0}});
  ASSERT_EQ(o.size(), 2u);
  EXPECT_NEAR(o[0].s_a_m, 5.0, 1e-12);
  EXPECT_NEAR(o[0].s_b_m, 0.0, 1e-12);
  EXPECT_NEAR(o[1].s_a_m, 10.0, 1e-12);
  EXPECT_NEAR(o[1].s_b_m, 5.0, 1e-12);
  EXPECT_TRUE(intersections({{0, 0}, {10, 0}}, {{0, 1}, {10, 1}}).empty());
  EXPECT_TRUE(intersections({{0, 0}, {10, 0}}, {{11, -1}, {11, 1}}).empty());
}

// Long polylines (their runs of 32 segments boxed): y = sin(x + 0.1) over [0, 10π] in 2000
// segments against the x axis in 1000: it crosses at x = kπ − 0.1, k = 1 … 10.
TEST(Polyline, IntersectionsOfLongPolylines) {
  Polyline wave, axis;
  for (int k = 0; k <= 2000; ++k) {
    const double x = 10 * std::numbers::pi * k / 2000;
    wave.emplace_back(x, std::sin(x + 0.1));
  }
  for (int k = 0; k <= 1000; ++k) axis.emplace_back(10 * std::numbers::pi * k / 1000, 0.0);
  const auto x = intersections(axis, wave);
  ASSERT_EQ(x.size(), 10u);
  for (std::size_t k = 0; k < 10; ++k) {
    EXPECT_NEAR(x[k].point.x(), (k + 1) * std::numbers::pi - 0.1, 1e-4);  // chords of 0.016 m
    EXPECT_NEAR(x[k].s_a_m, x[k].point.x(), 1e-9);
  }
}

}  // namespace
}  // namespace tillsim::field
