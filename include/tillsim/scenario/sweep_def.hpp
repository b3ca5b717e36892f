#pragma once
/// A sweep: a base scenario and the axes to vary, filled from YAML by scenario::load_sweep_file
/// (docs/sweeps.md). Points are the Cartesian product of the axes, the first axis slowest; point i
/// of P is the same point in every run, shard and process.

#include <cstdint>
#include <string>
#include <vector>

#include "tillsim/scenario/scenario.hpp"

namespace tillsim::scenario {

/// The axes that are not scenario keys: the field's L/W ratio and its area (in m² or in ha, one
/// of the two), from which field.width_m = √(A / ratio) and field.length_m = ratio · W follow.
inline constexpr const char* kRatioAxis = "ratio";
inline constexpr const char* kAreaAxis = "area_m2";
inline constexpr const char* kAreaHaAxis = "area_ha";

/// The most points a sweep holds (the product of its axes' sizes).
inline constexpr std::uint64_t kMaxSweepPoints = 100'000'000;

/// One axis: a key (a scenario key path, `ratio`, `area_m2` or `area_ha`) and its values as the scenario
/// would read them (ranges are expanded to the shortest text that reads back the same number).
struct Axis {
  std::string key;
  std::vector<std::string> values;
};

/// Output groups a sweep can keep, in the order their columns appear.
inline constexpr const char* kOutputGroups[] = {"totals", "breakdown", "closed_form", "efficiency", "methods", "clearance", "replications"};

struct SweepDef {
  int schema_version = 1;
  std::string name;
  std::string file;           ///< the sweep file as given
  std::string scenario_path;  ///< the base scenario, resolved against the sweep file's folder; empty: defaults
  Scenario base;              ///< the base scenario with `set` applied
  std::vector<Axis> axes;
  std::vector<std::string> outputs;  ///< groups, in kOutputGroups order
  [[nodiscard]] std::uint64_t points() const {
    std::uint64_t n = 1;
    for (const auto& a : axes) n *= a.values.size();
    return n;
  }
};

}  // namespace tillsim::scenario
