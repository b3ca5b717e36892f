#pragma once
// Internal to the report module: the rotary tiller's block of summary.json and of the readable
// summary (sim/report/rotary_report.cpp). Null / empty for a plow.
#include <string>

#include <nlohmann/json.hpp>

#include "tillsim/run/run.hpp"
#include "tillsim/scenario/scenario.hpp"

namespace tillsim::report::detail {

[[nodiscard]] nlohmann::ordered_json rotary_json(const run::MethodResult& m);
[[nodiscard]] std::string rotary_text(const run::MethodResult& m);
/// One tiller's outcome (a fleet machine's, over the jobs it worked).
[[nodiscard]] nlohmann::ordered_json rotary_json(const run::RotaryOutcome& o);
[[nodiscard]] std::string rotary_text(const run::RotaryOutcome& o);

}  // namespace tillsim::report::detail
