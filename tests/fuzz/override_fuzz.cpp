// Harness: `--set KEY=VALUE` arguments, one a line, parsed as the CLI parses them and applied to a
// shipped scenario, which is then run as the scenario harness runs it.
#include <vector>

#include "fuzz_support.hpp"

namespace {
/// The paper's setting on a small field; the overrides change any key of it.
constexpr std::string_view kBase = R"(schema_version: 1
name: override base
field: {length_m: 100, width_m: 50, headland_m: 7}
plan: {peripheral: best}
)";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tillsim;
  if (size > fuzz::kMaxInputBytes) return 0;
  fuzz::expect_documented_errors([&] {
    std::vector<scenario::Override> overrides;
    std::string_view rest = fuzz::text_of(data, size);
    while (!rest.empty()) {
      const auto end = rest.find('\n');
      overrides.push_back(scenario::parse_override(rest.substr(0, end)));
      rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);
    }
    const scenario::Scenario s = scenario::load_string(kBase, "base.yaml", overrides);
    fuzz::run_scenario(s, "base.yaml");
  });
  return 0;
}
