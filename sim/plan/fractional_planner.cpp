// The fractional planner: the closed form's own accounting. Real numbers of passes, strips and
// laps, one operation weighted by how many it stands for; a block's turns priced at the mean turn
// time over the intervals 0…w of a land (the phantom transition included), integrated with
// Gauss-Legendre nodes between the turn policy's breakpoints, exact for the paper's linear times.
// Its totals equal the closed forms because it makes the same approximations, not because it calls
// them. No transfers: the closed form has none.
#include <array>
#include <cmath>
#include <numbers>
#include <utility>

#include "planner_base.hpp"

namespace tillsim::plan::detail {
namespace {

using Eigen::Vector2d;
using route::Part;

/// Nodes and weights of 3-point Gauss-Legendre on [a, b].
std::array<std::pair<double, double>, 3> gauss3(double a, double b) {
  const double h = 0.5 * (b - a), m = 0.5 * (a + b), s = std::sqrt(0.6);
  return {{{m - h * s, h * 5.0 / 9.0}, {m, h * 8.0 / 9.0}, {m + h * s, h * 5.0 / 9.0}}};
}

class FractionalPlanner final : public RectanglePlanner {
 public:
  FractionalPlanner(const PlanInput& in, Plan& plan, const timing::TimeModel& model, const InnerPattern& pattern)
      : RectanglePlanner(in, plan, model, pattern) {
    joined_ = false;
  }

 protected:
  void pass_block(const PassBlock& blk) override {
    const field::Rect& block = blk.area;
    const double across = blk.along_y ? block.width() : block.height();
    const double passes = across / b_;
    const int section = blk.one_section ? blk.first_section : 0;
    const Vector2d from = blk.along_y ? Vector2d(block.x0 + b_ / 2, block.y0) : Vector2d(block.x0, block.y0 + b_ / 2);
    const Vector2d to = blk.along_y ? Vector2d(block.x0 + b_ / 2, block.y1) : Vector2d(block.x1, block.y0 + b_ / 2);
    add(work(from, to, b_, blk.part, section, 0, passes));
    std::vector<double> cuts{0.0};
    for (double x : policy_.breakpoints(0.0, blk.land_m, r_, pricer_)) cuts.push_back(x);
    cuts.push_back(blk.land_m);
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k)
      for (const auto& [x, w] : gauss3(cuts[k], cuts[k + 1]))
        add_turn(to, to, plan_.ops.back().heading_rad, x, blk.part, section, passes * w / blk.land_m);
  }

  void reverse_strips(const ReverseStrips& r) override {
    const Placement& p = r.places.at(r.representative);
    reverse_run(p.at + (b_ / 2) * r.stack, p.heading_rad, r.run_m, b_, r.part, r.section,
                static_cast<double>(r.places.size()) * r.band_m / b_);
  }

  double centred_runs(const CentredRuns& r) override {
    reverse_run(r.centre.at, r.centre.heading_rad, r.run_m, b_, r.part, r.section, r.count);
    return r.count;
  }

  double ring(const Ring& ring) override {
    const double laps = ring.band_m / b_, d = ring.band_m / 2;
    std::vector<RingPiece> pieces;
    ring.lap(d, pieces);
    double straights = 0;
    for (const RingPiece& piece : pieces) {
      if (piece.arc) {
        add_arc(piece.from, piece.to, piece.heading_rad, piece.radius_m, b_, 0, laps);
      } else {
        add(work(piece.from, piece.to, b_, Part::ring, 0, 0, laps));
        ++straights;
      }
    }
    // One corner per straight of every lap: 4·l/b, as the closed form counts them; it stands at the
    // lap's end, facing as the last run does (a heading in [0, 2π)).
    if (ring.corner_reverse_m && !pieces.empty()) {
      const double heading = pos_.heading_rad < 0 ? pos_.heading_rad + 2 * std::numbers::pi : pos_.heading_rad;
      add_corner(pieces.back().to, pieces.front().from, heading, ring.corner_reverse_m(d), 0, straights * laps);
    }
    return 0.0;
  }

  double innermost_lap_m(double band_m) const override { return band_m / 2; }
};

}  // namespace

std::unique_ptr<PlannerBase> make_fractional_planner(const PlanInput& in, Plan& plan, const timing::TimeModel& model,
                                                     const InnerPattern& pattern) {
  return std::make_unique<FractionalPlanner>(in, plan, model, pattern);
}

}  // namespace tillsim::plan::detail
