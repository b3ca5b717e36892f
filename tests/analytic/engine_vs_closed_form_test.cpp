// The discrete-event engine against the paper's closed forms and Table 1.
// Expected values: the golden vectors and the operation sequences behind them (docs/validation.md
// §2, computed independently of the engine), the spreads against Table 1 that the closed form's
// approximations predict, and the closed forms themselves from analytic/.
#include <algorithm>
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "tillsim/analytic/table1.hpp"
#include "tillsim/core/hash.hpp"
#include "tillsim/scenario/echo.hpp"
#include "tillsim/report/report.hpp"
#include "tillsim/run/run.hpp"

namespace tillsim {
namespace {


scenario::Scenario paper(double w, double len, std::string m, plan::Accounting a = plan::Accounting::discrete) {
  scenario::Scenario s;
  s.field = field::rectangle(len, w, 7.0);
  s.plan.peripheral = m;
  s.accounting = a;
  s.clearance.mode = check::ClearanceMode::off;  // times and areas here; clearance has its own tests
  return s;
}

struct Golden {
  std::string method;
  double w, len;
  int passes, turns;
  double total_s;
};

TEST(GoldenVectors, DiscreteTotalsAndInnerTurnIntervals) {
  const Golden rows[] = {
      {"semi_continuous", 28, 100, 20, 19, 4741.96}, {"semi_continuous", 35, 150, 30, 29, 8353.19},
      {"semi_continuous", 49, 200, 50, 49, 15075.65}, {"mixed", 35, 100, 50, 49, 6169.91},
      {"mixed", 49, 150, 70, 69, 11892.37},          {"mixed", 70, 200, 100, 99, 21726.06}};
  for (const auto& g : rows) {
    const auto r = run::simulate(paper(g.w, g.len, g.method));
    const auto& m = r.result();
    EXPECT_NEAR(m.total_s, g.total_s, 1e-6) << g.w << " x " << g.len;
    EXPECT_EQ(m.plan.inner_passes, g.passes);
    // Inner turns: b…9b in every land and 3.5 m between lands.
    std::map<long, int> iv;
    int inner_turns = 0;
    for (const auto& op : m.plan.ops)
      if (op.kind == route::OpKind::turn && op.part == route::Part::inner) {
        ++iv[std::lround(op.paper.turn_interval_m * 10)];
        ++inner_turns;
      }
    EXPECT_EQ(inner_turns, g.turns);
    const int lands = g.passes / 10;
    // 5b = 3.5 m is both an internal interval and the transition: lands + (lands − 1) of them.
    for (int k = 1; k <= 9; ++k) EXPECT_EQ(iv[7 * k], k == 5 ? 2 * lands - 1 : lands) << k;
    EXPECT_EQ(iv.size(), 9u);
  }
}

TEST(Fractional, EqualsTheExactAndRepairedClosedFormsOnAll88Table1Fields) {
  const auto cells = analytic::parse_table1_csv(analytic::builtin_table1_csv(), "table1");
  int fields = 0;
  for (const auto& cell : cells) {
    if (!cell.total_s) continue;
    ++fields;
    const double w = std::sqrt(cell.area_m2 / cell.l_over_w), len = cell.area_m2 / w;
    for (std::string m : {"mixed", "back", "semi_continuous", "continuous"}) {
      auto s = paper(w, len, m, plan::Accounting::fractional);
      const auto two = run::simulate(s).result();
      // Mixed with both strips is the repaired closed form; the others the exact one.
      EXPECT_NEAR(two.total_s, m == "mixed" ? two.closed_form->repaired_s : two.closed_form->exact_s, 1e-6)
          << m << " " << cell.l_over_w << "," << cell.area_m2;
      if (m == "mixed") {
        s.plan.mixed_headland_strips = 1;  // the paper's single strip: the exact (13)
        const auto one = run::simulate(s).result();
        EXPECT_NEAR(one.total_s, one.closed_form->exact_s, 1e-6) << cell.l_over_w << "," << cell.area_m2;
      }
    }
  }
  EXPECT_EQ(fields, 88);
}

TEST(Discrete, BestMethodLandsWithinTheStatedSpreadOfTable1) {
  // With `best`, discrete totals are −0.5 % … +6.5 % from the printed totals on all 88 cells: the
  // paper's rounded coefficients, whole passes, the end effects and the missing mixed strip, added
  // up from the closed forms before the engine existed, predicted −0.46 … +6.31 % (docs/validation.md
  // §2, "Discrete totals against the printed Table 1"). Mixed alone sits up to about 11.5 % above the
  // 58 cells the formulas give to mixed, because the paper counts one headland strip where a field
  // has two (E9).
  const auto rows = analytic::regenerate_table1(analytic::parse_table1_csv(analytic::builtin_table1_csv(), "table1"));
  double lo = 1e9, hi = -1e9, mixed_hi = -1e9;
  int mixed_cells = 0;
  for (const auto& row : rows) {
    if (!row.printed.total_s) continue;
    const double printed = *row.printed.total_s;
    const auto best = run::simulate(paper(row.width_m, row.length_m, "best"));
    const double rel = (best.result().total_s - printed) / printed * 100;
    lo = std::min(lo, rel);
    hi = std::max(hi, rel);
    if (row.published.best == analytic::Method::mixed) {
      ++mixed_cells;
      const auto mixed = run::simulate(paper(row.width_m, row.length_m, "mixed"));
      mixed_hi = std::max(mixed_hi, (mixed.result().total_s - printed) / printed * 100);
    }
  }
  EXPECT_GE(lo, -0.5);
  EXPECT_LE(hi, 6.5);
  EXPECT_EQ(mixed_cells, 58);
  EXPECT_NEAR(mixed_hi, 11.5, 0.1);  // measured 11.51 %
}

TEST(Checks, DurationsAddUpTimeNeverDecreasesAndOnlyPlacingTheMachineLeavesAnythingUnplowed) {
  for (std::string m : {"mixed", "back", "semi_continuous", "continuous"}) {
    const auto r = run::simulate(paper(50, 200, m)).result();
    double sum = 0.0, last_end = 0.0;
    for (const auto& rec : r.records) {
      sum += rec.duration_s;
      EXPECT_GE(rec.start_s, last_end - 1e-12);
      EXPECT_GE(rec.end_s, rec.start_s);
      last_end = rec.end_s;
    }
    EXPECT_NEAR(sum, r.total_s, 1e-9 * r.total_s) << m;
    EXPECT_TRUE(r.time_monotonic);
    EXPECT_EQ(r.events, 2 * r.plan.ops.size());
    // ceil rounding and two strips: the method plows the whole field, but for what placing the
    // machine leaves (the strips beside the bunds that the tractor's width and swing keep it from,
    // each pass moved in over its neighbour). The inner block's last strip is 0.3 m wide (50 m or
    // 36 m across at 0.7 m), plowed with the whole plow against the edge over 0.4 m of the strip
    // before, along the block's L − 2l = 186 m: 74.4 m² twice (hand). The continuous method also
    // plows its arcs inside the re-plowed corners.
    double placing_unplowed = 0.0, placing_twice = 0.0;
    for (const auto& n : r.area.unplowed) placing_unplowed += n.reason.find("passes") != std::string::npos ? n.area_m2 : 0.0;
    for (const auto& n : r.area.plowed_twice) placing_twice += n.reason.find("passes beside") != std::string::npos ? n.area_m2 : 0.0;
    EXPECT_NEAR(r.area.unplowed_m2, placing_unplowed, 1e-9) << m;
    EXPECT_GT(placing_unplowed, 0.0) << m;
    const double overlap_m2 = 0.4 * 186;
    if (m == "continuous") {
      EXPECT_GT(r.area.plowed_twice_m2, overlap_m2 + placing_twice + 1.0);
    } else {
      EXPECT_NEAR(r.area.plowed_twice_m2, overlap_m2 + placing_twice, 1e-6) << m;
    }
    // worked + unplowed − plowed twice = the field, within 0.01 %.
    EXPECT_NEAR(r.area.worked_m2 + r.area.unplowed_m2 - r.area.plowed_twice_m2, r.area.field_m2, 1e-4 * r.area.field_m2) << m;
  }
}

TEST(Checks, FieldEfficiencyAndCapacityFollowEP496) {
  const auto r = run::simulate(paper(28, 100, "semi_continuous")).result();
  // Theoretical time = A/(b·V1) = 2800/0.7 = 4000 s; total 4741.96 s (hand).
  // The theoretical time is that of the area plowed: the field less what placing the machine leaves.
  EXPECT_NEAR(r.theoretical_time_s, (2800.0 - r.area.unplowed_m2) / 0.7, 1e-9);
  EXPECT_NEAR(r.field_efficiency(), (2800.0 - r.area.unplowed_m2) / 0.7 / 4741.96, 1e-9);
  EXPECT_NEAR(r.capacity_ha_h(), (2800.0 - r.area.unplowed_m2) / 1e4 / (4741.96 / 3600), 1e-9);
  EXPECT_GT(r.area.unplowed_m2, 0.0);
}

TEST(Best, SimulatesEveryMethodAndKeepsTheFastest) {
  const auto r = run::simulate(paper(50, 200, "best"));
  ASSERT_EQ(r.methods.size(), 4u);
  for (const auto& m : r.methods) EXPECT_GE(m.total_s, r.result().total_s);
  EXPECT_EQ(r.result().plan.method_name(), "semi_continuous");
}

TEST(Determinism, TwoRunsWriteTheSameBytes) {
  const auto s = paper(44.5, 160, "best");
  const auto a = run::simulate(s), b = run::simulate(s);
  const report::Provenance p{"x.yaml", scenario::scenario_hash(s)};
  EXPECT_EQ(report::events_csv(a.result()), report::events_csv(b.result()));
  EXPECT_EQ(report::summary_json(s, a, p), report::summary_json(s, b, p));
}

TEST(Checks, AreaAccountingExplainsEveryGapAndOverlap) {
  // Whatever the rounding and whether l/b is whole, the worked area equals the field less the
  // explained gaps plus the explained overlaps (no "not explained" remainder).
  for (auto rounding : {plan::PassRounding::ceil, plan::PassRounding::nearest})
    for (double l : {7.0, 7.3, 6.9})
      for (std::string m : {"mixed", "back", "semi_continuous", "continuous"}) {
        auto s = paper(44.2, 150.5, m);
        s.field.headland_m = l;
        s.plan.pass_rounding = rounding;
        const auto r = run::simulate(s).result();
        double twice = 0.0, gaps = 0.0;
        for (const auto& n : r.area.plowed_twice) {
          EXPECT_EQ(n.reason.find("not explained"), std::string::npos) << m << " l=" << l;
          twice += n.area_m2;
        }
        for (const auto& n : r.area.unplowed) gaps += n.area_m2;
        EXPECT_NEAR(r.area.worked_m2, r.area.field_m2 - gaps + twice, 1e-6) << m << " l=" << l;
      }
}

TEST(Determinism, EventsOfTheDefaultScenarioArePinned) {
  // A pinned FNV-1a 64 hash of events.csv for the paper's default field (semi-continuous): any
  // change to the plan, the times, the clearance or the output format shows here. Update
  // deliberately (last: the exact clearance checker, whose figures differ from the sampled ones'
  // by at most 0.2 mm in this file).
  auto s = paper(50, 200, "semi_continuous");
  s.clearance.mode = check::ClearanceMode::report;  // the clearance columns are pinned too
  const std::string csv = report::events_csv(run::simulate(s).result());
  const std::uint64_t h = core::fnv1a64(csv);
  EXPECT_EQ(h, 0xa079edfb1722852cULL) << "events.csv hash " << std::hex << h << "\n" << csv.substr(0, 400);
}

TEST(SummaryOnly, PlansWithoutPathsGiveTheSameNumbersBitForBit) {
  // Sweeps build plans without paths under the paper model; every total, breakdown, count and area
  // must equal the full run's exactly (==, not near), on whole and clipped widths.
  for (double w : {35.0, 44.2, 50.0})
    for (auto a : {plan::Accounting::discrete, plan::Accounting::fractional})
    for (double transfer_speed : {0.0, 0.9}) {  // 0.9: transfers keep their paths for their times
      auto s = paper(w, 150, "best", a);
      s.clearance.mode = check::ClearanceMode::off;
      s.time_model.transfer_speed_m_s = transfer_speed;
      const auto full = run::simulate(s), lean = run::simulate(s, {.summary_only = true});
      ASSERT_EQ(full.methods.size(), lean.methods.size());
      for (std::size_t i = 0; i < full.methods.size(); ++i) {
        const auto &f = full.methods[i], &l = lean.methods[i];
        EXPECT_EQ(f.total_s, l.total_s) << w;
        EXPECT_EQ(f.time_by_kind_s, l.time_by_kind_s) << w;
        EXPECT_EQ(f.count_by_kind, l.count_by_kind) << w;
        EXPECT_EQ(f.area.worked_m2, l.area.worked_m2) << w;
        EXPECT_EQ(f.plan.ops.size(), l.plan.ops.size()) << w;
      }
      EXPECT_EQ(full.chosen, lean.chosen);
    }
}

}  // namespace
}  // namespace tillsim
