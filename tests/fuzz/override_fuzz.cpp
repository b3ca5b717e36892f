// Harness: `--set KEY=VALUE` arguments, one a line, parsed as the CLI parses them and applied to a
// shipped scenario, which is then run as the scenario harness runs it.
#include <vector>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tillsim;
  if (size > fuzz::kMaxInputBytes) return 0;
  fuzz::expect_documented_errors([&] {
    std::vector<scenario::Override> overrides;
    for (const auto line : fuzz::lines_of(fuzz::text_of(data, size))) overrides.push_back(scenario::parse_override(line));
    const scenario::Scenario s = scenario::load_string(fuzz::kOverrideBase, "base.yaml", overrides);
    fuzz::run_scenario(s, "base.yaml");
  });
  return 0;
}
