// The one planner on 200 generated parcels (tests/support/parcels.hpp: GPS-like traces 0.3–3 m
// apart with ±5 cm of noise, curved sides, rounded and reflex corners, L and U shapes): every plan
// one drive, its area accounted, and every transfer that leaves the field (the clearance check and
// a plain point-in-polygon test of its vertices as oracles) counted by the plan's own `driven:`
// line, never passed off as inside. Each parcel with one method, in turn, and one of the two
// machines of the real-parcel studies, in turn, at a headland its turns fit on a rectangle of the
// same area (10 m for the paper's machine, which needs 9.26 m there; 15 m for the 4.5 m-radius
// one, which needs 14.35–14.50 m). How many transfers leave is printed (docs/validation.md keeps
// the count: the goal is none). Label long: outside the sanitizer pass, which runs the region
// planner's own test of the same rules.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "support/parcels.hpp"
#include "tillsim/check/clearance.hpp"
#include "tillsim/field/field.hpp"
#include "tillsim/run/run.hpp"
#include "tillsim/run/world.hpp"
#include "tillsim/scenario/load.hpp"

namespace tillsim {
namespace {

using route::OpKind;

const char* const kMethods[] = {"semi_continuous", "mixed", "continuous", "back"};

std::string scenario_of(const parcels::Parcel& p, bool big, const char* method, double headland_m = 0) {
  std::string b = "[";
  for (std::size_t i = 0; i < p.outer.size(); ++i) b += fmt::format("{}[{:.4f}, {:.4f}]", i ? ", " : "", p.outer[i].x(), p.outer[i].y());
  b += "]";
  const std::string machine =
      big ? "tractor: {min_turn_radius_m: 4.5, length_m: 4.6, width_m: 2.4, rear_overhang_m: 1.0}\n"
            "implement: {width_m: 3.0, speed_km_h: 7, hitch_offset_m: 0.9, length_m: 2.0, body_width_m: 3.1, lateral_offset_m: 0}\n"
            "plan: {arc_radius_m: 5.0, peripheral: " + std::string(method) + "}\n"
          : "tractor: {min_turn_radius_m: 2.65}\nimplement: {kind: moldboard_plow, width_m: 0.7, speed_m_s: 1.0}\n"
            "plan: {peripheral: " + std::string(method) + "}\n";
  // The clearance of the transfers is judged here; the run's own check is left off.
  return fmt::format("schema_version: 1\nfield: {{headland_m: {}, boundary_m: {}}}\n{}clearance: {{mode: off}}\n",
                     headland_m > 0 ? headland_m : big ? 15 : 10, b, machine);
}

TEST(Parcels, TwoHundredGeneratedParcelsArePlannedAsOneDriveAndEveryTransferThatLeavesIsSaid) {
  const auto checker = check::make_box2d_checker(0.1);
  int planned = 0, leaving = 0, broken = 0, parcels_leaving = 0;
  std::vector<std::string> failures, leaving_list;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const auto kind = parcels::kinds()[seed % parcels::kinds().size()];
    parcels::Options o;
    o.obstacles = false;
    o.min_area_m2 = 8000;  // room for 15 m headlands round an arm of a U or an L
    const parcels::Parcel p = parcels::generate(seed, kind, o);
    const bool big = seed % 2 == 0;
    const char* method = kMethods[(seed / 2) % 4];
    const std::string what = fmt::format("{} seed {} ({} machine, {})", parcels::name(kind), seed, big ? "big" : "paper", method);
    scenario::Scenario s;
    run::RunResult r;
    try {
      s = scenario::load_string(scenario_of(p, big, method), "parcel.yaml");
      r = run::simulate(s);
    } catch (const std::exception& e) {
      failures.push_back(fmt::format("{}: {}", what, e.what()));
      continue;
    }
    const auto& m = r.result();
    ++planned;
    const field::Boundary boundary = field::boundary(s.field);
    const auto fp = vehicle::make_footprint(s.tractor, s.implement);
    EXPECT_NEAR(m.area.worked_m2 - m.area.plowed_twice_m2 + m.area.unplowed_m2, m.area.field_m2, 1e-3) << what;
    const auto& ops = m.plan.ops;
    for (std::size_t i = 1; i < ops.size(); ++i) {
      const auto a = ops[i - 1].path.end(), b = ops[i].path.start();
      if ((a.p - b.p).norm() > 1e-6 || std::abs(std::remainder(a.heading_rad - b.heading_rad, 2 * std::numbers::pi)) > 0.035) {
        ++broken;
        failures.push_back(fmt::format("{}: #{} {} does not start where #{} {} ended ({:.3g} m away, {:.3g} rad turned)", what, i,
                                       route::label(ops[i]), i - 1, route::label(ops[i - 1]), (a.p - b.p).norm(),
                                       std::remainder(a.heading_rad - b.heading_rad, 2 * std::numbers::pi)));
        break;
      }
    }
    int out_here = 0;
    for (std::size_t i = 0; i < ops.size(); ++i) {
      if (ops[i].kind != OpKind::transfer) continue;
      const auto c = checker->check(ops[i].path, fp, boundary);
      bool outside = c.min_clearance_m < -0.01;
      for (const auto& seg : ops[i].path.segments()) outside = outside || !boundary.contains(seg.start.p);
      if (outside) ++out_here, leaving_list.push_back(fmt::format("{}: transfer #{} leaves by {:.3f} m", what, i, -c.min_clearance_m));
    }
    // The plan says how many of its transfers found no way that keeps the machine in.
    int said = 0;
    for (const auto& line : m.plan.driven)
      if (line.find("found no path that keeps the machine in the field") != std::string::npos) said = std::stoi(line);
    if (out_here > said) failures.push_back(fmt::format("{}: {} transfers leave, the plan says {}", what, out_here, said));
    leaving += out_here;
    parcels_leaving += out_here > 0;
  }
  std::string all, listed;
  for (const auto& f : failures) all += "\n  " + f;
  for (const auto& f : leaving_list) listed += "\n  " + f;
  EXPECT_EQ(planned, 200) << all;
  EXPECT_EQ(broken, 0) << all;
  EXPECT_TRUE(failures.empty()) << all;
  std::cout << fmt::format("{} of {} parcels have a transfer that leaves the field, {} transfers in all:{}\n", parcels_leaving,
                           planned, leaving, listed);
}

TEST(Parcels, ARunWithoutPathsPlansTheSameOperationsAsOneWithThem) {
  // A sweep's run (no paths, no worded notes) and `tillsim run` make the same plan, whatever the
  // planner chooses by way of the paths it tries: one parcel of each kind, every method.
  for (std::uint64_t seed = 0; seed < parcels::kinds().size(); ++seed) {
    const auto kind = parcels::kinds()[seed];
    parcels::Options o;
    o.obstacles = false;
    o.min_area_m2 = 8000;
    const parcels::Parcel p = parcels::generate(seed + 11, kind, o);
    for (const char* method : kMethods) {
      const std::string what = fmt::format("{} seed {} {}", parcels::name(kind), seed + 11, method);
      const auto s = scenario::load_string(scenario_of(p, true, method), "parcel.yaml");
      run::World full(s), summary(s, run::Options{.summary_only = true});
      full.run(), summary.run();
      ASSERT_EQ(full.result().methods.size(), summary.result().methods.size()) << what;
      for (std::size_t i = 0; i < full.result().methods.size(); ++i) {
        const auto& a = full.result().methods[i];
        const auto& b = summary.result().methods[i];
        ASSERT_EQ(a.plan.ops.size(), b.plan.ops.size()) << what;
        for (std::size_t k = 0; k < a.plan.ops.size(); ++k) {
          ASSERT_EQ(a.plan.ops[k].kind, b.plan.ops[k].kind) << what << " #" << k;
          ASSERT_EQ(a.plan.ops[k].start, b.plan.ops[k].start) << what << " #" << k;
        }
        EXPECT_EQ(a.total_s, b.total_s) << what;
        EXPECT_EQ(a.area.unplowed_m2, b.area.unplowed_m2) << what;
      }
    }
  }
}

// A survey, not a check (run by hand; docs/validation.md §14 keeps its table): every generated
// parcel with every method and both machines, at the headlands of the test above or at those
// TILLSIM_SURVEY_HEADLANDS gives ("BIG,PAPER", m). Prints, per machine and method, how many plans
// have an operation that leaves the field by more than 1 cm (the clearance check), and the worst.
TEST(Parcels, DISABLED_EveryMethodAndBothMachinesSurveyed) {
  double big_m = 15, paper_m = 10;
  if (const char* h = std::getenv("TILLSIM_SURVEY_HEADLANDS")) ASSERT_EQ(std::sscanf(h, "%lf,%lf", &big_m, &paper_m), 2) << h;
  struct Count {
    int plans = 0, leaving = 0;
    double worst_m = 0;
    std::string worst;
  };
  std::map<std::string, Count> counts;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const auto kind = parcels::kinds()[seed % parcels::kinds().size()];
    parcels::Options o;
    o.obstacles = false;
    o.min_area_m2 = 8000;
    const parcels::Parcel p = parcels::generate(seed, kind, o);
    for (const bool big : {true, false}) {
      std::string y = scenario_of(p, big, "best", big ? big_m : paper_m);
      y.replace(y.find("clearance: {mode: off}"), 22, "clearance: {mode: report}");
      const auto r = run::simulate(scenario::load_string(y, "parcel.yaml"));
      for (const auto& m : r.methods) {
        Count& c = counts[fmt::format("{} machine, {}", big ? "big" : "paper", m.plan.method_name())];
        ++c.plans;
        double worst = 0;
        std::size_t at = 0;
        for (std::size_t i = 0; i < m.plan.ops.size(); ++i)
          if (const auto& k = m.clearance.by_op[i]; k && -k->min_clearance_m > worst) worst = -k->min_clearance_m, at = i;
        if (worst <= 0.01) continue;
        ++c.leaving;
        if (worst > c.worst_m)
          c.worst_m = worst, c.worst = fmt::format("{} seed {} #{} {}", parcels::name(kind), seed, at, route::label(m.plan.ops[at]));
      }
    }
  }
  for (const auto& [what, c] : counts)
    std::cout << fmt::format("{}: {} of {} plans leave by more than 1 cm; the worst by {:.2f} m ({})\n", what, c.leaving, c.plans,
                             c.worst_m, c.worst);
}

}  // namespace
}  // namespace tillsim
