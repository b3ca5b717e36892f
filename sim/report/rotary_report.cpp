// The rotary tiller's part of a run's outputs: its setting, kinematics and checks (seed 001), and
// the soil outcomes of its passes (seed 002's empirical defaults), as the run computed them.
#include "rotary_report.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "tillsim/core/tidy.hpp"
#include "tillsim/soil/pass_outcomes.hpp"
#include "tillsim/vehicle/rotary_tiller.hpp"

namespace tillsim::report::detail {
namespace {

using core::tidy;
using json = nlohmann::ordered_json;

/// A 3×3 share matrix in per cent, rows first.
json percent(const Eigen::Matrix3d& x) {
  json rows = json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({tidy(100 * x(i, 0)), tidy(100 * x(i, 1)), tidy(100 * x(i, 2))});
  return rows;
}

json soil_json(const soil::PassOutcomes& o) {
  json clods = json::array();
  for (const auto& c : o.clods)
    clods.push_back({{"layer", soil::name(c.layer)},
                     {"weibull", {{"m", tidy(c.weibull.m)}, {"a_per_mm", tidy(c.weibull.a_per_mm)}, {"b", tidy(c.weibull.b)}}},
                     {"mean_mm", tidy(c.mean_mm)},
                     {"sd_mm", tidy(c.sd_mm)},
                     {"x50_mm", tidy(c.x50_mm)},
                     {"passing_10mm_pct", tidy(c.passing_10mm_pct)},
                     {"passing_20mm_pct", tidy(c.passing_20mm_pct)},
                     {"clamped", c.clamped},
                     {"flags", c.flags},
                     {"row", c.row_id},
                     {"source", c.source}});
  const auto& t = o.transfer;
  // moved_pct: rows = the layer before, columns = where its soil goes. made_of_pct: rows = the layer
  // after, columns = the share of it from the upper, middle and lower layer before.
  auto composition = [](const soil::LayerComposition& c, double area_m2) {
    return json{{"passes", c.passes}, {"area_m2", tidy(area_m2)}, {"moved_pct", percent(c.moved)},
                {"made_of_pct", percent(c.composition.transpose())}, {"extrapolated", c.extrapolated}, {"flags", c.flags}};
  };
  return {{"empirical_default", true},
          {"note", "seed 002's few measurements as defaults, not a model of the rotor (docs/soil-clods.md, docs/soil-movement.md)"},
          {"rotor_type", soil::name(o.setting.rotor)},
          {"soil", soil::name(o.setting.soil)},
          {"pitch_mm", tidy(1e3 * o.setting.pitch_m)},
          {"flags", o.flags},
          {"clods", clods},
          {"transfer", {{"R_pct", percent(t.R)},
                        {"pitch_used_mm", tidy(1e3 * t.pitch_used_m)},
                        {"pitch_clamped", t.pitch_clamped},
                        {"rows_completed", t.row_completed},
                        {"source", t.source},
                        {"flags", t.flags}}},
          {"after_one_pass", composition(o.once, o.setting.area_once_m2)},
          {"worked_twice", o.setting.area_twice_m2 > 0 ? composition(o.twice, o.setting.area_twice_m2) : json(nullptr)}};
}

std::string soil_text(const soil::PassOutcomes& o) {
  std::string out = fmt::format(
      "soil outcomes (seed 002, EMPIRICAL DEFAULTS, not a model): {} rotor, {}, pitch {:.4g} mm\n", soil::name(o.setting.rotor),
      soil::name(o.setting.soil), 1e3 * o.setting.pitch_m);
  for (const auto& f : o.flags) out += fmt::format("  flag: {}\n", f);
  for (const auto& c : o.clods) {
    std::string flags;
    for (const auto& f : c.flags) flags += (flags.empty() ? "; flags: " : ", ") + f;
    out += fmt::format("  clods, {:<6} layer: mean {:.3g} mm, SD {:.3g} mm, x50 {:.3g} mm, passing 10 mm {:.3g} %, 20 mm {:.3g} % "
                       "(Weibull m = {:g}; row {}{})\n",
                       soil::name(c.layer), c.mean_mm, c.sd_mm, c.x50_mm, c.passing_10mm_pct, c.passing_20mm_pct, c.weibull.m,
                       c.row_id, flags);
  }
  // The thesis' one quality target (§2.1, citing Kanaya): dry direct-seeded rice wants 60-70 % of
  // the upper layer's clods by mass at or below 20 mm.
  if (!o.clods.empty()) {
    const double p20 = o.clods.front().passing_20mm_pct;
    out += fmt::format("  upper layer passing 20 mm: {:.3g} % ({} the 60-70 % dry direct-seeded rice asks, §2.1)\n", p20,
                       p20 < 60 ? "below" : p20 <= 70 ? "within" : "above");
  }
  auto matrix = [&out](const std::string& title, const char* orientation, const Eigen::Matrix3d& x) {
    out += fmt::format("  {} (%, {})\n", title, orientation);
    for (int i = 0; i < 3; ++i)
      out += fmt::format("    {:<6} {:6.1f} {:6.1f} {:6.1f}\n", soil::name(static_cast<soil::Layer>(i)), 100 * x(i, 0), 100 * x(i, 1),
                         100 * x(i, 2));
  };
  constexpr const char* kMoved = "rows: the layer before, columns: where its soil goes, upper, middle, lower";
  constexpr const char* kMadeOf = "rows: the layer after, columns: its soil from the upper, middle, lower layer before";
  matrix("soil movement R of one pass", kMoved, o.transfer.R);
  for (const auto& f : o.transfer.flags) out += fmt::format("    flag: {}\n", f);
  matrix(fmt::format("layers after one pass, {:.2f} m²", o.setting.area_once_m2), kMadeOf, o.once.composition.transpose());
  if (o.setting.area_twice_m2 > 0) {
    matrix(fmt::format("layers after two passes, the {:.2f} m² worked twice", o.setting.area_twice_m2), kMadeOf,
           o.twice.composition.transpose());
    if (!o.twice.flags.empty()) out += fmt::format("    flag: {}\n", o.twice.flags.back());  // the extrapolation
  }
  return out;
}

}  // namespace

json rotary_json(const run::MethodResult& m) { return m.rotary ? rotary_json(*m.rotary) : json(nullptr); }

json rotary_json(const run::RotaryOutcome& o) {
  const auto& t = o.tiller;
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  auto opt = [](const std::optional<rotary::Bite>& b, double rotary::Bite::*f) { return b ? json(tidy((*b).*f)) : json(nullptr); };
  json gear = nullptr;
  if (!t.gears.empty()) {
    json trials = json::array();
    for (const auto& g : t.gears) {
      json failed = json::array();
      for (const auto& r : g.failed) failed.push_back(r.code);
      trials.push_back({{"speed_m_s", tidy(g.speed_m_s)}, {"pitch_m", tidy(g.pitch_m)}, {"failed", failed}});
    }
    gear = {{"chosen_m_s", t.gear ? json(tidy(t.gears[*t.gear].speed_m_s)) : json(nullptr)}, {"gears", trials}};
  }
  json checks = json::array();
  for (const auto& c : vehicle::check_lines(t)) checks.push_back({{"code", c.code}, {"passed", c.passed}, {"what", c.what}});
  return {{"model", "seed 001 (Nagahiro, ch. 2), corrected (docs/errata.md R1-R8)"},
          {"radius_m", tidy(t.rotor.radius_m)},
          {"blades_per_plane", t.rotor.blades_per_plane},
          {"rotor_rpm", tidy(t.setting.rpm)},
          {"speed_m_s", tidy(t.setting.speed_m_s)},
          {"pitch_m", tidy(t.setting.pitch_m)},
          {"depth_m", tidy(t.depth_m)},
          {"lambda", tidy(t.kinematics.lambda)},
          {"circumferential_speed_m_s", tidy(t.kinematics.circumferential_speed_m_s)},
          {"theta7_deg", t.bite ? json(tidy(t.bite->theta7_rad * kDeg)) : json(nullptr)},
          {"ridge_height_m", opt(t.bite, &rotary::Bite::ridge_height_m)},
          {"ridge_area_m2", opt(t.bite, &rotary::Bite::ridge_area_m2)},
          {"bite_area_m2", opt(t.bite, &rotary::Bite::area_m2)},
          {"untilled_share", opt(t.bite, &rotary::Bite::untilled_share)},
          {"tip_speed_bottom_m_s", tidy(t.tip_speed_bottom_m_s)},
          {"tip_speed_surface_m_s", tidy(t.tip_speed_surface_m_s)},
          {"tip_accel_surface_m_s2", tidy(t.tip_accel_surface_m_s2)},
          {"theta_delta_at_depth_deg", tidy(t.angles_at_depth.delta * kDeg)},
          {"loosened_soil_m3", tidy(o.loosened_m3)},
          {"gear", gear},
          {"checks", checks},
          {"kinematics_note", o.implement.rotor_type == "down_cut" ? json(nullptr)
                                                                     : json("seed 001's kinematics are a down-cut rotor's; this block's "
                                                                            "kinematic numbers do not describe an up-cut rotor")},
          {"manoeuvres", "rotor lifted for every manoeuvre; corners reverse with the rotor lifted"},
          {"soil_outcomes", soil_json(o.soil)}};
}

std::string rotary_text(const run::MethodResult& m) { return m.rotary ? rotary_text(*m.rotary) : std::string(); }

std::string rotary_text(const run::RotaryOutcome& o) {
  const auto& t = o.tiller;
  std::string out = fmt::format(
      "rotary tiller (seed 001): r {:g} m, z {}, {:.4g} rpm, pitch {:.4g} m, {:.4g} m/s, depth {:g} m, width {:g} m\n",
      t.rotor.radius_m, t.rotor.blades_per_plane, t.setting.rpm, t.setting.pitch_m, t.setting.speed_m_s, t.depth_m,
      o.implement.width_m);
  if (t.gear) out += fmt::format("  gear {:g} m/s: the fastest of {} whose pitch passes the checks\n", t.gears[*t.gear].speed_m_s, t.gears.size());
  out += fmt::format("  λ {:.4g}, v_r {:.4g} m/s; tip speed {:.4g} m/s at the bottom, {:.4g} m/s at the surface\n",
                     t.kinematics.lambda, t.kinematics.circumferential_speed_m_s, t.tip_speed_bottom_m_s,
                     t.tip_speed_surface_m_s);
  if (t.bite)
    out += fmt::format("  bite {:.4g} cm² per blade, uncut ridge {:.4g} cm² ({:.3g} % of p·h, {:.3g} mm high); "
                       "loosened soil {:.5g} m³\n",
                       1e4 * t.bite->area_m2, 1e4 * t.bite->ridge_area_m2, 100 * t.bite->untilled_share,
                       1e3 * t.bite->ridge_height_m, o.loosened_m3);
  const auto lines = vehicle::check_lines(t);
  const auto passed = std::count_if(lines.begin(), lines.end(), [](const auto& c) { return c.passed; });
  out += fmt::format("  checks: {} of {} pass\n", passed, lines.size());
  for (const auto& c : lines) out += fmt::format("    {} {}\n", c.passed ? "pass" : "FAIL", c.what);
  out += "  rotor lifted for every manoeuvre; corners reverse with the rotor lifted\n";
  if (o.implement.rotor_type != "down_cut")
    out += "  note: seed 001's kinematics are a down-cut rotor's; the numbers above do not describe an up-cut rotor\n";
  out += soil_text(o.soil);
  return out;
}

}  // namespace tillsim::report::detail
