#include "tillsim/scenario/load.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "field_shape.hpp"
#include "schema.hpp"
#include "tillsim/plan/method.hpp"
#include "tillsim/plan/plan.hpp"
#include "tillsim/timing/time_model.hpp"
#include "tillsim/vehicle/rotary_tiller.hpp"

namespace tillsim::scenario {

std::vector<core::KeyProblem> derive(Scenario& s) {
  using vehicle::ImplementDef;
  // Reset what may have been derived before (a sweep or an override changed a key since).
  const ImplementDef defaults;
  if (!was_given(s, &ImplementDef::speed_m_s)) s.implement.speed_m_s = defaults.speed_m_s;
  if (!was_given(s, &ImplementDef::rotor_rpm)) s.implement.rotor_rpm = defaults.rotor_rpm;
  if (!was_given(s, &ImplementDef::pitch_m)) s.implement.pitch_m = defaults.pitch_m;
  if (!was_given(s, &timing::TimeModelDef::kind))
    s.time_model.kind = vehicle::is_rotary(s.implement) ? "kinematic" : timing::TimeModelDef{}.kind;
  // A speed that defaults to another follows it unless given.
  if (!was_given(s, &vehicle::TractorDef::reverse_turn_speed_m_s)) s.tractor.reverse_turn_speed_m_s = s.tractor.reverse_speed_m_s;
  std::vector<core::KeyProblem> shape;
  detail::derive_shape(s, shape);
  auto problems = vehicle::resolve_rotary(s.implement, given_key(s));
  // The soil is read only by a rotary tiller's soil outcomes.
  if (!vehicle::is_rotary(s.implement) && was_given(s, &field::FieldDef::soil))
    problems.push_back({core::Subject::of(&field::FieldDef::soil), "is read only for a rotary tiller (implement.kind: rotary_tiller)"});
  auto out = key_problems(problems);
  out.insert(out.begin(), shape.begin(), shape.end());
  return out;
}

namespace {

/// The replications: asked for by their count, of whole operations, and within the work limit.
std::vector<core::Problem> check_stochastic(const Scenario& s, const plan::PlanInput& in) {
  const auto& d = s.time_model.stochastic;
  const auto member = [](const char* path) { return detail::Schema::get().leaf(path)->subject; };
  std::vector<core::Problem> out;
  if (!d.on()) {
    for (const char* key : {"time_model.stochastic.seed", "time_model.stochastic.distribution", "time_model.stochastic.data"})
      if (const auto m = member(key); s.given.count(m)) out.push_back({m, "means nothing without time_model.stochastic.replications"});
    return out;
  }
  const auto count = member("time_model.stochastic.replications");
  if (s.accounting == plan::Accounting::fractional)
    out.push_back({count, "cannot replicate fractional accounting: it prices a real number of each manoeuvre, and a draw "
                          "is of one manoeuvre; use accounting: discrete"});
  // Every replication drives every operation of every method once more.
  constexpr double kMaxDraws = 1e9;
  const double methods = s.plan.peripheral == plan::kBest ? static_cast<double>(plan::methods().size()) : 1.0;
  const double work = d.replications * plan::estimated_operations(in) * methods;
  if (work > kMaxDraws)
    out.push_back({count, fmt::format("{} replications of about {:.3g} operations ({:g} methods) is {:.3g} operation times, more "
                                      "than the {:.0e} a run may draw: ask for fewer",
                                      d.replications, plan::estimated_operations(in), methods, work, kMaxDraws)});
  return out;
}

/// A fleet: machines that can work the same lands, on a field the fleet planner knows.
std::vector<core::KeyProblem> check_fleet(const Scenario& s) {
  std::vector<core::KeyProblem> out;
  if (s.fleet.empty()) return out;
  if (field::is_polygon(s.field))
    out.push_back({"fleet", "is planned on rectangular fields only; a field of another shape is worked by one machine"});
  if (s.accounting == plan::Accounting::fractional)
    out.push_back({"fleet", "cannot share fractional accounting's real numbers of passes among machines; use accounting: discrete"});
  if (s.time_model.stochastic.on())
    out.push_back({"fleet", "a fleet's replications are not built yet: run the fleet without time_model.stochastic, or "
                            "one machine with it"});
  const auto all = machines(s, &out);
  for (std::size_t i = 1; i < all.size(); ++i)
    if (all[i].implement.width_m != all[0].implement.width_m) {
      out.push_back({fmt::format("fleet[{}].implement.width_m", all[i].entry),
                     fmt::format("is {:g} m, and fleet[{}]'s {:g} m: the machines of a fleet work the same lands of "
                                 "round(w/b) passes, so they share one working width",
                                 all[i].implement.width_m, all[0].entry, all[0].implement.width_m)});
      break;
    }
  return out;
}

/// `plan.driving_angle_deg: best`: the search plans the field at every angle it tries, a bound on
/// which is checked before it starts.
std::vector<core::KeyProblem> check_angle_search(const Scenario& s, const plan::PlanInput& in) {
  if (!s.plan.driving_angle_best) return {};
  const std::size_t methods = s.plan.peripheral == plan::kBest ? plan::methods().size() : 1;
  const double work = plan::estimated_angle_search_work(in, methods);
  if (work <= plan::kMaxAngleSearchWork) return {};
  const std::size_t vertices = s.field.boundary_m.size();
  return {{"plan.driving_angle_deg",
           fmt::format("is best, which plans the field at up to {} angles, {} method{} twice at each: about {:.3g} operations' work "
                       "for this boundary of {} vertices (its planner cuts every line of passes against every vertex), more "
                       "than the {:.3g} the search may take; give plan.driving_angle_deg an angle (left out, the passes run "
                       "along the longest edge), or simplify the boundary to fewer vertices",
                       plan::kDrivingAnglesTried, methods, methods == 1 ? "" : "s", work, vertices, plan::kMaxAngleSearchWork)}};
}

}  // namespace

std::vector<core::KeyProblem> key_problems(const Scenario& s, const std::vector<core::Problem>& problems) {
  auto out = key_problems(problems);
  if (!s.field.boundary_file.empty())
    for (auto& p : out)
      if (p.key_path == "field.boundary_m") p.key_path = "field.boundary_file";
  return out;
}

Scenario machine_scenario(const Scenario& s, std::size_t entry, std::vector<core::KeyProblem>* problems) {
  Scenario m = s;
  m.fleet.clear();
  std::vector<core::KeyProblem> found;
  for (const auto& [key, text] : s.fleet[entry].keys)
    if (const std::string why = set_key(m, key, text); !why.empty()) found.push_back({key, why});
  for (auto& p : derive(m))
    if (p.key_path.rfind("tractor.", 0) == 0 || p.key_path.rfind("implement.", 0) == 0) found.push_back(std::move(p));
  if (problems)
    for (auto& p : found) problems->push_back({fmt::format("fleet[{}].{}", entry, p.key_path), p.message});
  return m;
}

std::vector<Machine> machines(const Scenario& s, std::vector<core::KeyProblem>* problems) {
  if (s.fleet.empty()) return {Machine{0, 0, s.tractor, s.implement}};
  std::vector<Machine> out;
  for (std::size_t e = 0; e < s.fleet.size(); ++e) {
    const Scenario m = machine_scenario(s, e, problems);
    for (int c = 0; c < s.fleet[e].count; ++c) out.push_back({static_cast<int>(e), c, m.tractor, m.implement});
  }
  return out;
}

std::vector<core::KeyProblem> check(const Scenario& s) {
  std::unique_ptr<timing::TimeModel> model;
  try {
    model = timing::make_time_model(s.time_model, s.tractor, s.implement);
  } catch (const std::invalid_argument& e) {
    return key_problems({{core::Subject::of(&timing::TimeModelDef::kind), e.what()}});
  }
  // The physical corner distance is a paper measure: a model that prices corners by their paths
  // would silently give the same times both ways.
  if (s.plan.corner_distance == plan::CornerDistance::physical && !model->reads_paper_measures())
    return key_problems({{core::Subject::of(&plan::PlanDef::corner_distance),
                          fmt::format("physical sets the corner distance the paper's regressions read (yc = d_k + r); the {} "
                                      "time model prices each corner by its path, which is the same either way: use "
                                      "time_model.kind: paper, or leave corner_distance at headland",
                                      s.time_model.kind)}});
  if (auto fleet = check_fleet(s); !fleet.empty()) return fleet;
  const plan::PlanInput in{s.field, s.tractor, s.implement, s.plan, s.accounting, s.clearance.margin_m};
  if (auto stochastic = check_stochastic(s, in); !stochastic.empty()) return key_problems(stochastic);
  if (auto geometry = plan::check_geometry(in); !geometry.empty()) return key_problems(s, geometry);
  if (auto search = check_angle_search(s, in); !search.empty()) return search;
  auto problems = key_problems(s, plan::check_methods(in, *model));
  // Several methods that cannot work the field (`best`): by key, each message once.
  if (problems.size() > 1) {
    std::stable_sort(problems.begin(), problems.end(), [](const auto& a, const auto& b) { return a.key_path < b.key_path; });
    problems.erase(std::unique(problems.begin(), problems.end(), [](const auto& a, const auto& b) { return a.message == b.message; }),
                   problems.end());
  }
  return problems;
}

std::string unread_keys_warning(const Scenario& s, const std::vector<std::string>& more_keys) {
  // What only one built-in model reads; a registered model's keys are its own business. The
  // measured regressions and V3 also set the closed form printed beside a run of either model, so
  // they are read under kinematic too; only the transfer speed is the paper model's alone.
  const auto read_by = [](const std::string& key) -> std::string_view {
    if (key == "time_model.transfer_speed_m_s") return "paper";
    static const std::vector<std::string_view> kinematic{
        "tractor.travel_speed_m_s", "tractor.turn_speed_m_s", "tractor.reverse_speed_m_s", "tractor.reverse_turn_speed_m_s",
        "tractor.cusp_s",           "tractor.lift_lower_s",   "tractor.working_arc_speed_m_s"};
    return std::find(kinematic.begin(), kinematic.end(), key) != kinematic.end() ? "kinematic" : "";
  };
  const std::string& kind = s.time_model.kind;
  if (kind != "paper" && kind != "kinematic") return {};
  auto keys = given_paths(s);
  for (const auto& k : more_keys) {
    // An axis of the kind (or of the implement, whose kind decides the default model) makes every
    // such key read at some point.
    if (k == "time_model.kind" || (k == "implement.kind" && !was_given(s, &timing::TimeModelDef::kind))) return {};
    const detail::Key* leaf = detail::Schema::get().leaf(k);
    keys.push_back(leaf ? leaf->given_path() : k);  // a key in km/h stands for its m/s key
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::string unread;
  std::string_view other;
  for (const auto& k : keys)
    if (const auto by = read_by(k); !by.empty() && by != kind) {
      unread += (unread.empty() ? "" : ", ") + k;
      other = by;
    }
  if (unread.empty()) return {};
  return fmt::format("warning: {} {} read only by the {} time model; this scenario's is {} (time_model.kind), so {} nothing",
                     unread, unread.find(',') == std::string::npos ? "is" : "are", other, kind,
                     unread.find(',') == std::string::npos ? "it changes" : "they change");
}

}  // namespace tillsim::scenario
