#include "tillsim/scenario/echo.hpp"

#include <variant>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "tillsim/core/hash.hpp"
#include "schema.hpp"
#include "tillsim/scenario/load.hpp"

namespace tillsim::scenario {

std::string echo_json(const Scenario& s) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& kv : flatten(s)) {
    // Nest dotted keys: "field.width_m" → {"field": {"width_m": …}}.
    nlohmann::ordered_json* node = &j;
    std::size_t start = 0;
    for (std::size_t dot; (dot = kv.key_path.find('.', start)) != std::string::npos; start = dot + 1)
      node = &(*node)[kv.key_path.substr(start, dot - start)];
    std::visit([&](const auto& v) { (*node)[kv.key_path.substr(start)] = v; }, kv.value);
  }
  // A fleet whole: each entry's count and the keys it sets, as the machine has them (SI units).
  if (!s.fleet.empty()) {
    auto& fleet = j["fleet"] = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < s.fleet.size(); ++k) {
      const auto& entry = s.fleet[k];
      nlohmann::ordered_json e = {{"count", entry.count}};
      const Scenario m = machine_scenario(s, k);
      for (const auto& [key, text] : entry.keys) {
        const std::string si = detail::Schema::get().leaf(key)->given_path();
        const auto dot = si.find('.');
        std::visit([&](const auto& v) { e[si.substr(0, dot)][si.substr(dot + 1)] = v; }, detail::Schema::get().leaf(si)->get(m));
      }
      fleet.push_back(std::move(e));
    }
  }
  return j.dump();
}

std::string scenario_hash(const Scenario& s) { return fmt::format("{:016x}", core::fnv1a64(echo_json(s))); }

}  // namespace tillsim::scenario
