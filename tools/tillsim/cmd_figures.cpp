// `tillsim figures`: the paper's Figs. 6, 16, 17, 18 and 19 regenerated as SVG.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "commands.hpp"
#include "tillsim/core/io.hpp"
#include "tillsim/report/figures.hpp"

namespace tillsim::cli {
namespace {

int run(const std::string& out_dir) {
  std::filesystem::create_directories(out_dir);
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  for (const auto& f : report::paper_figures())
    files.emplace_back(std::filesystem::path(out_dir) / f.file, report::render_svg(f.plot));
  core::write_files_atomically(files);
  for (const auto& [path, text] : files) fmt::print("wrote {}\n", path.string());
  return kOk;
}

}  // namespace

Runner add_figures(CLI::App& app) {
  auto out = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("figures", "The paper's Figs. 6, 16, 17, 18 and 19: formula lines and simulated points");
  sub->add_option("--out", *out, "Folder for fig06.svg, fig16.svg, fig17.svg, fig18.svg and fig19.svg")->required()->type_name("DIR");
  return [out] { return run(*out); };
}

}  // namespace tillsim::cli
