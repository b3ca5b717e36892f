// `tillsim headland`: the smallest headland in which a turn fits, by bisection on the clearance check.
#include <memory>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "commands.hpp"
#include "tillsim/check/clearance.hpp"
#include "tillsim/core/tidy.hpp"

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
};

int run(const Options& o) {
  if (!o.point && o.tractor.rear_overhang_m >= o.tractor.length_m) {
    usage_error("headland", "--rear-overhang-m", "must be less than --tractor-length-m");
    return kUsageError;
  }
  const auto checker = check::make_box2d_checker(0.01);
  const auto fp = o.point ? vehicle::point_footprint() : vehicle::make_footprint(o.tractor, o.implement);
  json types = json::object();
  std::string text = fmt::format("smallest headland at r = {:g} m, interval {:g} m, {}:\n", o.radius_m, o.interval_m,
                                 o.point ? "a point footprint (the path itself)" : "the tractor and implement footprint");
  bool any = false;
  for (auto t : turn::kTurnTypes) {
    if (o.type != "all" && o.type != turn::name(t)) continue;
    const auto l = check::min_headland_m(*checker, t, o.radius_m, o.interval_m, fp);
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
  CLI::App* sub = app.add_subcommand("headland", "Smallest headland in which a turn fits (Box2D clearance, bisection)");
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
