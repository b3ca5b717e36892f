// `tillsim figures`: the paper's Figs. 6, 16, 17, 18 and 19 regenerated as SVG (and PNG).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "commands.hpp"
#include "tillsim/core/io.hpp"
#include "tillsim/report/figures.hpp"
#include "tillsim/report/png.hpp"

namespace tillsim::cli {
namespace {

struct FiguresOptions {
  std::string out;
  bool png = false;
  int width_px = kChartWidthPx;
};

int run(const FiguresOptions& o) {
  if (o.png) require_png("--png");
  std::filesystem::create_directories(o.out);
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  for (const auto& f : report::paper_figures()) {
    auto path = std::filesystem::path(o.out) / f.file;
    std::string svg = report::render_svg(f.plot);
    if (o.png) files.emplace_back(std::filesystem::path(path).replace_extension(".png"), report::svg_to_png(svg, o.width_px));
    files.emplace_back(std::move(path), std::move(svg));
  }
  core::write_files_atomically(files);
  for (const auto& [path, text] : files) fmt::print("wrote {}\n", path.string());
  return kOk;
}

}  // namespace

Runner add_figures(CLI::App& app) {
  auto o = std::make_shared<FiguresOptions>();
  CLI::App* sub = app.add_subcommand("figures", "The paper's Figs. 6, 16, 17, 18 and 19: formula lines and simulated points");
  sub->add_option("--out", o->out, "Folder for fig06.svg, fig16.svg, fig17.svg, fig18.svg and fig19.svg")->required()->check(output_path({"", {}}))->type_name("DIR");
  sub->add_flag("--png", o->png, "Each figure as PNG too (fig06.png, …)");
  add_chart_width_option(sub, o->width_px);
  return [o] { return run(*o); };
}

}  // namespace tillsim::cli
