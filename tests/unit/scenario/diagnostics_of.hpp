#pragma once
// Loading an invalid scenario in tests: every diagnostic, as printed (FILE:LINE:COL: message).
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tillsim/scenario/load.hpp"

namespace tillsim::scenario::testing {

inline std::vector<std::string> diagnostics(const std::string& yaml, const std::vector<Override>& overrides = {},
                                            const std::string& file = "s.yaml") {
  try {
    (void)load_string(yaml, file, overrides);
  } catch (const core::InputError& e) {
    std::vector<std::string> out;
    for (const auto& d : e.diagnostics()) out.push_back(d.str());
    return out;
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

/// The UsageError message of a load with overrides ("no UsageError" when it loads).
inline std::string usage_error(const std::string& yaml, const std::vector<std::string>& sets) {
  std::vector<Override> ov;
  for (const auto& s : sets) ov.push_back(parse_override(s));
  try {
    (void)load_string(yaml, "s.yaml", ov);
  } catch (const core::UsageError& e) {
    return e.what();
  }
  return "no UsageError";
}

/// Every diagnostic of an invalid sweep, as printed.
inline std::vector<std::string> sweep_diagnostics(const std::string& yaml, const std::string& file = "w.yaml") {
  try {
    (void)load_sweep_string(yaml, file);
  } catch (const core::InputError& e) {
    std::vector<std::string> out;
    for (const auto& d : e.diagnostics()) out.push_back(d.str());
    return out;
  }
  return {"no InputError"};
}

}  // namespace tillsim::scenario::testing
