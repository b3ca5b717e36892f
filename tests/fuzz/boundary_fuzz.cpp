// Harness: a field's boundary, as a scenario gives it. The first byte chooses the form the rest
// takes: 'm' a field.boundary_m list (YAML), 'g' a GeoJSON file, 'w' a polygon in WKT in a CSV
// file (GDAL's CSV driver reads its WKT column), 'k' a line of more field keys (YAML, such as
// `boundary_feature: a` or `crs: EPSG:3857`) and then a GeoJSON file; anything else is skipped.
// The scenario is loaded as `tillsim run` loads it and, when valid, its warnings are made and it
// is simulated and reported.
#include <algorithm>

#include "fuzz_support.hpp"

namespace {
std::string scratch(const char* name, std::string_view text) { return tillsim::fuzz::scratch_file("boundary", name, text); }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tillsim;
  if (size < 1 || size > tillsim::fuzz::kMaxInputBytes) return 0;
  const char form = static_cast<char>(data[0]);
  const std::string_view rest = fuzz::text_of(data + 1, size - 1);
  std::string field;
  if (form == 'm') {
    field = "  boundary_m: " + std::string(rest) + "\n";
  } else if (form == 'g') {
    field = "  boundary_file: " + scratch("b.geojson", rest) + "\n";
  } else if (form == 'w') {
    field = "  boundary_file: " + scratch("b.csv", "id,WKT\n1,\"" + std::string(rest) + "\"\n") + "\n";
  } else if (form == 'k') {
    const auto eol = std::min(rest.find('\n'), rest.size());
    field = "  " + std::string(rest.substr(0, eol)) + "\n  boundary_file: " + scratch("b.geojson", rest.substr(std::min(eol + 1, rest.size()))) +
            "\n";
  } else {
    return 0;
  }
  // One method: the boundary is what is fuzzed here (the scenario harness fuzzes the methods); the
  // load plans every method it is asked for, and `best` made a 1000-vertex circle of the corpus
  // take 41 s under the sanitizers.
  const std::string yaml = "schema_version: 1\nfield:\n  headland_m: 7\n" + field +
                           "tractor: {min_turn_radius_m: 2.65}\nimplement: {width_m: 0.7}\nplan: {peripheral: semi_continuous}\n";
  fuzz::expect_documented_errors([&] {
    const scenario::Scenario s = scenario::load_string(yaml, "fuzz.yaml");
    fuzz::require(s.field.boundary_m.size() >= 3, "a boundary field loaded without its boundary");
    for (const auto& w : scenario::warnings(s)) fuzz::require(w.rfind("warning: ", 0) == 0, "a warning that does not say it is one");
    fuzz::run_scenario(s, "fuzz.yaml");
  });
  return 0;
}
