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

}  // namespace tillsim::scenario::testing
