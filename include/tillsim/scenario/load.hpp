#pragma once
/// Loading scenarios from YAML. The only module that sees YAML (sim/scenario/yaml_loader.cpp is
/// the one file that includes yaml-cpp). Every problem of a file is reported at once, each as
/// FILE:LINE:COL: message naming the key.

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "tillsim/core/diagnostic.hpp"
#include "tillsim/scenario/scenario.hpp"

namespace tillsim::scenario {

/// One command-line override, `--set key.path=value`.
struct Override {
  std::string key_path;
  std::string value;
  std::string text;  ///< the argument as given, for messages
};

/// Parses "key.path=value"; throws core::UsageError ("--set X: expected key.path=value").
[[nodiscard]] Override parse_override(std::string_view text);

/// Reads and validates a scenario file, then applies the overrides in order.
/// Throws core::InputError with every problem of the file (the CLI exits 3), or core::UsageError
/// for a bad override, one line naming it:
///   --set field.widht_m=3: unknown key 'widht_m' (did you mean 'width_m'?)
[[nodiscard]] Scenario load_file(const std::string& path, const std::vector<Override>& overrides = {});
/// The same from text; `file_name` is used in diagnostics.
[[nodiscard]] Scenario load_string(std::string_view yaml, const std::string& file_name,
                                   const std::vector<Override>& overrides = {});

/// Checks across keys that no single key's range can express (W − 2l ≥ b, a turn policy that
/// cannot make the plan's intervals, ...), by key path. Empty when the scenario can run.
[[nodiscard]] std::vector<core::KeyProblem> check(const Scenario& s);

/// One key of the schema with its value: the scenario as run, in schema order.
struct KeyValue {
  std::string key_path;
  std::variant<double, int, std::string> value;
};
/// Every key of the schema (defaults included) with its value in `s`.
[[nodiscard]] std::vector<KeyValue> flatten(const Scenario& s);

}  // namespace tillsim::scenario
