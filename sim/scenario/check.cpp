#include "tillsim/scenario/load.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "field_shape.hpp"
#include "schema.hpp"
#include "tillsim/field/boundary_file.hpp"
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
  // On a field planned as a polygon, transfers are driven across it between cells, to the
  // headland and into lands: the paper's model prices them at the travel speed unless told. The
  // rectangle keeps the paper's accounting, whose transfers take no time.
  if (!was_given(s, &timing::TimeModelDef::transfer_speed_m_s))
    s.time_model.transfer_speed_m_s = field::is_polygon(s.field) ? s.tractor.travel_speed_m_s : timing::TimeModelDef{}.transfer_speed_m_s;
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

/// Problems each fleet entry's machine has, by entry: a problem of a key the entry gives is named
/// fleet[K].KEY; one every entry has alike is the scenario's, said once; any other is the entry's
/// (`fleet[K]: KEY: ...`), which is what differs.
std::vector<core::KeyProblem> by_entry(const Scenario& s, const std::vector<std::pair<std::size_t, core::Problem>>& found) {
  const auto gives = [&](std::size_t e, const std::string& key) {
    return std::any_of(s.fleet[e].keys.begin(), s.fleet[e].keys.end(), [&](const auto& kv) {
      const detail::Key* k = detail::Schema::get().leaf(kv.first);
      return k && k->given_path() == key;
    });
  };
  std::vector<core::KeyProblem> out;
  for (const auto& entry : found) {
    const std::size_t e = entry.first;
    const core::Problem& p = entry.second;
    const std::string key = scenario::key_path(p.subject);
    const std::string leaf = detail::Schema::get().leaf_path_of(p.subject);
    if (!key.empty() && gives(e, leaf.empty() ? key : leaf)) {
      out.push_back({fmt::format("fleet[{}].{}", e, key), p.message});
      continue;
    }
    const auto alike = [&](const auto& other) { return other.second.subject == p.subject && other.second.message == p.message; };
    const bool everyone = static_cast<std::size_t>(std::count_if(found.begin(), found.end(), alike)) == s.fleet.size();
    core::KeyProblem kp = everyone ? core::KeyProblem{key.empty() ? std::string("fleet") : key, p.message}
                                   : core::KeyProblem{fmt::format("fleet[{}]", e), key.empty() ? p.message : fmt::format("{}: {}", key, p.message)};
    if (std::none_of(out.begin(), out.end(), [&](const auto& o) { return o.key_path == kp.key_path && o.message == kp.message; }))
      out.push_back(std::move(kp));
  }
  return out;
}

/// What `run` asks of a fleet's machines, each as it runs (its tractor, implement and time model):
/// the sizes no plan can work, then a method that can plan the field for every machine with the
/// same lands (plan::check_methods of the machines), each problem named by the entry it is of.
std::vector<core::KeyProblem> check_fleet_methods(const Scenario& s, const plan::PlanInput& in) {
  std::vector<plan::PlanInput> ins;
  std::vector<std::unique_ptr<timing::TimeModel>> models;
  std::vector<std::pair<std::size_t, core::Problem>> found;
  for (std::size_t e = 0; e < s.fleet.size(); ++e) {
    const Scenario m = machine_scenario(s, e);
    plan::PlanInput pin = in;
    pin.tractor = m.tractor;
    pin.implement = m.implement;
    try {
      models.push_back(timing::make_time_model(m.time_model, m.tractor, m.implement));
    } catch (const std::invalid_argument& x) {
      found.emplace_back(e, core::Problem{core::Subject::of(&timing::TimeModelDef::kind), x.what()});
      continue;
    }
    for (auto& p : plan::check_geometry(pin)) found.emplace_back(e, std::move(p));
    ins.push_back(std::move(pin));
  }
  if (!found.empty()) return by_entry(s, found);
  std::vector<const timing::TimeModel*> priced;
  for (const auto& m : models) priced.push_back(m.get());
  for (auto& p : plan::check_methods(ins, priced)) found.emplace_back(p.machine, std::move(p.problem));
  return by_entry(s, found);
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
  if (s.fleet.empty()) return {Machine{0, 0, s.tractor, s.implement, s.time_model}};
  std::vector<Machine> out;
  for (std::size_t e = 0; e < s.fleet.size(); ++e) {
    const Scenario m = machine_scenario(s, e, problems);
    for (int c = 0; c < s.fleet[e].count; ++c) out.push_back({static_cast<int>(e), c, m.tractor, m.implement, m.time_model});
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
  // A fleet is run as its machines are, each with its own tractor, implement and time model.
  auto problems = s.fleet.empty() ? std::vector<core::KeyProblem>{} : check_fleet_methods(s, in);
  if (s.fleet.empty())
    if (auto geometry = plan::check_geometry(in); !geometry.empty()) return key_problems(s, geometry);
  if (problems.empty())
    if (auto search = check_angle_search(s, in); !search.empty()) return search;
  if (s.fleet.empty()) problems = key_problems(s, plan::check_methods(in, *model));
  // Several methods that cannot work the field (`best`): by key, each message once.
  if (problems.size() > 1) {
    std::stable_sort(problems.begin(), problems.end(), [](const auto& a, const auto& b) { return a.key_path < b.key_path; });
    problems.erase(std::unique(problems.begin(), problems.end(), [](const auto& a, const auto& b) { return a.message == b.message; }),
                   problems.end());
  }
  return problems;
}

namespace {

/// "warning: A, B are read only WHERE; this scenarioWHAT, so they change nothing" (WHAT: "'s
/// field is ...", " has ...").
std::string nothing_changed(const std::vector<std::string>& keys, std::string_view where, std::string_view what) {
  const bool one = keys.size() == 1;
  return fmt::format("warning: {} {} read only {}; this scenario{}, so {} nothing", detail::join(keys, ", "), one ? "is" : "are",
                     where, what, one ? "it changes" : "they change");
}

/// The keys the time model does not read but the other built-in model does; empty when an axis
/// (`more_keys`) makes every such key read at some point.
std::string unread_by_the_time_model(const Scenario& s, const std::vector<std::string>& keys, const std::vector<std::string>& more_keys) {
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
  // An axis of the kind (or of the implement, whose kind decides the default model) makes every
  // such key read at some point.
  for (const auto& k : more_keys)
    if (k == "time_model.kind" || (k == "implement.kind" && !was_given(s, &timing::TimeModelDef::kind))) return {};
  std::vector<std::string> unread;
  std::string_view other;
  for (const auto& k : keys)
    if (const auto by = read_by(k); !by.empty() && by != kind) {
      unread.push_back(k);
      other = by;
    }
  if (unread.empty()) return {};
  return nothing_changed(unread, fmt::format("by the {} time model", other), fmt::format("'s is {} (time_model.kind)", kind));
}

/// Keys that only some scenarios read: what reads them, and what this scenario is instead.
struct ReadOnlyWhere {
  std::vector<std::string_view> keys;
  std::string_view axis;  ///< a sweep axis of this key makes them read at some point (empty: none can)
  bool (*reads)(const Scenario&);
  std::string (*where)(const Scenario&);  ///< "with field.boundary_file (...)"
  std::string (*what)(const Scenario&);   ///< "'s field is given by field.boundary_m", " has one machine"
};

int machine_count(const Scenario& s) {
  int n = 0;
  for (const auto& e : s.fleet) n += e.count;
  return std::max(n, 1);
}

/// A key read only by `method` (and `best`, which runs every method); `also` reads it on a field
/// other than the rectangle.
template <const char* method, const char* also = nullptr>
ReadOnlyWhere by_method(std::vector<std::string_view> keys) {
  return {std::move(keys), "plan.peripheral",
          [](const Scenario& s) {
            const auto& p = s.plan.peripheral;
            return p == plan::kBest || p == method || (also && field::is_polygon(s.field) && p == also);
          },
          [](const Scenario&) { return fmt::format("by the {} method", method); },
          [](const Scenario& s) { return fmt::format("'s is {} (plan.peripheral)", s.plan.peripheral); }};
}
constexpr char kMixed[] = "mixed", kSemiContinuous[] = "semi_continuous", kContinuous[] = "continuous";

const std::vector<ReadOnlyWhere>& read_only_where() {
  static const std::vector<ReadOnlyWhere> rules{
      {{"field.boundary_feature", "field.crs"}, "",
       [](const Scenario& s) { return !s.field.boundary_file.empty(); },
       [](const Scenario&) { return std::string("with field.boundary_file (they choose a GIS file's feature and its projection)"); },
       [](const Scenario& s) {
         return std::string(s.field.boundary_m.empty() ? "'s field is given by length_m and width_m" : "'s field is given by field.boundary_m");
       }},
      {{"plan.fleet_assignment", "plan.fleet_entry_interval_s"}, "fleet.count",
       [](const Scenario& s) { return machine_count(s) > 1; },
       [](const Scenario&) { return std::string("for a fleet of two machines or more (fleet:)"); },
       [](const Scenario&) { return std::string(" has one machine"); }},
      by_method<kMixed>({"plan.mixed_headland_strips"}),
      // A ring's corners: the semi-continuous method's, and the continuous method's on a polygon.
      by_method<kSemiContinuous, kContinuous>({"plan.corner_distance"}),
      // The arcs and the closed form of the continuous method; on a polygon the semi-continuous
      // laps' round bends are arcs too, priced at the same speed.
      by_method<kContinuous>({"plan.arc_radius_m"}),
      by_method<kContinuous, kSemiContinuous>({"time_model.arc_speed_m_s"}),
      {{"clearance.step_m"}, "clearance.mode",
       [](const Scenario& s) { return s.clearance.mode != check::ClearanceMode::off; },
       [](const Scenario&) { return std::string("when the clearance is checked"); },
       [](const Scenario&) { return std::string("'s clearance.mode is off"); }},
  };
  return rules;
}

}  // namespace

std::vector<std::string> unread_keys_warnings(const Scenario& s, const std::vector<std::string>& more_keys) {
  auto keys = given_paths(s);
  for (const auto& k : more_keys) {
    const detail::Key* leaf = detail::Schema::get().leaf(k);
    keys.push_back(leaf ? leaf->given_path() : k);  // a key in km/h stands for its m/s key
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::vector<std::string> out;
  if (auto line = unread_by_the_time_model(s, keys, more_keys); !line.empty()) out.push_back(std::move(line));
  for (const ReadOnlyWhere& rule : read_only_where()) {
    if (rule.reads(s)) continue;
    if (!rule.axis.empty() && std::find(more_keys.begin(), more_keys.end(), rule.axis) != more_keys.end()) continue;
    std::vector<std::string> unread;
    for (const auto& k : keys)
      if (std::find(rule.keys.begin(), rule.keys.end(), k) != rule.keys.end()) unread.push_back(k);
    if (!unread.empty()) out.push_back(nothing_changed(unread, rule.where(s), rule.what(s)));
  }
  return out;
}

std::string boundary_crs_warning(const Scenario& s) {
  const auto& f = s.field;
  if (f.boundary_file.empty() || std::abs(f.boundary_area_ratio - 1.0) <= field::kMaxAreaDistortion) return {};
  const double change = (f.boundary_area_ratio - 1.0) * 100;
  return fmt::format("warning: {}: {} scales the field's area by {:+.1f}% where it lies ({:.0f} m² projected against {:.0f} m² on the "
                     "ellipsoid), so the plan and its times are those of a field of the wrong size: {}",
                     f.crs.empty() ? "field.boundary_file" : "field.crs", f.boundary_crs, change,
                     f.boundary_ground_area_m2 * f.boundary_area_ratio, f.boundary_ground_area_m2,
                     f.crs.empty() ? "give field.crs, a projected CRS true to area there"
                                   : "leave field.crs out to project to the field's own UTM zone, or give a CRS true to area there");
}

std::vector<std::string> warnings(const Scenario& s, const std::vector<std::string>& more_keys) {
  std::vector<std::string> out = unread_keys_warnings(s, more_keys);
  if (auto w = boundary_crs_warning(s); !w.empty()) out.push_back(std::move(w));
  return out;
}

}  // namespace tillsim::scenario
