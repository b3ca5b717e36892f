// Harness: a CSV as `tillsim plot` reads it (report::read_text_table of its file, keeping the
// columns the chart reads), then the charts the command draws of it: the first column against the
// next two, the second by the third where the first holds its first row's value, and a heatmap of
// the first three, each rendered to SVG. Every position the SVG gives must be a finite number,
// and every warning must say something. (Not through PNG: librsvg costs tens of milliseconds an
// input, is not instrumented, and renders what the SVG checked here says.)
#include <cstdlib>
#include <vector>

#include "fuzz_support.hpp"
#include "tillsim/report/table_plot.hpp"

namespace {

using namespace tillsim;

/// Every number of a position attribute (cx="…", points="x,y …") is finite; the data's text never
/// holds `="` (markup_escape writes a quote as &quot;), so only the chart's own attributes match.
void require_finite_positions(const std::string& svg) {
  for (const char* name : {" cx=\"", " cy=\"", " x=\"", " y=\"", " x1=\"", " y1=\"", " x2=\"", " y2=\"", " width=\"", " height=\"",
                           " points=\""}) {
    const std::string_view key = name;
    for (auto at = svg.find(key); at != std::string::npos; at = svg.find(key, at + 1)) {
      const std::size_t begin = at + key.size(), end = svg.find('"', begin);
      fuzz::require(end != std::string::npos, "an attribute without its closing quote");
      const std::string value = svg.substr(begin, end - begin);
      const char* p = value.c_str();
      while (*p != '\0') {
        char* next = nullptr;
        const double v = std::strtod(p, &next);
        fuzz::require(next != p && std::isfinite(v), "a position that is not a finite number");
        p = next;
        while (*p == ',' || *p == ' ') ++p;
      }
    }
  }
}

void require_warnings_say_something(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) fuzz::require(!w.empty(), "an empty warning");
}

/// The chart of `spec`, read as the command reads it.
void line_chart(const std::string& path, const report::TablePlotSpec& spec) {
  fuzz::expect_documented_errors([&] {
    const report::TextTable t = report::read_text_table(path, report::columns_read(spec));
    std::vector<std::string> warnings;
    const report::Plot p = report::table_plot(t, spec, warnings);
    require_warnings_say_something(warnings);
    fuzz::require(!p.series.empty() && p.series.size() <= report::kMaxChartLines, "a chart of no lines, or more than it draws");
    for (const auto& s : p.series)
      for (const auto& [x, y] : s.points) fuzz::require(std::isfinite(x) && std::isfinite(y), "a point that is not finite");
    require_finite_positions(report::render_svg(p));
  });
}

void heatmap(const std::string& path, const report::TableHeatmapSpec& spec) {
  fuzz::expect_documented_errors([&] {
    const report::TextTable t = report::read_text_table(path, report::columns_read(spec));
    std::vector<std::string> warnings;
    const report::Heatmap m = report::table_heatmap(t, spec, warnings);
    require_warnings_say_something(warnings);
    fuzz::require(m.z.size() == m.xs.size() * m.ys.size() && m.z.size() <= report::kMaxHeatmapCells, "a grid of the wrong size");
    require_finite_positions(report::render_heatmap_svg(m));
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > fuzz::kMaxInputBytes) return 0;
  const std::string path = fuzz::scratch_file("plot", "sweep.csv", fuzz::text_of(data, size));
  // The header's names, as a user reads them before choosing the columns (all of them read).
  std::vector<std::string> names;
  std::string first_value;
  fuzz::expect_documented_errors([&] {
    const report::TextTable all = report::read_text_table(path);
    fuzz::require(all.width == all.columns.size() && all.ends.size() == all.rows() * all.width, "cells not one per column a row");
    names = all.columns;
    if (all.rows() > 0) first_value = std::string(all.cell(0, 0));
  });
  if (names.empty()) return 0;
  auto name = [&](std::size_t i) { return names[i % names.size()]; };
  line_chart(path, {name(0), {name(1), name(2)}, "", {}, ""});
  line_chart(path, {name(1), {name(2)}, name(2 + names.size() / 2), {{name(0), first_value}}, "a title"});
  heatmap(path, {name(0), name(1), name(2), {}, ""});
  return 0;
}
