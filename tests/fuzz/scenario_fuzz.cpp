// Harness: a scenario file, loaded as `tillsim run` loads it, then planned, simulated and reported
// with the clearance off and on.
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tillsim;
  if (size > fuzz::kMaxInputBytes) return 0;
  fuzz::expect_documented_errors([&] {
    const scenario::Scenario s = scenario::load_string(fuzz::text_of(data, size), "fuzz.yaml");
    fuzz::run_scenario(s, "fuzz.yaml");
  });
  return 0;
}
