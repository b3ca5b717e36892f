// `tillsim turn`: one turn's path and its measures.
#include <memory>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "commands.hpp"
#include "tillsim/core/tidy.hpp"
#include "tillsim/turn/turn_path.hpp"

namespace tillsim::cli {
namespace {

using json = nlohmann::ordered_json;
using core::tidy;

struct Options {
  std::string type;
  double radius_m = 2.65;
  double interval_m = 0.7;
  bool json = false;
};

std::vector<std::string> type_names() {
  std::vector<std::string> out;
  for (auto t : turn::kTurnTypes) out.emplace_back(turn::name(t));
  for (auto c : turn::kCornerTurns) out.emplace_back(turn::name(c));
  return out;
}

int run(const Options& o) {
  std::optional<path::Path> p;
  double x = o.interval_m;
  if (const auto c = turn::corner_turn_from_name(o.type)) {
    p = turn::corner_turn_path(*c, o.radius_m);
    x = 0.0;  // a corner has no interval
  } else {
    std::string why;
    p = turn::local_turn_path(*turn::turn_type_from_name(o.type), o.radius_m, o.interval_m, &why);
    if (!p) {
      usage_error("turn", "--interval-m", why);
      return kUsageError;
    }
  }
  const auto m = turn::measure(*p, x);
  if (o.json) {
    json segs = json::array();
    for (const auto& s : p->segments())
      segs.push_back({{"kind", s.is_arc() ? "arc" : "straight"},
                      {"drive", s.drive == path::Drive::forward ? "forward" : "reverse"},
                      {"length_m", tidy(s.length_m)},
                      {"turn_rad", tidy(s.curvature_1_m * s.length_m)}});
    json j{{"type", o.type},        {"radius_m", o.radius_m},          {"interval_m", x},
           {"length_m", tidy(m.length_m)}, {"forward_m", tidy(m.forward_m)}, {"reverse_m", tidy(m.reverse_m)},
           {"cusps", m.cusps},      {"depth_m", tidy(m.depth_m)},      {"bulge_m", tidy(m.bulge_m)},
           {"segments", segs}};
    fmt::print("{}\n", j.dump(2));
    return kOk;
  }
  fmt::print("{} turn, r = {:g} m{}\n", o.type, o.radius_m,
             turn::corner_turn_from_name(o.type) ? std::string(" (a corner: no interval)") : fmt::format(", interval {:g} m", x));
  fmt::print("  length   {:9.4f} m (forward {:.4f} m, reverse {:.4f} m), {} cusps\n", m.length_m, m.forward_m, m.reverse_m,
             m.cusps);
  fmt::print("  depth    {:9.4f} m beyond the pass end (the headland it needs)\n", m.depth_m);
  fmt::print("  bulge    {:9.4f} m sideways beyond the outer pass\n", m.bulge_m);
  for (const auto& s : p->segments())
    fmt::print("  {:<8} {:<7} {:8.4f} m{}\n", s.is_arc() ? "arc" : "straight",
               s.drive == path::Drive::forward ? "forward" : "reverse", s.length_m,
               s.is_arc() ? fmt::format(", turning {:+.2f}°", s.curvature_1_m * s.length_m * 180 / 3.141592653589793) : "");
  return kOk;
}

}  // namespace

Runner add_turn(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("turn", "Path and measures of one 180° headland turn or 90° corner turn");
  sub->add_option("--type", o->type, "Turn type")->required()->check(CLI::IsMember(type_names()));
  sub->add_option("--radius-m", o->radius_m, "Minimum turning radius r, m")->check(positive_finite())->capture_default_str();
  sub->add_option("--interval-m", o->interval_m, "Turning interval x between the two passes, m (180° turns)")
      ->check(non_negative_finite())
      ->capture_default_str();
  sub->add_flag("--json", o->json, "Print one JSON object");
  return [o] { return run(*o); };
}

}  // namespace tillsim::cli
