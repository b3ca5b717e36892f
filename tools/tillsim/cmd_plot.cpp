// `tillsim plot`: a chart of a sweep's result (any CSV whose first record names its columns).
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "commands.hpp"
#include "tillsim/core/diagnostic.hpp"
#include "tillsim/core/io.hpp"
#include "tillsim/report/table_plot.hpp"

namespace tillsim::cli {
namespace {

struct PlotOptions {
  std::string csv, x, by, z, out, title;
  std::vector<std::string> y, where;
  bool heatmap = false;
  int width_px = kChartWidthPx;
};

int run(const PlotOptions& o) {
  report::TablePlotSpec spec;
  spec.x = o.x;
  spec.by = o.by;
  spec.title = o.title;
  for (const auto& y : o.y)  // CLI11 split "a,b"; an empty item ("a,,b") names nothing
    if (!y.empty()) spec.y.push_back(y);
  for (const auto& w : o.where) {
    const auto eq = w.find('=');
    if (eq == std::string::npos || eq == 0)
      throw core::UsageError(fmt::format("--where {}: expected COLUMN=VALUE", w));
    spec.where.emplace_back(w.substr(0, eq), w.substr(eq + 1));
  }
  if (spec.y.empty()) throw core::UsageError("--y: name at least one column");
  if (o.heatmap && (o.z.empty() || spec.y.size() != 1 || !o.by.empty()))
    throw core::UsageError("--heatmap: give one --y column and the --z column its cells are coloured by (no --by)");
  if (!o.heatmap && !o.z.empty()) throw core::UsageError("--z: colours the cells of a --heatmap");
  const report::TableHeatmapSpec map_spec{spec.x, spec.y.front(), o.z, spec.where, spec.title};
  // Only the columns the chart reads are kept: a million rows of a wide sweep cost those cells alone.
  const report::TextTable table = report::read_text_table(o.csv, o.heatmap ? report::columns_read(map_spec) : report::columns_read(spec));
  std::vector<std::string> warnings;
  struct Warn {  // printed whether the chart is drawn or refused: they may say why nothing is left
    const std::vector<std::string>& lines;
    ~Warn() {
      for (const auto& w : lines) fmt::print(stderr, "tillsim plot: warning: {}\n", w);
    }
  } warn{warnings};
  const std::string svg = o.heatmap ? report::render_heatmap_svg(report::table_heatmap(table, map_spec, warnings))
                                    : report::render_svg(report::table_plot(table, spec, warnings));
  core::write_file_atomically(o.out, chart_file(o.out, svg, o.width_px));
  fmt::print("wrote {}\n", o.out);
  return kOk;
}

}  // namespace

Runner add_plot(CLI::App& app) {
  auto o = std::make_shared<PlotOptions>();
  CLI::App* sub = app.add_subcommand("plot", "A chart of a sweep's result: y columns against an x column, a line per group, or a --heatmap");
  sub->add_option("csv", o->csv, "The CSV (a sweep's --out)")->required()->check(input_path())->type_name("SWEEP.csv");
  sub->add_option("--x", o->x, "The column along the x axis")->required()->type_name("COL");
  sub->add_option("--y", o->y, "The column(s) along the y axis, one line each (a,b or repeated)")
      ->required()
      ->delimiter(',')
      ->type_name("COL");
  sub->add_option("--by", o->by, "One line per value of this column")->type_name("COL");
  sub->add_option("--where", o->where, "Only the rows whose COL is VALUE (repeatable)")->type_name("COL=VALUE");
  sub->add_flag("--heatmap", o->heatmap, "A grid over --x and --y coloured by --z (a two-axis sweep)");
  sub->add_option("--z", o->z, "The column that colours a --heatmap's cells")->type_name("COL");
  sub->add_option("--title", o->title, "The chart's title (default: the file and the columns)")->type_name("TEXT");
  sub->add_option("--out", o->out, "The chart: SVG, or PNG for a path ending in .png")->required()->check(chart_path())->type_name("FILE.svg|FILE.png");
  add_chart_width_option(sub, o->width_px);
  return [o] { return run(*o); };
}

}  // namespace tillsim::cli
