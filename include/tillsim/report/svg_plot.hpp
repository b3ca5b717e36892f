#pragma once
/// A small deterministic SVG line-and-marker chart (no dependency): axes with ticks, labels, a
/// title and a legend beside the plot area.

#include <string>
#include <utility>
#include <vector>

namespace tillsim::report {

struct Series {
  enum class Style { solid, dashed, markers };
  std::string name;
  std::string colour;  ///< any SVG colour, "#1b9e77"
  Style style = Style::solid;
  std::vector<std::pair<double, double>> points;
};

struct Plot {
  std::string title, x_label, y_label;
  std::vector<Series> series;
};

/// The chart as an SVG document; ranges are taken from the data (rounded out to nice ticks).
[[nodiscard]] std::string render_svg(const Plot& plot);

}  // namespace tillsim::report
