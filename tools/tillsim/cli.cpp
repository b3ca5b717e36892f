// tillsim's command line as a library function: every subcommand, its parsing and exit codes.
#include "cli.hpp"

#include <cstdio>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli_support.hpp"
#include "commands.hpp"
#include "tillsim/core/diagnostic.hpp"
#include "tillsim/core/version.hpp"

namespace tillsim::cli {

int main(const std::vector<std::string>& args) {
  // Whoever called us reads the streams next (a test, in-process): everything written is out.
  struct Flush {
    ~Flush() {
      std::fflush(stdout);
      std::fflush(stderr);
    }
  } flush;
  // CLI11 reads argc/argv; the words stay alive in `args` for the whole call.
  std::vector<char*> argv_storage;
  for (const auto& a : args) argv_storage.push_back(const_cast<char*>(a.c_str()));
  argv_storage.push_back(nullptr);
  const int argc = static_cast<int>(args.size());
  char** argv = argv_storage.data();
  CLI::App app{"tillsim: discrete-event simulator of tractor tillage and the closed-form model of Ong & Lee"};
  app.set_version_flag("--version", std::string(core::version()));
  app.require_subcommand(1);
  app.footer("Exit codes: 0 success, 1 runtime failure, 2 usage error, 3 invalid input file (docs/cli.md).");

  std::vector<std::pair<CLI::App*, Runner>> subcommands;
  auto add = [&](Runner (*reg)(CLI::App&)) {
    Runner run = reg(app);
    subcommands.emplace_back(app.get_subcommands({}).back(), std::move(run));
  };
  add(add_run);
  add(add_report);
  add(add_validate);
  add(add_turn);
  add(add_calibrate);
  add(add_headland);
  add(add_closed_form);
  add(add_table1);
  add(add_sweep);
  add(add_merge);
  add(add_figures);
  add(add_plot);
  add(add_rotary);
  add(add_soil_movement);
  add(add_sieve_fit);
  add(add_sampler_bias);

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
      return kUsageError;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);  // prints help, the version or the error
    return rc == 0 ? kOk : kUsageError;
  }
  for (auto& [sub, run] : subcommands) {
    if (!sub->parsed()) continue;
    try {
      return run();
    } catch (const core::UsageError& e) {
      fmt::print(stderr, "{}\n", e.what());
      return kUsageError;
    } catch (const core::InputError& e) {
      for (const auto& d : e.diagnostics()) fmt::print(stderr, "{}\n", d.str());
      return kInputError;
    } catch (const std::exception& e) {
      fmt::print(stderr, "tillsim {}: error: {}\n", sub->get_name(), e.what());
      return kRuntimeError;
    }
  }
  return kUsageError;  // unreachable: require_subcommand(1)
}

}  // namespace tillsim::cli
