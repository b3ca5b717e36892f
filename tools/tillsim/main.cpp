// tillsim: discrete-event field-operation simulator for tractor tillage.
#include <string>
#include <vector>

#include "cli.hpp"
#include "tillsim/core/memory.hpp"

int main(int argc, char** argv) {
  tillsim::core::keep_freed_memory();
  return tillsim::cli::main(std::vector<std::string>(argv, argv + argc));
}
