// The region planner on fields that are not rectangles: every plan one drive (each operation
// starts where the one before it ended), its transfers inside the field (the clearance check and a
// plain point-in-polygon test of every path vertex as oracles), its area accounted, on shapes of
// every kind and on traced boundaries (vertices 0.3–3 m apart, ±5 cm of noise).
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tillsim/check/clearance.hpp"
#include "tillsim/field/field.hpp"
#include "tillsim/run/run.hpp"
#include "tillsim/scenario/load.hpp"

namespace tillsim {
namespace {

using Eigen::Vector2d;
using route::OpKind;

/// The big machine of the real-parcel studies: a 4.5 m-radius tractor with a 3 m implement.
const std::string kBig =
    "tractor: {min_turn_radius_m: 4.5, length_m: 4.6, width_m: 2.4, rear_overhang_m: 1.0}\n"
    "implement: {width_m: 3.0, speed_km_h: 7, hitch_offset_m: 0.9, length_m: 2.0, body_width_m: 3.1, lateral_offset_m: 0}\n"
    "plan: {arc_radius_m: 5.0, peripheral: best}\n";
/// The paper's machine (scenarios/paper/default.yaml).
const std::string kPaper =
    "tractor: {min_turn_radius_m: 2.65}\nimplement: {kind: moldboard_plow, width_m: 0.7, speed_m_s: 1.0}\n"
    "plan: {peripheral: best}\n";

std::string points(const std::vector<Vector2d>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += fmt::format("{}[{:.4f}, {:.4f}]", i ? ", " : "", v[i].x(), v[i].y());
  return s + "]";
}

/// Each edge cut into pieces 0.3–3 m long, each vertex moved by up to ±5 cm (seeded).
std::vector<Vector2d> traced(const std::vector<Vector2d>& corners, unsigned seed) {
  std::mt19937_64 g(seed);
  auto u = [&](double a, double b) { return a + (b - a) * (static_cast<double>(g() >> 11) / 9007199254740992.0); };
  std::vector<Vector2d> out;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const Vector2d a = corners[k], b = corners[(k + 1) % corners.size()];
    const double len = (b - a).norm();
    for (double s = 0; s < len - 0.3; s += u(0.3, 3.0)) {
      // One draw a statement (the order of a call's arguments is the compiler's): y first, the
      // fields this test was written on.
      const double dy = u(-0.05, 0.05);
      const double dx = u(-0.05, 0.05);
      out.push_back(a + (b - a) * (s / len) + Vector2d(dx, dy));
    }
  }
  return out;
}

std::vector<Vector2d> rounded_rectangle(double w, double h, double r) {
  std::vector<Vector2d> out;
  const std::vector<Vector2d> c{{w - r, r}, {w - r, h - r}, {r, h - r}, {r, r}};
  for (int q = 0; q < 4; ++q)
    for (int i = 0; i <= 8; ++i) {
      const double a = (q - 1) * std::numbers::pi / 2 + i * std::numbers::pi / 16;
      out.push_back(c[q] + r * Vector2d(std::cos(a), std::sin(a)));
    }
  return out;
}

struct Field {
  std::string name;
  std::vector<Vector2d> boundary;
};

std::vector<Field> fields() {
  const std::vector<Vector2d> L{{0, 0}, {100, 0}, {100, 60}, {40, 60}, {40, 150}, {0, 150}};
  const std::vector<Vector2d> U{{0, 0}, {120, 0}, {120, 110}, {80, 110}, {80, 45}, {40, 45}, {40, 110}, {0, 110}};
  const std::vector<Vector2d> trapezoid{{0, 0}, {90, 0}, {75, 120}, {10, 120}};
  const std::vector<Vector2d> pentagon{{0, 0}, {110, 10}, {120, 70}, {60, 105}, {-5, 65}};
  return {{"L", L},
          {"L traced", traced(L, 1)},
          {"U", U},
          {"U traced", traced(U, 2)},
          {"trapezoid traced", traced(trapezoid, 3)},
          {"pentagon traced", traced(pentagon, 4)},
          {"rounded rectangle", rounded_rectangle(100, 70, 12)}};
}

/// Every operation starts where the one before it ended, facing the same way, as driven.
void expect_continuous(const plan::Plan& p, const std::string& what) {
  for (std::size_t i = 1; i < p.ops.size(); ++i) {
    const auto a = p.ops[i - 1].path.end(), b = p.ops[i].path.start();
    ASSERT_LT((a.p - b.p).norm(), 1e-6) << what << " #" << i << " " << route::label(p.ops[i - 1]) << " → " << route::label(p.ops[i]);
    // Facing the same way within 2°: a turn's types end facing exactly back, and the next strip of a
    // traced side leans by the trace's noise (a driver steers that as he lowers the implement).
    ASSERT_LT(std::abs(std::remainder(a.heading_rad - b.heading_rad, 2 * std::numbers::pi)), 0.035)
        << what << " heading at #" << i << " " << route::label(p.ops[i - 1]) << " → " << route::label(p.ops[i]);
  }
}

TEST(RegionPlanner, EveryPlanIsOneDriveWithItsTransfersInsideAndItsAreaAccounted) {
  const auto checker = check::make_box2d_checker(0.1);
  for (const auto& f : fields())
    for (const auto* machine : {&kPaper, &kBig}) {
      const bool big = machine == &kBig;
      // Headlands well beyond what the turns need: the transfers are what is judged here.
      const std::string yaml = fmt::format("schema_version: 1\nfield: {{headland_m: {}, boundary_m: {}}}\n{}clearance: {{mode: report}}\n",
                                           big ? 20 : 10, points(f.boundary), *machine);
      const auto s = scenario::load_string(yaml, f.name + ".yaml");
      const auto r = run::simulate(s);
      const field::Boundary boundary = field::boundary(s.field);
      for (const auto& m : r.methods) {
        const std::string what = fmt::format("{} {} {}", f.name, big ? "big" : "paper", m.plan.method_name());
        expect_continuous(m.plan, what);
        EXPECT_NEAR(m.area.worked_m2 - m.area.plowed_twice_m2 + m.area.unplowed_m2, m.area.field_m2, 1e-3) << what;
        const auto fp = vehicle::make_footprint(s.tractor, s.implement);
        for (std::size_t i = 0; i < m.plan.ops.size(); ++i) {
          const auto& op = m.plan.ops[i];
          if (op.kind != OpKind::transfer) continue;
          const auto c = checker->check(op.path, fp, boundary);
          EXPECT_GT(c.min_clearance_m, -0.01) << what << " transfer #" << i << " leaves by " << -c.min_clearance_m;
          // The oracle of the oracle: every vertex of the path inside.
          for (const auto& seg : op.path.segments()) EXPECT_TRUE(boundary.contains(seg.start.p)) << what << " #" << i;
        }
      }
    }
}

}  // namespace
}  // namespace tillsim
