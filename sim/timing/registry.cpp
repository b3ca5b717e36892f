// The registry of time models; the built-ins are registered here, in one place. Kinds are only
// ever added, and a lookup copies the factory under the lock, so a model is made outside it.
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "tillsim/timing/time_model.hpp"

namespace tillsim::timing {

namespace detail {
std::unique_ptr<TimeModel> make_paper(const TimeModelDef&, const vehicle::TractorDef&, const vehicle::ImplementDef&);
std::unique_ptr<TimeModel> make_kinematic(const TimeModelDef&, const vehicle::TractorDef&, const vehicle::ImplementDef&);
}  // namespace detail

namespace {

struct Registry {
  std::mutex mutex;
  std::vector<std::pair<std::string, TimeModelFactory>> kinds;

  Registry() {
    kinds.emplace_back("paper", detail::make_paper);
    kinds.emplace_back("kinematic", detail::make_kinematic);
  }
  static Registry& get() {
    static Registry r;
    return r;
  }
};

}  // namespace

void register_time_model(const std::string& kind, TimeModelFactory make) {
  if (kind.empty() || kind.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
    throw std::invalid_argument(fmt::format("register_time_model: '{}' is not a name of lower-case letters, digits and '_'", kind));
  if (!make) throw std::invalid_argument(fmt::format("register_time_model: '{}' has no factory", kind));
  Registry& r = Registry::get();
  const std::lock_guard lock(r.mutex);
  for (const auto& [name, f] : r.kinds)
    if (name == kind) throw std::invalid_argument(fmt::format("register_time_model: '{}' is registered already", kind));
  r.kinds.emplace_back(kind, std::move(make));
}

std::unique_ptr<TimeModel> make_time_model(const TimeModelDef& def, const vehicle::TractorDef& tractor,
                                           const vehicle::ImplementDef& implement) {
  TimeModelFactory make;
  {
    Registry& r = Registry::get();
    const std::lock_guard lock(r.mutex);
    for (const auto& [name, f] : r.kinds)
      if (name == def.kind) make = f;
  }
  if (!make) throw std::invalid_argument(fmt::format("unknown time model '{}'", def.kind));
  return make(def, tractor, implement);
}

std::vector<std::string> time_model_kinds() {
  Registry& r = Registry::get();
  const std::lock_guard lock(r.mutex);
  std::vector<std::string> out;
  for (const auto& [name, f] : r.kinds) out.push_back(name);
  return out;
}

}  // namespace tillsim::timing
