// The polygon checker (check::BoundaryIndex) against hand calculation, the Box2D checker and the
// Eigen brute force, on fields that are not convex, GPS-traced rings and fields with holes.
#include "tillsim/check/boundary_index.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <thread>

#include <gtest/gtest.h>

#include "random_turn.hpp"
#include "tillsim/turn/turn_path.hpp"

namespace tillsim::check {
namespace {

constexpr double pi = std::numbers::pi;
using V = Eigen::Vector2d;
using Ring = std::vector<V>;

/// Proper crossings or touches between non-adjacent edges (the ring is not simple).
bool simple(const Ring& r) {
  const std::size_t n = r.size();
  auto orient = [](const V& a, const V& b, const V& c) { return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x(); };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;
      const V &a = r[i], &b = r[(i + 1) % n], &c = r[j], &d = r[(j + 1) % n];
      const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
      if (o1 == 0 && o2 == 0) {  // on one line: they meet if their boxes do
        if (std::max(a.x(), b.x()) >= std::min(c.x(), d.x()) && std::max(c.x(), d.x()) >= std::min(a.x(), b.x()) &&
            std::max(a.y(), b.y()) >= std::min(c.y(), d.y()) && std::max(c.y(), d.y()) >= std::min(a.y(), b.y()))
          return false;
        continue;
      }
      if (((o1 <= 0 && o2 >= 0) || (o1 >= 0 && o2 <= 0)) && ((o3 <= 0 && o4 >= 0) || (o3 >= 0 && o4 <= 0))) return false;
    }
  return true;
}

/// Random fields, about 60 m across: convex, L, U, star-like (a reflex corner between every two
/// spikes), and a GPS trace of an L about 120 m across (its edges cut every 0.3–3 m and each point
/// moved by up to 5 cm: about 300 vertices).
enum class Shape { convex, l, u, star, gps };
constexpr Shape kShapes[] = {Shape::convex, Shape::l, Shape::u, Shape::star, Shape::gps};
const char* name(Shape s) {
  switch (s) {
    case Shape::convex: return "convex";
    case Shape::l: return "L";
    case Shape::u: return "U";
    case Shape::star: return "star";
    case Shape::gps: return "gps";
  }
  return "?";
}

Ring random_ring(Shape shape, std::mt19937& rng) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (;;) {
    Ring r;
    switch (shape) {
      case Shape::convex: {
        const int n = 3 + static_cast<int>(U(rng) * 8);
        std::vector<double> a;
        for (int i = 0; i < n; ++i) a.push_back(2 * pi * U(rng));
        std::sort(a.begin(), a.end());
        const double rx = 15 + 15 * U(rng), ry = 15 + 15 * U(rng);
        for (const double t : a) r.emplace_back(rx * std::cos(t), ry * std::sin(t));
        break;
      }
      case Shape::l: case Shape::gps: {
        const double size = shape == Shape::gps ? 3.0 : 1.0;  // a GPS ring's L is about 120 m across: ~300 vertices
        const double w = size * (30 + 20 * U(rng)), h = size * (30 + 20 * U(rng));
        const double cx = 10 + (w - 20) * U(rng), cy = 10 + (h - 20) * U(rng);
        r = {{0, 0}, {w, 0}, {w, cy}, {cx, cy}, {cx, h}, {0, h}};
        for (auto& p : r) p -= V(cx / 2, cy / 2);
        break;
      }
      case Shape::u: {
        const double w = 30 + 20 * U(rng), h = 30 + 20 * U(rng), gap = 6 + 10 * U(rng), depth = 8 + (h - 16) * U(rng);
        const double g0 = (w - gap) * (0.3 + 0.4 * U(rng));
        r = {{0, 0}, {w, 0}, {w, h}, {g0 + gap, h}, {g0 + gap, h - depth}, {g0, h - depth}, {g0, h}, {0, h}};
        for (auto& p : r) p -= V(w / 2, 4);
        break;
      }
      case Shape::star: {
        const int n = 5 + static_cast<int>(U(rng) * 5);
        for (int i = 0; i < 2 * n; ++i) {
          const double t = pi * i / n + 0.2 * (U(rng) - 0.5);
          const double rad = i % 2 == 0 ? 18 + 10 * U(rng) : 8 + 6 * U(rng);
          r.emplace_back(rad * std::cos(t), rad * std::sin(t));
        }
        break;
      }
    }
    if (shape != Shape::gps)
      for (auto& p : r) p *= 1.5;  // about 60 m across
    if (shape == Shape::gps) {
      Ring dense;
      std::normal_distribution<double> noise(0.0, 0.05 / 2);
      for (std::size_t k = 0; k < r.size(); ++k) {
        const V a = r[k], b = r[(k + 1) % r.size()];
        for (double s = 0; s < (b - a).norm(); s += 0.3 + 2.7 * U(rng)) {
          const V p = a + s / (b - a).norm() * (b - a);
          dense.push_back(p + V(std::clamp(noise(rng), -0.05, 0.05), std::clamp(noise(rng), -0.05, 0.05)));
        }
      }
      r = dense;
    }
    if (simple(r)) return r;
  }
}

/// Whether, at the pose, a footprint vertex `depth` outside the field is as far from edge e1 as from
/// e2 (a ridge between them), or either edge is named by a field corner inside a part.
bool same_depth(const vehicle::Footprint& fp, const path::Pose& pose, const Boundary& field, std::size_t e1, std::size_t e2,
                double depth) {
  if (e1 == e2 || field.reflex(e1) || field.reflex(e2)) return true;
  const double c = std::cos(pose.heading_rad), s = std::sin(pose.heading_rad);
  for (const auto& part : fp.parts)
    for (const auto& v : part) {
      const V q = pose.p + V(c * v.x() - s * v.y(), s * v.x() + c * v.y());
      auto to = [&](std::size_t e) {
        const V a = field[e], b = field[e + 1];
        const double t = std::clamp((q - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
        return (q - (a + t * (b - a))).norm();
      };
      if (!field.contains(q) && std::abs(to(e1) - depth) < 1e-3 && std::abs(to(e2) - depth) < 1e-3) return true;
    }
  return false;
}

vehicle::Footprint paper_machine() { return vehicle::make_footprint({}, {}); }
vehicle::Footprint big_machine() {
  vehicle::TractorDef t;
  t.length_m = 4.6, t.width_m = 2.4, t.rear_overhang_m = 1.0, t.min_turn_radius_m = 4.5;
  vehicle::ImplementDef im;
  im.width_m = 3.0, im.hitch_offset_m = 0.9, im.length_m = 2.0, im.body_width_m = 3.1;
  return vehicle::make_footprint(t, im);
}

/// A random manoeuvre of the kinds plans drive, from a random pose near the boundary (up to 0.5 m
/// outside, 15 m inside it): a turn of any type, a corner turn, a Dubins transfer, a straight, a
/// reverse run.
path::Path random_path(std::mt19937& rng, double r, const Boundary& field) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const std::size_t k = static_cast<std::size_t>(U(rng) * field.size()) % field.size();
  const V a = field[k], b = field[k + 1], inward = V(-(b - a).y(), (b - a).x()).normalized();
  const path::Pose from{a + U(rng) * (b - a) + (-0.5 + 15.5 * U(rng)) * inward, 2 * pi * U(rng)};
  const V ahead(std::cos(from.heading_rad), std::sin(from.heading_rad)), left(-ahead.y(), ahead.x());
  switch (static_cast<int>(U(rng) * 5)) {
    case 0: return test::random_turn(rng, r, from);
    case 1: {
      const path::Pose to{from.p + (r + 6 * U(rng)) * ahead + (U(rng) < 0.5 ? 1 : -1) * (r + 6 * U(rng)) * left,
                          from.heading_rad + (2 * U(rng) - 1) * 0.75 * pi};
      if (auto q = path::corner_turn(from, to, r)) return *q;
      return path::dubins(from, to, r);
    }
    case 2: {
      const path::Pose to{from.p + V(-8 + 16 * U(rng), -8 + 16 * U(rng)), 2 * pi * U(rng)};
      return path::dubins(from, to, r);
    }
    case 3: return path::Path(from).straight(2 + 12 * U(rng), path::Drive::forward, true);
    default: {
      const double len = 1 + 10 * U(rng);
      return path::Path(from).straight(len, path::Drive::reverse).arc(r, (U(rng) - 0.5) * pi, path::Drive::reverse).straight(len);
    }
  }
}

TEST(PolygonClearance, AgreesWithBox2dAndTheBruteForceOnRandomFieldsAndPaths) {
  std::mt19937 rng(20270101);  // fixed seed: the same cases on every run
  int crossing = 0, cases = 0;
  for (const Shape shape : kShapes) {
    // Box2D samples every 1 cm (2 cm on a GPS ring): a minimum between samples sits above the true
    // one by the samples' sagitta, under 0.5 mm; every stretch that reaches the bund is searched
    // to 0.1 mm.
    const auto box2d = make_box2d_checker(shape == Shape::gps ? 0.02 : 0.01);
    for (int f = 0; f < (shape == Shape::gps ? 4 : 8); ++f) {
      const Ring ring = random_ring(shape, rng);
      const Boundary field(ring);
      const BoundaryIndex index(field);
      for (int i = 0; i < (shape == Shape::gps ? 5 : 6); ++i) {
        const bool big = (i % 2) == 1;
        const auto fp = big ? big_machine() : paper_machine();
        const auto p = random_path(rng, big ? 4.5 : 2.65, field);
        const auto mine = index.clearance(p, fp);
        const auto b = box2d->check(p, fp, field);
        const auto o = brute_force_clearance(p, fp, field, 0.005);
        const std::string what = std::string(name(shape)) + " field " + std::to_string(f) + " path " + std::to_string(i);
        EXPECT_NEAR(mine.min_clearance_m, b.min_clearance_m, 1e-3) << what;
        if (std::abs(mine.min_clearance_m) > 1e-3) {
          EXPECT_EQ(mine.crosses, b.crosses) << what;
        }
        // Over the bund, the edge it is measured to; where the deepest vertex is as far from two edges
        // (the ridge between them), the samples either side of it name either.
        if (mine.min_clearance_m < -1e-3) {
          EXPECT_TRUE(same_depth(fp, mine.worst, field, mine.edge, b.edge, -mine.min_clearance_m))
              << what << ": edges " << mine.edge << " and " << b.edge;
        }
        // No sample of the brute force lies below the minimum (searched to 0.01 mm)…
        EXPECT_LE(mine.min_clearance_m, o.min_clearance_m + 2e-5) << what;
        // …and the minimum is the brute force's clearance at the worst pose, on the path at s_m.
        EXPECT_NEAR((p.at(mine.s_m).p - mine.worst.p).norm(), 0.0, 1e-6) << what;
        EXPECT_NEAR(brute_force_clearance(path::Path(mine.worst), fp, field).min_clearance_m, mine.min_clearance_m, 1e-9) << what;
        crossing += mine.crosses;
        ++cases;
      }
    }
  }
  EXPECT_GT(crossing, cases / 5);  // the cases cover both sides of the bund
  EXPECT_LT(crossing, cases * 4 / 5);
}

// An L of 20 m with its inner (reflex) corner at (10, 10).
const Boundary kL{{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}};

vehicle::Footprint square(double half) { return {{{{-half, -half}, {half, -half}, {half, half}, {-half, half}}}}; }

TEST(PolygonClearance, AFieldCornerInsideAPartCrossesWithNoVertexOutside) {
  // Hand (as NonConvexClearance's): a 2√2 m square turned 45° at (9.5, 9.5) has every vertex inside
  // the L and the corner (10, 10) inside it, 1/√2 from its side x + y = 21.
  const BoundaryIndex index(kL);
  const auto c = index.clearance(path::Path(path::Pose{{9.5, 9.5}, pi / 4}), square(std::sqrt(2.0)));
  EXPECT_TRUE(c.crosses);
  EXPECT_NEAR(c.min_clearance_m, -1 / std::sqrt(2.0), 1e-12);
  EXPECT_EQ(c.edge, 3u);  // named by the corner: edge 3 starts there
  // 2 m back along the diagonal it clears the corner by 3/√2 (x + y = 17 to the corner).
  const auto d = index.clearance(path::Path(path::Pose{{7.5, 7.5}, pi / 4}), square(std::sqrt(2.0)));
  EXPECT_FALSE(d.crosses);
  EXPECT_NEAR(d.min_clearance_m, 3 / std::sqrt(2.0), 1e-12);
}

TEST(PolygonClearance, AStraightThroughTheMissingSquareIsFoundWithoutSamples) {
  // Hand: a point from (7, 15) to (15, 7), both ends inside the L, cuts the missing square along
  // x + y = 22; its deepest point is (11, 11), 1 m beyond both inner edges.
  const auto p = path::Path({{7, 15}, -pi / 4}).straight(8 * std::sqrt(2.0));
  const auto c = BoundaryIndex(kL).clearance(p, vehicle::point_footprint());
  EXPECT_TRUE(c.crosses);
  EXPECT_NEAR(c.min_clearance_m, -1.0, 1e-5);
  EXPECT_NEAR(c.worst.p.x(), 11.0, 1e-4);
  EXPECT_NEAR(c.worst.p.y(), 11.0, 1e-4);
  EXPECT_GE(c.swept_contacts, 1);
}

TEST(PolygonClearance, AnExcursionOfAnArcBetweenItsEndsIsFound) {
  // Hand: a point drives 1 m to the bund x = 1 of the L's east arm (moved so), then a left half
  // circle of r = 0.2 out to x = 1.2 and back onto the bund at (1, 0.4): both ends of the arc are
  // on the bund, the deepest point (1.2, 0.2) is 0.2 m beyond it.
  const Boundary l{{-19, -10}, {1, -10}, {1, 10}, {-9, 10}, {-9, 20}, {-19, 20}};
  path::Path p(path::Pose{{0, 0}, 0.0});
  p.straight(1.0).arc(0.2, pi);
  const auto c = BoundaryIndex(l).clearance(p, vehicle::point_footprint());
  EXPECT_TRUE(c.crosses);
  EXPECT_NEAR(c.min_clearance_m, -0.2, 1e-5);
  EXPECT_NEAR(c.worst.p.x(), 1.2, 1e-5);
  EXPECT_NEAR(c.worst.p.y(), 0.2, 5e-3);  // within 0.01 mm of the depth, a pose within 3 mm of the apex
  EXPECT_EQ(c.edge, 1u);
}

TEST(PolygonClearance, APassEndingOnTheBundTouchesIt) {
  // Hand: a 1 m square driven north in the L's west arm from y = 2 until its front is on the north
  // bund y = 20 touches it (0), and 1 cm further crosses by 1 cm; its sides clear the arm's sides
  // x = 0 and x = 10 by 4.5 m.
  const BoundaryIndex index(kL);
  const auto to = path::Path({{5, 2}, pi / 2}).straight(17.5);
  const auto c = index.clearance(to, square(0.5));
  EXPECT_FALSE(c.crosses);
  EXPECT_NEAR(c.min_clearance_m, 0.0, 1e-12);
  EXPECT_NEAR(c.s_m, 17.5, 1e-9);  // where it first comes that close
  EXPECT_EQ(c.edge, 4u);
  const auto over = index.clearance(path::Path({{5, 2}, pi / 2}).straight(17.51), square(0.5));
  EXPECT_TRUE(over.crosses);
  EXPECT_NEAR(over.min_clearance_m, -0.01, 1e-9);
  // Along the arm's middle the least clearance is to the north bund at the start's distance.
  EXPECT_NEAR(index.clearance(path::Path({{5, 10}, pi / 2}).straight(4), square(0.5)).min_clearance_m, 4.5, 1e-12);
}

TEST(PolygonClearance, AnEdgeAcrossAPartWithNeitherInsideTheOtherIsADistanceOfNothing) {
  // A 1 m inlet, 6 m deep, in the south bund of a 20 m square; a 4 m × 2 m part across it, every
  // vertex inside the field and neither of the inlet's corners inside the part. Its distance to the
  // inlet's sides is 0 (they cross it), as Box2D's b2Distance has it; the measure has no depth for
  // it (only a vertex outside or a corner inside has one), so it touches rather than crosses.
  const Boundary inlet{{0, 0}, {9.5, 0}, {9.5, 6}, {10.5, 6}, {10.5, 0}, {20, 0}, {20, 20}, {0, 20}};
  const vehicle::Footprint part{{{{-2, -1}, {2, -1}, {2, 1}, {-2, 1}}}};
  const path::Path at(path::Pose{{10, 3}, 0.0});
  const auto c = BoundaryIndex(inlet).clearance(at, part);
  EXPECT_EQ(c.min_clearance_m, 0.0);
  EXPECT_FALSE(c.crosses);
  EXPECT_NEAR(make_box2d_checker()->check(at, part, inlet).min_clearance_m, 0.0, 1e-6);
  // Driven 1 m along the inlet it stays so; driven across it from the west, its front vertices,
  // halfway across the inlet, are 0.5 m from its sides.
  EXPECT_EQ(BoundaryIndex(inlet).clearance(path::Path({{10, 2.5}, pi / 2}).straight(1), part).min_clearance_m, 0.0);
  const auto across = BoundaryIndex(inlet).clearance(path::Path({{5, 3}, 0.0}).straight(10), part);
  EXPECT_TRUE(across.crosses);
  EXPECT_NEAR(across.min_clearance_m, -0.5, 1e-5);
}

// A 40 m square field with a 4 m square obstacle (a hole) from (10, 10) to (14, 14).
const std::vector<Ring> kHoled{{{0, 0}, {40, 0}, {40, 40}, {0, 40}}, {{10, 10}, {14, 10}, {14, 14}, {10, 14}}};

TEST(PolygonClearance, AHoleIsABundOnEverySide) {
  const BoundaryIndex index(kHoled);
  EXPECT_EQ(index.edge_count(), 8u);
  EXPECT_TRUE(index.contains({5, 5}));
  EXPECT_FALSE(index.contains({12, 12}));  // in the obstacle
  EXPECT_TRUE(index.contains({14, 12}));   // on its edge
  // Hand: a point driven east along y = 9 passes 1 m south of the obstacle (its edge y = 10, edge 4,
  // the hole turned clockwise so the field lies on its edges' left); the south bund is 9 m away.
  const auto past = index.clearance(path::Path({{2, 9}, 0.0}).straight(20), vehicle::point_footprint());
  EXPECT_FALSE(past.crosses);
  EXPECT_NEAR(past.min_clearance_m, 1.0, 1e-12);
  EXPECT_GE(past.edge, 4u);
  EXPECT_NEAR(index.edge(past.edge).first.y(), 10.0, 0.0);
  // A 1 m square driven through the middle of it: its vertices get 1.5 m inside it at most (one
  // vertex or another is that deep from x = 11 to x = 13).
  const auto through = index.clearance(path::Path({{2, 12}, 0.0}).straight(20), square(0.5));
  EXPECT_TRUE(through.crosses);
  EXPECT_NEAR(through.min_clearance_m, -1.5, 1e-5);
  EXPECT_GE(through.worst.p.x(), 11.0 - 1e-3);
  EXPECT_LE(through.worst.p.x(), 13.0 + 1e-3);
  // A 4 m square part over an obstacle of 0.2 m, which holds none of its vertices: the obstacle's
  // corners are inside the part, 1.9 m from its sides.
  const BoundaryIndex post(std::vector<Ring>{{{0, 0}, {40, 0}, {40, 40}, {0, 40}}, {{11.9, 11.9}, {12.1, 11.9}, {12.1, 12.1}, {11.9, 12.1}}});
  const auto over = post.clearance(path::Path(path::Pose{{12, 12}, 0.0}), square(2.0));
  EXPECT_TRUE(over.crosses);
  EXPECT_NEAR(over.min_clearance_m, -1.9, 1e-12);
  // Rings given either way round give the same answers.
  const BoundaryIndex turned(std::vector<Ring>{{{0, 0}, {0, 40}, {40, 40}, {40, 0}}, {{10, 10}, {10, 14}, {14, 14}, {14, 10}}});
  EXPECT_NEAR(turned.clearance(path::Path({{2, 12}, 0.0}).straight(20), square(0.5)).min_clearance_m, -1.5, 1e-5);
  EXPECT_THROW(BoundaryIndex(std::vector<Ring>{{{0, 0}, {1, 0}}}), std::invalid_argument);
  EXPECT_THROW(BoundaryIndex(std::vector<Ring>{}), std::invalid_argument);
}

TEST(PolygonClearance, LeavesByIsTheMarginLessTheClearanceWhereItMatters) {
  std::mt19937 rng(5);  // fixed seed: the same cases on every run
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const auto fp = big_machine();
  int fits = 0, leaves = 0;
  for (int f = 0; f < 6; ++f) {
    const Boundary field(random_ring(f % 2 ? Shape::gps : Shape::star, rng));
    const BoundaryIndex index(field);
    for (int i = 0; i < 20; ++i) {
      const auto p = random_path(rng, 4.5, field);
      const double margin = 0.5 * U(rng);
      const double c = index.clearance(p, fp).min_clearance_m;
      const double full = index.leaves_by(p, fp, margin, 1e9);  // never stops early
      const std::string what = std::to_string(f) + "/" + std::to_string(i);
      EXPECT_NEAR(full, std::max(margin - c, 0.0), 1e-4) << what;  // clipped at −slack = 0
      // With a slack the value below 0 is exact too, down to −slack.
      EXPECT_NEAR(index.leaves_by(p, fp, margin, 1e9, 2.0), std::max(margin - c, -2.0), 1e-4) << what;
      // Stopping as soon as it leaves: a value above 0, and no more than the true one.
      const double quick = index.leaves_by(p, fp, margin);
      if (margin - c > 1e-4) {
        EXPECT_GT(quick, 0.0) << what;
        EXPECT_LE(quick, margin - c + 1e-9) << what;
        ++leaves;
      } else if (margin - c < -1e-4) {
        EXPECT_LE(quick, 0.0) << what;
        ++fits;
      }
    }
  }
  EXPECT_GT(fits, 10);
  EXPECT_GT(leaves, 10);
  // Near 0, the sign: the square of APassEndingOnTheBundTouchesIt 0.1 mm short of the bund keeps a
  // margin of 0.05 mm and not one of 0.15 mm.
  const BoundaryIndex index(kL);
  const auto p = path::Path({{5, 2}, pi / 2}).straight(17.5 - 1e-4);
  EXPECT_LE(index.leaves_by(p, square(0.5), 0.5e-4), 0.0);
  EXPECT_GT(index.leaves_by(p, square(0.5), 1.5e-4), 0.0);
  EXPECT_NEAR(index.leaves_by(p, square(0.5), 1.5e-4), 0.5e-4, 1e-9);
}

TEST(PolygonClearance, TwoThreadsGetTheSameAnswersAsOne) {
  std::mt19937 rng(9);  // fixed seed: the same cases on every run
  const Boundary field(random_ring(Shape::gps, rng));
  const BoundaryIndex index(field);
  const auto checker = make_polygon_checker();  // its index kept per thread
  std::vector<path::Path> paths;
  for (int i = 0; i < 60; ++i) paths.push_back(random_path(rng, 4.5, field));
  const auto fp = big_machine();
  auto all = [&](std::vector<double>& out) {
    for (const auto& p : paths) out.push_back(index.clearance(p, fp).min_clearance_m), out.push_back(checker->check(p, fp, field).min_clearance_m);
  };
  std::vector<double> one, a, b;
  all(one);
  std::thread ta([&] { all(a); }), tb([&] { all(b); });
  ta.join(), tb.join();
  EXPECT_EQ(a, one);
  EXPECT_EQ(b, one);
}

}  // namespace
}  // namespace tillsim::check
