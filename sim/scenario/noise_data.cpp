#include "noise_data.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "tillsim/core/io.hpp"
#include "tillsim/timing/calibrate.hpp"

namespace tillsim::scenario::detail {

std::vector<core::KeyProblem> read_noise_data(Scenario& s, const std::string& scenario_file) {
  auto& d = s.time_model.stochastic;
  std::filesystem::path path(d.data);
  if (path.is_relative()) path = std::filesystem::path(scenario_file).parent_path() / path;
  std::vector<core::KeyProblem> problems;
  try {
    d.measurements = timing::parse_measurements(core::read_input_file(path), path.string());
    if (d.measurements.empty()) problems.push_back({kNoiseDataKey, fmt::format("{}: holds no measurements", path.string())});
  } catch (const core::InputError& e) {
    for (const auto& diag : e.diagnostics()) problems.push_back({kNoiseDataKey, diag.str()});
  } catch (const std::exception& e) {
    problems.push_back({kNoiseDataKey, e.what()});
  }
  return problems;
}

}  // namespace tillsim::scenario::detail
