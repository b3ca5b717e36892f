#pragma once
/// What `tillsim run` and `tillsim report` share: the scenario loaded and settled as run loads it,
/// the output paths checked against it, and the exit code of a check the scenario makes an error.

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tillsim/run/run.hpp"
#include "tillsim/scenario/scenario.hpp"

namespace tillsim::cli {

/// An output file with the option that asks for it ("--svg map.svg").
using OutputPath = std::pair<std::string, std::filesystem::path>;

/// Two options on one file, or an output over the scenario file, are refused before any work (a
/// usage error, "tillsim COMMAND: ...").
void check_outputs(std::string_view command, const std::string& scenario_path, const std::vector<OutputPath>& outs);

struct Prepared {
  scenario::Scenario scenario;
  std::string hash;  ///< of the scenario as given, `best` driving angle included
};

/// The scenario with the overrides, a warning of keys its time model does not read, its hash, and
/// its driving angle settled (so that every output is drawn at the angle found).
[[nodiscard]] Prepared prepare(std::string_view command, const std::string& scenario_path, const std::vector<std::string>& sets,
                               unsigned jobs);

/// kCheckFailed, the reason printed, when clearance.mode is error and the chosen plan leaves the
/// field or does not fit; kOk otherwise.
[[nodiscard]] int clearance_exit(std::string_view command, const scenario::Scenario& s, const run::RunResult& result,
                                 const std::string& scenario_path);

}  // namespace tillsim::cli
