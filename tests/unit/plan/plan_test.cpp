// Plans built from field geometry: pass counts, land order, turn intervals, peripheral sequences.
// Expected values: the operation sequences of docs/validation.md §2 ("What the engine plans") and hand counts.
#include "tillsim/plan/plan.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <map>

#include <gtest/gtest.h>

#include "tillsim/field/field.hpp"
#include "tillsim/plan/method.hpp"
#include "tillsim/timing/time_model.hpp"

namespace tillsim::plan {
namespace {

/// The notes of the paper's accounting, without those of placing the machine (the strips beside the
/// bunds that the tractor's width and swing keep it from, the ends short of a bund), which depend on
/// the machine, not on the method.
std::vector<AreaNote> of_paper(const std::vector<AreaNote>& notes) {
  std::vector<AreaNote> out;
  for (const auto& n : notes)
    if (n.reason.find("passes beside a bund") == std::string::npos && n.reason.find("passes end short") == std::string::npos &&
        n.reason.find("passes start short") == std::string::npos)
      out.push_back(n);
  return out;
}

PlanInput paper_field(double w, double len) {
  PlanInput in;
  in.field = field::rectangle(len, w, 7.0);
  return in;
}

const auto model = timing::make_time_model({}, {}, {});

using route::OpKind;
using route::Operation;
using route::Part;

/// The plan of the named method; a failure of the test when there is none.
Plan build(const PlanInput& in, std::string_view method) {
  const PeripheralMethod* m = find_method(method);
  if (!m) {
    ADD_FAILURE() << "no method " << method;
    return {};
  }
  Outcome o = build_plan(in, *m, *model);
  if (!o.ok()) {
    ADD_FAILURE() << method << ": " << o.why.reason;
    return {};
  }
  return std::move(*o.plan);
}

std::vector<double> intervals(const Plan& p, Part part) {
  std::vector<double> out;
  for (const auto& op : p.ops)
    if (op.kind == OpKind::turn && op.part == part) out.push_back(std::round(op.paper.turn_interval_m * 1e6) / 1e6);
  return out;
}

int count(const Plan& p, OpKind k) {
  return static_cast<int>(std::count_if(p.ops.begin(), p.ops.end(), [k](const Operation& o) { return o.kind == k; }));
}

TEST(StripCount, IsRobustToFloatingPointNoise) {
  EXPECT_EQ(field::strip_count(21.0, 0.7, true), 30);  // 21/0.7 = 30.000000000000004
  EXPECT_EQ(field::strip_count(14.0, 0.7, true), 20);
  EXPECT_EQ(field::strip_count(36.0, 0.7, true), 52);  // 51.43 → 52, the last strip clipped
  EXPECT_EQ(field::strip_count(36.0, 0.7, false), 51);
  EXPECT_EQ(field::strip_count(0.3, 0.7, false), 1);
}

TEST(PassOrder, GatheringStartsAtTheCentreAndAlternates) {
  // docs/validation.md §2: c = ⌊(n − 1)/2⌋, then c+1, c−1, c+2, …; an even land ends at its high edge.
  EXPECT_EQ(pass_order(10, 10, "gathering"), (std::vector<int>{4, 5, 3, 6, 2, 7, 1, 8, 0, 9}));
  // Two full lands: the second starts at its own centre (slot 14), 3.5 m = 5 slots from slot 9.
  const auto two = pass_order(20, 10, "gathering");
  EXPECT_EQ(two[10], 14);
  // Odd lands end at their low edge, so the block is swept from its high end downwards.
  EXPECT_EQ(pass_order(9, 9, "gathering"), (std::vector<int>{4, 5, 3, 6, 2, 7, 1, 8, 0}));
  const auto odd = pass_order(18, 9, "gathering");
  EXPECT_EQ(odd.front(), 13);
  EXPECT_EQ(odd[8], 9);
  EXPECT_EQ(odd[9], 4);  // (n + 1)/2 = 5 slots
}

TEST(PassOrder, CastingWorksFromTheEdgesIn) {
  EXPECT_EQ(pass_order(6, 6, "casting"), (std::vector<int>{0, 5, 1, 4, 2, 3}));
}

TEST(PassOrder, EveryOrderVisitsEverySlotOnce) {
  for (auto pattern : {"gathering", "casting"})
    for (int passes : {1, 2, 7, 10, 23, 52})
      for (int n : {1, 3, 9, 10}) {
        auto o = pass_order(passes, n, pattern);
        std::sort(o.begin(), o.end());
        for (int i = 0; i < passes; ++i) ASSERT_EQ(o[i], i) << passes << " " << n;
      }
}

TEST(InnerBlock, IntervalsOfTwoFullLands) {
  // The first golden vector (semi, 28 × 100; docs/validation.md §2): 20 passes, 19 turns: b…9b twice
  // and the 3.5 m transition.
  const Plan p = build(paper_field(28, 100), "semi_continuous");
  auto got = intervals(p, Part::inner);
  std::sort(got.begin(), got.end());
  std::vector<double> want;
  for (int land = 0; land < 2; ++land)
    for (int k = 1; k <= 9; ++k) want.push_back(std::round(k * 0.7 * 1e6) / 1e6);
  want.push_back(3.5);
  std::sort(want.begin(), want.end());
  EXPECT_EQ(got, want);
  EXPECT_EQ(p.inner_passes, 20);
}

TEST(InnerBlock, CastingAndGatheringGiveTheSameIntervals) {
  for (double w : {28.0, 35.0, 49.0}) {
    PlanInput in = paper_field(w, 150);
    auto gather = intervals(build(in, "semi_continuous"), Part::inner);
    in.plan.inner_pattern = "casting";
    auto cast = intervals(build(in, "semi_continuous"), Part::inner);
    std::sort(gather.begin(), gather.end());
    std::sort(cast.begin(), cast.end());
    EXPECT_EQ(gather, cast) << w;
  }
}

TEST(InnerBlock, PartialLandStartsAtItsCentreAndTheLastStripIsPlowedAgainstTheEdge) {
  // W − 2l = 36 m: 52 passes, five lands of 10 and one of 2; transition 4·0.7 + … = slot 49 → 50.
  const Plan p = build(paper_field(50, 200), "semi_continuous");
  EXPECT_EQ(p.inner_passes, 52);
  const auto iv = intervals(p, Part::inner);
  ASSERT_EQ(iv.size(), 51u);
  EXPECT_DOUBLE_EQ(iv[49], 0.7);  // into slot 50 (the partial land's centre ⌊(2 − 1)/2⌋ = 0)
  // The last strip, 36 − 51·0.7 = 0.3 m, is plowed with the whole plow against the ring's edge:
  // its pass runs b/2 inside the edge, 0.3 m from the one before, and re-plows 0.4 m of it (hand).
  double last_x = 0.0;
  for (const auto& op : p.ops)
    if (op.kind == OpKind::work && op.part == Part::inner) {
      EXPECT_DOUBLE_EQ(op.worked_width_m, 0.7);
      last_x = std::max(last_x, op.start.x());
    }
  EXPECT_NEAR(last_x, 50 - 7 - 0.35, 1e-9);
  ASSERT_EQ(of_paper(p.plowed_twice).size(), 1u);
  EXPECT_NEAR(of_paper(p.plowed_twice)[0].area_m2, (0.7 - (36.0 - 51 * 0.7)) * 186, 1e-9);
  EXPECT_TRUE(of_paper(p.unplowed).empty());
}

TEST(InnerBlock, NearestRoundingLeavesTheRestUnplowed) {
  PlanInput in = paper_field(50, 200);
  in.plan.pass_rounding = PassRounding::nearest;
  const Plan p = build(in, "semi_continuous");
  EXPECT_EQ(p.inner_passes, 51);
  ASSERT_FALSE(of_paper(p.unplowed).empty());
  EXPECT_NEAR(of_paper(p.unplowed)[0].area_m2, (36.0 - 51 * 0.7) * 186, 1e-6);
}

TEST(Peripheral, MixedPlowsBothStripsAndFourCorners) {
  // docs/validation.md §2: per headland a land of l/b = 10 passes of W − 2l with 9 turns at b…9b;
  // 4 corners × 10 runs.
  const Plan p = build(paper_field(35, 100), "mixed");
  EXPECT_EQ(intervals(p, Part::headland_strip).size(), 18u);
  EXPECT_EQ(count(p, OpKind::reverse), 40);
  int strip_passes = 0;
  for (const auto& op : p.ops)
    if (op.kind == OpKind::work && op.part == Part::headland_strip) {
      ++strip_passes;
      EXPECT_NEAR(op.paper.length_m, 21.0, 1e-9);
    }
  EXPECT_EQ(strip_passes, 20);
  EXPECT_EQ(p.inner_passes, 50);  // the full width W
}

TEST(Peripheral, OneMixedStripLeavesTheOtherUnplowed) {
  PlanInput in = paper_field(35, 100);
  in.plan.mixed_headland_strips = 1;
  const Plan p = build(in, "mixed");
  ASSERT_EQ(of_paper(p.unplowed).size(), 1u);
  EXPECT_NEAR(of_paper(p.unplowed)[0].area_m2, 7 * 21, 1e-9);
  EXPECT_NE(of_paper(p.unplowed)[0].reason.find("E9"), std::string::npos);
}

TEST(Peripheral, SemiContinuousHas39CornersAndPinwheelRuns) {
  const Plan p = build(paper_field(28, 100), "semi_continuous");
  EXPECT_EQ(count(p, OpKind::corner), 39);
  std::map<long, int> lengths;
  for (const auto& op : p.ops)
    if (op.kind == OpKind::work && op.part == Part::ring) ++lengths[std::lround(op.paper.length_m * 1000)];
  EXPECT_EQ(lengths, (std::map<long, int>{{21000, 20}, {93000, 20}}));  // W − l and L − l, 2 per lap
}

TEST(Peripheral, PhysicalCornerDistanceGrowsWithTheLap) {
  // Corner time at d_k + r with d_k = (k − ½)b; at (K = 5, A = 5000) the 39 corners take
  // 3·yc(d_1 + r) + 4·Σ_{k=2..10} yc(d_k + r) = 31.2 + 475.2 = 506.4 s (hand calculation).
  PlanInput in = paper_field(std::sqrt(1000.0), std::sqrt(1000.0) * 5);
  in.plan.corner_distance = CornerDistance::physical;
  const Plan p = build(in, "semi_continuous");
  double corners_s = 0.0;
  for (const auto& op : p.ops)
    if (op.kind == OpKind::corner) corners_s += model->duration_s(op);
  EXPECT_NEAR(corners_s, 506.4, 1e-9);
}

TEST(Peripheral, BackPlowingRunsHalfTheWidth) {
  const Plan p = build(paper_field(30, 100), "back");
  EXPECT_EQ(count(p, OpKind::reverse), 40);  // 2 headlands × 2 halves × 10 runs
  for (const auto& op : p.ops)
    if (op.kind == OpKind::reverse) {
      EXPECT_NEAR(op.paper.length_m, 15.0, 1e-12);
    }
}

TEST(Peripheral, ContinuousLapsArcsAndCornerResidue) {
  // docs/validation.md §2: 10 laps × 4 arcs of r1 = 3.5 m; 4 corners × ⌈7.07⌉ = 8 reverse runs of
  // l√2 = 9.90 m.
  const Plan p = build(paper_field(35, 100), "continuous");
  EXPECT_EQ(count(p, OpKind::arc), 40);
  EXPECT_EQ(count(p, OpKind::reverse), 32);
  double straight = 0.0;
  for (const auto& op : p.ops)
    if (op.kind == OpKind::work && op.part == Part::ring) straight += op.paper.length_m;
  EXPECT_NEAR(straight, 10 * 2 * (35 + 100 - 14 - 14), 1e-9);  // l/b · 2(W + L − 2l − 4r1)
  ASSERT_EQ(of_paper(p.plowed_twice).size(), 1u);                       // the arcs inside the re-plowed corners
}

TEST(Plan, PathIsContinuousInPositionAndHeading) {
  // Every operation's path starts at the pose where the previous one's ends (transfers fill the
  // gaps), and every segment at the end of the one before; for every method, pattern and rounding.
  for (auto pattern : {"gathering", "casting"})
    for (auto rounding : {PassRounding::ceil, PassRounding::nearest})
      for (double w : {40.0, 44.5})
        for (std::string m : {"mixed", "back", "semi_continuous", "continuous"}) {
          PlanInput in = paper_field(w, 120.3);
          in.plan.inner_pattern = pattern;
          in.plan.pass_rounding = rounding;
          in.plan.corner_distance = CornerDistance::physical;
          const Plan p = build(in, m);
          path::Pose at = p.ops.front().path.start();
          for (std::size_t i = 0; i < p.ops.size(); ++i) {
            const auto& segs = p.ops[i].path.segments();
            // A run too short for the machine to drive between its stops is not worked and stays put;
            // a transfer the paper counts may join poses that coincide as driven.
            ASSERT_FALSE(segs.empty() && p.ops[i].kind != OpKind::transfer && p.ops[i].paper.length_m > p.ops[i].unworked_m + 1e-9)
                << m << " op " << i << " has no path";
            for (const auto& s : segs) {
              ASSERT_LT((s.start.p - at.p).norm(), 1e-9) << m << " op " << i << " " << name(p.ops[i].kind);
              ASSERT_LT(std::abs(path::angle_diff(s.start.heading_rad, at.heading_rad)), 1e-9) << m << " op " << i;
              at = s.end();
            }
          }
        }
}

TEST(Plan, OperationPathsMatchTheirLengthsAndWorkedFlags) {
  // Only working operations have working segments. A pass along a bund is lowered with the
  // implement's rear on its start line and lifted with its front on its end line, so its reference
  // point works its length less what it leaves unworked and less the implement's 1.5 m; a lap
  // driven round arcs works its own (inset) length, and a diagonal corner run what lies in the field:
  // no more than the paper's.
  for (std::string m : {"mixed", "back", "semi_continuous", "continuous"}) {
    const Plan p = build(paper_field(35, 100), m);
    const double implement_m = PlanInput{}.implement.length_m;
    for (const auto& op : p.ops) {
      double working = 0.0;
      for (const auto& s : op.path.segments()) working += s.working ? s.length_m : 0.0;
      const bool works = op.kind == OpKind::work || op.kind == OpKind::arc || op.kind == OpKind::reverse;
      if (!works) EXPECT_EQ(working, 0.0) << m << " " << name(op.kind);
      else if (op.kind == OpKind::arc || (op.part == Part::ring && m == "continuous") || op.part == Part::ring_corner)
        // the lap driven further in; the diagonal corner runs, worked where they lie in the field
        EXPECT_LE(working, op.paper.length_m + 1e-9) << m << " " << name(op.kind);
      else
        EXPECT_NEAR(working, std::max(0.0, op.paper.length_m - op.unworked_m - implement_m), 1e-6) << m << " " << name(op.kind);
    }
  }
}

TEST(Check, NamesTheKeyThatMakesThePlanImpossible) {
  PlanInput in = paper_field(14, 100);
  auto problems = check(in, *model);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].subject, core::Subject::of(&field::FieldDef::width_m));
  EXPECT_EQ(problems[0].message, "must be ≥ 2·field.headland_m + implement.width_m = 14.7 m (got 14)");

  in = paper_field(35, 100);
  in.plan.turn_policy = "u";  // inner intervals start at b = 0.7 m < 2r
  problems = check(in, *model);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].subject, core::Subject::of(&PlanDef::turn_policy));
  EXPECT_NE(problems[0].message.find("u turns need an interval in [5.3, inf] m"), std::string::npos)
      << problems[0].message;

  in = paper_field(35, 100);
  in.plan.turn_policy = "figure8";  // 6r = 15.9 m covers every interval here
  EXPECT_TRUE(check(in, *model).empty());

  in = paper_field(20, 100);
  in.plan.peripheral = "continuous";
  in.plan.arc_radius_m = 5.0;
  problems = check(in, *model);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].subject, core::Subject::of(&PlanDef::arc_radius_m));
  in.plan.peripheral = "best";  // best can do without the continuous method
  EXPECT_TRUE(check(in, *model).empty());
}

TEST(TurnPolicy, EachFixedTypeIsRefusedOutsideItsDomainWithTheReason) {
  // Hand: lands of 10 passes need 0.7…6.3 m; 2r = 5.3 m, 6r = 15.9 m (r = 2.65).
  PlanInput in = paper_field(35, 100);
  in.plan.turn_policy = "omega";  // 5.6 and 6.3 m exceed 2r
  auto problems = check(in, *model);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].message.find("omega turns need an interval in [0, 5.3] m (r = 2.65 m), the plan needs 5.6 m"),
            std::string::npos)
      << problems[0].message;
  in.plan.turn_policy = "figure8";
  in.plan.section_m = 17.5;  // 25 passes: intervals up to 16.8 m > 6r
  problems = check(in, *model);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].message.find("figure8 turns need an interval in [0, 15.9] m"), std::string::npos)
      << problems[0].message;
  in.plan.turn_policy = "v";  // V turns make any interval
  EXPECT_TRUE(check(in, *model).empty());
  in = paper_field(35, 100);
  in.plan.turn_policy = "fishtail";  // geometrically fine, but the paper never timed it
  problems = check(in, *model);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].message.find("the paper time model has no time for fishtail turns"), std::string::npos)
      << problems[0].message;
}

TEST(TurnPolicy, FastestPicksTheLowestMeasuredLine) {
  // At x = b = 0.7 m the figure-8 line (12.546 s) is below Ω (12.58 s), E26; at 1.4 m Ω
  // (12.16 s) beats figure-8 (13.092 s); at 5.6 m Ω is out of its domain and U (10.16 s) is fastest.
  PlanInput in = paper_field(35, 100);
  in.plan.turn_policy = "fastest";
  const Plan p = build(in, "semi_continuous");
  for (const auto& op : p.ops) {
    if (op.kind != OpKind::turn) continue;
    const long x10 = std::lround(op.paper.turn_interval_m * 10);
    const auto want = x10 == 7 ? turn::TurnType::figure8 : x10 == 56 ? turn::TurnType::u : turn::TurnType::omega;
    if (x10 == 7 || x10 == 14 || x10 == 56) {
      EXPECT_EQ(*op.turn_type, want) << op.paper.turn_interval_m;
    }
  }
}

TEST(InnerBlock, CastingAndGatheringDifferOnlyInTransitionsIntoAPartialLand) {
  // W − 2l = 30.8 m: 44 whole passes, four lands of 10 and one of 4 (a width with a clipped last
  // strip would also shorten the turns into that strip). Gathering enters the partial land at
  // its centre slot ⌊(4 − 1)/2⌋ = 1 (1.4 m from the last pass), casting at its edge slot 0 after
  // ending mid-land (3.5 m): the multisets differ by exactly that one transition.
  PlanInput in = paper_field(44.8, 150);
  auto gather = intervals(build(in, "semi_continuous"), Part::inner);
  in.plan.inner_pattern = "casting";
  auto cast = intervals(build(in, "semi_continuous"), Part::inner);
  std::sort(gather.begin(), gather.end());
  std::sort(cast.begin(), cast.end());
  ASSERT_EQ(gather.size(), cast.size());
  EXPECT_EQ(std::count(gather.begin(), gather.end(), 1.4) - std::count(cast.begin(), cast.end(), 1.4), 1);
  EXPECT_EQ(std::count(cast.begin(), cast.end(), 3.5) - std::count(gather.begin(), gather.end(), 3.5), 1);
}

}  // namespace
}  // namespace tillsim::plan

namespace tillsim::plan {
namespace {

TEST(Ring, StartsAtTheStraightNearestToWhereTheInnerBlockEnded) {
  // Hand: 50 m × 200 m, l = 7 m, b = 1.6 m: the inner block is 36 m wide, 23 passes (an odd count),
  // so it ends at its far end (y = 193 m). The ring's straights begin at the four corners of the
  // lap; the nearest to the end of the last pass is within the headland's reach of it, where the
  // fixed first corner (by the south bund) lay about 190 m away.
  auto in = paper_field(50, 200);
  in.implement.width_m = 1.6;
  for (const std::string_view method : {"semi_continuous", "continuous"}) {
    const Plan p = build(in, method);
    // The ring's first run (the transfer before it starts where the inner block ended, whatever the ring).
    const auto first_ring = std::find_if(p.ops.begin(), p.ops.end(),
                                         [](const Operation& o) { return o.part == Part::ring && o.kind == OpKind::work; });
    ASSERT_NE(first_ring, p.ops.end()) << method;
    const Operation& last_inner = *std::find_if(std::make_reverse_iterator(first_ring), p.ops.rend(),
                                                [](const Operation& o) { return o.part == Part::inner && o.kind == OpKind::work; });
    EXPECT_NEAR(last_inner.end.y(), 193.0, 1e-9) << method;
    EXPECT_LT((first_ring->start - last_inner.end).norm(), 15.0) << method;
  }
}

}  // namespace
}  // namespace tillsim::plan

namespace tillsim::plan {
namespace {

TEST(Placing, APassEndsWithTheTractorsFrontAtTheMarginAndLeavesWhatTheImplementCannotReach) {
  // Semi-continuous with a 3 m headland: each ring run ends l = 3 m short of the next bund. The
  // implement would lift with its front on the end line, the axle 0.75 m past it and the tractor's
  // front (3.02 − 0.6 =) 2.42 m further: 3.17 m, past the bund by 0.17 m. So the front stops at
  // the bund (at the margin: 0.2 m short of it) and the implement 0.17 m (0.37 m) short of the
  // line, unworked; a run starts at the bund behind it, where the implement's rear keeps the margin
  // too (0.2 m more unworked) (hand).
  for (const double margin : {0.0, 0.2}) {
    PlanInput in = paper_field(50, 200);
    in.field.headland_m = 3.0;
    in.margin_m = margin;
    const Plan p = build(in, "semi_continuous");
    int runs = 0;
    for (const auto& op : p.ops) {
      if (op.kind != OpKind::work || op.part != Part::ring) continue;
      EXPECT_NEAR(op.unworked_m, 0.17 + 2 * margin, 1e-9);
      const auto end = op.path.end();
      const Eigen::Vector2d u(std::cos(end.heading_rad), std::sin(end.heading_rad));
      const Eigen::Vector2d front = end.p + 2.42 * u;
      // The bund ahead is 3 m beyond the run's nominal end.
      EXPECT_NEAR((front - op.end).dot(u), 3.0 - margin, 1e-9);
      ++runs;
    }
    EXPECT_EQ(runs, 5 * 4);  // ⌈3/0.7⌉ = 5 laps of 4 runs
    double short_m2 = 0.0;
    for (const auto& n : p.unplowed)
      if (n.reason.find("passes end short") != std::string::npos) short_m2 += n.area_m2;
    // The ring's runs (4 laps of 0.7 m and one of 3 − 4·0.7 = 0.2 m) lose (0.17 + margin) m each;
    // the inner block's passes, which also end 3 m short of a bund, add theirs to the same note.
    const double ring_m = 4 * 4 * 0.7 + 4 * 0.2;
    EXPECT_GE(short_m2, (0.17 + margin) * ring_m - 1e-9);
  }
}

TEST(Placing, ACutOffsetToTheLeftWorksTheMirrorImage) {
  // With the cut 0.13 m left of the tractor's centre line instead of right, the ring is worked the
  // other way round (the bund on the cut's side) and the plan is the mirror image in x = W/2: each
  // operation's start at W − x, its heading π − h, its path's end mirrored, and the same strip
  // beside the bunds left unplowed (the tractor's wider side away from the bund either way).
  for (const char* method : {"semi_continuous", "continuous", "mixed", "back"}) {
    PlanInput right = paper_field(50, 200), left = right;
    left.implement.lateral_offset_m = -right.implement.lateral_offset_m;
    const Plan a = build(right, method), b = build(left, method);
    ASSERT_EQ(a.ops.size(), b.ops.size()) << method;
    for (std::size_t i = 0; i < a.ops.size(); ++i) {
      const auto &x = a.ops[i], &y = b.ops[i];
      EXPECT_NEAR(y.start.x(), 50 - x.start.x(), 1e-9) << method << " #" << i;
      EXPECT_NEAR(y.start.y(), x.start.y(), 1e-9) << method << " #" << i;
      EXPECT_NEAR(std::abs(path::angle_diff(y.heading_rad, std::numbers::pi - x.heading_rad)), 0.0, 1e-9) << method << " #" << i;
      EXPECT_NEAR(y.path.end().p.x(), 50 - x.path.end().p.x(), 1e-6) << method << " #" << i;
      EXPECT_NEAR(y.path.end().p.y(), x.path.end().p.y(), 1e-6) << method << " #" << i;
      EXPECT_NEAR(y.path.length_m(), x.path.length_m(), 1e-9) << method << " #" << i;
    }
    double ua = 0, ub = 0;
    for (const auto& n : a.unplowed) ua += n.area_m2;
    for (const auto& n : b.unplowed) ub += n.area_m2;
    EXPECT_NEAR(ub, ua, 1e-9) << method;
  }
  // The note names the real machine's sides.
  PlanInput left = paper_field(50, 200);
  left.implement.lateral_offset_m = -left.implement.lateral_offset_m;
  bool named = false;
  for (const auto& n : build(left, "semi_continuous").unplowed)
    named = named || n.reason.find("reaches 0.95 m right and 0.69 m left") != std::string::npos;
  EXPECT_TRUE(named);
}

TEST(Placing, APassBesideABundKeepsTheWiderTractorInsideOnEitherSide) {
  // Back: the headland's first strip of reverse runs is beside the south bund, its cut's centre
  // b/2 = 0.35 m from it. The machine reaches 0.82 − 0.13 = 0.69 m right of the cut's centre and
  // 0.82 + 0.13 = 0.95 m left of it (the implement's 0.45 m less): facing east the bund is on the
  // right, facing west on the left. A run is joined by transfers that turn onto and off its line,
  // so it also keeps the room the machine swings into in a quarter arc of r = 2.65 m: the front
  // corner on the bund's side, 2.42 m ahead and 0.82 m out, swings √(2.42² + 3.47²) − 3.47 =
  // 0.7605 m wider. Either way the axle runs 0.82 + 0.7605 = 1.5805 m from the bund (hand), and the
  // cut moves in 0.34 + 0.7605 m facing east, 0.60 + 0.7605 m facing west.
  const Plan p = build(paper_field(50, 200), "back");
  int east = 0, west = 0;
  for (const auto& op : p.ops) {
    if (op.kind != OpKind::reverse || std::abs(op.start.y() - 0.35) > 1e-9) continue;
    EXPECT_NEAR(op.path.start().p.y(), 0.82 + std::hypot(2.42, 3.47) - 3.47, 1e-9);
    (std::cos(op.heading_rad) > 0 ? east : west) += 1;
  }
  EXPECT_EQ(east, 1);
  EXPECT_EQ(west, 1);
  double beside_m2 = 0.0;
  for (const auto& n : p.unplowed)
    if (n.reason.find("passes beside a bund") != std::string::npos) beside_m2 += n.area_m2;
  EXPECT_GE(beside_m2, (0.34 + 0.60 + 2 * (std::hypot(2.42, 3.47) - 3.47)) * 25 - 1e-9);  // two runs of W/2 = 25 m
}

}  // namespace
}  // namespace tillsim::plan
