#include "tillsim/report/field_map.hpp"

#include "tillsim/plan/method.hpp"
#include "tillsim/report/markup.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <fmt/format.h>

namespace tillsim::report {

namespace {

using route::OpKind;
using V = Eigen::Vector2d;

// Colours from the Okabe–Ito and Paul Tol palettes (both colour-blind safe), one per legend entry,
// so that no two entries of a map share one. Where two are still alike to some eyes, the sample's
// shape tells them apart: reverse driving is dashed, the worst footprint a patch, leaving a cross.
constexpr const char* kWork = "#999933";
constexpr const char* kReverseSample = "#222222";
constexpr const char* kFootprint = "#d55e00";
constexpr const char* kLeaves = "#000000";
constexpr const char* kStart = "#f0e442";
// Screen units, so that a dash is as long on the map as in the inset whatever the field's size.
constexpr const char* kReverseDash = "6 4";
constexpr double kManoeuvre_px = 1.5;

const char* colour_of(const route::Operation& op) {
  if (op.kind == OpKind::turn && op.turn_type) {
    switch (op.driven_type.value_or(*op.turn_type)) {
      case turn::TurnType::u: return "#cc79a7";
      case turn::TurnType::omega: return "#e69f00";
      case turn::TurnType::figure8: return "#332288";
      case turn::TurnType::v: return "#44aa99";
      case turn::TurnType::fishtail: return "#aa4499";
      case turn::TurnType::rs_ccc: return "#56b4e9";
      case turn::TurnType::hook_away: return "#117733";
      case turn::TurnType::hook_toward: return "#ee3377";
    }
  }
  return kind_colour(op.kind);
}

// Forward segments drawn dotted, telling the hook toward from the pinks near it (u, fishtail).
const char* dash_of(const route::Operation& op) {
  return op.kind == OpKind::turn && op.turn_type && op.driven_type.value_or(*op.turn_type) == turn::TurnType::hook_toward ? "2 2" : "";
}

std::string legend_name(const route::Operation& op) {
  return op.kind == OpKind::work ? std::string("working pass") : route::label(op);
}

// Field frame to SVG's y-down screen: the box [x0, x1] × [y0, y1] with its top-left corner at
// `origin`, north (the passes' +y) up, or, `rotated` a quarter turn clockwise, to the right.
struct Proj {
  bool rotated = false;
  double scale = 1.0;  // px per m
  V origin{0, 0};
  field::Rect box;
  [[nodiscard]] V operator()(const V& p) const {
    return rotated ? V(origin.x() + (p.y() - box.y0) * scale, origin.y() + (p.x() - box.x0) * scale)
                   : V(origin.x() + (p.x() - box.x0) * scale, origin.y() + (box.y1 - p.y()) * scale);
  }
  [[nodiscard]] double width_px() const { return (rotated ? box.height() : box.width()) * scale; }
  [[nodiscard]] double height_px() const { return (rotated ? box.width() : box.height()) * scale; }
};

std::string path_of(const Proj& P, const std::vector<V>& v) {
  std::string d;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const V q = P(v[k]);
    d += fmt::format("{}{:.2f},{:.2f} ", k ? "L" : "M", q.x(), q.y());
  }
  return d + "Z";
}

std::string points_of(const Proj& P, const std::vector<V>& v) {
  std::string pts;
  for (const auto& p : v) {
    const V q = P(p);
    pts += fmt::format("{:.2f},{:.2f} ", q.x(), q.y());
  }
  return pts;
}

// A round tick spacing, 1, 2 or 5 × 10^k, giving about n ticks over the range.
double nice_step(double range_m, int n) {
  const double raw = range_m / n, p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

struct Line {
  std::vector<V> p;  // field frame, m
  bool reverse = false;
};

enum class Swatch { line, patch, cross, dot };
struct Entry {
  std::string colour, dash;
  Swatch swatch = Swatch::line;
};

}  // namespace

std::string field_map_svg(const field::FieldDef& f, const run::MethodResult& r, const vehicle::Footprint& fp,
                          const vehicle::Reach& reach, const std::string& title) {
  const auto& ops = r.plan.ops;
  // What is drawn of each operation, in the field frame: one polyline per segment (arcs sampled
  // every ~0.25 m). A working segment is drawn where the cut passes: beside the reference point by
  // the cut's offset, and, on a straight, from the implement's rear at its start to its front at its end.
  std::vector<std::vector<Line>> lines(ops.size());
  std::vector<field::Rect> op_box(ops.size());
  const field::Rect e = field::extent(f);
  field::Rect all = e;  // room for turns that reach beyond the field (shown, not hidden) and the footprint
  auto grow = [](field::Rect& b, const V& p) {
    b.x0 = std::min(b.x0, p.x()), b.x1 = std::max(b.x1, p.x());
    b.y0 = std::min(b.y0, p.y()), b.y1 = std::max(b.y1, p.y());
  };
  for (std::size_t i = 0; i < ops.size(); ++i) {
    op_box[i] = {ops[i].start.x(), ops[i].start.y(), ops[i].start.x(), ops[i].start.y()};
    for (const auto& seg : ops[i].path.segments()) {
      const int n = seg.is_arc() ? std::max(2, static_cast<int>(std::ceil(seg.length_m / 0.25))) : 1;
      const bool cut = seg.working && seg.drive == path::Drive::forward;
      auto& line = lines[i].emplace_back();
      line.reverse = seg.drive == path::Drive::reverse;
      for (int k = 0; k <= n; ++k) {
        const auto pose = seg.at(seg.length_m * k / n);
        V p = pose.p;
        if (cut) {
          const V u(std::cos(pose.heading_rad), std::sin(pose.heading_rad));
          p += reach.cut_offset_m * V(u.y(), -u.x());
          if (!seg.is_arc()) p -= (k == 0 ? reach.implement_rear_m : reach.implement_front_m) * u;
        }
        line.p.push_back(p);
        grow(op_box[i], p);
      }
    }
    grow(all, {op_box[i].x0, op_box[i].y0});
    grow(all, {op_box[i].x1, op_box[i].y1});
  }
  const auto& c = r.clearance;
  std::vector<std::vector<V>> worst_fp;
  if (c.checked && c.worst_op) {
    const auto& w = c.worst();
    const Eigen::Rotation2Dd rot(w.worst.heading_rad);
    for (const auto& part : fp.parts) {
      auto& placed = worst_fp.emplace_back();
      for (const auto& v : part) grow(all, placed.emplace_back(w.worst.p + rot * v));
    }
  }
  const bool fleet = r.agents.size() > 1;

  // The header: the title, how the field lies, and the worst clearance in words.
  std::vector<std::string> notes;
  if (f.side_names.size() == 4)
    notes.push_back(fmt::format("drawn in the field frame; the passes run at {:.2f}° from east; sides: bottom {}, right {}, "
                                "top {}, left {}",
                                f.frame.driving_angle_deg, f.side_names[0], f.side_names[1], f.side_names[2], f.side_names[3]));
  if (field::is_polygon(f)) {
    std::string names;
    for (std::size_t k = 0; k < f.edge_names.size() && k < 8; ++k) names += (k ? ", " : "") + f.edge_names[k];
    if (f.edge_names.size() > 8) names += fmt::format(", … ({} edges)", f.edge_names.size());
    notes.push_back(fmt::format("drawn in the field frame{}; edge k runs from vertex k to k + 1 as given: {}",
                                f.boundary_m.empty() ? std::string() : fmt::format(", the passes at {:.2f}° from east", f.frame.driving_angle_deg),
                                names));
  }
  if (c.checked && c.worst_op) {
    const auto& w = c.worst();
    const auto& op = ops[*c.worst_op];
    // "the field's south edge", "the field's edge 2 (N)"
    const std::string name = w.edge < c.bunds.size() ? c.bunds[w.edge] : std::string("edge");
    const std::string edge = name.rfind("edge", 0) == 0 ? " " + name : " " + name + " edge";
    // Clearance is the distance from the footprint to the boundary, negative outside the field.
    notes.push_back(w.min_clearance_m <= -0.005 ? fmt::format("Worst clearance: the machine reaches {:.2f} m beyond the field's{}",
                                                              -w.min_clearance_m, edge)
                    : w.min_clearance_m < 0.005 ? fmt::format("Worst clearance: the machine comes to the field's{} at its closest", edge)
                                                : fmt::format("Worst clearance: the machine stays {:.2f} m inside the field's{} at its closest",
                                                              w.min_clearance_m, edge));
    notes.push_back(fmt::format("during the {}{} (operation {}{}), at x = {:.2f} m, y = {:.2f} m; its outline is drawn there",
                                route::label(op), fleet ? fmt::format(" of machine {}", op.agent + 1) : std::string(), *c.worst_op,
                                *c.worst_op < r.records.size() ? fmt::format(", from {:.1f} s", r.records[*c.worst_op].start_s) : std::string(),
                                w.worst.p.x(), w.worst.p.y()));
  }
  // A field much longer than wide is drawn a quarter turn clockwise, its passes left to right: drawn
  // upright it would be a sliver as tall as the page. Broken into pieces its turns would repeat, so
  // it is turned instead, and its legend goes below it. 5:1 keeps the paper's 4:1 field upright.
  const bool rotated = all.height() > 5 * all.width();
  if (rotated) notes.insert(notes.begin(), "turned a quarter clockwise to fit the page: the passes run left to right");
  std::string head = fmt::format("<text x=\"{:.1f}\" y=\"20\" font-size=\"14\">{}</text>\n", 20.0, markup_escape(title));
  std::size_t longest = title.size();
  for (std::size_t k = 0; k < notes.size(); ++k) {
    head += fmt::format("<text class=\"note\" x=\"{:.1f}\" y=\"{}\" font-size=\"11\">{}</text>\n", 20.0, 38 + 14 * k, markup_escape(notes[k]));
    longest = std::max(longest, notes[k].size());
  }

  const double ex_m = rotated ? all.height() : all.width(), ey_m = rotated ? all.width() : all.height();
  const bool landscape = ex_m > ey_m;
  const double margin_l = 70, margin = 30, top = 38 + 14.0 * notes.size() + 16;
  Proj P{rotated, landscape ? std::min(1100 / ex_m, 600 / ey_m) : std::min(900 / ey_m, 600 / ex_m), V(margin_l, top), all};
  const double scale = P.scale, map_r = margin_l + P.width_px(), map_b = top + P.height_px();
  const double pass_px_per_m = 0.6 * scale;  // a pass as wide as most of its cut on the map, in the inset too
  static constexpr std::array<const char*, 5> kMachine{kWork, "#6699cc", "#ddcc77", "#004488", "#bbbbbb"};
  auto colour_at = [&](const route::Operation& op) {
    return fleet && op.kind == OpKind::work ? kMachine[static_cast<std::size_t>(op.agent) % kMachine.size()] : colour_of(op);
  };
  // Where each machine starts: its first operation's start.
  std::map<int, V> starts;
  for (const auto& op : ops) starts.emplace(op.agent, op.start);
  const V start = ops.empty() ? V(0, 0) : ops.front().start;
  const double l = f.headland_m;
  const bool ring = r.plan.method && r.plan.method->inner_block() == plan::InnerBlock::inside_ring;
  // A polygon's inner block, as the plan cut it.
  const bool polygon = field::is_polygon(f);

  // The drawing, by a projection: the map, and the inset again at its own scale with the same
  // screen widths (not a scaled copy, whose lines and markers would swell with the zoom). `window`
  // keeps only the operations that reach it.
  auto draw = [&](const Proj& Q, const field::Rect* window) {
    std::string s;
    // Field, headlands (the two end bands and, for ring methods, the side bands), bunds.
    if (polygon) {
      s += fmt::format("<path d=\"{}\" fill=\"#f3ead7\"/>\n", path_of(Q, f.framed_m));
      for (const auto& ring_m : r.plan.inner_area) s += fmt::format("<path d=\"{}\" fill=\"#fbf8f0\"/>\n", path_of(Q, ring_m));
      s += fmt::format("<path class=\"field\" d=\"{}\" fill=\"none\" stroke=\"#5a3d1e\" stroke-width=\"2\"/>\n", path_of(Q, f.framed_m));
    } else {
      const double ix0 = ring ? l : 0, ix1 = ring ? f.width_m - l : f.width_m;
      const std::vector<V> outline{{0.0, 0.0}, {f.width_m, 0.0}, {f.width_m, f.length_m}, {0.0, f.length_m}};
      s += fmt::format("<path d=\"{}\" fill=\"#f3ead7\"/>\n", path_of(Q, outline));
      s += fmt::format("<path d=\"{}\" fill=\"#fbf8f0\"/>\n",
                       path_of(Q, {{ix0, l}, {ix1, l}, {ix1, f.length_m - l}, {ix0, f.length_m - l}}));
      s += fmt::format("<path class=\"field\" d=\"{}\" fill=\"none\" stroke=\"#5a3d1e\" stroke-width=\"2\"/>\n", path_of(Q, outline));
    }
    for (std::size_t i = 0; i < ops.size(); ++i) {
      const auto& op = ops[i];
      const auto& b = op_box[i];
      if (window && (b.x1 < window->x0 - 1 || b.x0 > window->x1 + 1 || b.y1 < window->y0 - 1 || b.y0 > window->y1 + 1)) continue;
      // The inset's copies are not the map's operations: a class of their own.
      s += fmt::format("<g class=\"{}\" data-seq=\"{}\" data-kind=\"{}\"{}>", window ? "op-copy" : "op", i, route::name(op.kind),
                       op.turn_type ? fmt::format(" data-turn=\"{}\"", turn::name(*op.turn_type)) : "");
      const double width = op.kind == OpKind::work ? std::max(0.6, op.worked_width_m * pass_px_per_m) : kManoeuvre_px;
      for (const auto& line : lines[i]) {
        const char* dash = line.reverse ? kReverseDash : dash_of(op);
        s += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{:.2f}\"{}{}/>", points_of(Q, line.p),
                         colour_at(op), width, *dash ? fmt::format(" stroke-dasharray=\"{}\"", dash) : "",
                         op.kind == OpKind::transfer ? " stroke-opacity=\"0.6\"" : "");
      }
      s += "</g>\n";
    }
    // Clearance: a cross at the worst pose of each manoeuvre that leaves the field, and the
    // footprint at the worst pose of all.
    if (c.checked) {
      for (std::size_t i = 0; i < c.by_op.size(); ++i)
        if (c.by_op[i] && c.leaves(*c.by_op[i])) {
          const V p = Q(c.by_op[i]->worst.p);
          s += fmt::format("<path class=\"leaves\" data-seq=\"{}\" d=\"M{:.2f},{:.2f}l7,7m0,-7l-7,7\" stroke=\"{}\" "
                           "stroke-width=\"1.5\"/>\n",
                           i, p.x() - 3.5, p.y() - 3.5, kLeaves);
        }
      if (c.worst_op) {
        s += fmt::format("<g class=\"worst\" data-seq=\"{}\">", *c.worst_op);
        for (const auto& part : worst_fp)
          s += fmt::format("<polygon points=\"{0}\" fill=\"{1}\" fill-opacity=\"0.35\" stroke=\"{1}\" stroke-width=\"1\"/>",
                           points_of(Q, part), kFootprint);
        s += "</g>\n";
      }
    }
    for (const auto& kv : starts) {
      const V p = Q(kv.second);
      s += fmt::format("<circle class=\"start\" data-agent=\"{}\" cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"5\" fill=\"{}\" stroke=\"black\" "
                       "stroke-width=\"1.2\"/>\n",
                       kv.first, p.x(), p.y(), kStart);
    }
    return s;
  };

  std::string s = head + "<g id=\"map\">\n" + draw(P, nullptr);
  // The order of work: a number on the first pass of each land (headland strip, ring, back half),
  // in the order they are first worked, and an arrow the way that pass is driven. A fleet numbers
  // each machine's own, machine.order.
  {
    std::map<std::tuple<int, int, int>, int> seen;  // (machine, part, section) → order
    std::map<int, int> count;                       // per machine
    for (std::size_t i = 0; i < ops.size(); ++i) {
      const auto& op = ops[i];
      if (op.kind != OpKind::work || lines[i].empty() || lines[i].front().p.size() < 2) continue;
      const route::Part part = op.part == route::Part::headland_corner ? route::Part::headland_strip
                               : op.part == route::Part::ring_corner  ? route::Part::ring
                                                                      : op.part;
      const auto key = std::make_tuple(op.agent, static_cast<int>(part), op.section);
      if (seen.count(key)) continue;
      const int n = seen[key] = ++count[op.agent];
      const V a = P(lines[i].front().p.front()), b = P(lines[i].front().p.back());
      if ((b - a).norm() < 1e-9) continue;
      const V m = (a + b) / 2, d = (b - a).normalized(), q(-d.y(), d.x());
      const V tip = m + 20 * d, base = m + 11 * d;
      const std::string text = fleet ? fmt::format("{}.{}", op.agent + 1, n) : fmt::format("{}", n);
      s += fmt::format("<g class=\"land\" data-seq=\"{}\" data-order=\"{}\"><circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{}\" fill=\"white\" "
                       "stroke=\"black\" stroke-width=\"0.8\"/><text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"9\" text-anchor=\"middle\">{}</text>"
                       "<path d=\"M{:.2f},{:.2f}L{:.2f},{:.2f}L{:.2f},{:.2f}Z\" fill=\"black\"/></g>\n",
                       i, text, m.x(), m.y(), fleet ? 9 : 7, m.x(), m.y() + 3, text, tip.x(), tip.y(), base.x() + 4 * q.x(),
                       base.y() + 4 * q.y(), base.x() - 4 * q.x(), base.y() - 4 * q.y());
    }
  }
  for (const auto& kv : starts) {
    const V p = P(kv.second);
    s += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"11\" font-weight=\"bold\">{}</text>\n", p.x() + 7, p.y() - 6,
                     fleet ? fmt::format("start {}", kv.first + 1) : std::string("start"));
  }
  s += "</g>\n";

  // Axes in metres, of the field frame (origin at the field's lower-left corner, x across the
  // passes, y along them), below and left of the drawing.
  {
    s += "<g class=\"axes\" font-size=\"10\">\n";
    const double hx0 = rotated ? all.y0 : all.x0, hx1 = rotated ? all.y1 : all.x1;
    const double vy0 = rotated ? all.x0 : all.y0, vy1 = rotated ? all.x1 : all.y1;
    auto at = [&](double h, double v) { return rotated ? P(V(v, h)) : P(V(h, v)); };  // screen point of (horizontal, vertical) field coordinates
    const double by = map_b + 8, bx = margin_l - 8;
    s += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{2:.2f}\" y2=\"{1:.2f}\" stroke=\"black\"/>"
                     "<line x1=\"{3:.2f}\" y1=\"{4:.2f}\" x2=\"{3:.2f}\" y2=\"{5:.2f}\" stroke=\"black\"/>\n",
                     margin_l, by, map_r, bx, top, map_b);
    auto label = [](double v) { return fmt::format("{:g}", std::abs(v) < 1e-9 ? 0.0 : v); };
    const double hs = nice_step(hx1 - hx0, landscape ? 10 : 5), vs = nice_step(vy1 - vy0, landscape ? 3 : 8);
    for (double v = std::ceil(hx0 / hs - 1e-9) * hs; v <= hx1 + 1e-9; v += hs) {
      const double x = at(v, vy0).x();
      s += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\" stroke=\"black\"/>"
                       "<text x=\"{0:.2f}\" y=\"{3:.2f}\" text-anchor=\"middle\">{4}</text>\n",
                       x, by, by + 4, by + 15, label(v));
    }
    for (double v = std::ceil(vy0 / vs - 1e-9) * vs; v <= vy1 + 1e-9; v += vs) {
      const double y = at(hx0, v).y();
      s += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{2:.2f}\" y2=\"{1:.2f}\" stroke=\"black\"/>"
                       "<text x=\"{3:.2f}\" y=\"{4:.2f}\" text-anchor=\"end\">{5}</text>\n",
                       bx - 4, y, bx, bx - 6, y + 3.5, label(v));
    }
    s += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\">{}</text>\n", (margin_l + map_r) / 2, by + 30,
                     rotated ? "y, along the passes (m)" : "x, across the passes (m)");
    // A tall map names its vertical axis along it; a flat one, too low for that, above it.
    if (landscape)
      s += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"end\">{} (m)</text>\n", bx, top - 6, rotated ? "x" : "y");
    else
      s += fmt::format("<text transform=\"translate({:.2f},{:.2f}) rotate(-90)\" text-anchor=\"middle\">{}</text>\n", bx - 36,
                       (top + map_b) / 2, rotated ? "x, across the passes (m)" : "y, along the passes (m)");
    s += "</g>\n";
  }

  // Legend: each entry's colour and sample (data-colour, data-dash), sorted by name, then the marks.
  // A turn is drawn in the colour of the type it is driven as: one entry per such type, naming the
  // paper's types it is driven in place of.
  std::map<std::string, Entry> legend;
  std::map<std::string, std::pair<const route::Operation*, std::set<std::string>>> driven;  // driven type → a turn, paper's types
  for (const auto& op : ops) {
    if (op.kind == OpKind::turn && op.turn_type) {
      auto& d = driven[std::string(turn::name(op.driven_type.value_or(*op.turn_type)))];
      d.first = &op;
      d.second.emplace(turn::name(*op.turn_type));
      continue;
    }
    legend.emplace(fleet && op.kind == OpKind::work ? fmt::format("working pass, machine {}", op.agent + 1) : legend_name(op),
                   Entry{colour_at(op), "", Swatch::line});
  }
  for (const auto& kv : driven) {
    auto others = kv.second.second;
    const bool itself = others.erase(kv.first) > 0;
    std::string name = "turn " + kv.first;
    const char* sep = itself ? ", also in place of " : ", in place of ";
    for (const auto& t : others) (name += sep) += t, sep = " and ";
    legend.emplace(name, Entry{colour_of(*kv.second.first), dash_of(*kv.second.first), Swatch::line});
  }
  std::vector<std::pair<std::string, Entry>> marks;
  marks.emplace_back("reverse driving (dashed, in its manoeuvre's colour)", Entry{kReverseSample, kReverseDash, Swatch::line});
  if (c.checked && c.worst_op) {
    marks.emplace_back("the machine's outline at its worst clearance", Entry{kFootprint, "", Swatch::patch});
    if (c.leaving > 0)
      marks.emplace_back(c.margin_m > 0 ? fmt::format("closer than {:g} m to the edge: {} of {} manoeuvres", c.margin_m, c.leaving, c.checked_ops)
                                        : fmt::format("leaves the field: {} of {} manoeuvres", c.leaving, c.checked_ops),
                         Entry{kLeaves, "", Swatch::cross});
  }
  if (!ops.empty()) marks.emplace_back(fleet ? "start of each machine's work" : "start of work", Entry{kStart, "", Swatch::dot});
  const double panel_y = landscape ? map_b + 60 : top + 10;
  const double lx = landscape ? margin_l : map_r + 30;
  double ly = panel_y;
  std::size_t longest_entry = 55;  // the lands' entry, in characters
  s += "<g class=\"legend\">\n";
  auto entry = [&](const std::string& name, const Entry& en) {
    longest_entry = std::max(longest_entry, name.size());
    s += fmt::format("<g class=\"entry\" data-colour=\"{}\" data-dash=\"{}\">", en.colour, en.dash);
    switch (en.swatch) {
      case Swatch::line:
        s += fmt::format("<line class=\"swatch\" x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"{3}\" stroke-width=\"3\"{4}/>",
                         lx, ly, lx + 24, en.colour, en.dash.empty() ? "" : fmt::format(" stroke-dasharray=\"{}\"", en.dash));
        break;
      case Swatch::patch:
        s += fmt::format("<rect class=\"swatch\" x=\"{0:.1f}\" y=\"{1:.1f}\" width=\"24\" height=\"10\" fill=\"{2}\" fill-opacity=\"0.35\" "
                         "stroke=\"{2}\"/>",
                         lx, ly - 5, en.colour);
        break;
      case Swatch::cross:
        s += fmt::format("<path class=\"swatch\" d=\"M{:.1f},{:.1f}l7,7m0,-7l-7,7\" stroke=\"{}\" stroke-width=\"1.5\"/>", lx + 8.5, ly - 3.5,
                         en.colour);
        break;
      case Swatch::dot:
        s += fmt::format("<circle class=\"swatch\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"5\" fill=\"{}\" stroke=\"black\" stroke-width=\"1.2\"/>", lx + 12,
                         ly, en.colour);
        break;
    }
    s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text></g>\n", lx + 30, ly + 4, name);
    ly += 18;
  };
  for (const auto& kv : legend) entry(kv.first, kv.second);
  for (const auto& kv : marks) entry(kv.first, kv.second);
  if (!ops.empty()) {
    s += fmt::format("<g class=\"entry\"><circle cx=\"{0:.1f}\" cy=\"{1:.1f}\" r=\"7\" fill=\"white\" stroke=\"black\" stroke-width=\"0.8\"/>"
                     "<text x=\"{0:.1f}\" y=\"{2:.1f}\" font-size=\"9\" text-anchor=\"middle\">1</text>"
                     "<path d=\"M{3:.1f},{1:.1f}l-9,-4v8Z\" fill=\"black\"/><text x=\"{4:.1f}\" y=\"{5:.1f}\">{6}</text></g>\n",
                     lx + 7, ly, ly + 3, lx + 27, lx + 30, ly + 4,
                     fleet ? "machine.land, in each machine's order; arrow: its first pass"
                           : "lands in the order worked; arrow: the first pass's way");
    ly += 18;
  }
  s += "</g>\n";
  ly += 12;
  const double nice = std::pow(10.0, std::floor(std::log10(ex_m / 2)));
  s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"black\" stroke-width=\"3\"/>"
                   "<text x=\"{0:.1f}\" y=\"{3:.1f}\">{4:g} m</text>\n",
                   lx, ly, lx + nice * scale, ly + 16, nice);
  s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">{} · {:.1f} s</text>\n", lx, ly + 40, r.plan.method_name(), r.total_s);
  ly += 40;

  // An inset at a larger scale, where the turns can be read: around the worst pose, or the start.
  // The window: at most 24 m × 16 m, and small enough to be drawn at least 1.5 times larger; beside
  // the legend under a landscape map, below it otherwise.
  const double inset_w = 270;
  const double win_wide_m = std::min({24.0, ex_m, inset_w / (1.5 * scale)}), win_high_m = std::min(win_wide_m * 2 / 3, ey_m);
  const V focus = c.checked && c.worst_op ? c.worst().worst.p : start;
  const double wwx = rotated ? win_high_m : win_wide_m, wwy = rotated ? win_wide_m : win_high_m;  // the window's size in x and y
  const double wx0 = std::clamp(focus.x() - wwx / 2, all.x0, all.x1 - wwx), wy0 = std::clamp(focus.y() - wwy / 2, all.y0, all.y1 - wwy);
  const field::Rect window{wx0, wy0, wx0 + wwx, wy0 + wwy};
  const double k = inset_w / (win_wide_m * scale);
  const double legend_w = std::max(inset_w, 30 + 6.5 * static_cast<double>(longest_entry));  // 6.5 px a character at 12 px
  const double ix = landscape ? lx + legend_w + 20 : lx, iy = landscape ? panel_y + 6 : ly + 20;
  const Proj Q{rotated, scale * k, V(ix, iy), window};
  const double inset_h = Q.height_px();
  {
    const V a = P(V(window.x0, window.y0)), b = P(V(window.x1, window.y1));
    s += fmt::format("<rect class=\"window\" x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"none\" "
                     "stroke=\"#333\" stroke-width=\"1\" stroke-dasharray=\"4 2\"/>\n",
                     std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::abs(b.x() - a.x()), std::abs(b.y() - a.y()));
    s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">inset ×{:.1f} of the dashed window, lines as wide as on the map</text>\n", ix,
                     iy - 6, k);
    s += fmt::format("<clipPath id=\"window\"><rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\"/></clipPath>\n", ix, iy,
                     inset_w, inset_h);
    s += "<g class=\"inset\" clip-path=\"url(#window)\">\n" + draw(Q, &window) + "</g>\n";
    s += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"none\" stroke=\"#333\"/>\n", ix, iy,
                     inset_w, inset_h);
    s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"black\" stroke-width=\"3\"/>"
                     "<text x=\"{0:.1f}\" y=\"{3:.1f}\">5 m</text>\n",
                     ix, iy + inset_h + 12, ix + 5 * Q.scale, iy + inset_h + 28);
  }
  s += "</svg>\n";
  // Room for the longest note, at 11 px about 6 px a character.
  const double W = std::max({map_r + margin, landscape ? ix + inset_w + margin : lx + legend_w + margin, 20 + 6.0 * static_cast<double>(longest)});
  const double H = std::max({map_b + 50, ly + 20, iy + inset_h + 40});
  return fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} {1:.0f}\" "
                     "font-family=\"sans-serif\" font-size=\"12\">\n"
                     "<rect width=\"{0:.0f}\" height=\"{1:.0f}\" fill=\"white\"/>\n",
                     W, H) +
         s;
}

const char* kind_colour(OpKind kind) {
  switch (kind) {
    case OpKind::work: return kWork;
    case OpKind::reverse: return "#661100";
    case OpKind::corner: return "#0072b2";
    case OpKind::arc: return "#009e73";
    case OpKind::transfer: return "#888888";
    case OpKind::turn: return "#444444";
  }
  return "#444444";
}

}  // namespace tillsim::report
