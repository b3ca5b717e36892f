// `tillsim headland`: the headland a scenario's machine needs, per method, by simulating the plans;
// or, without a scenario, the smallest headland in which one turn fits, by bisection.
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "commands.hpp"
#include "tillsim/check/clearance.hpp"
#include "tillsim/core/diagnostic.hpp"
#include "tillsim/core/tidy.hpp"
#include "tillsim/plan/method.hpp"
#include "tillsim/run/driving_angle.hpp"
#include "tillsim/run/headland.hpp"
#include "tillsim/scenario/load.hpp"
#include "tillsim/vehicle/footprint.hpp"

namespace tillsim::cli {
namespace {

using json = nlohmann::ordered_json;
using core::tidy;

struct Options {
  std::string type = "all";
  double radius_m = 2.65;
  double interval_m = 0.7;
  bool point = false;
  vehicle::TractorDef tractor;
  vehicle::ImplementDef implement;
  bool json = false;
  std::string scenario_path;
  std::vector<std::string> sets;
  std::string method;
  bool all = false;
  std::optional<double> to_m;
};

/// The scenario form: every method's narrowest headland, by simulating the whole plan.
int run_scenario(const Options& o) {
  if (!o.method.empty() && !plan::find_method(o.method)) {
    std::string names;
    for (const auto* m : plan::methods()) names += (names.empty() ? "" : ", ") + std::string(m->name());
    usage_error("headland", "--method", fmt::format("unknown method '{}' (one of {})", o.method, names));
    return kUsageError;
  }
  const std::optional<std::string> method = o.method.empty() ? std::nullopt : std::optional<std::string>(o.method);
  const std::size_t methods = method ? 1 : plan::methods().size();
  // The file's own headland is not read: the scenario is checked at the narrowest width searched,
  // and one that no width can fit is refused at once, at the key to blame.
  scenario::Scenario s = scenario::load_file(o.scenario_path, overrides(o.sets), [&](scenario::Scenario& x) {
    const run::HeadlandRange range = run::headland_range(x, methods, o.to_m);
    if (!range.problems.empty() && range.problems.front().key_path.empty())  // --to-m's own
      throw core::UsageError(fmt::format("tillsim headland: {}", range.problems.front().message));
    if (range.problems.empty()) x.field.headland_m = range.from_m;
    return range.problems;
  });
  // `best` is found once, at that narrowest width, and every width is tried at that angle.
  run::settle_driving_angle(s);
  const auto found = [&] {
    try {
      return run::find_min_headland(s, method, o.all, o.to_m);
    } catch (const core::UsageError& e) {  // a search too large to start
      throw core::UsageError(fmt::format("tillsim headland: {}", e.what()));
    }
  }();
  json methods_json = json::object();
  std::string text = fmt::format(
      "narrowest headland on a 1 cm grid at which no operation of the plan leaves the field{} ({} × {} m field; widths "
      "{:.2f} to {:.2f} m, {} per method, {}; {:.3g} operations' work done, of the {:.3g} a search may do):\n",
      s.clearance.margin_m > 0 ? fmt::format(" or comes within {:g} m of a bund", s.clearance.margin_m) : "", s.field.width_m,
      s.field.length_m, found.from_m, found.to_m, found.widths, found.all ? "every one simulated" : "simulated upward to the first that fits",
      found.work_done, run::kMaxHeadlandSearchWork);
  for (const auto& a : found.methods) {
    json m;
    m["min_headland_m"] = a.min_headland_m ? json(tidy(*a.min_headland_m)) : json(nullptr);
    if (a.min_headland_m) {
      m["total_s_at_min"] = tidy(a.total_s_at_min);
      m["limiting_operation"] = a.limiting_operation;
      json again = json::array();
      for (double w : a.fails_again_at_m) again.push_back(tidy(w));
      m["fails_again_at_m"] = found.all ? again : json(nullptr);  // null: the wider widths were not searched (--all)
      text += fmt::format("  {:<16} {:.2f} m  (total {:.2f} s there; 1 cm less: {}){}{}\n", a.method, *a.min_headland_m,
                          a.total_s_at_min, a.limiting_operation,
                          a.fails_again_at_m.empty() ? ""
                                                     : fmt::format("; leaves again at {} wider widths, the first {:.2f} m",
                                                                   a.fails_again_at_m.size(), a.fails_again_at_m.front()),
                          a.bounded.empty() ? "" : "; " + a.bounded);
    } else {
      m["reason"] = a.reason;
      text += fmt::format("  {:<16} none: {}\n", a.method, a.reason);
    }
    m["widths_simulated"] = a.simulated;
    m["bounded"] = a.bounded.empty() ? json(nullptr) : json(a.bounded);
    methods_json[a.method] = m;
  }
  text += fmt::format("below {:.2f} m no plan fits: {}\n", found.from_m, found.bound_why);
  text += "the plan's turns start where the implement lifts (its front on the headland's edge)\n";
  if (o.json) {
    json j{{"methods", methods_json},
           {"searched",
            {{"from_m", tidy(found.from_m)},
             {"to_m", tidy(found.to_m)},
             {"step_m", 0.01},
             {"bound", found.bound_why},
             {"widths", found.widths},
             {"all", found.all},
             {"work_bound_operations", tidy(run::kMaxHeadlandSearchWork)},
             {"work_operations", tidy(found.work_done)},
             {"plan_work_bound_operations", tidy(found.trial_work)}}}};
    fmt::print("{}\n", j.dump(2));
  } else {
    fmt::print("{}", text);
  }
  return kOk;
}

int run(const Options& o) {
  if (!o.scenario_path.empty()) return run_scenario(o);
  if (!o.point && o.tractor.rear_overhang_m >= o.tractor.length_m) {
    usage_error("headland", "--rear-overhang-m", "must be less than --tractor-length-m");
    return kUsageError;
  }
  const auto checker = check::make_box2d_checker(0.01);
  const auto fp = o.point ? vehicle::point_footprint() : vehicle::make_footprint(o.tractor, o.implement);
  json types = json::object();
  std::string text = fmt::format("smallest headland at r = {:g} m, interval {:g} m, {}:\n", o.radius_m, o.interval_m,
                                 o.point ? "a point footprint (the path itself)"
                                         : "the tractor and implement footprint, the turn starting where the implement lifts "
                                           "with its front on the headland's edge");
  bool any = false;
  for (auto t : turn::kTurnTypes) {
    if (o.type != "all" && o.type != turn::name(t)) continue;
    const auto l = check::min_headland_m(*checker, t, o.radius_m, o.interval_m, fp,
                                         o.point ? 0.0 : vehicle::reach(o.tractor, o.implement).implement_front_m);
    any |= l.has_value();
    types[std::string(turn::name(t))] = l ? json(tidy(*l)) : json(nullptr);
    text += fmt::format("  {:<9} {}\n", turn::name(t),
                        l ? fmt::format("{:.3f} m", *l) : std::string("- (the interval is outside this type's domain)"));
  }
  if (o.type != "all" && !any) {
    usage_error("headland", "--interval-m",
                fmt::format("{} turns cannot make an interval of {:g} m at r = {:g} m", o.type, o.interval_m, o.radius_m));
    return kUsageError;
  }
  const auto& t = o.tractor;
  const auto& i = o.implement;
  const json footprint = o.point ? json{{"kind", "point"}}
                                 : json{{"kind", "tractor_and_implement"},
                                        {"tractor_length_m", t.length_m},
                                        {"tractor_width_m", t.width_m},
                                        {"rear_overhang_m", t.rear_overhang_m},
                                        {"hitch_offset_m", i.hitch_offset_m},
                                        {"implement_length_m", i.length_m},
                                        {"implement_body_width_m", i.body_width_m}};
  if (o.json) {
    json j{{"type", o.type}, {"radius_m", o.radius_m}, {"interval_m", o.interval_m}};
    if (o.type != "all") j["min_headland_m"] = types[o.type];
    j["types"] = types;
    j["footprint"] = footprint;
    fmt::print("{}\n", j.dump(2));
  } else {
    fmt::print("{}", text);
  }
  return kOk;
}

}  // namespace

Runner add_headland(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "headland", "Narrowest headland a scenario's machine needs, per method (simulating the plans); or, without a "
                  "scenario, the smallest headland in which one turn fits (Box2D clearance, bisection)");
  sub->add_option("scenario", o->scenario_path, "Scenario file (YAML): search every method's plan")
      ->check(input_path())
      ->type_name("SCENARIO");
  add_set_option(sub, o->sets);
  sub->add_option("--method", o->method, "With a scenario: only this peripheral method");
  sub->add_option("--to-m", o->to_m, "With a scenario: the widest headland to try, m (by default the widest the field admits)")
      ->check(positive_finite(0, 10000));
  sub->add_flag("--all", o->all,
                "With a scenario: simulate every width up to the widest the field admits (fails_again_at_m), not only up to "
                "the first that fits");
  std::vector<std::string> types{"all"};
  for (auto t : turn::kTurnTypes) types.emplace_back(turn::name(t));
  sub->add_option("--type", o->type, "Turn type, or all")->check(CLI::IsMember(types))->capture_default_str();
  sub->add_option("--radius-m", o->radius_m, "Minimum turning radius r, m")->check(positive_finite(0, 100))->capture_default_str();
  sub->add_option("--interval-m", o->interval_m, "Turning interval x, m")->check(non_negative_finite(100))->capture_default_str();
  sub->add_flag("--point", o->point, "A point footprint (the path itself) instead of the tractor and implement");
  auto& t = o->tractor;
  auto& i = o->implement;
  sub->add_option("--tractor-length-m", t.length_m, "Tractor overall length, m")->check(positive_finite(0, 30))->capture_default_str();
  sub->add_option("--tractor-width-m", t.width_m, "Tractor overall width, m")->check(positive_finite(0, 30))->capture_default_str();
  sub->add_option("--rear-overhang-m", t.rear_overhang_m, "Rear axle to the tractor's rear, m")->check(non_negative_finite(30))->capture_default_str();
  sub->add_option("--hitch-offset-m", i.hitch_offset_m, "Rear axle to the implement's front, m")->check(non_negative_finite(30))->capture_default_str();
  sub->add_option("--implement-length-m", i.length_m, "Implement length, m")->check(non_negative_finite(30))->capture_default_str();
  sub->add_option("--implement-body-width-m", i.body_width_m, "Implement overall width, m")->check(non_negative_finite(30))->capture_default_str();
  sub->add_flag("--json", o->json, "Print one JSON object");
  return [o] { return run(*o); };
}

}  // namespace tillsim::cli
