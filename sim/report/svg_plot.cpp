#include "tillsim/report/svg_plot.hpp"

#include "tillsim/report/markup.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <tuple>

#include <fmt/format.h>

namespace tillsim::report {

namespace {

/// The radius of the series' markers (px); 0 for a plain line. Rings are larger than dots, so a
/// ring drawn over a dot still shows both.
double marker_radius(Series::Style st) {
  if (st == Series::Style::rings) return 6.0;
  return st == Series::Style::markers || st == Series::Style::solid_markers ? 3.5 : 0.0;
}

/// An axis: its range and the step of its ticks (every whole multiple of the step in the range).
struct Axis {
  double lo, hi, step;
};

/// hi − lo, or, where that overflows (from −1e308 to 1e308), twice the difference of the halves
/// (which a double holds): `half` tells which, so that callers divide it out again.
struct Difference {
  double value;
  bool half;
};
Difference difference(double lo, double hi) {
  const double d = hi - lo;
  return std::isfinite(d) ? Difference{d, false} : Difference{hi / 2 - lo / 2, true};
}

/// Where v stands in [lo, hi], 0 at lo and 1 at hi: (v − lo) / (hi − lo), from the halves where
/// the span overflows (not always: halving a subnormal span loses it). NaN when lo = hi.
double fraction(double v, double lo, double hi) {
  const Difference span = difference(lo, hi);
  return span.half ? (v / 2 - lo / 2) / span.value : (v - lo) / span.value;
}

/// (a + b) / 2, from the halves where the sum overflows.
double midpoint(double a, double b) {
  const double s = a + b;
  return std::isfinite(s) ? s / 2 : a / 2 + b / 2;
}

/// A range that is a single value made one: ±1 about it, or ±1/1000 of it where ±1 does not change
/// it (1e20), kept within the doubles. (hi < lo is not a range either, and is taken as lo.)
void widen(double& lo, double& hi) {
  if (hi > lo) return;
  constexpr double kMax = std::numeric_limits<double>::max();
  const double v = lo, d = v - 1 < v && v + 1 > v ? 1.0 : std::abs(v) * 1e-3;
  lo = std::max(v - d, -kMax), hi = std::min(v + d, kMax);
}

/// The nice axis (ticks 1, 2 or 5 × 10^k apart, 3 to 12 intervals) that wastes least of the plot
/// on either side of [lo, hi]: a range from the data is widened out to whole ticks, a fixed one
/// kept, its ticks chosen to land on its ends where they can. Among steps wasting about as little,
/// the one nearest 7 intervals; so data from 1 to 10 get ticks 1, 2, …, 10, not an axis from 0.
Axis nice_axis(double lo, double hi, bool fixed) {
  // Lengths are measured in units of f: 1, or 1/2 where the span itself overflows (±1e308), so
  // that every difference below is finite; with f = 1 each is the plain one.
  const double f = std::isfinite(hi - lo) ? 1.0 : 0.5;
  const double span = hi * f - lo * f;
  if (!std::isfinite(span) || !(span > 0)) return {lo, hi, 0.0};  // no ticks
  const double e = std::ceil(std::log10(span) - std::log10(f));
  const double top = std::pow(10.0, e);
  struct Pick {
    double step, waste, first, last;
    int intervals;
  };
  std::vector<Pick> picks;
  for (int k = 0; k <= 3; ++k)  // 12 intervals at most: steps down to span / 12 > top / 1000
    for (const double m : {5.0, 2.0, 1.0}) {
      double s = m * top / std::pow(10.0, k);
      if (!std::isfinite(s)) s = m * std::pow(10.0, e - k);  // 5e308 overflows, 5e307 does not
      const double first = fixed ? std::ceil(lo / s - 1e-9) * s : std::floor(lo / s + 1e-9) * s;
      const double last = fixed ? std::floor(hi / s + 1e-9) * s : std::ceil(hi / s - 1e-9) * s;
      const double n = (last * f - first * f) / s / f;
      if (!std::isfinite(s) || !std::isfinite(first) || !std::isfinite(last) || !(n >= 2.5 && n <= 12.5)) continue;
      const int intervals = static_cast<int>(std::lround(n));
      if (intervals >= 3 && intervals <= 12)
        picks.push_back({s, std::abs(first * f - lo * f) + std::abs(hi * f - last * f), first, last, intervals});
    }
  if (picks.empty()) return {lo, hi, span / 4 / f};
  double least = picks.front().waste;
  for (const auto& p : picks) least = std::min(least, p.waste);
  const Pick* best = nullptr;
  for (const auto& p : picks)
    if (p.waste <= least + 0.02 * span && (!best || std::abs(p.intervals - 7) < std::abs(best->intervals - 7))) best = &p;
  if (fixed) return {lo, hi, best->step};
  return {best->first, best->last, best->step};
}

/// The ticks of [lo, hi], each a whole multiple of the step (computed from its index, so the
/// label is the value where it stands, not an accumulated sum).
std::vector<double> ticks(double lo, double hi, double step) {
  std::vector<double> out;
  if (!(step > 0) || !std::isfinite(lo / step) || !std::isfinite(hi / step) || std::abs(hi / step) > 1e15) return out;
  // Near the largest double, hi plus the margin overflows: then hi itself is the end.
  const double end = std::isfinite(hi + step * 1e-9) ? hi + step * 1e-9 : hi;
  for (auto i = static_cast<long long>(std::ceil(lo / step - 1e-9)); i * step <= end && out.size() <= 100; ++i)
    out.push_back(static_cast<double>(i) * step + 0.0);  // + 0.0: no "-0"
  return out;
}


/// The document's opening, its white page and the title centred over the plot area.
std::string open_svg(double width, double height, double title_x, const std::string& title) {
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"{0}\" height=\"{1}\" fill=\"white\"/>\n",
      width, height);
  s += fmt::format("<text x=\"{}\" y=\"24\" text-anchor=\"middle\" font-size=\"14\">{}</text>\n", title_x, markup_escape(title));
  return s;
}

/// The plot area's frame and the axis titles under and beside it.
std::string frame_and_axis_titles(double left, double top, double pw, double ph, double height, const std::string& x_label,
                                  const std::string& y_label) {
  std::string s =
      fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>\n", left, top, pw, ph);
  s += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", left + pw / 2, height - 16, markup_escape(x_label));
  s += fmt::format("<text x=\"18\" y=\"{0}\" text-anchor=\"middle\" transform=\"rotate(-90 18 {0})\">{1}</text>\n",
                   top + ph / 2, markup_escape(y_label));
  return s;
}

/// Viridis at t in [0, 1], by linear steps between eleven of its colours.
std::string viridis(double t) {
  static constexpr std::array<std::array<int, 3>, 11> kStops{{{68, 1, 84},
                                                             {72, 36, 117},
                                                             {65, 68, 135},
                                                             {53, 95, 141},
                                                             {42, 120, 142},
                                                             {33, 145, 140},
                                                             {34, 168, 132},
                                                             {68, 191, 112},
                                                             {122, 209, 81},
                                                             {189, 223, 38},
                                                             {253, 231, 37}}};
  t = (std::isnan(t) ? 0.0 : std::clamp(t, 0.0, 1.0)) * (kStops.size() - 1);
  const std::size_t k = std::min(static_cast<std::size_t>(t), kStops.size() - 2);
  const double f = t - static_cast<double>(k);
  std::array<int, 3> c{};
  for (std::size_t i = 0; i < 3; ++i) c[i] = static_cast<int>(std::lround(kStops[k][i] + f * (kStops[k + 1][i] - kStops[k][i])));
  return fmt::format("#{:02x}{:02x}{:02x}", c[0], c[1], c[2]);
}

/// Where cell i of increasing centres `v` begins and ends: half way to its neighbours (a lone
/// value gets a unit cell, or one of 1/500 of it where ±0.5 does not change it, 1e20). Sums and
/// differences of halves, so that values near the ends of the doubles give cells within them.
std::pair<double, double> cell_span(const std::vector<double>& v, std::size_t i) {
  constexpr double kMax = std::numeric_limits<double>::max();
  if (v.size() == 1) {
    const double d = v[0] - 0.5 < v[0] && v[0] + 0.5 > v[0] ? 0.5 : std::abs(v[0]) * 1e-3;
    return {std::max(v[0] - d, -kMax), std::min(v[0] + d, kMax)};
  }
  // Half the gap to the one neighbour, at either end.
  auto half_gap = [](double a, double b) {
    const Difference d = difference(a, b);
    return d.half ? d.value : d.value / 2;
  };
  const double lo = i > 0 ? midpoint(v[i - 1], v[i]) : std::max(v[0] - half_gap(v[0], v[1]), -kMax);
  const double hi = i + 1 < v.size() ? midpoint(v[i], v[i + 1]) : std::min(v[i] + half_gap(v[i - 1], v[i]), kMax);
  return {lo, hi};
}

/// The most points of lines with markers a chart marks (lines with more in all are drawn unmarked).
constexpr std::size_t kMaxMarkedPoints = 10000;

/// When a line is too long to draw whole, the indices of the points to draw: a line of finite
/// points in x order with more than 4 a pixel column (a million-row sweep) is drawn through each
/// column's first, lowest, highest and last point, in their order, which is the same line at the
/// chart's resolution. Nothing (draw every point) otherwise. `column(x)`: the pixel column of x,
/// 0 … columns − 1, not decreasing in x.
template <class Column>
std::optional<std::vector<std::size_t>> decimated(const std::vector<std::pair<double, double>>& pts, Column column,
                                                  std::size_t columns) {
  if (pts.size() <= 4 * columns) return std::nullopt;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (!std::isfinite(pts[i].first) || !std::isfinite(pts[i].second) || (i > 0 && pts[i].first < pts[i - 1].first))
      return std::nullopt;
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < pts.size();) {
    const auto c = column(pts[i].first);
    std::size_t j = i, lowest = i, highest = i;
    for (; j < pts.size() && column(pts[j].first) == c; ++j) {
      if (pts[j].second < pts[lowest].second) lowest = j;
      if (pts[j].second > pts[highest].second) highest = j;
    }
    std::array<std::size_t, 4> four{i, lowest, highest, j - 1};
    std::sort(four.begin(), four.end());
    for (const std::size_t k : four)
      if (keep.empty() || keep.back() != k) keep.push_back(k);
    i = j;
  }
  return keep;
}

/// Up to about a dozen of the values to label an axis with, evenly picked, the first and last among them.
std::vector<std::size_t> labelled(std::size_t n) {
  const std::size_t every = std::max<std::size_t>(1, (n + 11) / 12);
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < n; i += every) out.push_back(i);
  if (out.back() != n - 1) out.push_back(n - 1);
  return out;
}
}  // namespace

std::string render_heatmap_svg(const Heatmap& m) {
  constexpr double W = 1080, H = 600, left = 80, right = 260, top = 50, bottom = 60;
  const double pw = W - left - right, ph = H - top - bottom;
  double z0 = std::numeric_limits<double>::infinity(), z1 = -z0;
  for (const double z : m.z)
    if (std::isfinite(z)) z0 = std::min(z0, z), z1 = std::max(z1, z);
  if (!std::isfinite(z0)) z0 = 0, z1 = 2;  // no cell has a value
  widen(z0, z1);
  // Plain doubles, not structured bindings: the lambdas below capture them.
  const double x0 = cell_span(m.xs, 0).first, xe = cell_span(m.xs, m.xs.size() - 1).second;
  const double y0 = cell_span(m.ys, 0).first, ye = cell_span(m.ys, m.ys.size() - 1).second;
  auto px = [&](double x) { return left + fraction(x, x0, xe) * pw; };
  auto py = [&](double y) { return top + ph - fraction(y, y0, ye) * ph; };
  std::string s = open_svg(W, H, left + pw / 2, m.title);
  for (std::size_t j = 0; j < m.ys.size(); ++j)
    for (std::size_t i = 0; i < m.xs.size(); ++i) {
      const auto [a, b] = cell_span(m.xs, i);
      const auto [c, d] = cell_span(m.ys, j);
      const double z = m.z[j * m.xs.size() + i];
      const double X = px(a), Y = py(d), w = px(b) - px(a), h = py(c) - py(d);
      if (std::isfinite(z)) {
        s += fmt::format("<rect class=\"cell\" data-z=\"{:.12g}\" x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"{}\"/>\n",
                         z, X, Y, w, h, viridis(fraction(z, z0, z1)));
      } else {
        s += fmt::format("<g class=\"cell\" data-z=\"none\"><rect x=\"{0:.2f}\" y=\"{1:.2f}\" width=\"{2:.2f}\" height=\"{3:.2f}\" "
                         "fill=\"white\" stroke=\"#bbb\"/><line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{4:.2f}\" y2=\"{5:.2f}\" "
                         "stroke=\"#bbb\"/></g>\n",
                         X, Y, w, h, X + w, Y + h);
      }
    }
  // The axes are labelled at the values the grid has.
  for (const std::size_t i : labelled(m.xs.size()))
    s += fmt::format("<text class=\"x-tick\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{:g}</text>\n", px(m.xs[i]), top + ph + 18, m.xs[i]);
  for (const std::size_t j : labelled(m.ys.size()))
    s += fmt::format("<text class=\"y-tick\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">{:g}</text>\n", left - 6, py(m.ys[j]) + 4, m.ys[j]);
  s += frame_and_axis_titles(left, top, pw, ph, H, m.x_label, m.y_label);
  // The colour bar: 50 steps from the lowest value (bottom) to the highest.
  const double bx = left + pw + 40, bw = 22;
  for (int k = 0; k < 50; ++k)
    s += fmt::format("<rect x=\"{:.1f}\" y=\"{:.2f}\" width=\"{}\" height=\"{:.2f}\" fill=\"{}\"/>\n", bx, top + ph * (49 - k) / 50.0,
                     bw, ph / 50.0 + 0.5, viridis((k + 0.5) / 50));
  s += fmt::format("<rect class=\"colour-bar\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>\n", bx, top, bw, ph);
  // Labelled at nice values inside the range, each where its colour is.
  for (const double z : ticks(z0, z1, nice_axis(z0, z1, true).step)) {
    const double y = top + ph * (1 - fraction(z, z0, z1));
    s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.2f}\" x2=\"{2:.1f}\" y2=\"{1:.2f}\" stroke=\"black\"/>\n", bx + bw, y, bx + bw + 4);
    s += fmt::format("<text class=\"z-tick\" x=\"{:.1f}\" y=\"{:.2f}\">{:g}</text>\n", bx + bw + 6, y + 4, z);
  }
  s += fmt::format("<text x=\"{0:.1f}\" y=\"{1}\" text-anchor=\"middle\" transform=\"rotate(-90 {0:.1f} {1})\">{2}</text>\n",
                   bx + bw + 70, top + ph / 2, markup_escape(m.z_label));
  if (std::any_of(m.z.begin(), m.z.end(), [](double z) { return !std::isfinite(z); }))
    s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"11\">crossed cells: no value</text>\n", bx - 10, top + ph + 40);
  s += "</svg>\n";
  return s;
}

std::string render_svg(const Plot& plot) {
  constexpr double W = 1080, H = 600, left = 70, right = 350, top = 50, bottom = 60;
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& s : plot.series)
    for (const auto& [x, y] : s.points) {
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  if (plot.x_range) std::tie(x0, x1) = *plot.x_range;
  if (plot.y_range) std::tie(y0, y1) = *plot.y_range;
  if (!std::isfinite(x0) || !std::isfinite(x1)) x0 = 0, x1 = 1;  // no point to draw
  if (!std::isfinite(y0) || !std::isfinite(y1)) y0 = 0, y1 = 1;
  widen(x0, x1);
  widen(y0, y1);
  const Axis ax = nice_axis(x0, x1, plot.x_range.has_value()), ay = nice_axis(y0, y1, plot.y_range.has_value());
  x0 = ax.lo, x1 = ax.hi, y0 = ay.lo, y1 = ay.hi;
  // Markers on the range's ends would be cut in half by the frame: the range is drawn inset by a
  // marker's size (and its stroke) on every side.
  double largest = 0.0;
  for (const auto& ser : plot.series) largest = std::max(largest, marker_radius(ser.style));
  const double pad = largest > 0 ? largest + 2 : 0.0;  // + a ring's stroke and a pixel
  const double pw = W - left - right, ph = H - top - bottom, iw = pw - 2 * pad, ih = ph - 2 * pad;
  if (plot.equal_aspect) {  // widen the range that is drawn larger per unit, about its middle
    // No difference overflows; a range widened past the doubles draws nothing.
    auto per_px = [](double lo, double hi, double px) {
      const Difference d = difference(lo, hi);
      return d.half ? d.value / px * 2 : d.value / px;
    };
    const double per_x = per_px(x0, x1, iw), per_y = per_px(y0, y1, ih);
    if (per_x < per_y) {
      const double mid = midpoint(x0, x1), half = 0.5 * per_y * iw;
      x0 = mid - half, x1 = mid + half;
    } else {
      const double mid = midpoint(y0, y1), half = 0.5 * per_x * ih;
      y0 = mid - half, y1 = mid + half;
    }
  }
  // Only finite positions reach the document: a point whose position is not is drawn as a gap.
  auto px = [&](double x) { return left + pad + fraction(x, x0, x1) * iw; };
  auto py = [&](double y) { return top + pad + ih - fraction(y, y0, y1) * ih; };  // y up in data, down in SVG
  const auto columns = static_cast<std::size_t>(iw) + 1;
  auto column = [&](double x) {
    return std::min(columns - 1, static_cast<std::size_t>(std::clamp(std::floor(fraction(x, x0, x1) * iw), 0.0, iw)));
  };
  auto is_line = [](const Series& ser) {
    return ser.style == Series::Style::solid || ser.style == Series::Style::dashed || ser.style == Series::Style::solid_markers;
  };
  std::vector<std::string> decimation_notes;
  std::vector<std::optional<std::vector<std::size_t>>> drawn;
  std::size_t marked = 0;  // the points of lines with markers that are not decimated
  for (const auto& ser : plot.series) {
    drawn.push_back(is_line(ser) ? decimated(ser.points, column, columns) : std::nullopt);
    if (drawn.back())
      decimation_notes.push_back(fmt::format("{}: {} of {} points drawn", ser.name, drawn.back()->size(), ser.points.size()));
    else if (ser.style == Series::Style::solid_markers)
      marked += ser.points.size();
  }
  // Past some thousands of markers the lines are no longer read by their dots, and each dot costs
  // a renderer as much as a line: many lines of many points are drawn unmarked.
  const bool mark_lines = marked <= kMaxMarkedPoints;
  if (!mark_lines) decimation_notes.push_back(fmt::format("{} points: too many to mark", marked));

  std::string s = open_svg(W, H, left + pw / 2, plot.title);
  // Each tick labelled with the value it stands at.
  for (const double x : ticks(x0, x1, ax.step)) {
    if (!std::isfinite(px(x))) continue;
    s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#ddd\"/>\n", px(x), top,
                     top + ph);
    s += fmt::format("<text class=\"x-tick\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{:g}</text>\n", px(x), top + ph + 18, x);
  }
  for (const double y : ticks(y0, y1, ay.step)) {
    if (!std::isfinite(py(y))) continue;
    s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"#ddd\"/>\n", left, py(y),
                     left + pw);
    s += fmt::format("<text class=\"y-tick\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">{:g}</text>\n", left - 6, py(y) + 4, y);
  }
  s += frame_and_axis_titles(left, top, pw, ph, H, plot.x_label, plot.y_label);
  // The data are clipped to the plot area (the inset keeps the markers in range whole); the
  // legend lists the series that ask for it.
  s += fmt::format("<clipPath id=\"plot-area\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>\n", left, top,
                   pw, ph);
  int row = 0;
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const Series& ser = plot.series[i];
    const auto& few = drawn[i];
    const double ly = top + 10 + 18.0 * row, lx = left + pw + 16;
    s += fmt::format("<g class=\"series\" data-name=\"{}\" clip-path=\"url(#plot-area)\">", markup_escape(ser.name));
    const bool line = is_line(ser);
    const char* dash = ser.style == Series::Style::dashed ? " stroke-dasharray=\"6 4\"" : "";
    if (line) {
      std::string pts;
      auto flush = [&] {
        if (!pts.empty())
          s += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.8\"{}/>", pts, ser.colour, dash);
        pts.clear();
      };
      const std::size_t n = few ? few->size() : ser.points.size();
      for (std::size_t k = 0; k < n; ++k) {
        const auto [x, y] = ser.points[few ? (*few)[k] : k];
        const double X = px(x), Y = py(y);
        if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(X) || !std::isfinite(Y)) {
          flush();
          continue;
        }
        pts += fmt::format("{:.2f},{:.2f} ", X, Y);
      }
      flush();
    }
    // A decimated line is too dense to mark: its markers would be one band.
    const double r = few || (line && !mark_lines) ? 0.0 : marker_radius(ser.style);
    const double legend_r = marker_radius(ser.style);
    const std::string paint = ser.style == Series::Style::rings
                                  ? fmt::format("fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\"", ser.colour)
                                  : fmt::format("fill=\"{}\"", ser.colour);
    if (r > 0)
      for (const auto& [x, y] : ser.points)
        if (std::isfinite(x) && std::isfinite(y) && std::isfinite(px(x)) && std::isfinite(py(y)))
          s += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{}\" {}/>", px(x), py(y), r, paint);
    s += "</g>\n";
    if (!ser.in_legend) continue;
    if (line)
      s += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" stroke-width=\"1.8\"{}/>\n", lx,
                       ly, lx + 24, ly, ser.colour, dash);
    if (legend_r > 0) s += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{}\" {}/>\n", lx + 12, ly, legend_r, paint);
    s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n", lx + 30, ly + 4, markup_escape(ser.name));
    ++row;
  }
  std::vector<std::string> notes = plot.notes;
  notes.insert(notes.end(), decimation_notes.begin(), decimation_notes.end());
  if (std::any_of(drawn.begin(), drawn.end(), [](const auto& d) { return d.has_value(); }))
    notes.emplace_back("(each pixel column's first, lowest, highest, last)");
  for (const auto& note : notes) {
    s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"11\">{}</text>\n", left + pw + 16, top + 14 + 18.0 * row,
                     markup_escape(note));
    ++row;
  }
  s += "</svg>\n";
  return s;
}

}  // namespace tillsim::report
