#pragma once
/// tillsim's command line as a library function, so that a program (or a test, in-process) can
/// run any subcommand: tillsim::cli::main({"tillsim", "run", "scenario.yaml"}).

#include <string>
#include <vector>

namespace tillsim::cli {

/// Runs the command line `args` (args[0] is the program's name) and returns its exit code
/// (0 success, 1 runtime failure, 2 usage error, 3 invalid input file, 4 a check the scenario makes
/// an error failed). Writes to standard output and standard error as the tillsim program does.
int main(const std::vector<std::string>& args);

}  // namespace tillsim::cli
