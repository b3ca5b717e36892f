// The planner of a field that is not a rectangle: the polygon in its frame (passes along y), its
// inner area cut into cells that each line of passes crosses once, worked in lands; its periphery
// by the method's plan_shape_periphery; its coverage measured on the strips worked, not counted.
// Passes and runs are placed by the machine's reach alone (the implement works each line end to
// end, no bund moves it): the clearance check then says where the machine leaves the field.
#include "tillsim/plan/shape_areas.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "planner_base.hpp"
#include "tillsim/plan/planner.hpp"

namespace tillsim::plan {

namespace {

using Eigen::Vector2d;
using field::Region;
using route::OpKind;
using route::Part;

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Where the lines p + s·u and q + t·v meet (they are not parallel: the sides turn).
Vector2d meet(const Vector2d& p, const Vector2d& u, const Vector2d& q, const Vector2d& v) {
  return p + u * (cross(q - p, v) / cross(u, v));
}

}  // namespace

std::vector<Side> sides(const field::Boundary& b) {
  const std::size_t n = b.size();
  auto dir = [&](std::size_t k) { return Vector2d((b[k + 1] - b[k]).normalized()); };
  std::vector<std::size_t> corners;  // where the boundary turns
  for (std::size_t k = 0; k < n; ++k) {
    const Vector2d t0 = dir(k + n - 1), t1 = dir(k);
    if (std::abs(cross(t0, t1)) > 1e-6 || t0.dot(t1) < 0) corners.push_back(k);
  }
  std::vector<Side> out;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const std::size_t next = corners[(i + 1) % corners.size()];
    Side s;
    s.first_edge = corners[i];
    s.edges = (next + n - corners[i]) % n;
    s.a = b[corners[i]];
    s.b = b[next];
    s.along = (s.b - s.a).normalized();
    s.inward = Vector2d(-s.along.y(), s.along.x());
    s.reflex_at_a = b.reflex(corners[i]);
    out.push_back(s);
  }
  for (std::size_t i = 0; i < out.size(); ++i) out[i].reflex_at_b = out[(i + 1) % out.size()].reflex_at_a;
  return out;
}

ShapeAreas shape_areas(const field::FieldDef& f, InnerBlock inner) {
  ShapeAreas out;
  out.boundary = field::boundary(f);
  out.sides = sides(out.boundary);
  out.field = Region(out.boundary.vertices());
  const double l = f.headland_m;
  if (inner == InnerBlock::inside_ring) {
    out.inner = out.field.inset(l);
    return out;
  }
  // A band is its side swept along the passes, inward, so far that it is l wide across the side:
  // the passes that end on the side end on the band's inner line.
  std::vector<Region> areas;
  for (std::size_t i = 0; i < out.sides.size(); ++i) {
    const Side& s = out.sides[i];
    if (std::abs(s.along.x()) < std::abs(s.along.y())) continue;  // more than 45° from across the passes
    const Vector2d sweep(0.0, (s.inward.y() > 0 ? 1.0 : -1.0) * l / std::abs(s.inward.y()));
    areas.push_back(out.field.intersection(Region(field::Polygon{s.a, s.b, s.b + sweep, s.a + sweep})));
    out.bands.push_back({i, areas.back()});
  }
  out.inner = out.field.minus(Region::union_of(areas));
  return out;
}

namespace detail {
namespace {

/// A piece of a line of passes or strips: at `c` across, from s0 to s1 along.
struct Piece {
  double c = 0, s0 = 0, s1 = 0;
  int slot = 0;  ///< its line's place across, from the block's low edge (whole slots are b apart)
  double width = 0;
  int section = 0;
};

/// The axes a band of pieces is laid out on: p(c, s) = origin + c·across + s·along.
struct Axes {
  Vector2d origin{0, 0}, across{1, 0}, along{0, 1};
  [[nodiscard]] Vector2d at(double c, double s) const { return origin + c * across + s * along; }
};

/// The intervals common to two sorted lists of intervals.
std::vector<std::pair<double, double>> common(const std::vector<std::pair<double, double>>& a,
                                              const std::vector<std::pair<double, double>>& b) {
  std::vector<std::pair<double, double>> out;
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const double lo = std::max(a[i].first, b[j].first), hi = std::min(a[i].second, b[j].second);
    if (hi > lo) out.emplace_back(lo, hi);
    (a[i].second < b[j].second ? i : j) += 1;
  }
  return out;
}

class ShapePlannerImpl final : public PlannerBase {
 public:
  ShapePlannerImpl(const PlanInput& in, Plan& plan, const timing::TimeModel& model, const InnerPattern& pattern,
                   const PeripheralMethod& method)
      : PlannerBase(in, plan, model, pattern),
        areas_(shape_areas(in.field, method.inner_block())),
        near_(areas_.field.inset(-1e-3)) {
    place_in(polygon_bunds(areas_.boundary.vertices()));
    // Where the reference point may go on a transfer: the field shrunk by how far the machine
    // reaches sideways, then by how far it reaches any way (a way through the first may swing the
    // machine's ends over a bund where it bends).
    double side_m = 0.0;
    for (const auto& v : vertices_) side_m = std::max(side_m, std::abs(v.y()));
    std::vector<InsideRouter> routers;
    for (const double d : {side_m + margin_m() + 0.05, body_m_ + margin_m() + 0.05})
      for (const auto& piece : areas_.field.inset(d).polygons())
        if (piece.ring.size() >= 3) routers.emplace_back(piece.ring);
    route_in(std::move(routers));
  }

  void inner_block(InnerBlock) override { shape_inner_block(); }
  void finish() override {
    PlannerBase::finish();
    if (in_.coverage) shape_finish();
  }
  [[nodiscard]] std::size_t end_bands() const override { return areas_.bands.size(); }
  [[nodiscard]] BandMiddle band_middle(std::size_t, double) const override {
    infeasible(core::Subject::of(&PlanDef::mixed_headland_strips),
               "is 1, the paper's accounting of its rectangle; a field of another shape is worked whole (2)");
  }

  /// The inner area in cells of lands.
  void shape_inner_block() {
    const Region& inner = areas_.inner;
    const auto box = inner.bounds();  // (no structured binding: the lambdas below capture these)
    const Vector2d lo = box.first, hi = box.second;
    if (inner.empty() || inner.area_m2() < 1e-6)
      infeasible(core::Subject::of(&field::FieldDef::headland_m),
                 fmt::format("leaves no inner area: headlands of {:g} m cover the whole field", headland_m()));
    const double across = hi.x() - lo.x();
    const int passes = strips(across);
    const Axes axes{{lo.x(), 0.0}, {1, 0}, {0, 1}};
    // A pass runs while its cut touches the inner area (its centre in the area swept half a cut
    // across): the area is covered whole, a cut reaching into the headland there, which is worked
    // again; and while its centre is inside the field (beside a side that leans, the cut may
    // reach over it: the clearance check says so, the area notes measure it).
    const double width = std::min(b_, across);
    const Region reach = inner.swept({width / 2, 0.0});
    auto along = [&](const Region& area, double x) {  // the intervals of the line of passes at x inside `area`
      std::vector<std::pair<double, double>> at;
      for (const auto& s : area.clip(axes.at(x, lo.y() - 1), axes.at(x, hi.y() + 1))) at.emplace_back(s.from.y(), s.to.y());
      return at;
    };
    std::vector<std::vector<Piece>> cells;
    std::vector<std::pair<std::size_t, Piece>> open;  // the cells the last line of passes continued
    for (int j = 0; j < passes; ++j) {
      const double c = pass_centre(j, across);  // as on a rectangle
      const std::vector<std::pair<double, double>> span = common(along(reach, c), along(areas_.field, c));
      std::vector<std::pair<std::size_t, Piece>> now;
      for (const auto& [y0, y1] : span) {
        if (y1 - y0 < shortest_m()) continue;
        const Piece p{c, y0, y1, j, width, 0};
        // It continues a cell when it overlaps one piece of the last line that overlaps it alone,
        // and a driver would turn between them (joinable).
        std::optional<std::size_t> cell;
        int overlapping = 0;
        for (const auto& [k, q] : open)
          if (y0 < q.s1 && q.s0 < y1) ++overlapping, cell = k;
        if (overlapping == 1) {
          const Piece& q = cells[*cell].back();
          const int shared = static_cast<int>(std::count_if(span.begin(), span.end(), [&](const auto& r) { return r.first < q.s1 && q.s0 < r.second; }));
          if (shared != 1 || !joinable(axes, q, p)) cell.reset();
        } else {
          cell.reset();
        }
        if (!cell) cell = cells.size(), cells.emplace_back();
        cells[*cell].push_back(p);
        now.emplace_back(*cell, p);
      }
      open = std::move(now);
    }
    int section = 1;
    int pieces = 0;
    for (auto& cell : cells) {
      // The inner pattern's lands over the cell's own pieces (its slots counted from its first).
      std::vector<Piece> ordered;
      int lands = 0;
      for (const auto& [slot, land] : pattern_.order(static_cast<int>(cell.size()), n_)) {
        Piece p = cell[static_cast<std::size_t>(slot)];
        p.section = section + land;
        lands = std::max(lands, land + 1);
        ordered.push_back(p);
      }
      work_pieces(axes, ordered, Part::inner, across);
      section += lands;
      pieces += static_cast<int>(cell.size());
    }
    plan_.inner_passes = pieces;
  }

  void band_strips(std::size_t k, double corner_m, int section) override {
    const auto [axes, lines] = band_lines(k);
    std::vector<Piece> middle;
    for (const auto& piece : lines)
      if (piece.s1 - piece.s0 > 2 * corner_m + 1e-9) {
        Piece m = piece;
        m.s0 += corner_m, m.s1 -= corner_m, m.section = section;
        middle.push_back(m);
      }
    work_pieces(axes, middle, Part::headland_strip, headland_m());
  }

  void band_reverse_runs(std::size_t k, double corner_m, Part part, int section) override {
    const auto [axes, lines] = band_lines(k);
    const Vector2d u = axes.along;
    const double forward = std::atan2(u.y(), u.x()), back = std::atan2(-u.y(), -u.x());
    // First every strip's run at the pieces' far ends (facing back), then at their near ends.
    for (const bool far_end : {true, false})
      for (const auto& p : lines) {
        const bool halves = corner_m <= 0 || p.s1 - p.s0 <= 2 * corner_m + 1e-9;
        const double mid = (p.s0 + p.s1) / 2;
        const double from = halves ? mid : far_end ? p.s1 - corner_m : p.s0 + corner_m;
        const double run = halves ? (p.s1 - p.s0) / 2 : corner_m;
        reverse_run(axes.at(p.c, from), far_end ? back : forward, run, p.width, part, section, 1.0);
      }
  }

  void ring_with_corners(const std::function<double(double d)>& corner_reverse_m) override { laps(corner_reverse_m, std::nullopt); }

  void ring_with_arcs(double arc_radius_m, const std::function<double(double d)>& corner_reverse_m) override {
    laps(corner_reverse_m, arc_radius_m);
    // The corner pieces outside the arcs, reverse-plowed last from the headland's inner corner to
    // the bund's along the bisector: as many runs as the first lap's arc chord is wide, 2·r1·sin(θ/2)
    // (r1·√2 at a right angle, the paper's count).
    const double l = headland_m();
    const std::size_t n = areas_.sides.size();
    int corner = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (areas_.sides[i].reflex_at_b) continue;
      ++corner;
      const Vector2d bund = corner_at(i, 0, i + 1, 0), in = corner_at(i, l, i + 1, l);
      const double theta = turn_at(i);
      reverse_runs_centred({{in, std::atan2(in.y() - bund.y(), in.x() - bund.x())},
                            2 * arc_radius_m * std::sin(theta / 2) / b_,
                            (in - bund).norm(),
                            Part::ring_corner,
                            corner});
    }
  }

  /// Measures what the strips worked cover: the plan's notes of the field's area left unplowed
  /// and worked twice are what the geometry gives, exactly (to GEOS's precision).
  void shape_finish() {
    std::vector<Region> strips;
    double worked = 0.0;
    for (const auto& op : plan_.ops) {
      if (op.worked_width_m <= 0) continue;
      const Vector2d u(std::cos(op.heading_rad), std::sin(op.heading_rad));
      if (op.kind == OpKind::work) strips.push_back(Region::strip(op.start, op.end, op.worked_width_m));
      else if (op.kind == OpKind::reverse) strips.push_back(Region::strip(op.start - op.paper.length_m * u, op.start, op.worked_width_m));
      else if (op.kind != OpKind::arc) continue;
      worked += op.worked_area_m2();
    }
    for (const auto& a : arcs_) strips.push_back(Region::arc_strip(a.centre, a.radius_m, a.from_rad, a.turn_rad, a.width_m));
    const Region covered = Region::union_of(strips, 1e-9);  // on a nanometre grid: no strip is lost
    const double field_m2 = areas_.field.area_m2(), inside_m2 = covered.intersection(areas_.field).area_m2();
    const double beyond_m2 = covered.area_m2() - inside_m2;
    if (const double gap = field_m2 - inside_m2; gap > 1e-6) {
      const Region left = areas_.field.minus(covered);
      std::size_t pieces = 0;
      double largest = 0.0;
      Vector2d where{0, 0};
      for (const auto& [ring, holes, a] : left.polygons()) {
        if (a < 1e-4) continue;  // slivers of rounding where strips abut
        ++pieces;
        if (a > largest) {
          largest = a, where = Vector2d::Zero();
          for (const auto& v : ring) where += v / static_cast<double>(ring.size());
        }
      }
      unplowed(gap, [&] {
        return fmt::format("{} piece{} of the field no strip covers, the largest {:.2f} m² about ({:.1f}, {:.1f}) in the field "
                           "frame: where passes end on lines at an angle to them, at corners that are not right angles, "
                           "beside sides the passes run along at an angle, and where a band's strips stop short of "
                           "its ends (measured on the strips as worked)",
                           pieces, pieces == 1 ? "" : "s", largest, where.x(), where.y());
      });
    }
    if (const double twice = worked - inside_m2; twice > 1e-6)
      plowed_twice(twice, [&] {
        return fmt::format("strips overlap where passes end on lines at an angle to them, at corners, and where a last strip "
                           "is worked with the whole implement{} (measured on the strips as worked)",
                           beyond_m2 > 1e-6 ? fmt::format("; {:.2f} m² of it is the implement beyond the boundary, beside sides "
                                                          "that lean and at corners sharper than a right angle", beyond_m2)
                                            : std::string());
      });
  }

 private:
  using Operation = route::Operation;

  /// Where the line `d_i` in from side i meets the line `d_j` in from side j (found along side i's).
  [[nodiscard]] Vector2d corner_at(std::size_t i, double d_i, std::size_t j, double d_j) const {
    const std::size_t n = areas_.sides.size();
    const Side& s = areas_.sides[i % n];
    const Side& t = areas_.sides[j % n];
    return meet(s.a + d_i * s.inward, s.along, t.a + d_j * t.inward, t.along);
  }

  /// How far the sides turn at the end of side i (left, counter-clockwise: positive at a convex
  /// corner, negative at a reflex one), rad.
  [[nodiscard]] double turn_at(std::size_t i) const {
    const Vector2d& u = areas_.sides[i].along;
    const Vector2d& v = areas_.sides[(i + 1) % areas_.sides.size()].along;
    return std::atan2(cross(u, v), u.dot(v));
  }

  /// The headland's laps from the outside in, counter-clockwise. Without `arc_m`, each side's run
  /// goes from the bund behind it to the headland's inner line ahead at a convex corner (the
  /// pinwheel) and to the lap's own corner at a reflex one, a corner manoeuvre between runs. With
  /// `arc_m` (continuous), each convex corner is a working arc of that radius tangent to the lap's
  /// two lines, driven without stopping; a reflex corner keeps the corner manoeuvre, since an arc
  /// there bulges out of the corner and would swing the implement over the bund.
  void laps(const std::function<double(double d)>& corner_reverse_m, std::optional<double> arc_m) {
    const double l = headland_m();
    const int laps = strips(l);
    const std::size_t n = areas_.sides.size();
    const auto arced = [&](std::size_t i) { return arc_m && !areas_.sides[i % n].reflex_at_b; };  // the end of side i
    // How far before the lap's corner the arc leaves its line: r1·tan(θ/2).
    const auto arc_back = [&](std::size_t i) { return arced(i) ? *arc_m * std::tan(turn_at(i % n) / 2) : 0.0; };
    // Each lap's runs; the first lap starts at the run nearest where the inner block ended.
    std::size_t start = 0;
    bool first = true, after_arc = false;
    for (int k = 1; k <= laps; ++k) {
      const double d = strip_centre(k - 1, l), width = std::min(b_, l - (k - 1) * b_);
      std::vector<std::pair<Vector2d, Vector2d>> runs;
      for (std::size_t i = 0; i < n; ++i) {
        const Side& s = areas_.sides[i];
        // From the corner behind (the lap's own, the bund's, or where the arc leaves it) to the
        // corner ahead (the lap's own, the headland's inner line, or where the arc begins).
        const std::size_t before = i + n - 1, after = i + 1;
        const Vector2d from = arced(before) ? corner_at(i, d, before, d) + arc_back(before) * s.along
                                            : corner_at(i, d, before, s.reflex_at_a ? d : 0.0);
        const Vector2d to = arced(i) ? corner_at(i, d, after, d) - arc_back(i) * s.along
                                     : corner_at(i, d, after, s.reflex_at_b ? d : l);
        if (!from.allFinite() || !to.allFinite() || !((to - from).dot(s.along) > 1e-6)) {
          if (arc_back(before) + arc_back(i) > 0)
            infeasible(core::Subject::of(&PlanDef::arc_radius_m),
                       fmt::format("is {:g} m: the arcs at the ends of {} leave its lap {:g} m from the bund no run along it",
                                   *arc_m, areas_.boundary.edge_name(s.first_edge), d));
          infeasible(core::Subject::of(&field::FieldDef::headland_m),
                     fmt::format("is too wide for {}: its lap {:g} m from the bund has no run along it",
                                 areas_.boundary.edge_name(s.first_edge), d));
        }
        runs.emplace_back(from, to);
      }
      if (k == 1 && has_pos_) {
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < n; ++i)
          if (const double away = (runs[i].first - pos_.p).norm(); away < best - 1e-9) best = away, start = i;
      }
      for (std::size_t m = 0; m < n; ++m) {
        const std::size_t i = (start + m) % n;
        const auto& [from, to] = runs[i];
        // A ring of arcs is driven as one line, the reference point the cut's offset inside it.
        Pass run = work(from, to, width, Part::ring, 0, k, 1.0, !arc_m);
        if (arc_m) {
          const double h = run.op.heading_rad;
          run.driven = {axle_at(from, h), axle_at(to, h)};
          if (paths_) run.op.path = path::Path(run.driven.start).straight((to - from).norm(), path::Drive::forward, true);
        }
        if (!first && !after_arc) {
          // The corner manoeuvre at any angle, as driven: on to where an arc of r turning onto the
          // next run's line lands on it, then along the line to where it starts (backing where it
          // lies behind).
          Operation c = make(OpKind::corner, Part::ring_corner, pos_.p, from, pos_.heading_rad, 1.0, 0, k);
          c.paper.corner_reverse_m = corner_reverse_m(d);
          if (paths_) {
            auto p = path::corner_turn(at_, run.driven.start, r_);
            c.path = p ? *std::move(p) : path::transfer(at_, run.driven.start, r_);
          }
          add(std::move(c), run.op.heading_rad, Driven{at_, run.driven.start});
        }
        first = false;
        const double h = run.op.heading_rad;
        add(std::move(run));
        after_arc = arced(i);
        if (after_arc) {
          // On to the next side's line, the cut on the arc of r1 about a centre r1 to the left.
          const double theta = turn_at(i);
          const Vector2d left(-std::sin(h), std::cos(h)), centre = to + *arc_m * left;
          const Vector2d r = to - centre;
          const Vector2d end = centre + Vector2d(std::cos(theta) * r.x() - std::sin(theta) * r.y(),
                                                 std::sin(theta) * r.x() + std::cos(theta) * r.y());
          arcs_.push_back({centre, *arc_m, std::atan2(-left.y(), -left.x()), theta, width});
          add_arc(to, end, h, *arc_m, width, k, 1.0, to, theta);
        }
      }
    }
  }

  /// The shortest piece the machine can work: lowered with the implement's rear on its start, it
  /// is lifted with the implement's front on its end. Shorter ones are left (the area notes say so).
  [[nodiscard]] double shortest_m() const { return std::max(1e-6, reach_.implement_rear_m - reach_.implement_front_m); }


  /// Whether a turn from piece a to the next line's piece b, at either end, is one a driver makes:
  /// neither end more than 2·field.headland_m beyond the other along the passes (further, the
  /// machine would drive the length of a headland to turn), the two lines extended to where the
  /// turn begins, and the way across, inside the field.
  [[nodiscard]] bool joinable(const Axes& ax, const Piece& a, const Piece& b) const {
    const double most = 2 * headland_m();
    if (std::abs(a.s1 - b.s1) > most || std::abs(a.s0 - b.s0) > most) return false;
    for (const bool high : {true, false}) {
      const double s = high ? std::max(a.s1, b.s1) : std::min(a.s0, b.s0);
      const Vector2d pa = ax.at(a.c, high ? a.s1 : a.s0), pb = ax.at(b.c, high ? b.s1 : b.s0);
      for (const auto& [p, q] : {std::pair{pa, ax.at(a.c, s)}, std::pair{pb, ax.at(b.c, s)}, std::pair{ax.at(a.c, s), ax.at(b.c, s)}})
        if ((q - p).norm() > 1e-9) {
          const auto in = near_.clip(p, q);
          if (in.size() != 1 || (in[0].from - p).norm() > 1e-6 || (in[0].to - q).norm() > 1e-6) return false;
        }
    }
    return true;
  }

  /// Works pieces in order, alternating their direction, a turn between consecutive ones at the
  /// end where the further of the two ends lies (each extended to it by a transfer); their slots
  /// are of a block `across` wide.
  void work_pieces(const Axes& ax, const std::vector<Piece>& pieces, Part part, double across) {
    auto pass_of = [&](std::size_t i) {
      const Piece& p = pieces[i];
      const bool up = i % 2 == 0;
      return work(ax.at(p.c, up ? p.s0 : p.s1), ax.at(p.c, up ? p.s1 : p.s0), p.width, part, p.section, 0);
    };
    std::optional<Pass> next;  // made before the turn to it, so that the turn is driven to where it starts
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      const Piece& p = pieces[i];
      const bool up = i % 2 == 0;
      Pass pass = next ? std::move(*next) : pass_of(i);
      const double heading = pass.op.heading_rad;
      add(std::move(pass));
      if (i + 1 == pieces.size()) break;
      next = pass_of(i + 1);
      const Piece& q = pieces[i + 1];
      const double s = up ? std::max(p.s1, q.s1) : std::min(p.s0, q.s0);
      const double interval = turn_interval(p.slot, q.slot, p.c, q.c, across);
      // The paper's turn where the further end lies, the straights to it transfers; as driven, the
      // turn from where the implement lifted to where it is lowered, the offset along the passes
      // in its path.
      add_turn(ax.at(p.c, s), ax.at(q.c, s), heading, interval, part, p.section, 1.0, next->driven.start);
    }
  }

  /// End band k's strips, stacked from its side, in pieces along it.
  [[nodiscard]] std::pair<Axes, std::vector<Piece>> band_lines(std::size_t k) const {
    const EndBand& band = areas_.bands.at(k);
    const Side& s = areas_.sides[band.side];
    const Axes ax{s.a, s.inward, s.along};
    const double l = headland_m(), reach = (s.b - s.a).norm() + 2 * l + 1.0;
    std::vector<Piece> out;
    const int n = strips(l);
    for (int j = 0; j < n; ++j) {
      const double c = strip_centre(j, l);
      for (const auto& seg : band.area.clip(ax.at(c, -reach), ax.at(c, 2 * reach))) {
        const double s0 = (seg.from - s.a).dot(s.along), s1 = (seg.to - s.a).dot(s.along);
        if (s1 - s0 >= shortest_m()) out.push_back({c, s0, s1, j, std::min(b_, l - j * b_), 0});
      }
    }
    return {ax, out};
  }

  ShapeAreas areas_;
  /// The working arcs as planned, for the coverage: about their centre from the angle `from_rad`.
  struct Arc {
    Vector2d centre;
    double radius_m, from_rad, turn_rad, width_m;
  };
  std::vector<Arc> arcs_;
  Region near_;  ///< the field grown by a millimetre (rounding): where a turn between two lines of a cell may go
};

}  // namespace

std::unique_ptr<PlannerBase> make_region_planner(const PlanInput& in, Plan& plan, const timing::TimeModel& model,
                                                 const InnerPattern& pattern, const PeripheralMethod& method) {
  return std::make_unique<ShapePlannerImpl>(in, plan, model, pattern, method);
}

}  // namespace detail
}  // namespace tillsim::plan
