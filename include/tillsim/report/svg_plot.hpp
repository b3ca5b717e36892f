#pragma once
/// A small deterministic SVG line-and-marker chart (no dependency): axes with ticks, labels, a
/// title and a legend beside the plot area.

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tillsim::report {

/// A line (a NaN y breaks it into pieces) or a set of markers (filled dots or open rings).
struct Series {
  enum class Style { solid, dashed, markers, rings };
  std::string name;
  std::string colour;  ///< any SVG colour, "#1b9e77"
  Style style = Style::solid;
  std::vector<std::pair<double, double>> points;
  bool in_legend = true;
};

struct Plot {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  std::optional<std::pair<double, double>> x_range, y_range;  ///< fixed axis ranges; else from the data
  std::vector<std::string> notes;                             ///< lines of text under the legend
  bool equal_aspect = false;  ///< one unit is as long on both axes (drawings to scale)
};

/// A grid of values over two axes: z[j * xs.size() + i] at (xs[i], ys[j]); NaN where none.
struct Heatmap {
  std::string title, x_label, y_label, z_label;
  std::vector<double> xs, ys;  ///< increasing
  std::vector<double> z;
};

/// The grid as an SVG document: each cell a rectangle reaching half way to its neighbours,
/// coloured on the viridis scale (colour-blind-safe, light for high values) with a colour bar;
/// a cell without a value is left white and crossed. Each cell carries class="cell" and data-z.
[[nodiscard]] std::string render_heatmap_svg(const Heatmap& map);

/// The chart as an SVG document; ranges are taken from the data (rounded out to nice ticks) unless
/// fixed; each series element carries class="series" and data-name.
[[nodiscard]] std::string render_svg(const Plot& plot);

}  // namespace tillsim::report
