#pragma once
/// Every subcommand registers itself on the app and returns the function that runs it
/// (after a successful parse) and yields the exit code.

#include <functional>

#include <CLI/CLI.hpp>

namespace tillsim::cli {

using Runner = std::function<int()>;

/// `tillsim closed-form`: the paper's closed-form model for one field.
Runner add_closed_form(CLI::App& app);
/// `tillsim table1`: Table 1 of the paper, printed against regenerated.
Runner add_table1(CLI::App& app);
/// `tillsim run`: a scenario through the discrete-event engine.
Runner add_run(CLI::App& app);
/// `tillsim report`: a scenario run and written as one HTML page.
Runner add_report(CLI::App& app);
/// `tillsim validate`: scenario files checked without running them.
Runner add_validate(CLI::App& app);
/// `tillsim turn`: one turn's path and measures.
Runner add_turn(CLI::App& app);
/// `tillsim calibrate`: the paper's measurements fitted.
Runner add_calibrate(CLI::App& app);
/// `tillsim headland`: the smallest headland in which a turn fits.
Runner add_headland(CLI::App& app);
/// `tillsim sweep`: every point of a sweep file.
Runner add_sweep(CLI::App& app);
/// `tillsim merge`: the parts of a sharded sweep joined.
Runner add_merge(CLI::App& app);
/// `tillsim figures`: the paper's figures regenerated.
Runner add_figures(CLI::App& app);
/// `tillsim plot`: a chart of a sweep's result.
Runner add_plot(CLI::App& app);
/// `tillsim rotary`: the rotary tiller of seed 001 for one setting.
Runner add_rotary(CLI::App& app);
/// `tillsim soil-movement`: the soil transfer matrix from KCl/EC data (seed 002).
Runner add_soil_movement(CLI::App& app);
/// `tillsim sieve-fit`: sieve data fitted to the clod-size laws of seed 002.
Runner add_sieve_fit(CLI::App& app);
/// `tillsim sampler-bias`: the sampler and separator cutting bias of seed 002 §3.2.
Runner add_sampler_bias(CLI::App& app);

}  // namespace tillsim::cli
