#include "tillsim/tillsim.hpp"

namespace tillsim {

Scenario load_scenario(const std::string& path, const std::vector<std::string>& set) {
  std::vector<scenario::Override> overrides;
  for (const auto& text : set) overrides.push_back(scenario::parse_override(text));
  try {
    return scenario::load_file(path, overrides);
  } catch (const core::InputError& e) {
    throw InputError(e);
  }
}

std::map<std::string, double> breakdown_s(const run::MethodResult& m) {
  std::map<std::string, double> out;
  for (int k = 0; k < route::kOpKinds; ++k) out[route::name(static_cast<route::OpKind>(k))] = m.time_by_kind_s[k];
  return out;
}

World::World(const Scenario& s, const run::Options& options) : world_(s, options) {}

bool World::step() {
  result_made_ = false;
  return world_.step();
}
void World::run() {
  result_made_ = false;
  world_.run();
}
double World::now_s() const { return world_.now_s(); }
bool World::done() const { return world_.done(); }

const Result& World::result() {
  if (result_made_) return result_;
  result_.detail = world_.result();
  result_.method = std::string(world_.method());
  result_.breakdown_s.clear();
  result_.total_s = 0.0;
  if (!result_.detail.methods.empty() && world_.done()) {
    const auto& m = result_.detail.result();
    result_.total_s = m.total_s;
    result_.breakdown_s = breakdown_s(m);
  }
  result_made_ = true;
  return result_;
}

}  // namespace tillsim
