#include "tillsim/report/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include <fmt/format.h>

namespace tillsim::report {

namespace {

/// A tick step of 1, 2 or 5 × 10^k giving about `target` ticks over the span.
double nice_step(double span, int target) {
  const double raw = span / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (raw <= m * mag) return m * mag;
  return 10.0 * mag;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else out += c;
  }
  return out;
}

}  // namespace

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
  if (!(x1 > x0)) x0 -= 1, x1 += 1;
  if (!(y1 > y0)) y0 -= 1, y1 += 1;
  const double xs = nice_step(x1 - x0, 8), ys = nice_step(y1 - y0, 8);
  if (!plot.x_range) x0 = std::floor(x0 / xs) * xs, x1 = std::ceil(x1 / xs) * xs;  // fixed ranges stay as asked
  if (!plot.y_range) y0 = std::floor(y0 / ys) * ys, y1 = std::ceil(y1 / ys) * ys;
  const double pw = W - left - right, ph = H - top - bottom;
  if (plot.equal_aspect) {  // widen the range that is drawn larger per unit, about its middle
    const double per_x = (x1 - x0) / pw, per_y = (y1 - y0) / ph;
    if (per_x < per_y) {
      const double mid = 0.5 * (x0 + x1), half = 0.5 * per_y * pw;
      x0 = mid - half, x1 = mid + half;
    } else {
      const double mid = 0.5 * (y0 + y1), half = 0.5 * per_x * ph;
      y0 = mid - half, y1 = mid + half;
    }
  }
  auto px = [&](double x) { return left + (x - x0) / (x1 - x0) * pw; };
  auto py = [&](double y) { return top + ph - (y - y0) / (y1 - y0) * ph; };  // y up in data, down in SVG

  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"{0}\" height=\"{1}\" fill=\"white\"/>\n",
      W, H);
  s += fmt::format("<text x=\"{}\" y=\"24\" text-anchor=\"middle\" font-size=\"14\">{}</text>\n", left + pw / 2,
                   escape(plot.title));
  // Ticks at whole multiples of the step inside the (possibly widened) range.
  for (double x = std::ceil(x0 / xs - 1e-9) * xs + 0.0; x <= x1 + xs * 1e-9; x += xs) {
    s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#ddd\"/>\n", px(x), top,
                     top + ph);
    s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{:g}</text>\n", px(x), top + ph + 18,
                     std::round(x / xs) * xs);
  }
  for (double y = std::ceil(y0 / ys - 1e-9) * ys + 0.0; y <= y1 + ys * 1e-9; y += ys) {
    s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"#ddd\"/>\n", left, py(y),
                     left + pw);
    s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">{:g}</text>\n", left - 6, py(y) + 4,
                     std::round(y / ys) * ys);
  }
  s += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>\n", left, top, pw, ph);
  s += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", left + pw / 2, H - 16, escape(plot.x_label));
  s += fmt::format("<text x=\"18\" y=\"{0}\" text-anchor=\"middle\" transform=\"rotate(-90 18 {0})\">{1}</text>\n",
                   top + ph / 2, escape(plot.y_label));
  // The data are clipped to the plot area; the legend lists the series that ask for it.
  s += fmt::format("<clipPath id=\"plot-area\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>\n", left, top,
                   pw, ph);
  int row = 0;
  for (const auto& ser : plot.series) {
    const double ly = top + 10 + 18.0 * row, lx = left + pw + 16;
    const bool dots = ser.style == Series::Style::markers || ser.style == Series::Style::rings;
    // Lines are clipped to the plot area; markers are not, so one on the frame shows whole.
    s += fmt::format("<g class=\"series\" data-name=\"{}\"{}>", escape(ser.name), dots ? "" : " clip-path=\"url(#plot-area)\"");
    if (dots) {
      const std::string paint = ser.style == Series::Style::markers
                                    ? fmt::format("fill=\"{}\"", ser.colour)
                                    : fmt::format("fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\"", ser.colour);
      // Rings are larger than dots, so a ring drawn over a dot still shows both.
      const double r = ser.style == Series::Style::markers ? 3.5 : 6.0;
      for (const auto& [x, y] : ser.points)
        if (std::isfinite(x) && std::isfinite(y))
          s += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{}\" {}/>", px(x), py(y), r, paint);
      s += "</g>\n";
      if (ser.in_legend) s += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{}\" {}/>\n", lx + 12, ly, r, paint);
    } else {
      const char* dash = ser.style == Series::Style::dashed ? " stroke-dasharray=\"6 4\"" : "";
      std::string pts;
      auto flush = [&] {
        if (!pts.empty())
          s += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.8\"{}/>", pts, ser.colour, dash);
        pts.clear();
      };
      for (const auto& [x, y] : ser.points) {
        if (!std::isfinite(x) || !std::isfinite(y)) {
          flush();
          continue;
        }
        pts += fmt::format("{:.2f},{:.2f} ", px(x), py(y));
      }
      flush();
      s += "</g>\n";
      if (ser.in_legend)
        s += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" stroke-width=\"1.8\"{}/>\n", lx,
                         ly, lx + 24, ly, ser.colour, dash);
    }
    if (ser.in_legend) {
      s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n", lx + 30, ly + 4, escape(ser.name));
      ++row;
    }
  }
  for (const auto& note : plot.notes) {
    s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"11\">{}</text>\n", left + pw + 16, top + 14 + 18.0 * row,
                     escape(note));
    ++row;
  }
  s += "</svg>\n";
  return s;
}

}  // namespace tillsim::report
