// Fields of other shapes than the rectangle: parallelograms and trapezoids whose inner passes are
// counted and measured by hand, an L whose lines of passes fall into two cells, a U whose lines
// are cut in two, and the coverage of random polygons accounted to the last square millimetre.
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tillsim/run/run.hpp"
#include "tillsim/scenario/load.hpp"

namespace tillsim::scenario {
namespace {

using route::OpKind;
using route::Part;

// The paper's setting (scenarios/paper/default.yaml) with the field left to `field`.
std::string paper(const std::string& field, const std::string& method = "semi_continuous") {
  return "schema_version: 1\nfield: {headland_m: 7, " + field +
         "}\ntractor: {min_turn_radius_m: 2.65}\nimplement: {kind: moldboard_plow, width_m: 0.7, speed_m_s: 1.0}\n"
         "plan: {peripheral: " + method + "}\n";
}

std::vector<double> inner_lengths(const plan::Plan& p) {
  std::vector<double> out;
  for (const auto& op : p.ops)
    if (op.kind == OpKind::work && op.part == Part::inner) out.push_back(op.paper.length_m);
  return out;
}

int count_of(const std::vector<double>& v, double length_m) {
  return static_cast<int>(std::count_if(v.begin(), v.end(), [&](double x) { return std::abs(x - length_m) < 1e-6; }));
}

/// Every operation starts where the one before it ended, facing the same way (as driven).
void expect_continuous(const plan::Plan& p) {
  for (std::size_t i = 1; i < p.ops.size(); ++i) {
    const auto a = p.ops[i - 1].path.end(), b = p.ops[i].path.start();
    EXPECT_LT((a.p - b.p).norm(), 1e-6) << "#" << i << " " << route::label(p.ops[i - 1]) << " → " << route::label(p.ops[i]);
    EXPECT_LT(std::abs(std::remainder(a.heading_rad - b.heading_rad, 2 * std::numbers::pi)), 1e-6) << "#" << i;
  }
}

/// worked − plowed twice + unplowed = the field's area (the accounting identity).
void expect_accounted(const run::MethodResult& m, double field_m2) {
  EXPECT_NEAR(m.area.field_m2, field_m2, 1e-6);
  EXPECT_NEAR(m.area.worked_m2 - m.area.plowed_twice_m2 + m.area.unplowed_m2, field_m2, 1e-6);
  for (const auto& n : m.area.plowed_twice) EXPECT_EQ(n.reason.find("not explained"), std::string::npos) << n.reason;
}

/// A parametric shape of the paper's 50 m × 200 m (semi-continuous): its inner passes, `lines` of
/// them, `full` running the whole 186 m between the ring's ends and none longer; its operations
/// joined and its area, still W·L, accounted. A pass runs where its cut's centre is in the inner
/// area (beside a slanted end the cut reaches half its width over it, worked again by the ring).
void expect_inner_lines(const std::string& shape, std::size_t lines, int full) {
  const auto r = run::simulate(load_string(paper("length_m: 200, width_m: 50, " + shape), "shape.yaml"));
  const auto& m = r.result();
  const auto lengths = inner_lengths(m.plan);
  EXPECT_EQ(lengths.size(), lines);
  EXPECT_EQ(count_of(lengths, 186.0), full);
  for (const double x : lengths) EXPECT_LE(x, 186.0 + 1e-9);
  expect_continuous(m.plan);
  expect_accounted(m, 10000.0);
}

TEST(Shape, AParallelogramsInnerPassesAreCountedAndMeasuredByHand) {
  // 50 m ends across the passes, 200 m apart, the sides leaning 10°; the ring of 7 m inside it
  // (semi-continuous). By hand: the inset's ends lie 7 m in (y = 7, 193), 186 m apart; a side
  // moves l / cos 10° = 7.1081 m across, so an end of the inset is 50 − 2·7.1081 = 35.7838 m wide
  // and its far end is 186·tan 10° = 32.7971 m further across: the passes span 68.5809 m, in
  // ⌈68.5809 / 0.7⌉ = 98 lines. A line runs the full 186 m where its centre meets both ends: in
  // [32.7971, 35.7838] from the near corner, (j + ½)·0.7 there: j = 47…50, four passes.
  expect_inner_lines("shape: parallelogram, skew_deg: 10", 98, 4);
}

TEST(Shape, ATrapezoidsInnerPassesAreCountedAndMeasuredByHand) {
  // Ends of 66.667 m and 33.333 m (taper 0.5, mean 50 m), 200 m apart: each side leans
  // 16.667/200 (tan φ = 1/12, cos φ = 0.996546). The inset moves a side l / cos φ = 7.0243 m
  // across: at y = 7 the inner area runs from 7/12 + 7.0243 = 7.6076 m to 59.0591 m, 51.4515 m:
  // ⌈73.502⌉ = 74 lines. At y = 193 it runs from 23.1076 to 43.5591 m; a line is 186 m long where
  // its centre meets that end: in [23.1076, 43.5591] − 7.6076 = [15.5, 35.9515], (j + ½)·0.7
  // there: j = 22…50, 29.
  expect_inner_lines("shape: trapezoid, taper: 0.5", 74, 29);
}

TEST(Shape, AnLsLinesFallIntoTwoCellsJoinedByATransfer) {
  // A 100 × 60 m block with a 40 × 150 m arm on its west side; the inset by 7 m is the arm
  // x ∈ [7, 33], y ∈ [7, 143] and the block x ∈ [7, 93], y ∈ [7, 53]: 86 m across, ⌈122.86⌉ = 123
  // lines. A line is the arm's (136 m) while its centre is at x ≤ 33: (j + ½)·0.7 ≤ 26, j ≤ 36:
  // 37 of them; the other 86 are the block's (46 m). The arm's last line and the
  // block's first end 90 m apart: no headland holds that turn, so they are two cells, joined by a
  // transfer (hand).
  const auto r = run::simulate(load_string(
      paper("boundary_m: [[0, 0], [100, 0], [100, 60], [40, 60], [40, 150], [0, 150]]"), "l.yaml"));
  const auto& m = r.result();
  const auto lengths = inner_lengths(m.plan);
  EXPECT_EQ(lengths.size(), 123u);
  EXPECT_EQ(count_of(lengths, 136.0), 37);
  EXPECT_EQ(count_of(lengths, 46.0), 86);
  // Between the first inner pass and the last, one transfer leaves an arm pass for a block pass.
  int between_cells = 0;
  const auto& ops = m.plan.ops;
  for (std::size_t i = 0; i + 1 < ops.size(); ++i)
    if (ops[i].kind == OpKind::transfer && ops[i].part == Part::inner && i > 0 && ops[i - 1].kind == OpKind::work &&
        std::abs(ops[i - 1].paper.length_m - 136.0) < 1e-6 && ops[i + 1].kind == OpKind::work &&
        std::abs(ops[i + 1].paper.length_m - 46.0) < 1e-6)
      ++between_cells;
  EXPECT_EQ(between_cells, 1);
  expect_continuous(m.plan);
  expect_accounted(m, 100 * 60 + 40 * 90);
}

TEST(Shape, TheMixedMethodsOneStripAccountingIsTheRectanglesAndRefusedOnAnotherShape) {
  // plan.mixed_headland_strips: 1 leaves one of the rectangle's two end headlands' middle strip
  // unplowed, the paper's accounting (docs/errata.md E9); a field of another shape has as many
  // bands as sides its passes end on, and `best` skips mixed there, naming the key.
  const auto r = run::simulate(load_string(
      paper("boundary_m: [[0, 0], [100, 0], [100, 60], [40, 60], [40, 150], [0, 150]]", "best, mixed_headland_strips: 1"), "l.yaml"));
  bool skipped = false;
  for (const auto& k : r.skipped)
    if (k.method == "mixed") skipped = k.why.reason.find("rectangle's two end headlands") != std::string::npos;
  EXPECT_TRUE(skipped);
  for (const auto& m : r.methods) EXPECT_NE(m.plan.method_name(), "mixed");
}

TEST(Shape, AUsLinesAcrossItsArmsAreCutInTwoPieces) {
  // A U: 100 m wide, 100 m deep, a 40 m wide notch 60 m deep in the middle of its top; passes at
  // 0° (along x). The inset's lines at y ∈ (47, 93) cross the arms x ∈ [7, 23] and [77, 93]:
  // pieces of 16 m, two a line; below y = 33 a line crosses the whole 86 m (hand).
  const auto r = run::simulate(load_string(
      "schema_version: 1\nfield: {headland_m: 7, boundary_m: [[0, 0], [100, 0], [100, 100], [70, 100], [70, 40], [30, 40], "
      "[30, 100], [0, 100]]}\ntractor: {min_turn_radius_m: 2.65}\nimplement: {kind: moldboard_plow, width_m: 0.7, "
      "speed_m_s: 1.0}\nplan: {peripheral: semi_continuous, driving_angle_deg: 0}\n",
      "u.yaml"));
  const auto& m = r.result();
  const auto lengths = inner_lengths(m.plan);
  EXPECT_GT(count_of(lengths, 16.0), 2 * 60);  // (93 − 47)/0.7 ≈ 65 lines, two pieces each
  EXPECT_GT(count_of(lengths, 86.0), 30);
  expect_continuous(m.plan);
  expect_accounted(m, 100 * 100 - 40 * 60);
}

/// The ring's operations of a continuous plan by kind and lap: arcs, corners, reverse runs.
struct RingCount {
  int arcs = 0, corners = 0, corner_runs = 0;
  double arc_m = 0.0;
};
RingCount ring_of(const plan::Plan& p) {
  RingCount c;
  for (const auto& op : p.ops) {
    if (op.kind == OpKind::arc) ++c.arcs, c.arc_m += op.paper.length_m;
    if (op.kind == OpKind::corner) ++c.corners;
    if (op.kind == OpKind::reverse && op.part == Part::ring_corner) ++c.corner_runs;
  }
  return c;
}

TEST(Shape, TheContinuousRingArcsEveryConvexCornerAndTurnsAReflexOneWithTheCornerManoeuvre) {
  // The L (above): 10 laps of 0.7 m in its 7 m headland. Its five convex corners are right angles:
  // an arc of r1 = 3.5 m at each, 10 × 5 = 50 arcs of π/2·3.5 m; ⌈2·3.5·sin 45°/0.7⌉ = ⌈7.07⌉ = 8
  // reverse runs at each, 40. Its reflex corner is the corner manoeuvre on every lap: 10 (hand).
  const auto l = run::simulate(load_string(
      paper("boundary_m: [[0, 0], [100, 0], [100, 60], [40, 60], [40, 150], [0, 150]]", "continuous"), "l.yaml"));
  const auto lc = ring_of(l.result().plan);
  EXPECT_EQ(lc.arcs, 50);
  EXPECT_NEAR(lc.arc_m, 50 * std::numbers::pi / 2 * 3.5, 1e-9);
  EXPECT_EQ(lc.corners, 10);
  EXPECT_EQ(lc.corner_runs, 40);
  expect_continuous(l.result().plan);
  expect_accounted(l.result(), 100 * 60 + 40 * 90);
  // The paper's field as a parallelogram leaning 20°: corners of 70° (the ring turns 110°) and
  // 110° (it turns 70°). Each lap's arcs turn it once round, 2π·3.5 m; at the sharp corners
  // ⌈2·3.5·sin 55°/0.7⌉ = ⌈8.19⌉ = 9 runs, at the blunt ones ⌈2·3.5·sin 35°/0.7⌉ = ⌈5.74⌉ = 6 (hand).
  const auto q = run::simulate(load_string(paper("length_m: 200, width_m: 50, shape: parallelogram, skew_deg: 20", "continuous"), "q.yaml"));
  const auto qc = ring_of(q.result().plan);
  EXPECT_EQ(qc.arcs, 40);
  EXPECT_NEAR(qc.arc_m, 10 * 2 * std::numbers::pi * 3.5, 1e-9);
  EXPECT_EQ(qc.corners, 0);
  EXPECT_EQ(qc.corner_runs, 2 * 9 + 2 * 6);
  expect_continuous(q.result().plan);
  expect_accounted(q.result(), 200 * 50);
  // Every strip counts: beyond the strips the moved-in laps leave by the bunds (the placing rule),
  // the coverage leaves no more than the slivers where strips meet at an angle (a union that lost
  // a strip would leave one 0.7 m wide along a whole side, 140 m² and more).
  EXPECT_LT(q.result().plan.coverage_gap_m2, 10.0);
}

TEST(Shape, RandomPolygonsAreAccountedExactly) {
  // Star-shaped polygons about a centre, convex and not, of 5 to 9 vertices at radii 60–110 m:
  // every method that plans one accounts for its whole area (worked − twice + unplowed), and
  // joins its operations.
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> radius(60.0, 110.0), jitter(-0.25, 0.25);
  int planned = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const int n = 5 + trial % 5;
    const bool convex = trial % 2 == 0;
    std::string pts;
    double area = 0.0;
    std::vector<std::pair<double, double>> v;
    for (int k = 0; k < n; ++k) {
      const double a = 2 * std::numbers::pi * (k + jitter(rng)) / n;
      const double rr = convex ? 90.0 : radius(rng);
      v.emplace_back(200 + rr * std::cos(a), 200 + rr * std::sin(a));
    }
    for (int k = 0; k < n; ++k) {
      const auto& [x0, y0] = v[static_cast<std::size_t>(k)];
      const auto& [x1, y1] = v[static_cast<std::size_t>((k + 1) % n)];
      area += (x0 * y1 - x1 * y0) / 2;
      pts += fmt::format("{}[{:.17g}, {:.17g}]", k ? ", " : "", x0, y0);
    }
    auto s = load_string(paper("boundary_m: [" + pts + "]", "best"), "r.yaml");
    s.clearance.mode = check::ClearanceMode::off;  // the coverage is the subject here
    const auto r = run::simulate(s);
    SCOPED_TRACE(pts);
    for (const auto& m : r.methods) {
      expect_accounted(m, std::abs(area));
      expect_continuous(m.plan);
      ++planned;
    }
  }
  // Mixed and back on each, semi-continuous and continuous on most (a short side may refuse a lap,
  // or continuous's arcs a side).
  EXPECT_GE(planned, 12 * 2 + 2 * 6);
}

}  // namespace
}  // namespace tillsim::scenario
