#pragma once
/// A small deterministic SVG line-and-marker chart (no dependency): axes with ticks, labels, a
/// title and a legend beside the plot area.

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tillsim::report {

/// A line (a NaN y breaks it into pieces), a set of markers (filled dots or open rings), or a
/// solid line with a dot on each point.
struct Series {
  enum class Style { solid, dashed, markers, rings, solid_markers };
  std::string name;
  std::string colour;  ///< any SVG colour, "#1b9e77"
  Style style = Style::solid;
  std::vector<std::pair<double, double>> points;
  bool in_legend = true;
};

struct Plot {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  /// Fixed axis ranges, ticked at their ends where a nice step allows; else from the data, out to
  /// the nearest nice ticks (not to 0 unless the data come near it). A chart with markers draws
  /// its range inset by a marker, so none on the range's ends is cut by the frame.
  std::optional<std::pair<double, double>> x_range, y_range;
  std::vector<std::string> notes;  ///< lines of text under the legend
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

/// The chart as an SVG document; each series element carries class="series" and data-name, each
/// tick label class="x-tick" or "y-tick", and the data are clipped to the plot area (clipPath
/// "plot-area", the frame). Any finite data get finite axes (±1e308 included); a point whose
/// position would not be finite is a gap. A line of finite points in x order with more than 4 a
/// pixel column is drawn through each column's first, lowest, highest and last point, unmarked,
/// and lines with markers of more than 10 000 points in all are drawn unmarked: each is said in a
/// note, so that a chart of a million points stays a chart of some thousand elements.
[[nodiscard]] std::string render_svg(const Plot& plot);

}  // namespace tillsim::report
