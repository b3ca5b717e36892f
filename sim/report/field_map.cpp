#include "tillsim/report/field_map.hpp"

#include "tillsim/plan/method.hpp"
#include "tillsim/plan/shape_areas.hpp"

#include <algorithm>
#include <cmath>
#include <array>
#include <map>

#include <Eigen/Geometry>
#include <fmt/format.h>

namespace tillsim::report {

namespace {

using route::OpKind;

const char* colour_of(const route::Operation& op) {
  if (op.kind == OpKind::turn && op.turn_type) {
    switch (op.driven_type.value_or(*op.turn_type)) {
      case turn::TurnType::u: return "#1b9e77";
      case turn::TurnType::omega: return "#d95f02";
      case turn::TurnType::figure8: return "#7570b3";
      case turn::TurnType::v: return "#e7298a";
      case turn::TurnType::fishtail: return "#a6761d";
      case turn::TurnType::rs_ccc: return "#1f78b4";
      case turn::TurnType::hook_away: return "#e6ab02";
      case turn::TurnType::hook_toward: return "#b8860b";
    }
  }
  switch (op.kind) {
    case OpKind::work: return "#6b8e23";
    case OpKind::reverse: return "#c0392b";
    case OpKind::corner: return "#2c7fb8";
    case OpKind::arc: return "#006d2c";
    case OpKind::transfer: return "#999999";
    case OpKind::turn: return "#000000";
  }
  return "#000000";
}

std::string legend_name(const route::Operation& op) {
  return op.kind == OpKind::work ? std::string("working pass") : route::label(op);
}

}  // namespace

std::string field_map_svg(const field::FieldDef& f, const run::MethodResult& r, const vehicle::Footprint& fp,
                          const vehicle::Reach& reach, const std::string& title) {
  // Room for turns that reach beyond the field (shown, not hidden) and for the legend.
  const field::Rect e = field::extent(f);
  double min_x = e.x0, max_x = e.x1, min_y = e.y0, max_y = e.y1;
  for (const auto& op : r.plan.ops)
    for (const auto& s : op.path.segments())
      for (double t : {0.0, 0.5, 1.0}) {
        const auto p = s.at(t * s.length_m).p;
        min_x = std::min(min_x, p.x()), max_x = std::max(max_x, p.x());
        min_y = std::min(min_y, p.y()), max_y = std::max(max_y, p.y());
      }
  // The footprint at the worst pose is drawn: make room for it too.
  const auto& c = r.clearance;
  std::vector<std::vector<Eigen::Vector2d>> worst_fp;
  if (c.checked && c.worst_op) {
    const auto& w = c.worst();
    const Eigen::Rotation2Dd rot(w.worst.heading_rad);
    for (const auto& part : fp.parts) {
      auto& placed = worst_fp.emplace_back();
      for (const auto& v : part) {
        placed.push_back(w.worst.p + rot * v);
        min_x = std::min(min_x, placed.back().x()), max_x = std::max(max_x, placed.back().x());
        min_y = std::min(min_y, placed.back().y()), max_y = std::max(max_y, placed.back().y());
      }
    }
  }
  const double margin = 30, legend_w = 300, target = 900;
  const double scale = std::min(target / (max_y - min_y), 600.0 / (max_x - min_x));
  const double W = (max_x - min_x) * scale + 2 * margin + legend_w;
  double H = (max_y - min_y) * scale + 2 * margin + 40;  // grows if the legend and inset need more
  auto X = [&](double x) { return margin + (x - min_x) * scale; };
  auto Y = [&](double y) { return margin + 30 + (max_y - y) * scale; };  // y flipped: north up

  std::string s;  // the body; the <svg> element with the final height goes in front at the end
  s += fmt::format("<text x=\"{:.1f}\" y=\"20\" font-size=\"14\">{}</text>\n", margin, title);
  // A field given by its boundary is drawn in its field frame, passes upwards: say how it lies.
  if (f.side_names.size() == 4)
    s += fmt::format("<text x=\"{0:.1f}\" y=\"36\" font-size=\"11\">drawn in the field frame, passes upwards; they run at "
                     "{1:.2f}° from east</text>\n<text x=\"{0:.1f}\" y=\"50\" font-size=\"11\">sides: bottom {2}, right {3}, "
                     "top {4}, left {5}</text>\n",
                     margin, f.frame.driving_angle_deg, f.side_names[0], f.side_names[1], f.side_names[2], f.side_names[3]);
  if (field::is_polygon(f)) {
    s += fmt::format("<text x=\"{:.1f}\" y=\"36\" font-size=\"11\">drawn in the field frame, passes upwards{}; edge k runs "
                     "from vertex k to k + 1 as given</text>\n",
                     margin, f.boundary_m.empty() ? std::string() : fmt::format(", at {:.2f}° from east", f.frame.driving_angle_deg));
    std::string names;
    for (std::size_t k = 0; k < f.edge_names.size() && k < 8; ++k) names += (k ? ", " : "") + f.edge_names[k];
    if (f.edge_names.size() > 8) names += fmt::format(", … ({} edges)", f.edge_names.size());
    s += fmt::format("<text x=\"{:.1f}\" y=\"50\" font-size=\"11\">{}</text>\n", margin, names);
  }
  // Field, headlands (the two end bands and, for ring methods, the side bands), bunds.
  s += "<g id=\"map\">\n";
  const double l = f.headland_m;
  const bool ring = r.plan.method && r.plan.method->inner_block() == plan::InnerBlock::inside_ring;
  if (field::is_polygon(f)) {
    // The polygon in the headland's colour, the inner area of the passes over it, then the bunds.
    auto path_of = [&](const field::Polygon& v) {
      std::string d;
      for (std::size_t k = 0; k < v.size(); ++k) d += fmt::format("{}{:.2f},{:.2f} ", k ? "L" : "M", X(v[k].x()), Y(v[k].y()));
      return d + "Z ";
    };
    const auto areas = plan::shape_areas(f, ring ? plan::InnerBlock::inside_ring : plan::InnerBlock::between_end_headlands);
    s += fmt::format("<path d=\"{}\" fill=\"#f3ead7\"/>\n", path_of(f.framed_m));
    for (const auto& [v, holes, area] : areas.inner.polygons()) s += fmt::format("<path d=\"{}\" fill=\"#fbf8f0\"/>\n", path_of(v));
    s += fmt::format("<path d=\"{}\" fill=\"none\" stroke=\"#5a3d1e\" stroke-width=\"2\"/>\n", path_of(f.framed_m));
  } else {
  s += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"#f3ead7\"/>\n", X(0), Y(f.length_m),
                   f.width_m * scale, f.length_m * scale);
  const double ix0 = ring ? l : 0, ix1 = ring ? f.width_m - l : f.width_m;
  s += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"#fbf8f0\"/>\n", X(ix0),
                   Y(f.length_m - l), (ix1 - ix0) * scale, (f.length_m - 2 * l) * scale);
  s += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"none\" stroke=\"#5a3d1e\" "
                   "stroke-width=\"2\"/>\n",
                   X(0), Y(f.length_m), f.width_m * scale, f.length_m * scale);
  }
  // One group per operation, one polyline per segment (arcs sampled every ~0.25 m).
  std::map<std::string, std::string> legend;
  // A fleet's passes in a colour per machine, the first machine's the olive of a lone machine's;
  // none is one of the turns' colours.
  static constexpr std::array<const char*, 5> kMachine{"#6b8e23", "#56b4e9", "#cc79a7", "#000000", "#8da0cb"};
  const bool fleet = r.agents.size() > 1;
  for (std::size_t i = 0; i < r.plan.ops.size(); ++i) {
    const auto& op = r.plan.ops[i];
    const bool by_machine = fleet && op.kind == OpKind::work;
    const char* colour = by_machine ? kMachine[static_cast<std::size_t>(op.agent) % kMachine.size()] : colour_of(op);
    legend.emplace(by_machine ? fmt::format("working pass, machine {}", op.agent + 1) : legend_name(op), colour);
    s += fmt::format("<g class=\"op\" data-seq=\"{}\" data-kind=\"{}\"{}>", i, route::name(op.kind),
                     op.turn_type ? fmt::format(" data-turn=\"{}\"", turn::name(*op.turn_type)) : "");
    for (const auto& seg : op.path.segments()) {
      const int n = seg.is_arc() ? std::max(2, static_cast<int>(std::ceil(seg.length_m / 0.25))) : 1;
      std::string pts;
      // A working segment is drawn where the cut passes: beside the reference point by the cut's
      // offset, and, on a straight, from the implement's rear at its start to its front at its end.
      const bool cut = seg.working && seg.drive == path::Drive::forward;
      for (int k = 0; k <= n; ++k) {
        const auto pose = seg.at(seg.length_m * k / n);
        Eigen::Vector2d p = pose.p;
        if (cut) {
          const Eigen::Vector2d u(std::cos(pose.heading_rad), std::sin(pose.heading_rad));
          p += reach.cut_offset_m * Eigen::Vector2d(u.y(), -u.x());
          if (!seg.is_arc()) p -= (k == 0 ? reach.implement_rear_m : reach.implement_front_m) * u;
        }
        pts += fmt::format("{:.2f},{:.2f} ", X(p.x()), Y(p.y()));
      }
      const bool rev = seg.drive == path::Drive::reverse;
      const double width = op.kind == OpKind::work ? std::max(0.6, op.worked_width_m * scale * 0.6) : 1.2;
      s += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{:.2f}\"{}{}/>", pts, colour, width,
                       rev ? " stroke-dasharray=\"3 2\"" : "", op.kind == OpKind::transfer ? " stroke-opacity=\"0.6\"" : "");
    }
    s += "</g>\n";
  }
  // Clearance: a cross at the worst pose of each manoeuvre that leaves the field, and the footprint
  // at the worst pose of all.
  if (c.checked) {
    for (std::size_t i = 0; i < c.by_op.size(); ++i)
      if (c.by_op[i] && c.leaves(*c.by_op[i])) {
        const auto p = c.by_op[i]->worst.p;
        s += fmt::format("<path class=\"leaves\" data-seq=\"{}\" d=\"M{:.2f},{:.2f}l6,6m0,-6l-6,6\" stroke=\"#d7191c\" "
                         "stroke-width=\"1.5\"/>\n",
                         i, X(p.x()) - 3, Y(p.y()) - 3);
      }
    if (c.worst_op) {
      const auto& w = c.worst();
      s += fmt::format("<g class=\"worst\" data-seq=\"{}\">", *c.worst_op);
      for (const auto& part : worst_fp) {
        std::string pts;
        for (const auto& q : part) pts += fmt::format("{:.2f},{:.2f} ", X(q.x()), Y(q.y()));
        s += fmt::format("<polygon points=\"{}\" fill=\"#d7191c\" fill-opacity=\"0.35\" stroke=\"#d7191c\" "
                         "stroke-width=\"1\"/>",
                         pts);
      }
      s += "</g>\n";
      legend.emplace(fmt::format("footprint at worst clearance {:+.2f} m", w.min_clearance_m),
                     "#d7191c");
      if (c.leaving > 0) legend.emplace(fmt::format("× leaves the field ({} of {})", c.leaving, c.checked_ops), "#d7191c");
    }
  }
  s += "</g>\n";
  // Legend, with a dashed sample for reverse driving, and a scale bar of a round length.
  const double lx = X(max_x) + 20;
  double ly = margin + 40;
  for (const auto& [name, colour] : legend) {
    s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"{3}\" stroke-width=\"3\"/>"
                     "<text x=\"{4:.1f}\" y=\"{5:.1f}\">{6}</text>\n",
                     lx, ly, lx + 24, colour, lx + 30, ly + 4, name);
    ly += 18;
  }
  s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"black\" stroke-width=\"1.5\" "
                   "stroke-dasharray=\"3 2\"/><text x=\"{3:.1f}\" y=\"{4:.1f}\">reverse driving (dashed)</text>\n",
                   lx, ly, lx + 24, lx + 30, ly + 4);
  ly += 30;
  const double nice = std::pow(10.0, std::floor(std::log10((max_x - min_x) / 2)));
  s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"black\" stroke-width=\"3\"/>"
                   "<text x=\"{0:.1f}\" y=\"{3:.1f}\">{4:g} m</text>\n",
                   lx, ly, lx + nice * scale, ly + 16, nice);
  s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">{} · {:.1f} s</text>\n", lx, ly + 40, r.plan.method_name(), r.total_s);
  // An inset at a larger scale, where the turns can be read: around the worst pose, or the
  // south-west corner. The same drawing reused (<use>), clipped to the window; the window is
  // outlined on the map.
  // The window: at most 24 m × 16 m, and small enough to be drawn at least 1.5 times larger.
  const double inset_w = legend_w - 30;
  const double win_w = std::min({24.0, max_x - min_x, inset_w / (1.5 * scale)});
  const double win_h = std::min(win_w * 2 / 3, max_y - min_y);
  Eigen::Vector2d focus(min_x + win_w / 2, min_y + win_h / 2);
  if (c.checked && c.worst_op) focus = c.worst().worst.p;
  const double wx0 = std::clamp(focus.x() - win_w / 2, min_x, max_x - win_w);
  const double wy0 = std::clamp(focus.y() - win_h / 2, min_y, max_y - win_h);
  const double k = inset_w / (win_w * scale), inset_h = win_h * scale * k;
  const double iy = ly + 60;
  H = std::max(H, iy + inset_h + 40);
  {
    s += fmt::format("<clipPath id=\"window\"><rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\"/></clipPath>\n",
                     X(wx0), Y(wy0 + win_h), win_w * scale, win_h * scale);
    s += fmt::format("<rect class=\"window\" x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"none\" "
                     "stroke=\"#333\" stroke-width=\"1\" stroke-dasharray=\"4 2\"/>\n",
                     X(wx0), Y(wy0 + win_h), win_w * scale, win_h * scale);
    s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">inset ×{:.1f} of the dashed window</text>\n", lx, iy - 6, k);
    s += fmt::format("<g class=\"inset\" transform=\"translate({:.2f},{:.2f}) scale({:.4f}) translate({:.2f},{:.2f})\">"
                     "<use href=\"#map\" xlink:href=\"#map\" clip-path=\"url(#window)\"/></g>\n",
                     lx, iy, k, -X(wx0), -Y(wy0 + win_h));
    s += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"none\" stroke=\"#333\"/>\n",
                     lx, iy, inset_w, inset_h);
    s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"black\" stroke-width=\"3\"/>"
                     "<text x=\"{0:.1f}\" y=\"{3:.1f}\">5 m</text>\n",
                     lx, iy + inset_h + 12, lx + 5 * scale * k, iy + inset_h + 28);
  }
  s += "</svg>\n";
  return fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\"{0:.0f}\" "
                     "height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"sans-serif\" font-size=\"12\">\n"
                     "<rect width=\"{0:.0f}\" height=\"{1:.0f}\" fill=\"white\"/>\n",
                     W, H) +
         s;
}

}  // namespace tillsim::report
