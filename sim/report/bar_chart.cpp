#include "tillsim/report/bar_chart.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace tillsim::report {
namespace {

/// A tick step of 1, 2 or 5 × 10^k that gives at most `most` steps up to `top`.
double tick_step(double top, int most) {
  double step = std::pow(10.0, std::floor(std::log10(top / most)));
  for (const double factor : {2.0, 2.5, 2.0})
    if (top / step > most) step *= factor;
  return step;
}

}  // namespace

std::string stacked_bars_svg(const BarChart& c) {
  // Fixed pixel layout: the same chart for the same numbers, byte for byte.
  constexpr double kWidth = 960, kLeft = 150, kRight = 90, kTop = 64, kBar = 26, kGap = 12, kAxis = 48;
  const double plot_w = kWidth - kLeft - kRight;
  const double height = kTop + static_cast<double>(c.bars.size()) * (kBar + kGap) + kAxis;
  double top = 0.0;
  for (const auto& row : c.values) {
    double sum = 0.0;
    for (const double v : row) sum += v;
    top = std::max(top, sum);
  }
  const double step = top > 0 ? tick_step(top, 8) : 1.0;
  const double axis_max = top > 0 ? std::ceil(top / step) * step : 1.0;
  const auto X = [&](double v) { return kLeft + v / axis_max * plot_w; };

  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"bars\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"{0}\" height=\"{1}\" fill=\"white\"/>\n"
      "<text x=\"{2}\" y=\"20\" font-size=\"14\">{3}</text>\n",
      kWidth, height, kLeft, markup_escape(c.title));
  // The legend, one row over the bars, only the parts some bar has.
  double lx = kLeft;
  for (std::size_t p = 0; p < c.parts.size(); ++p) {
    bool used = false;
    for (const auto& row : c.values) used |= row[p] > 0;
    if (!used) continue;
    s += fmt::format("<rect x=\"{:.1f}\" y=\"33\" width=\"12\" height=\"12\" fill=\"{}\"/><text x=\"{:.1f}\" y=\"43\">{}</text>\n", lx,
                     c.colours[p], lx + 16, markup_escape(c.parts[p]));
    lx += 16 + 7.0 * static_cast<double>(c.parts[p].size()) + 18;
  }
  const double axis_y = kTop + static_cast<double>(c.bars.size()) * (kBar + kGap);
  for (double v = 0.0; v <= axis_max + step / 2; v += step) {
    s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" stroke=\"#dddddd\"/>"
                     "<text x=\"{0:.1f}\" y=\"{3}\" text-anchor=\"middle\">{4:g}</text>\n",
                     X(v), kTop - 6, axis_y, axis_y + 16, v);
  }
  s += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{2:.1f}\" y2=\"{1}\" stroke=\"#333333\"/>\n", kLeft, axis_y, X(axis_max));
  s += fmt::format("<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", kLeft + plot_w / 2, axis_y + 38,
                   markup_escape(c.value_label));
  for (std::size_t b = 0; b < c.bars.size(); ++b) {
    const double y = kTop + static_cast<double>(b) * (kBar + kGap);
    s += fmt::format("<text x=\"{}\" y=\"{:.1f}\" text-anchor=\"end\"{}>{}</text>\n", kLeft - 8, y + kBar / 2 + 4,
                     c.marked == b ? " font-weight=\"bold\"" : "", markup_escape(c.bars[b]));
    double at = 0.0;
    for (std::size_t p = 0; p < c.parts.size(); ++p) {
      const double v = c.values[b][p];
      if (v <= 0) continue;
      s += fmt::format("<rect class=\"part\" data-bar=\"{0}\" data-part=\"{1}\" data-value=\"{2:.2f}\" x=\"{3:.2f}\" y=\"{4:.1f}\" "
                       "width=\"{5:.2f}\" height=\"{6}\" fill=\"{7}\"><title>{0}: {1} {2:.2f}</title></rect>\n",
                       markup_escape(c.bars[b]), markup_escape(c.parts[p]), v, X(at), y, X(at + v) - X(at), kBar, c.colours[p]);
      at += v;
    }
    s += fmt::format("<text x=\"{:.2f}\" y=\"{:.1f}\">{:.2f}</text>\n", X(at) + 6, y + kBar / 2 + 4, at);
  }
  return s + "</svg>\n";
}

}  // namespace tillsim::report
