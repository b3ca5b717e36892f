// The planner of a field that is not a rectangle, in its frame (passes along y): its boundary
// simplified inside itself, cut into corners and sides (field::outline); the inner area cut into
// cells that each line of passes crosses once, worked in lands; the end headlands as bands along
// every side the passes end on, their strips following the side; the ring as laps that follow the
// sides, bends and all, with a corner manoeuvre (or an arc) only at corners. The machine is placed
// by the rectangle's rule against the polygon's own bunds (planner_base), its turns chosen to keep
// it inside, its transfers routed round the field's inner corners; the coverage is measured on the
// strips worked, against the boundary as given.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "planner_base.hpp"
#include "tillsim/field/polyline.hpp"
#include "tillsim/plan/shape_areas.hpp"

namespace tillsim::plan {

namespace {

using Eigen::Vector2d;
using field::Polyline;
using field::Region;

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// The polygon of a band `width_m` wide inward (to the left) of a polyline: the union of each
/// segment's rectangle, so that a bend inward leaves no loop.
Region band_along(const Polyline& line, double width_m) {
  std::vector<Region> parts;
  std::optional<Vector2d> last_in;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Vector2d a = line[i], b = line[i + 1], d = b - a;
    if (d.norm() < 1e-9) continue;
    const Vector2d in = Vector2d(-d.y(), d.x()).normalized() * width_m;
    parts.emplace_back(field::Polygon{a, b, b + in, a + in});
    // Where the line bends away from the band, the two rectangles meet at a point only: the wedge
    // between them belongs to the band too.
    if (last_in && std::abs(cross(*last_in, in)) > 1e-12 * width_m * width_m) {
      field::Polygon wedge{a, a + *last_in, a + in};
      if (field::signed_area_m2(wedge) < 0) std::swap(wedge[1], wedge[2]);
      parts.emplace_back(wedge);
    }
    last_in = in;
  }
  return Region::union_of(parts, 1e-9);
}

/// The polygon a polyline sweeps moved `width_m` along the passes (y) into the field: each
/// segment's parallelogram, towards the side its inward (left) normal points. With the band
/// along it, it gives every pass that ends on the line the headland's width of room ahead, also
/// where the line curves round towards the passes (a corner rounded over metres).
Region swept_along_passes(const Polyline& line, double width_m) {
  std::vector<Region> parts;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Vector2d a = line[i], b = line[i + 1], d = b - a;
    if (d.norm() < 1e-9 || std::abs(d.x()) < 1e-9 * d.norm()) continue;
    const Vector2d v(0.0, d.x() < 0 ? -width_m : width_m);  // the left normal's side along y
    field::Polygon q{a, b, b + v, a + v};
    if (field::signed_area_m2(q) < 0) std::swap(q[1], q[3]);
    parts.emplace_back(q);
  }
  return parts.empty() ? Region() : Region::union_of(parts, 1e-9);
}

/// Whether a side runs along the passes: all its points within half the implement's width across
/// them, so that no line of passes ends on it.
bool runs_along(const field::Side& s, double width_m) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : s.points) lo = std::min(lo, p.x()), hi = std::max(hi, p.x());
  return hi - lo < width_m / 2;
}

}  // namespace

ShapeAreas shape_areas(const field::FieldDef& f, InnerBlock inner, double radius_m, double width_m) {
  ShapeAreas out;
  out.boundary = field::boundary(f);
  const field::Simplified s = field::simplify(out.boundary.vertices(), f.simplify_m);
  out.planned = s.polygon;
  if (field::signed_area_m2(out.planned) < 0) std::reverse(out.planned.begin(), out.planned.end());
  out.vertices_removed = s.vertices_removed;
  out.area_removed_m2 = s.area_removed_m2;
  out.outline = field::outline(out.planned, 2 * radius_m, f.corner_deg);
  out.field = Region(out.planned);
  const double l = f.headland_m;
  if (inner == InnerBlock::inside_ring) {
    out.inner = out.field.inset(l);
    return out;
  }
  // A band along each side the passes end on, l wide inward of it; where two meet, the first has
  // the corner.
  // A band runs on round the bends of the corners at its ends (where passes end too on a corner
  // rounded over metres), up to the next side.
  const auto& corners = out.outline.corners;
  const auto with_corners = [&](std::size_t i) {
    const field::Side& side = out.outline.sides[i];
    if (corners.empty()) return side.points;
    const std::size_t n = out.planned.size();
    const field::Corner& before = corners[i % corners.size()];
    const field::Corner& after = corners[(i + 1) % corners.size()];
    Polyline line;
    for (std::size_t v = before.first_vertex; v != before.last_vertex; v = (v + 1) % n) line.push_back(out.planned[v]);
    line.insert(line.end(), side.points.begin(), side.points.end());
    for (std::size_t v = (after.first_vertex + 1) % n, end = (after.last_vertex + 1) % n; after.first_vertex != after.last_vertex && v != end;
         v = (v + 1) % n)
      line.push_back(out.planned[v]);
    return line;
  };
  Region taken;
  for (std::size_t i = 0; i < out.outline.sides.size(); ++i) {
    const field::Side& side = out.outline.sides[i];
    if (runs_along(side, width_m)) continue;
    Polyline line = with_corners(i);
    Region band = out.field.intersection(band_along(line, l).united(swept_along_passes(line, l)));
    if (!taken.empty()) band = band.minus(taken);
    if (band.empty() || band.area_m2() < 1e-6) continue;
    out.bands.push_back({i, band, std::move(line)});
    taken = taken.empty() ? band : taken.united(band);
  }
  // Opened by a tenth of a millimetre: a sliver the bands' union leaves between them along one
  // line is no place for a pass.
  out.inner = taken.empty() ? out.field : out.field.minus(taken).inset(1e-4).inset(-1e-4);
  return out;
}

namespace detail {
namespace {

/// A piece of a line of passes: at `c` across, from s0 to s1 along.
struct Piece {
  double c = 0, s0 = 0, s1 = 0;
  int slot = 0;  ///< its line's place across, from the block's low edge (whole slots are b apart)
  double width = 0;
  int section = 0;
};

/// The axes of the inner block: p(c, s) = (c, s).
Vector2d at(double c, double s) { return {c, s}; }

/// The parts of a polyline inside a region (its boundary included), in order along it.
std::vector<Polyline> pieces_inside(const Region& region, const Polyline& line) {
  std::vector<double> cuts{0.0, field::length_m(line)};
  const auto parts = region.polygons();
  for (const auto& part : parts) {
    Polyline ring = part.ring;
    ring.push_back(ring.front());
    for (const auto& x : field::intersections(line, ring)) cuts.push_back(x.s_a_m);
  }
  std::sort(cuts.begin(), cuts.end());
  std::vector<Polyline> out;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (cuts[i + 1] - cuts[i] < 1e-6) continue;
    const Vector2d mid = field::point_at(line, (cuts[i] + cuts[i + 1]) / 2).point;
    const bool in = std::any_of(parts.begin(), parts.end(), [&](const auto& part) { return field::Boundary(part.ring).contains(mid); });
    if (!in) continue;
    Polyline piece = field::slice(line, cuts[i], cuts[i + 1]);
    // Joined to the piece before where they meet.
    if (!out.empty() && (out.back().back() - piece.front()).norm() < 1e-9) out.back().insert(out.back().end(), piece.begin() + 1, piece.end());
    else out.push_back(std::move(piece));
  }
  return out;
}

/// The crossing of two polylines nearest a point, as an arc length along the first; empty when they do not meet.
std::optional<double> crossing_near(const Polyline& a, const Polyline& b, const Vector2d& near) {
  std::optional<double> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (const auto& x : field::intersections(a, b))
    if (const double d = (x.point - near).norm(); d < best_d) best_d = d, best = x.s_a_m;
  return best;
}

class RegionPlanner final : public PlannerBase {
 public:
  RegionPlanner(const PlanInput& in, Plan& plan, const timing::TimeModel& model, const InnerPattern& pattern,
                const PeripheralMethod& method)
      : PlannerBase(in, plan, model, pattern),
        areas_(shape_areas(in.field, method.inner_block(), in.tractor.min_turn_radius_m, in.implement.width_m)),
        near_(areas_.field.inset(-1e-3)) {
    // The machine keeps the margin from the bunds as given; the plan is laid out on the simplified
    // boundary inside them.
    place_in(polygon_bunds(areas_.boundary.vertices()));
    join_as_driven();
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
    plan.simplified_vertices = areas_.vertices_removed;
    plan.simplified_area_m2 = areas_.area_removed_m2;
    for (const auto& p : areas_.inner.polygons()) plan.inner_area.push_back(p.ring);
  }

  void inner_block(InnerBlock) override;
  void finish() override;
  [[nodiscard]] std::size_t end_bands() const override { return areas_.bands.size(); }
  [[nodiscard]] BandMiddle band_middle(std::size_t k, double corner_m) const override;
  void band_strips(std::size_t k, double corner_m, int section) override;
  void band_reverse_runs(std::size_t k, double corner_m, route::Part part, int section) override;
  void ring_with_corners(const std::function<double(double d)>& corner_reverse_m) override { laps(corner_reverse_m, std::nullopt); }
  void ring_with_arcs(double arc_radius_m, const std::function<double(double d)>& corner_reverse_m) override;

 private:
  using Operation = route::Operation;
  using OpKind = route::OpKind;
  using Part = route::Part;

  /// A strip of a band: its cut's line, following the band's side, and its place across.
  struct Strip {
    Polyline cut;
    int slot = 0;
    double width = 0;
  };
  /// Band k's strips, stacked from its side, each cut where it leaves the band.
  [[nodiscard]] std::vector<Strip> band_lines(std::size_t k) const;
  /// A working run along a polyline: its path follows the line's bends at the turning radius, the
  /// implement lowered with its rear on the start and lifted with its front on the end; each end
  /// pose moved back along the line until the machine keeps the margin there. An end joined to a
  /// working arc (`arc_behind`, `arc_ahead`) is driven as the ring's arcs are, as a whole: the
  /// reference point beside the cut's end, where the arc begins, the implement taken to follow.
  /// `record`: note what it leaves unworked and what it cuts (false: only where it would be driven).
  Pass work_line(const Polyline& cut, double width, Part part, int section, int lap, bool arc_behind = false,
                 bool arc_ahead = false, bool record = true);
  /// A reverse run along a polyline: lifted where the cut ends, backed along the line to where it
  /// starts, lowered there and plowed forward along it, following its bends; placed as work_line.
  void reverse_line(const Polyline& cut, double width, Part part, int section);
  /// Works pieces in order, alternating their direction, a turn between consecutive ones.
  void work_pieces(const std::vector<Piece>& pieces, Part part, double across);
  /// A band strip's cut run along its side (`along_side`) or back, moved in from the bund as far
  /// as the machine's room from it needs (beside the bund; the strip it leaves is noted where
  /// `record`).
  Polyline kept_from_bund(Polyline cut, const Strip& strip, bool along_side, bool record = true);
  /// Works a band's strips in the inner pattern's order, alternating, a turn between neighbours.
  void work_strips(const std::vector<Strip>& strips, double corner_m, int section);
  /// The laps of the ring (arcs at convex corners with `arc_m`).
  void laps(const std::function<double(double d)>& corner_reverse_m, std::optional<double> arc_m);
  /// Side i's line `d` in from the bund, extended at both ends so that it meets its neighbours'.
  [[nodiscard]] Polyline side_line(std::size_t i, double d) const;
  [[nodiscard]] bool joinable(const Piece& a, const Piece& b) const;
  [[nodiscard]] double shortest_m() const { return std::max(1e-6, reach_.implement_rear_m - reach_.implement_front_m); }
  [[nodiscard]] std::string side_name(std::size_t i) const {
    const auto& s = areas_.outline.sides[i % areas_.outline.sides.size()];
    return s.edges <= 1 ? fmt::format("the side along edge {}", s.first_edge)
                        : fmt::format("the side along edges {}–{}", s.first_edge, (s.first_edge + s.edges - 1) % areas_.planned.size());
  }

  ShapeAreas areas_;
  Region near_;  ///< the field grown by a millimetre (rounding): where a turn between two lines of a cell may go
  /// The strips worked, for the coverage: each cut line and its width (reverse runs and passes
  /// included); and the working arcs as planned, about their centre from the angle `from_rad`.
  std::vector<std::pair<Polyline, double>> cuts_;
  struct Arc {
    Vector2d centre;
    double radius_m, from_rad, turn_rad, width_m;
  };
  std::vector<Arc> arcs_;
  int arcs_refused_ = 0;                        ///< laps' corners turned with the manoeuvre, not an arc
  int bends_followed_ = 0;                      ///< laps' corners of a method without arcs followed on one
  std::set<std::size_t> cornered_first_lap_;   ///< the corners (by index) the first lap so turned
};

// ---------------------------------------------------------------------------------------------
// The inner block

void RegionPlanner::inner_block(InnerBlock) {
  const Region& inner = areas_.inner;
  const auto box = inner.bounds();
  const Vector2d lo = box.first, hi = box.second;
  if (inner.empty() || inner.area_m2() < 1e-6)
    infeasible(core::Subject::of(&field::FieldDef::headland_m),
               fmt::format("leaves no inner area: headlands of {:g} m cover the whole field", headland_m()));
  const double across = hi.x() - lo.x();
  const int passes = strips(across);
  // A pass runs where its cut's centre is in the inner area: beside an inner line at an angle the
  // cut reaches half its width over it (worked again by the headland) or short of it.
  const double width = std::min(b_, across);
  std::vector<std::vector<Piece>> cells;
  std::vector<std::pair<std::size_t, Piece>> open;  // the cells the last line of passes continued
  for (int j = 0; j < passes; ++j) {
    const double c = lo.x() + pass_centre(j, across);
    std::vector<std::pair<double, double>> span;
    for (const auto& s : inner.clip(at(c, lo.y() - 1), at(c, hi.y() + 1))) span.emplace_back(s.from.y(), s.to.y());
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
        if (shared != 1 || !joinable(q, p)) cell.reset();
      } else {
        cell.reset();
      }
      if (!cell) cell = cells.size(), cells.emplace_back();
      cells[*cell].push_back(p);
      now.emplace_back(*cell, p);
    }
    open = std::move(now);
  }
  // Cells in the order that keeps the transfers between them short: from the first, each time the
  // nearest cell not yet worked, by the distance from where the last ended to either end of the
  // next's first line (greedy; a handful of cells on a real parcel).
  std::vector<std::size_t> order;
  std::vector<bool> done(cells.size(), false);
  Vector2d here = cells.empty() ? Vector2d(lo) : Vector2d(cells[0].front().c, cells[0].front().s0);
  for (std::size_t n = 0; n < cells.size(); ++n) {
    std::size_t best = cells.size();
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (done[k]) continue;
      const Piece& f = cells[k].front();
      const double d = std::min((at(f.c, f.s0) - here).norm(), (at(f.c, f.s1) - here).norm());
      if (n == 0 ? k == 0 : d < best_d - 1e-9) best = k, best_d = d;
      if (n == 0) break;
    }
    done[best] = true;
    order.push_back(best);
    const auto& cell = cells[best];
    // The cell's last pass ends at the end its parity gives.
    const Piece& last = cell.back();
    here = at(last.c, cell.size() % 2 == 1 ? last.s1 : last.s0);
  }
  int section = 1, pieces = 0;
  for (const std::size_t k : order) {
    const auto& cell = cells[k];
    // The inner pattern's lands over the cell's own pieces (its slots counted from its first).
    std::vector<Piece> ordered;
    int lands = 0;
    for (const auto& [slot, land] : pattern_.order(static_cast<int>(cell.size()), n_)) {
      Piece p = cell[static_cast<std::size_t>(slot)];
      p.section = section + land;
      lands = std::max(lands, land + 1);
      ordered.push_back(p);
    }
    work_pieces(ordered, Part::inner, across);
    section += lands;
    pieces += static_cast<int>(cell.size());
  }
  plan_.inner_passes = pieces;
}

bool RegionPlanner::joinable(const Piece& a, const Piece& b) const {
  // Neither end more than 2·field.headland_m beyond the other along the passes (further, the
  // machine would drive the length of a headland to turn), the two lines extended to where the
  // turn begins, and the way across, inside the field.
  const double most = 2 * headland_m();
  if (std::abs(a.s1 - b.s1) > most || std::abs(a.s0 - b.s0) > most) return false;
  for (const bool high : {true, false}) {
    const double s = high ? std::max(a.s1, b.s1) : std::min(a.s0, b.s0);
    const Vector2d pa = at(a.c, high ? a.s1 : a.s0), pb = at(b.c, high ? b.s1 : b.s0);
    for (const auto& [p, q] : {std::pair{pa, at(a.c, s)}, std::pair{pb, at(b.c, s)}, std::pair{at(a.c, s), at(b.c, s)}})
      if ((q - p).norm() > 1e-9) {
        const auto in = near_.clip(p, q);
        if (in.size() != 1 || (in[0].from - p).norm() > 1e-6 || (in[0].to - q).norm() > 1e-6) return false;
      }
  }
  return true;
}

void RegionPlanner::work_pieces(const std::vector<Piece>& pieces, Part part, double across) {
  auto pass_of = [&](std::size_t i) {
    const Piece& p = pieces[i];
    const bool up = i % 2 == 0;
    Pass pass = work(at(p.c, up ? p.s0 : p.s1), at(p.c, up ? p.s1 : p.s0), p.width, part, p.section, 0);
    if (const auto cut = worked_cut(pass.driven)) cuts_.push_back({{cut->first, cut->second}, p.width});
    return pass;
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
    // The paper's turn where the further end lies; as driven, from where the implement lifted to
    // where it is lowered, with the straight the offset along the passes needs.
    add_turn(at(p.c, s), at(q.c, s), heading, turn_interval(p.slot, q.slot, p.c, q.c, across), part, p.section, 1.0,
             next->driven.start);
  }
}

// ---------------------------------------------------------------------------------------------
// Runs along a line

PlannerBase::Pass RegionPlanner::work_line(const Polyline& cut, double width, Part part, int section, int lap, bool arc_behind,
                                           bool arc_ahead, bool record) {
  const double len = field::length_m(cut);
  const Vector2d d0 = (cut[1] - cut[0]).normalized();
  Pass p{make(OpKind::work, part, cut.front(), cut.back(), std::atan2(d0.y(), d0.x()), 1.0, section, lap), {}};
  Operation& w = p.op;
  w.paper.length_m = len;
  w.worked_width_m = width;
  // The reference point runs beside the cut (its centre is right of the centre line), on a line
  // extended past both ends as far as the implement lies behind the axle.
  const double ext = reach_.implement_rear_m + 1.0;
  const Polyline axle = field::offset(cut, reach_.cut_offset_m, ext, 0.0);
  const double total = field::length_m(axle);
  double s0 = ext + (arc_behind ? 0.0 : reach_.implement_rear_m), s1 = ext + len + (arc_ahead ? 0.0 : reach_.implement_front_m);
  auto pose_at = [&](double s) {
    const field::Tangent t = field::point_at(axle, s);
    return path::Pose{t.point, std::atan2(t.dir.y(), t.dir.x())};
  };
  auto fits = [&](double s) { return PlannerBase::fits(path::Path(pose_at(s))); };
  // Each end moved back along the line (to a millimetre) until the machine keeps the margin there.
  double lost_ahead = 0, lost_behind = 0;
  if (s1 > s0 && !fits(s1)) {
    double lo = s0, hi = s1;  // lo: taken to fit
    while (hi - lo > 1e-3) (fits((lo + hi) / 2) ? lo : hi) = (lo + hi) / 2;
    lost_ahead = s1 - lo, s1 = lo;
  }
  if (s1 > s0 && !fits(s0)) {
    double lo = s0, hi = s1;  // hi: taken to fit
    while (hi - lo > 1e-3) (fits((lo + hi) / 2) ? hi : lo) = (lo + hi) / 2;
    lost_behind = hi - s0, s0 = hi;
  }
  if (record) note_stops(lost_ahead * width, lost_behind * width);
  w.unworked_m = std::min(len, lost_ahead + lost_behind);
  s1 = std::max(s1, s0);
  p.driven = {pose_at(s0), pose_at(s1)};
  {
    path::Path route = path::along(field::slice(axle, s0, std::min(s1, total)), r_, path::Drive::forward, true);
    p.line = field::slice(axle, 0.0, std::min(s1, total));
    if (route.segments().empty()) route = path::Path(p.driven.start);
    // As the path runs: its first segment's heading where the line's pose lies on a bend.
    p.driven.start = route.start();
    p.driven.end = route.end();
    if (paths_) w.path = std::move(route);
  }
  if (record && len - lost_ahead - lost_behind > 1e-9) cuts_.push_back({field::slice(cut, lost_behind, len - lost_ahead), width});
  return p;
}

void RegionPlanner::reverse_line(const Polyline& cut, double width, Part part, int section) {
  if (cut.size() < 2) return;
  Pass run = work_line(cut, width, part, section, 0);
  Operation& r = run.op;
  const Vector2d d1 = (cut.back() - cut[cut.size() - 2]).normalized();
  r.kind = OpKind::reverse;
  r.start = r.end;
  r.heading_rad = std::atan2(d1.y(), d1.x());
  if (paths_) {
    path::Path p = path::retraced(r.path);
    p.append(r.path);
    r.path = std::move(p);
  }
  const path::Pose lifted = run.driven.end;
  add(std::move(r), std::nullopt, Driven{lifted, lifted});
  line_ = std::move(run.line);
}

// ---------------------------------------------------------------------------------------------
// End bands

std::vector<RegionPlanner::Strip> RegionPlanner::band_lines(std::size_t k) const {
  const EndBand& band = areas_.bands.at(k);
  const double l = headland_m();
  std::vector<Strip> out;
  const int n = strips(l);
  for (int j = 0; j < n; ++j) {
    const double c = strip_centre(j, l);
    const Polyline line = field::offset(band.line, c, 2 * l + 2 * r_ + 1.0, r_);
    // A strip the band's shape cuts in pieces keeps those a driver would work: none shorter than
    // the implement, and beside a longer one none shorter than the turning diameter (a scrap at a
    // corner is not worth the way there and back; the coverage counts it).
    auto pieces = pieces_inside(band.area, line);
    double longest = 0.0;
    for (const auto& piece : pieces) longest = std::max(longest, field::length_m(piece));
    for (auto& piece : pieces) {
      const double len = field::length_m(piece);
      if (len >= shortest_m() && (len >= 2 * r_ || len >= longest)) out.push_back({std::move(piece), j, std::min(b_, l - j * b_)});
    }
  }
  return out;
}

BandMiddle RegionPlanner::band_middle(std::size_t k, double corner_m) const {
  BandMiddle m;
  m.width_m = headland_m();
  for (const auto& s : band_lines(k)) {
    const double len = std::max(0.0, field::length_m(s.cut) - 2 * corner_m);
    m.area_m2 += len * s.width;
    m.length_m = std::max(m.length_m, len);
  }
  return m;
}

void RegionPlanner::band_strips(std::size_t k, double corner_m, int section) {
  std::vector<Strip> middle;
  for (auto& s : band_lines(k)) {
    const double len = field::length_m(s.cut);
    if (len <= 2 * corner_m + shortest_m()) continue;  // left to the reverse runs
    middle.push_back({field::slice(s.cut, corner_m, len - corner_m), s.slot, s.width});
  }
  work_strips(middle, corner_m, section);
}

Polyline RegionPlanner::kept_from_bund(Polyline cut, const Strip& strip, bool along_side, bool record) {
  // The bund is on the right of a run along the side, on its left of one run back.
  const double c = strip_centre(strip.slot, headland_m());
  const double need = record ? driven_lap_m(c, field::length_m(cut) * strip.width / b_, along_side)
                             : placing() ? std::max(c, room_m(along_side)) : c;
  if (need > c + 1e-9)
    if (Polyline moved = field::offset(cut, (need - c) * (along_side ? 1.0 : -1.0), 0.0, 0.0); moved.size() >= 2) cut = std::move(moved);
  return cut;
}

/// How far from facing back a strip's next may start and still be joined by a turn (the noise of a
/// traced side, a gentle bend between them), rad.
constexpr double kTurnFacingBack_rad = 0.15;

void RegionPlanner::work_strips(const std::vector<Strip>& strips_in, double, int section) {
  if (strips_in.empty()) return;
  // One land of all the band's strips in the inner pattern's order (as the rectangle's headland
  // strip); a strip cut in pieces is worked piece by piece.
  int slots = 0;
  for (const auto& s : strips_in) slots = std::max(slots, s.slot + 1);
  // Each slot's pieces one after another the way it is run (along its side, then back on the next
  // slot), so that the machine goes on along a strip from one piece to the next.
  std::vector<std::pair<const Strip*, bool>> ordered;  // a piece, and whether it is run along the side
  bool along = true;
  for (const auto& [slot, land] : pattern_.order(slots, slots)) {
    std::vector<const Strip*> of_slot;
    for (const auto& s : strips_in)
      if (s.slot == slot) of_slot.push_back(&s);
    if (of_slot.empty()) continue;
    if (!along) std::reverse(of_slot.begin(), of_slot.end());
    for (const Strip* s : of_slot) ordered.emplace_back(s, along);
    along = !along;
  }
  std::optional<Pass> next;
  auto pass_of = [&](std::size_t i) {
    const auto& [strip, run_along] = ordered[i];
    Polyline cut = strip->cut;
    if (!run_along) std::reverse(cut.begin(), cut.end());
    return work_line(kept_from_bund(std::move(cut), *strip, run_along), strip->width, Part::headland_strip, section, 0);
  };
  for (std::size_t i = 0; i < ordered.size(); ++i) {
    Pass pass = next ? std::move(*next) : pass_of(i);
    const double heading = std::atan2(std::sin(pass.driven.end.heading_rad), std::cos(pass.driven.end.heading_rad));
    const Vector2d end = pass.op.end;
    add(std::move(pass.op), heading, pass.driven);
    line_ = std::move(pass.line);
    if (i + 1 == ordered.size()) break;
    next = pass_of(i + 1);
    // On along the same strip to its next piece: a transfer (add makes it); else a turn, where the
    // next strip starts facing back (a strip that ran round a bend may end facing along the next
    // side, where no turn type joins the two: a transfer does).
    if (ordered[i + 1].first->slot == ordered[i].first->slot) continue;
    if (std::abs(path::angle_diff(next->driven.start.heading_rad, pass.driven.end.heading_rad)) < std::numbers::pi - kTurnFacingBack_rad) continue;
    const double interval = std::abs(ordered[i + 1].first->slot - ordered[i].first->slot) * b_;
    add_turn(end, next->op.start, heading, interval, Part::headland_strip, section, 1.0, next->driven.start);
  }
}

void RegionPlanner::band_reverse_runs(std::size_t k, double corner_m, Part part, int section) {
  const std::vector<Strip> lines = band_lines(k);
  // Halves split level with the middle of the band's first strip, so that the machine lifts beside
  // where it lifted on the strip before (a sideways shift, as on a rectangle), within each strip.
  const Vector2d split = lines.empty() ? Vector2d::Zero() : field::point_at(lines.front().cut, field::length_m(lines.front().cut) / 2).point;
  // A strip's run at one end (`first_end`: its start): its cut, empty where the strip leaves none.
  auto run_of = [&](const Strip& s, bool first_end, bool record) {
    const double len = field::length_m(s.cut);
    // A strip too short for a middle (band_strips leaves it) is plowed back in two halves.
    const bool halves = corner_m <= 0 || len <= 2 * corner_m + shortest_m();
    const double mid = std::clamp(field::nearest_s(s.cut, split), std::min(len / 2, shortest_m()), std::max(len / 2, len - shortest_m()));
    // Back plowing: the first place faces back and plows the far half, as on the rectangle.
    const bool facing_along = halves ? !first_end : first_end;
    const double from = halves ? mid : first_end ? corner_m : len - corner_m;
    const double run = halves ? (facing_along ? mid : len - mid) : corner_m;
    // The run plows towards `from` (where it is lifted), along the strip from its end.
    Polyline cut = facing_along ? field::slice(s.cut, from - run, from) : field::slice(s.cut, from, from + run);
    if (!facing_along) std::reverse(cut.begin(), cut.end());
    if (field::length_m(cut) <= 1e-6) return Polyline{};
    return kept_from_bund(std::move(cut), s, facing_along, record);
  };
  // First every strip's runs at one end of the band (at its start facing along it, at its end
  // facing back), then at the other; with corner_m = 0 both halves from the middle, the far half
  // first. The first end is the nearer whose first run a transfer reaches inside the field (a
  // machine that plowed the band's last strip beside the bund towards an end cannot turn about
  // there, where its ends swing over the bund); where neither is, the nearer.
  bool start_first = true;
  if (corner_m > 0 && has_pos_ && !lines.empty()) {
    const Polyline& c = lines.front().cut;
    start_first = (c.front() - pos_.p).norm() <= (c.back() - pos_.p).norm();
    if (placing())
      for (const bool first_end : {start_first, !start_first}) {
        const Polyline cut = run_of(lines.front(), first_end, false);
        if (cut.size() < 2) continue;
        bool reached = false;
        (void)inside_path(at_, work_line(cut, lines.front().width, part, section, 0, false, false, false).driven.end, &reached);
        if (reached) {
          start_first = first_end;
          break;
        }
      }
  }
  for (const bool at_start : {start_first, !start_first})
    for (const auto& s : lines)
      if (const Polyline cut = run_of(s, at_start, true); !cut.empty()) reverse_line(cut, s.width, part, section);
}

// ---------------------------------------------------------------------------------------------
// The ring

Polyline RegionPlanner::side_line(std::size_t i, double d) const {
  const auto& sides = areas_.outline.sides;
  const field::Side& s = sides[i % sides.size()];
  return field::offset(s.points, d, 2 * headland_m() + 4 * r_ + 10.0, r_);
}

void RegionPlanner::ring_with_arcs(double r1, const std::function<double(double d)>& corner_reverse_m) {
  laps(corner_reverse_m, r1);
  // The corner pieces outside the arcs, reverse-plowed last from the headland's inner corner to
  // the bund's along the bisector: as many runs as the first lap's arc chord is wide, 2·r1·sin(θ/2)
  // (r1·√2 at a right angle, the paper's count).
  const double l = headland_m();
  const auto& sides = areas_.outline.sides;
  const auto& corners = areas_.outline.corners;
  int corner = 0;
  // A field with no corner (a round one) has no corner pieces.
  for (std::size_t i = 0; !corners.empty() && i < sides.size(); ++i) {
    const field::Corner& c = corners[(i + 1) % corners.size()];
    if (c.turn_rad <= 0) continue;
    // Where the first lap turned this corner with the corner manoeuvre, its runs reached the bund.
    if (cornered_first_lap_.count((i + 1) % sides.size())) continue;
    ++corner;
    const auto bund = crossing_near(side_line(i, 0), side_line(i + 1, 0), c.apex);
    const auto in = crossing_near(side_line(i, l), side_line(i + 1, l), c.apex);
    if (!bund || !in) continue;
    // A bend rounded at least as wide as the first lap's arc leaves no piece outside it.
    const double bend_m = std::abs(c.turn_rad) > 1e-9 ? c.length_m / std::abs(c.turn_rad) : 0.0;
    if (bend_m - b_ / 2 >= r1) continue;
    // The runs reach the bund, or the boundary where a rounded bend keeps it short of the sides'
    // meeting point.
    const Vector2d pi = field::point_at(side_line(i, l), *in).point;
    Vector2d pb = field::point_at(side_line(i, 0), *bund).point;
    if (const auto inside = near_.clip(pi, pb); !inside.empty() && (inside.front().from - pi).norm() < 1e-6) pb = inside.front().to;
    if ((pi - pb).norm() < 1e-6) continue;
    reverse_runs_centred({{pi, std::atan2(pi.y() - pb.y(), pi.x() - pb.x())},
                          2 * r1 * std::sin(c.turn_rad / 2) / b_,
                          (pi - pb).norm(),
                          Part::ring_corner,
                          corner});
    cuts_.push_back({{pb, pi}, 2 * r1 * std::sin(c.turn_rad / 2)});
  }
}

/// The factors a lap's arc at a corner is widened by, in turn, where it would take the machine over
/// a bund.
constexpr std::array kArcWidening{1.0, 1.25, 1.5, 2.0, 3.0};

void RegionPlanner::laps(const std::function<double(double d)>& corner_reverse_m, std::optional<double> arc_m) {
  const double l = headland_m();
  const int laps = strips(l);
  const auto& sides = areas_.outline.sides;
  const auto& corners = areas_.outline.corners;
  if (sides.empty()) infeasible(core::Subject::of(&field::FieldDef::boundary_m), "has no side to drive a lap along");
  std::size_t start_side = 0;
  bool first = true, after_arc = false;
  for (int k = 1; k <= laps; ++k) {
    const double d0 = strip_centre(k - 1, l), width = std::min(b_, l - (k - 1) * b_);
    double lap_m = 0;
    for (const auto& s : sides) lap_m += s.length_m;
    // The lap keeps the machine's room from the bund on its right.
    const double d = driven_lap_m(d0, lap_m * width / b_);
    // The lap's sides, each with the corner behind it (its turn and where it lies): a side whose
    // run vanishes this far in (shorter than its corners take) is left out, its neighbours meeting
    // at one corner of both turns, as in the inward offset of the lap outside it.
    std::vector<std::size_t> sid;
    std::vector<double> turn_behind, bend_behind;  // the corner's turn, and the radius its bend is rounded to
    std::vector<Vector2d> apex_behind;
    std::vector<char> arc_ok;  // whether the corner behind may be turned on a working arc
    std::vector<int> widened;  // how many times its arc was widened to keep the machine in
    for (std::size_t i = 0; i < sides.size(); ++i) {
      sid.push_back(i);
      arc_ok.push_back(1);
      widened.push_back(0);
      const field::Corner* c = corners.empty() ? nullptr : &corners[i % corners.size()];
      turn_behind.push_back(c ? c->turn_rad : 0.0);
      bend_behind.push_back(c && std::abs(c->turn_rad) > 1e-9 ? c->length_m / std::abs(c->turn_rad) : 0.0);
      apex_behind.push_back(c ? c->apex : sides[i].points.front());
    }
    // Each side's run: its line d in, from the bund behind (the line before it at 0) to the
    // headland's inner line ahead (the next side's line at l) at a convex corner, to the lap's own
    // corner (the next line at d) at a reflex one; with arcs, short of each convex corner by the
    // arc's tangent r1·tan(θ/2).
    struct Run {
      Polyline cut;
      double arc_back_m = 0, arc_ahead_m = 0;
    };
    std::vector<Run> runs;
    std::size_t n = 0;
    const auto turn_after = [&](std::size_t m) { return corners.empty() ? 0.0 : turn_behind[(m + 1) % n]; };
    // The arc at the corner after position m: of r1, or of the lap's own rounding where the
    // boundary's bend is rounded wider (a lap d in from a bend of radius R follows R − d).
    const auto arc_after = [&](std::size_t m) {
      return std::max(arc_m.value_or(0.0), bend_behind[(m + 1) % n] - d) * kArcWidening[widened[(m + 1) % n]];
    };
    // A corner whose bend the lap can follow (its reference point's arc no tighter than the
    // tractor turns) is driven round on a working arc by every method, as a driver follows a round
    // bend: there is no corner there to make a manoeuvre in, and one would take the machine over
    // the bend's bund.
    const auto followed = [&](std::size_t m) { return bend_behind[(m + 1) % n] - d - reach_.cut_offset_m >= r_ - 1e-9; };
    const auto arced = [&](std::size_t m) { return turn_after(m) > 0 && arc_ok[(m + 1) % n] && (arc_m || followed(m)); };
    // Whether the method's arcs were refused there (its own corners are arcs), not a bend's.
    const auto refuse = [&](std::size_t c) { arc_ok[c] = 0, arcs_refused_ += arc_m ? 1 : 0; };
    for (;;) {
      n = sid.size();
      runs.assign(n, Run{});
      std::optional<std::size_t> vanished;
      bool arcs_dropped = false;
      for (std::size_t m = 0; m < n && !vanished && !arcs_dropped; ++m) {
        const std::size_t i = sid[m], before = (m + n - 1) % n, after = (m + 1) % n;
        const Polyline line = side_line(i, d);
        double from, to;
        if (corners.empty()) {
          from = 0, to = field::length_m(line);
        } else {
          const bool convex_behind = turn_behind[m] > 0, convex_ahead = turn_behind[after] > 0;
          const auto f = crossing_near(line, side_line(sid[before], arced(before) || !convex_behind ? d : 0.0), apex_behind[m]);
          const auto t = crossing_near(line, side_line(sid[after], arced(m) || !convex_ahead ? d : l), apex_behind[after]);
          if (!f || !t || !(*t > *f + 1e-6)) {
            vanished = m;
            break;
          }
          from = *f, to = *t;
          if (arced(before)) runs[m].arc_back_m = arc_after(before) * std::tan(turn_after(before) / 2), from += runs[m].arc_back_m;
          if (arced(m)) runs[m].arc_ahead_m = arc_after(m) * std::tan(turn_after(m) / 2), to -= runs[m].arc_ahead_m;
          if (!(to > from + 1e-6)) {
            // The arcs at its ends leave the side no run: this lap turns those corners with the
            // corner manoeuvre instead (the run is laid again without them).
            for (const std::size_t c : {m, after})
              if (arc_ok[c] && turn_behind[c] > 0) {
                refuse(c), arcs_dropped = true;
                if (k == 1) cornered_first_lap_.insert(sid[c]);
              }
            if (!arcs_dropped) vanished = m;
            break;
          }
        }
        runs[m].cut = field::slice(line, from, to);
      }
      // An arc that would take the machine over a bund (at a bend rounded too tight for it) is
      // widened, or else not driven: this lap turns that corner with the corner manoeuvre, its
      // runs laid again.
      if (arcs_dropped) continue;
      if (!vanished) {
        bool refused = false;
        for (std::size_t m = 0; m < n; ++m) {
          if (!arced(m)) continue;
          const Polyline& c = runs[m].cut;
          const Vector2d dir = (c.back() - c[c.size() - 2]).normalized();
          const double h = std::atan2(dir.y(), dir.x());
          path::Path p(axle_at(c.back(), h));
          p.arc(arc_after(m) - reach_.cut_offset_m, turn_after(m), path::Drive::forward, true);
          if (placing() && !fits(p)) {
            // Wider, it swings the machine's ends out less and lies further from the bund at the
            // bend's middle (what it leaves there is measured); the widest refused, the manoeuvre.
            const std::size_t c = (m + 1) % n;
            refused = true;
            if (widened[c] + 1 < static_cast<int>(kArcWidening.size())) {
              ++widened[c];
            } else {
              refuse(c);
              if (k == 1) cornered_first_lap_.insert(sid[c]);
            }
          }
        }
        if (refused) continue;
      }
      if (!vanished) break;
      if (n <= 3)
        infeasible(core::Subject::of(&field::FieldDef::headland_m),
                   fmt::format("is too wide for {}: its lap {:g} m from the bund has no run along it", side_name(sid[*vanished]), d));
      const std::size_t m = *vanished, after = (m + 1) % n;
      // Its neighbours would meet turning back on themselves: no lap fits that far in.
      if (std::abs(turn_behind[after] + turn_behind[m]) >= std::numbers::pi - 1e-3)
        infeasible(core::Subject::of(&field::FieldDef::headland_m),
                   fmt::format("is too wide for {}: its lap {:g} m from the bund has no run along it", side_name(sid[m]), d));
      turn_behind[after] += turn_behind[m];
      bend_behind[after] = 0.0;
      apex_behind[after] = (apex_behind[m] + apex_behind[after]) / 2;
      sid.erase(sid.begin() + static_cast<std::ptrdiff_t>(m));
      arc_ok.erase(arc_ok.begin() + static_cast<std::ptrdiff_t>(m));
      widened.erase(widened.begin() + static_cast<std::ptrdiff_t>(m));
      bend_behind.erase(bend_behind.begin() + static_cast<std::ptrdiff_t>(m));
      turn_behind.erase(turn_behind.begin() + static_cast<std::ptrdiff_t>(m));
      apex_behind.erase(apex_behind.begin() + static_cast<std::ptrdiff_t>(m));
    }
    // Every lap starts on the side the first started on (or the first after it that is left).
    std::size_t start = 0;
    while (start + 1 < n && sid[start] < start_side) ++start;
    if (sid[start] < start_side) start = 0;
    if (k == 1 && has_pos_) {
      // The run that starts nearest the machine, of those a transfer reaches inside the field (a
      // run starts at the bund behind it, and in a sharp corner none may); where none is, the nearest.
      std::vector<std::size_t> order(n);
      for (std::size_t m = 0; m < n; ++m) order[m] = m;
      const auto away = [&](std::size_t m) { return (runs[m].cut.front() - pos_.p).norm(); };
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return away(a) < away(b) - 1e-9; });
      start = order.front();
      if (placing())
        for (const std::size_t m : order) {
          const Pass run = work_line(runs[m].cut, width, Part::ring, 0, k, arced((m + n - 1) % n), arced(m), false);
          bool reached = false;
          (void)inside_path(at_, run.driven.start, &reached);
          if (reached) {
            start = m;
            break;
          }
        }
      start_side = sid[start];
    }
    for (std::size_t m = 0; m < n; ++m) {
      const std::size_t i = (start + m) % n;
      Pass run = work_line(runs[i].cut, width, Part::ring, 0, k, arced((i + n - 1) % n), arced(i));
      if (!first && !after_arc) {
        // The corner manoeuvre at any angle, as driven: on to where an arc of r turning onto the
        // next run's line lands on it, then along the line to where it starts (backing where it
        // lies behind).
        Operation c = make(OpKind::corner, Part::ring_corner, pos_.p, run.op.start, pos_.heading_rad, 1.0, 0, k);
        c.paper.corner_reverse_m = corner_reverse_m(d0);
        if (paths_) {
          // Where it would take the machine over a bund (at a reflex corner, its body round the
          // field's inner corner), the first way a transfer takes that keeps it in.
          auto p = path::corner_turn(at_, run.driven.start, r_);
          if (!p || !fits(*p)) {
            bool fits = false;
            path::Path q = inside_path(at_, run.driven.start, &fits);
            if (fits || !p) p = std::move(q);
          }
          c.path = *std::move(p);
        }
        add(std::move(c), run.op.heading_rad, Driven{at_, run.driven.start});
      }
      first = false;
      const path::Pose end_pose = run.driven.end;
      const Vector2d cut_end = run.op.end;
      const double h_end = end_pose.heading_rad;
      add(std::move(run.op), h_end, run.driven);
      line_ = std::move(run.line);
      after_arc = arced(i);
      if (after_arc && !arc_m) ++bends_followed_;
      if (after_arc) {
        // On to the next side's run, the cut on the arc of r1 about a centre r1 to the left.
        const double theta = turn_after(i);
        const double rho = arc_after(i);
        const Vector2d left(-std::sin(h_end), std::cos(h_end)), centre = cut_end + rho * left;
        const Vector2d rv = cut_end - centre;
        const Vector2d end = centre + Vector2d(std::cos(theta) * rv.x() - std::sin(theta) * rv.y(),
                                               std::sin(theta) * rv.x() + std::cos(theta) * rv.y());
        arcs_.push_back({centre, rho, std::atan2(-left.y(), -left.x()), theta, width});
        add_arc(cut_end, end, h_end, rho, width, k, 1.0, cut_end, theta);
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Coverage

void RegionPlanner::finish() {
  PlannerBase::finish();
  if (arcs_refused_)
    plan_.driven.push_back(fmt::format(
        "{} corner{} of the laps turned with the corner manoeuvre instead of a working arc: the arc would take the machine "
        "over the bund where the boundary's bend is rounded tighter than the arc, or leave a short side no run between "
        "two arcs (priced as corner manoeuvres)",
        arcs_refused_, arcs_refused_ == 1 ? " is" : "s are"));
  if (bends_followed_)
    plan_.driven.push_back(fmt::format(
        "{} corner{} of the laps rounded wider than the tractor turns {} followed on a working arc instead of being turned "
        "with the corner manoeuvre (priced as the continuous method's arcs, by time_model.arc_speed_m_s)",
        bends_followed_, bends_followed_ == 1 ? "" : "s", bends_followed_ == 1 ? "is" : "are"));
  if (!in_.coverage) return;
  // What the strips worked cover, measured against the boundary as given: unplowed is the field
  // less it, plowed twice the worked area less it, so that worked − plowed twice + unplowed is the
  // field. The notes of placing the machine say what part of each comes from it; the rest is noted
  // as the geometry gives it.
  std::vector<Region> strips;
  double worked = 0.0;
  for (const auto& op : plan_.ops) worked += op.worked_area_m2();
  for (const auto& [line, width] : cuts_)
    for (std::size_t i = 0; i + 1 < line.size(); ++i)
      if ((line[i + 1] - line[i]).norm() > 1e-9) strips.push_back(Region::strip(line[i], line[i + 1], width));
  for (const auto& a : arcs_) strips.push_back(Region::arc_strip(a.centre, a.radius_m, a.from_rad, a.turn_rad, a.width_m));
  const Region given(areas_.boundary.vertices());
  const Region covered = Region::union_of(strips, 1e-9);  // on a nanometre grid: no strip is lost
  const double field_m2 = given.area_m2(), inside_m2 = covered.intersection(given).area_m2();
  const double beyond_m2 = covered.area_m2() - inside_m2;
  const double unplowed_m2 = std::max(0.0, field_m2 - inside_m2), twice_m2 = std::max(0.0, worked - inside_m2);
  // Keeps the placing notes where they fit within what the geometry gives; else one note says all.
  auto settle = [&](std::vector<AreaNote>& notes, double total, auto&& rest_reason) {
    double noted = 0.0;
    for (const auto& n : notes) noted += n.area_m2;
    if (noted > total + 1e-6) {
      std::string why = word([&] {
        std::string w;
        for (const auto& n : notes) w += (w.empty() ? "" : "; ") + n.reason;
        return w;
      });
      notes.clear();
      if (total > 1e-6) notes.push_back({total, word([&] { return rest_reason() + (why.empty() ? "" : "; also: " + why); }), {}});
    } else if (total - noted > 1e-6) {
      notes.push_back({total - noted, word(rest_reason), {}});
    }
    return std::max(0.0, total - noted);
  };
  plan_.coverage_gap_m2 = settle(plan_.unplowed, unplowed_m2, [&] {
    const Region left = given.minus(covered);
    std::size_t pieces = 0;
    double largest = 0.0, all = 0.0;
    Vector2d where{0, 0};
    for (const auto& [ring, holes, a] : left.polygons()) {
      if (a < 1e-4) continue;  // slivers of rounding where strips abut
      ++pieces, all += a;
      if (a > largest) {
        largest = a, where = Vector2d::Zero();
        for (const auto& v : ring) where += v / static_cast<double>(ring.size());
      }
    }
    // The pieces are all the field no strip covers: the strips the placing notes name are among them.
    return fmt::format("{} piece{} of the field no strip covers, {:.2f} m² in all (what any other note names "
                       "included), the largest {:.2f} m² about ({:.1f}, {:.1f}) in the field frame: where passes end on "
                       "lines at an angle to them, at corners, between the boundary as given and as simplified ({} "
                       "vertices, {:.2f} m² left out), and where a band's strips stop short of its ends (measured on "
                       "the strips as worked)",
                       pieces, pieces == 1 ? "" : "s", all, largest, where.x(), where.y(), areas_.vertices_removed,
                       areas_.area_removed_m2);
  });
  settle(plan_.plowed_twice, twice_m2, [&] {
    return fmt::format("strips overlap where passes end on lines at an angle to them, at corners, and where a last strip "
                       "is worked with the whole implement{} (measured on the strips as worked)",
                       beyond_m2 > 1e-6 ? fmt::format("; {:.2f} m² of it is the implement beyond the boundary", beyond_m2)
                                        : std::string());
  });
}

}  // namespace

std::unique_ptr<PlannerBase> make_region_planner(const PlanInput& in, Plan& plan, const timing::TimeModel& model,
                                                 const InnerPattern& pattern, const PeripheralMethod& method) {
  return std::make_unique<RegionPlanner>(in, plan, model, pattern, method);
}

}  // namespace detail
}  // namespace tillsim::plan
