// tillsim: discrete-event field-operation simulator for tractor tillage (command-line front end).
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli_support.hpp"
#include "commands.hpp"
#include "tillsim/core/memory.hpp"
#include "tillsim/core/diagnostic.hpp"
#include "tillsim/core/version.hpp"

int main(int argc, char** argv) {
  tillsim::core::keep_freed_memory();
  using namespace tillsim;
  CLI::App app{"tillsim: discrete-event simulator of tractor tillage and the closed-form model of Ong & Lee"};
  app.set_version_flag("--version", std::string(core::version()));
  app.require_subcommand(1);
  app.footer("Exit codes: 0 success, 1 runtime failure, 2 usage error, 3 invalid input file (docs/cli.md).");

  std::vector<std::pair<CLI::App*, cli::Runner>> subcommands;
  auto add = [&](cli::Runner (*reg)(CLI::App&)) {
    cli::Runner run = reg(app);
    subcommands.emplace_back(app.get_subcommands({}).back(), std::move(run));
  };
  add(cli::add_run);
  add(cli::add_validate);
  add(cli::add_turn);
  add(cli::add_calibrate);
  add(cli::add_headland);
  add(cli::add_closed_form);
  add(cli::add_table1);
  add(cli::add_sweep);
  add(cli::add_merge);
  add(cli::add_figures);
  add(cli::add_rotary);
  add(cli::add_soil_movement);
  add(cli::add_sieve_fit);
  add(cli::add_sampler_bias);

  // One line per usage error, naming the program (CLI11 adds a "Run with --help" line by default).
  app.failure_message([](const CLI::App*, const CLI::Error& e) { return std::string("tillsim: ") + e.what() + "\n"; });
  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const auto& [sub, run] : subcommands) {
      known |= sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      fmt::print(stderr, "tillsim: unknown subcommand '{}' (subcommands: {})\n", argv[1], names);
      return cli::kUsageError;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);  // prints help, the version or the error
    return rc == 0 ? cli::kOk : cli::kUsageError;
  }
  for (auto& [sub, run] : subcommands) {
    if (!sub->parsed()) continue;
    try {
      return run();
    } catch (const core::UsageError& e) {
      fmt::print(stderr, "{}\n", e.what());
      return cli::kUsageError;
    } catch (const core::InputError& e) {
      for (const auto& d : e.diagnostics()) fmt::print(stderr, "{}\n", d.str());
      return cli::kInputError;
    } catch (const std::exception& e) {
      fmt::print(stderr, "tillsim {}: error: {}\n", sub->get_name(), e.what());
      return cli::kRuntimeError;
    }
  }
  return cli::kUsageError;  // unreachable: require_subcommand(1)
}
