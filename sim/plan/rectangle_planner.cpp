// A method's requests on the rectangle W × L: its end headlands are the south and north bands
// W × l, its ring the band l wide all round, each worked through the rectangle's blocks of passes,
// reverse strips and rings in closed form (the discrete and the fractional planner each work
// those as their accounting does).
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "planner_base.hpp"

namespace tillsim::plan::detail {

using Eigen::Vector2d;
using route::Part;

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

void RectanglePlanner::inner_block(InnerBlock where) {
  const double W = width_m(), L = length_m(), l = headland_m();
  const field::Rect area = where == InnerBlock::inside_ring ? field::Rect{l, l, W - l, L - l} : field::Rect{0, l, W, L - l};
  pass_block({area, true, n_, n_ * b_, Part::inner, 1});
  if (in_.accounting == Accounting::discrete) plan_.inner_passes = strips(area.width());
}

BandMiddle RectanglePlanner::band_middle(std::size_t, double corner_m) const {
  const double w = width_m() - 2 * corner_m, l = headland_m();
  return {w * l, w, l};
}

void RectanglePlanner::band_strips(std::size_t k, double corner_m, int section) {
  // The band's middle by passes across x, one land of all its strips, its turns in the corners.
  const double W = width_m(), L = length_m(), l = headland_m();
  const double y0 = k == 0 ? 0.0 : L - l;
  pass_block({{corner_m, y0, W - corner_m, y0 + l}, false, strips(l), l, Part::headland_strip, section, true});
}

void RectanglePlanner::band_reverse_runs(std::size_t k, double corner_m, Part part, int section) {
  const double W = width_m(), L = length_m(), l = headland_m();
  const double y0 = k == 0 ? 0.0 : L - l;
  if (corner_m > 0) {
    // The two ends, each run facing away from the side bund it backs up to.
    reverse_strips({{{{corner_m, y0}, 0.0}, {{W - corner_m, y0}, kPi}}, {0, 1}, l, corner_m, part, section, "headland corners"});
    return;
  }
  // Both halves start at the middle: one run facing each way; the one facing east stands for both
  // where one run stands for all.
  reverse_strips({{{{W / 2, y0}, kPi}, {{W / 2, y0}, 0.0}}, {0, 1}, l, W / 2, part, section, "back-plowed headland", 1});
}

void RectanglePlanner::ring_with_corners(const std::function<double(double d)>& corner_reverse_m) {
  const double W = width_m(), L = length_m(), l = headland_m();
  Ring r;
  r.band_m = l;
  r.gap_along_m = 2 * (W + L - 2 * l);
  r.gap_what = "semi-continuous ring";
  // The pinwheel: each run from the bund behind to l short of the bund ahead.
  r.lap = [=](double d, std::vector<RingPiece>& pieces) {
    pieces = {{false, {0, d}, {W - l, d}}, {false, {W - d, 0}, {W - d, L - l}}, {false, {W, L - d}, {l, L - d}}, {false, {d, L}, {d, l}}};
  };
  r.corner_reverse_m = corner_reverse_m;
  ring(r);
}

void RectanglePlanner::ring_with_arcs(double r1, const std::function<double(double d)>&) {
  const double W = width_m(), L = length_m(), l = headland_m();
  const double d_max = innermost_lap_m(l);
  if (std::min(W, L) - 2 * d_max - 2 * r1 < -1e-9)
    infeasible(core::Subject::of(&PlanDef::arc_radius_m),
               fmt::format("continuous laps need 2·r1 + 2·(l − b/2) ≤ min(W, L) = {:g} m; r1 = {:g} m is too large",
                           std::min(W, L), r1));
  const std::size_t first_op = mark();
  Ring r;
  r.band_m = l;
  r.gap_along_m = 2 * (W + L - 2 * l);
  r.gap_what = "continuous ring";
  r.lap = [=](double d, std::vector<RingPiece>& pieces) {
    const std::array<Vector2d, 8> q{Vector2d{d + r1, d},         Vector2d{W - d - r1, d}, Vector2d{W - d, d + r1},
                                    Vector2d{W - d, L - d - r1}, Vector2d{W - d - r1, L - d},
                                    Vector2d{d + r1, L - d},     Vector2d{d, L - d - r1}, Vector2d{d, d + r1}};
    pieces.clear();
    for (int side = 0; side < 4; ++side) {
      pieces.push_back({false, q[2 * side], q[2 * side + 1]});
      pieces.push_back({true, q[2 * side + 1], q[(2 * side + 2) % 8], side * kPi / 2, r1});
    }
  };
  const double ring_gap = ring(r);
  // The corner squares, each by runs across its diagonal, facing into the field.
  const std::array<std::pair<Vector2d, double>, 4> corners{
      {{{l, l}, -3 * kPi / 4}, {{W - l, l}, -kPi / 4}, {{W - l, L - l}, kPi / 4}, {{l, L - l}, 3 * kPi / 4}}};
  double runs = 0;
  for (int c = 0; c < 4; ++c)
    runs = centred_runs({{corners[c].first, corners[c].second + kPi}, r1 * std::numbers::sqrt2 / b_, l * std::numbers::sqrt2,
                         Part::ring_corner, c + 1});
  const double ring_area = 2 * l * (W + L - 2 * l) - ring_gap;  // what the laps should cover
  const double excess = worked_since(first_op) - ring_area;
  if (excess > 1e-6)
    plowed_twice(excess, [&] {
      return fmt::format("continuous ring: the arcs plow into the corner squares that the {:g} reverse runs "
                         "of {:.2f} m per corner plow again",
                         runs, l * std::numbers::sqrt2);
    });
  else if (excess < -1e-6)
    unplowed(-excess, "continuous ring: corner pieces the arcs and reverse runs do not reach");
}

}  // namespace tillsim::plan::detail
