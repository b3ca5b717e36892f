// The discrete planner: whole passes, strips and laps, one turn between consecutive passes and a
// transfer wherever an operation does not start where the last one ended, as a tractor drives.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "planner_base.hpp"

namespace tillsim::plan::detail {
namespace {

using Eigen::Vector2d;
using route::Part;
constexpr double kHalfPi = std::numbers::pi / 2;

class DiscretePlanner final : public RectanglePlanner {
 public:
  using RectanglePlanner::RectanglePlanner;

 protected:
  void pass_block(const PassBlock& blk) override {
    const field::Rect& block = blk.area;
    const bool along_y = blk.along_y;
    const double across = along_y ? block.width() : block.height();
    const double lo_across = along_y ? block.x0 : block.y0;
    const double lo = along_y ? block.y0 : block.x0, hi = along_y ? block.y1 : block.x1;
    const int passes = strips(across);
    const char* what = blk.part == Part::inner ? "inner block" : "headland strip";
    const bool gap = note_gap(across, passes, hi - lo, what) > 0.0;
    const auto order = pattern_.order(passes, blk.passes_per_land);
    // The gap lies beyond the last slot, in its land.
    if (gap && blk.part == Part::inner && !blk.one_section)
      for (const auto& [slot, land] : order)
        if (slot == passes - 1) lies_in(plan_.unplowed, blk.first_section + land);
    auto point = [&](double c, double a) { return along_y ? Vector2d(c, a) : Vector2d(a, c); };
    // A last strip narrower than b is plowed with the plow's edge on the block's edge, not centred
    // on the strip, which would put the tractor over the bund.
    auto centre = [&](int j) { return lo_across + pass_centre(j, across); };
    // Pass i of the order: its slot's strip, the way it runs (alternating), its land.
    struct Slot {
      int slot, section;
      double c, strip, width;
      bool against_edge, forward;
    };
    auto slot_of = [&](std::size_t i) {
      Slot q{order[i].first, blk.first_section + (blk.one_section ? 0 : order[i].second), 0, 0, 0, false, i % 2 == 0};
      q.c = centre(q.slot);
      // A clipped last strip is plowed with the whole plow against the edge: it works b, b − w of
      // it over the strip before (a block narrower than b is worked only where it lies).
      q.strip = std::min(b_, across - q.slot * b_);
      q.against_edge = q.strip < b_ - 1e-9 && across >= b_ - 1e-9;
      q.width = q.against_edge ? b_ : q.strip;
      return q;
    };
    auto pass_of = [&](const Slot& q) {
      return work(point(q.c, q.forward ? lo : hi), point(q.c, q.forward ? hi : lo), q.width, blk.part, q.section, 0);
    };
    std::optional<Pass> next_pass;  // made before the turn to it, so that the turn is driven to where it starts
    for (std::size_t i = 0; i < order.size(); ++i) {
      const Slot q = slot_of(i);
      if (q.against_edge) {
        plowed_twice((b_ - q.strip) * (hi - lo), [&] {
          return fmt::format("{}: the last strip, {:.3f} m wide, is worked with the whole {:g} m implement against the "
                             "edge, over {:.3f} m of the strip before it",
                             what, q.strip, b_, b_ - q.strip);
        });
        if (blk.part == Part::inner) lies_in(plan_.plowed_twice, q.section);
      }
      Pass pass = next_pass ? std::move(*next_pass) : pass_of(q);
      const Vector2d to = pass.op.end;
      const double heading = pass.op.heading_rad;
      add(std::move(pass));
      if (i + 1 == order.size()) break;
      const Slot n = slot_of(i + 1);
      next_pass = pass_of(n);
      add_turn(to, next_pass->op.start, heading, turn_interval(q.slot, n.slot, q.c, n.c, across), blk.part, q.section, 1.0,
               next_pass->driven.start);
    }
  }

  void reverse_strips(const ReverseStrips& r) override {
    const int runs = strips(r.band_m);
    note_gap(r.band_m, runs, r.run_m * static_cast<double>(r.places.size()), r.gap_what);
    for (const Placement& p : r.places)
      for (int j = 0; j < runs; ++j)
        reverse_run(p.at + strip_centre(j, r.band_m) * r.stack, p.heading_rad, r.run_m, std::min(b_, r.band_m - j * b_),
                    r.part, r.section, 1.0);
  }

  double centred_runs(const CentredRuns& r) override { return reverse_runs_centred(r); }

  double ring(const Ring& ring) override {
    const int laps = strips(ring.band_m);
    const double gap = note_gap(ring.band_m, laps, ring.gap_along_m, ring.gap_what);
    bool first = true;
    const bool cornered = static_cast<bool>(ring.corner_reverse_m);
    std::vector<RingPiece> pieces, driven;
    std::size_t start = 0;  // the piece each lap begins with
    for (int k = 1; k <= laps; ++k) {
      const double d = strip_centre(k - 1, ring.band_m), width = std::min(b_, ring.band_m - (k - 1) * b_);
      ring.lap(d, pieces);
      // A ring joined by corners places each run as driven (work does); one joined by working arcs
      // is driven as a whole, further in where the machine needs it, with the implement taken to
      // follow the tractor round the arcs. The paper's pieces stay where the paper has them.
      driven.clear();
      if (!cornered) {
        double lap_m = 0.0;
        for (const auto& piece : pieces) lap_m += piece.arc ? kHalfPi * piece.radius_m : (piece.to - piece.from).norm();
        ring.lap(driven_lap_m(d, lap_m * width / b_), driven);
      }
      // A driver starts the ring at the straight nearest to where the inner block ended (the laps
      // are the same whichever corner they begin at; only the way there is shorter).
      if (k == 1 && has_pos_) {
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < pieces.size(); ++j)
          if (const double away = (pieces[j].from - pos_.p).norm(); !pieces[j].arc && away < best - 1e-9) best = away, start = j;
      }
      // Every lap begins at the same place (a method's laps may differ in their number of pieces).
      for (auto* v : {&pieces, &driven})
        if (!v->empty()) std::rotate(v->begin(), v->begin() + static_cast<std::ptrdiff_t>(start % v->size()), v->end());
      for (std::size_t j = 0; j < pieces.size(); ++j) {
        const RingPiece& piece = pieces[j];
        if (piece.arc) {
          add_arc(piece.from, piece.to, piece.heading_rad, piece.radius_m, width, k, 1.0,
                  driven.empty() ? std::nullopt : std::optional(driven[j].from));
          continue;
        }
        Pass run = work(piece.from, piece.to, width, Part::ring, 0, k, 1.0, cornered);
        if (!driven.empty()) {
          const double h = run.op.heading_rad;
          run.driven = {axle_at(driven[j].from, h), axle_at(driven[j].to, h)};
          if (paths_)
            run.op.path = path::Path(run.driven.start)
                              .straight((driven[j].to - driven[j].from).norm(), path::Drive::forward, true);
        }
        if (cornered && !first)
          add_corner(pos_.p, piece.from, pos_.heading_rad, ring.corner_reverse_m(d), k, 1.0, run.driven.start);
        first = false;
        add(std::move(run));
      }
    }
    return gap;
  }

  double innermost_lap_m(double band_m) const override { return strip_centre(strips(band_m) - 1, band_m); }
};

}  // namespace

std::unique_ptr<PlannerBase> make_discrete_planner(const PlanInput& in, Plan& plan, const timing::TimeModel& model,
                                                   const InnerPattern& pattern) {
  return std::make_unique<DiscretePlanner>(in, plan, model, pattern);
}

}  // namespace tillsim::plan::detail
