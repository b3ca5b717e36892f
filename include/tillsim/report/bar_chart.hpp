#pragma once
/// A small deterministic SVG chart of horizontal stacked bars: one bar per item (a method), its
/// parts (the time breakdown) laid end to end, a legend over the bars and a value axis under them.

#include <optional>
#include <string>
#include <vector>

#include "tillsim/report/markup.hpp"

namespace tillsim::report {

struct BarChart {
  std::string title;
  std::string value_label;           ///< the value axis' title, with its unit: "time (s)"
  std::vector<std::string> bars;     ///< one label per bar, top to bottom
  std::vector<std::string> parts;    ///< the parts' names, in the legend and along each bar
  std::vector<std::string> colours;  ///< one SVG colour per part
  std::vector<std::vector<double>> values;  ///< values[bar][part], ≥ 0
  std::optional<std::size_t> marked;        ///< a bar whose label is drawn bold (the chosen method)
};

/// The chart as an SVG element (no XML declaration, so it can sit inline in HTML); each part of a
/// bar is a <rect class="part"> with data-bar, data-part and data-value, and a <title> tooltip.
[[nodiscard]] std::string stacked_bars_svg(const BarChart& chart);

}  // namespace tillsim::report
