// `tillsim rotary`: the rotary tiller of seed 001 for one setting: kinematics, bite, checks.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <tuple>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "commands.hpp"
#include "tillsim/core/io.hpp"
#include "tillsim/core/tidy.hpp"
#include "tillsim/report/svg_plot.hpp"
#include "tillsim/rotary/kinematics.hpp"
#include "tillsim/vehicle/rotary_tiller.hpp"

namespace tillsim::cli {
namespace {

using json = nlohmann::ordered_json;
using core::tidy;
constexpr double kPi = std::numbers::pi;
double deg(double rad) { return rad * 180.0 / kPi; }

struct Options {
  rotary::Rotor rotor;
  std::optional<double> speed_m_s, rpm, pitch_m, y_m;
  double depth_m = 0.12;
  rotary::Limits limits;
  double relief_angle_deg = vehicle::ImplementDef{}.relief_angle_deg;
  bool json = false;
  std::string grid_path, svg_path;
};

json num_or_null(std::optional<double> v) { return v ? json(tidy(*v)) : json(nullptr); }

/// Two successive blade paths in one plane, the bite between them and the uncut ridge, to scale (cm).
std::string drawing(const rotary::Rotor& r, const rotary::Setting& s, double h, const std::optional<rotary::Bite>& b) {
  report::Plot p;
  p.title = fmt::format("Rotary tiller: two successive blade paths, r = {:g} cm, p = {:g} cm, h = {:g} cm (to scale)",
                        100 * r.radius_m, 100 * s.pitch_m, 100 * h);
  p.x_label = "x, along the travel (cm)";
  p.y_label = "y, above the furrow bottom (cm)";
  p.equal_aspect = true;
  const double th = std::acos(1 - std::min(h * 1.25, r.radius_m) / r.radius_m);
  auto path = [&](double shift, const char* name, const char* colour) {
    report::Series ser{name, colour, report::Series::Style::solid, {}};
    for (int i = 0; i <= 400; ++i) {
      const auto q = rotary::trochoid(r, s, -th + 2 * th * i / 400);
      ser.points.emplace_back(100 * (q.x() + shift), 100 * q.y());
    }
    return ser;
  };
  p.series.push_back(path(0.0, "blade path k (bottom at x = 0)", "#1f77b4"));
  p.series.push_back(path(s.pitch_m, "blade path k + 1 (one pitch on)", "#d95f02"));
  const double x_lo = 100 * rotary::trochoid(r, s, th).x(), x_hi = 100 * (rotary::trochoid(r, s, -th).x() + s.pitch_m);
  p.series.push_back({"soil surface (depth h)", "#5a3d1e", report::Series::Style::dashed, {{x_lo, 100 * h}, {x_hi, 100 * h}}});
  p.series.push_back({"furrow bottom", "#999999", report::Series::Style::dashed, {{x_lo, 0.0}, {x_hi, 0.0}}});
  if (b) {
    // The bite: from point 7 up the previous cut (path k, front branch) to the surface, along it,
    // down the new cut (path k + 1, front branch) to its bottom, and back up its rear branch to 7.
    const double t7 = b->theta7_rad, th_h = std::acos(1 - h / r.radius_m);
    report::Series bite{fmt::format("bite, A = {:.2f} cm²", 1e4 * b->area_m2), "#2ca02c", report::Series::Style::solid, {}};
    auto add = [&](double shift, double from, double to) {
      for (int i = 0; i <= 100; ++i) {
        const auto q = rotary::trochoid(r, s, from + (to - from) * i / 100);
        bite.points.emplace_back(100 * (q.x() + shift), 100 * q.y());
      }
    };
    add(0.0, -t7, -th_h);
    add(s.pitch_m, -th_h, 0.0);
    add(s.pitch_m, 0.0, t7);
    report::Series ridge{fmt::format("uncut ridge, R = {:.3f} cm², {:.2f} cm high", 1e4 * b->ridge_area_m2,
                                     100 * b->ridge_height_m),
                         "#d62728", report::Series::Style::solid, {}};
    std::swap(bite.points, ridge.points);
    add(0.0, 0.0, -t7);
    add(s.pitch_m, t7, 0.0);
    std::swap(bite.points, ridge.points);
    ridge.points.push_back(ridge.points.front());
    p.series.push_back(bite);
    p.series.push_back(ridge);
  }
  p.notes = {fmt::format("v = {:g} m/s, n = {:.1f} rpm, z = {}", s.speed_m_s, s.rpm, r.blades_per_plane)};
  return report::render_svg(p);
}

/// The book's §2.3 grid: r × p × y × v, for the rotor's z.
std::string grid_csv(int z) {
  std::string out =
      "r_m,p_m,y_m,v_m_s,z,rpm,lambda,circumferential_speed_m_s,theta_alpha_deg,theta_alpha_as_printed_deg,theta_gamma_deg,"
      "theta_beta_deg,theta_delta_deg,tip_speed_m_s,tip_accel_m_s2,theta7_deg,theta7_approx_deg,ridge_area_m2,"
      "bite_area_h10_m2,bite_area_h12_m2,bite_area_h15_m2,bite_area_approx_h12_m2,bite_area_as_printed_h12_m2\n";
  for (double r : {0.20, 0.225, 0.25, 0.275, 0.30})
    for (double p : {0.05, 0.08, 0.11, 0.14, 0.17, 0.20})
      for (int yi = 1; yi <= 10; ++yi)
        for (double v : {0.3, 0.4, 0.5, 0.6, 0.8, 0.9, 1.0}) {
          const rotary::Rotor rot{r, z};
          const auto s = rotary::from_speed_and_pitch(rot, v, p);
          const double y = 0.03 * yi;
          const auto k = rotary::kinematics(rot, s);
          const auto a = rotary::angles_at(rot, s, y);
          const auto b10 = rotary::bite(rot, s, 0.10), b12 = rotary::bite(rot, s, 0.12), b15 = rotary::bite(rot, s, 0.15);
          auto opt = [](const std::optional<rotary::Bite>& b, double rotary::Bite::*m) {
            return b ? fmt::format("{:.12g}", (*b).*m) : std::string();
          };
          out += fmt::format("{:g},{:g},{:g},{:g},{},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{},{},{},{},{},{},{},{}\n",
                             r, p, y, v, z, s.rpm, k.lambda, k.circumferential_speed_m_s, deg(a.alpha),
                             deg(a.alpha_as_printed), deg(a.gamma), deg(a.beta), deg(a.delta), rotary::tip_speed_m_s(rot, s, y),
                             rotary::tip_accel_m_s2(rot, s, y),
                             b12 ? fmt::format("{:.12g}", deg(b12->theta7_rad)) : std::string(),
                             b12 ? fmt::format("{:.12g}", deg(rotary::theta7_approx_rad(rot, s))) : std::string(),
                             opt(b12, &rotary::Bite::ridge_area_m2),
                             opt(b10, &rotary::Bite::area_m2), opt(b12, &rotary::Bite::area_m2), opt(b15, &rotary::Bite::area_m2),
                             opt(b12, &rotary::Bite::area_approx_m2), opt(b12, &rotary::Bite::area_as_printed_m2));
        }
  return out;
}

int run(const Options& o) {
  // The scenario implement's resolution (vehicle::resolve_setting): two of speed, rotor speed and
  // pitch set the third; missing ones default to the book's standard case, the rotor speed
  // (375 rpm) first, then the pitch (8 cm).
  vehicle::ImplementDef imp;
  imp.kind = "rotary_tiller";
  imp.radius_m = o.rotor.radius_m;
  imp.blades_per_plane = o.rotor.blades_per_plane;
  imp.depth_m = o.depth_m;
  if (o.speed_m_s) imp.speed_m_s = *o.speed_m_s;
  if (o.rpm) imp.rotor_rpm = *o.rpm;
  if (o.pitch_m) imp.pitch_m = *o.pitch_m;
  using vehicle::ImplementDef;
  // The three options of the setting, each as the member it sets.
  const std::array<std::tuple<core::Subject, const char*, bool>, 3> flags{
      std::tuple{core::Subject::of(&ImplementDef::speed_m_s), "--speed-m-s", o.speed_m_s.has_value()},
      std::tuple{core::Subject::of(&ImplementDef::rotor_rpm), "--rpm", o.rpm.has_value()},
      std::tuple{core::Subject::of(&ImplementDef::pitch_m), "--pitch-m", o.pitch_m.has_value()}};
  const auto given = [&flags](const core::Subject& m) {
    return std::any_of(flags.begin(), flags.end(), [&](const auto& f) { return std::get<0>(f) == m && std::get<2>(f); });
  };
  if (const auto problems = vehicle::resolve_setting(imp, given); !problems.empty()) {
    const auto it = std::find_if(flags.begin(), flags.end(), [&](const auto& f) { return std::get<0>(f) == problems.front().subject; });
    usage_error("rotary", it == flags.end() ? "the setting" : std::get<1>(*it), problems.front().message);
    return kUsageError;
  }
  // The tip never leaves 0 ≤ y ≤ 2r: a depth or a height beyond the rotor's diameter is no setting.
  const double diameter_m = 2 * o.rotor.radius_m;
  for (const auto& [name, v] : {std::pair{"--depth-m", std::optional(o.depth_m)}, std::pair{"--y-m", o.y_m}})
    if (v && *v > diameter_m) {
      usage_error("rotary", name,
                  fmt::format("must be at most the rotor's diameter 2r = {:g} m: the blade tip never reaches beyond it (got {:g})",
                              diameter_m, *v));
      return kUsageError;
    }
  const rotary::Setting s = rotary::from_speed_and_rpm(o.rotor, imp.speed_m_s, imp.rotor_rpm);
  auto limits = o.limits;
  limits.relief_angle_rad = o.relief_angle_deg * kPi / 180;
  const double y = o.y_m.value_or(o.depth_m);
  const auto k = rotary::kinematics(o.rotor, s);
  const auto b = rotary::bite(o.rotor, s, o.depth_m);
  const auto a = rotary::angles_at(o.rotor, s, y);
  const auto reasons = rotary::check(o.rotor, s, o.depth_m, limits);
  // At λ = 1 exactly the tip stands still at the bottom (a cusp), where (2.12) and (2.8) as printed are 0/0.
  if (!std::isfinite(rotary::tip_accel_m_s2(o.rotor, s, y)) || !std::isfinite(a.alpha_as_printed)) {
    usage_error("rotary", "--y-m",
                fmt::format("at y = {:g} m the tip stands still (λ = v/v_r = {:.6g}, a cusp of its path), where (2.12) and (2.8) "
                            "as printed are 0/0: give a height above the bottom",
                            y, k.lambda));
    return kUsageError;
  }
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  if (!o.grid_path.empty()) files.emplace_back(o.grid_path, grid_csv(o.rotor.blades_per_plane));
  if (!o.svg_path.empty()) files.emplace_back(o.svg_path, drawing(o.rotor, s, o.depth_m, b));
  core::write_files_atomically(files);
  json reasons_json = json::array();
  for (const auto& r : reasons) reasons_json.push_back({{"code", r.code}, {"message", r.message}});
  auto field = [&](double rotary::Bite::*m) { return b ? std::optional((*b).*m) : std::nullopt; };
  json j{{"radius_m", tidy(o.rotor.radius_m)},
         {"blades_per_plane", o.rotor.blades_per_plane},
         {"speed_m_s", tidy(s.speed_m_s)},
         {"rpm", tidy(s.rpm)},
         {"pitch_m", tidy(s.pitch_m)},
         {"depth_m", tidy(o.depth_m)},
         {"lambda", tidy(k.lambda)},
         {"omega_rad_s", tidy(k.omega_rad_s)},
         {"circumferential_speed_m_s", tidy(k.circumferential_speed_m_s)},
         // (2.19) approximates θ7 only where the trochoids intersect; elsewhere r − a ≤ 0 or near it.
         {"theta7_deg", b ? json(tidy(deg(b->theta7_rad))) : json(nullptr)},
         {"theta7_approx_deg", b ? json(tidy(deg(rotary::theta7_approx_rad(o.rotor, s)))) : json(nullptr)},
         {"ridge_height_m", num_or_null(field(&rotary::Bite::ridge_height_m))},
         {"ridge_area_m2", num_or_null(field(&rotary::Bite::ridge_area_m2))},
         {"bite_area_m2", num_or_null(field(&rotary::Bite::area_m2))},
         {"bite_area_approx_m2", num_or_null(field(&rotary::Bite::area_approx_m2))},
         {"bite_area_as_printed_m2", num_or_null(field(&rotary::Bite::area_as_printed_m2))},
         {"untilled_share", num_or_null(field(&rotary::Bite::untilled_share))},
         {"y_m", tidy(y)},
         {"tip_speed_m_s", tidy(rotary::tip_speed_m_s(o.rotor, s, y))},
         {"tip_accel_m_s2", tidy(rotary::tip_accel_m_s2(o.rotor, s, y))},
         {"theta_alpha_deg", tidy(deg(a.alpha))},
         {"theta_alpha_as_printed_deg", tidy(deg(a.alpha_as_printed))},
         {"theta_beta_deg", tidy(deg(a.beta))},
         {"theta_gamma_deg", tidy(deg(a.gamma))},
         {"theta_delta_deg", tidy(deg(a.delta))},
         {"feasible", reasons.empty()},
         {"reasons", reasons_json}};
  if (o.json) {
    fmt::print("{}\n", j.dump(2));
    return kOk;
  }
  fmt::print("rotary tiller: r = {:g} m, z = {}, v = {:g} m/s, n = {:.2f} rpm, pitch {:g} m, depth {:g} m\n", o.rotor.radius_m,
             o.rotor.blades_per_plane, s.speed_m_s, s.rpm, s.pitch_m, o.depth_m);
  fmt::print("  λ = v/v_r = {:.5f}, v_r = {:.4f} m/s, ω = {:.3f} rad/s\n", k.lambda, k.circumferential_speed_m_s, k.omega_rad_s);
  if (b) {
    fmt::print("  θ7 = {:.5f}° exact, {:.5f}° by (2.19)\n", deg(b->theta7_rad), deg(rotary::theta7_approx_rad(o.rotor, s)));
    fmt::print("  uncut ridge {:.4f} cm², {:.3f} cm high; bite {:.4f} cm² ((2.20): {:.4f}; (2.16) as printed: {:.2f}); "
               "untilled {:.2f} %\n",
               1e4 * b->ridge_area_m2, 100 * b->ridge_height_m, 1e4 * b->area_m2, 1e4 * b->area_approx_m2,
               1e4 * b->area_as_printed_m2, 100 * b->untilled_share);
  } else {
    fmt::print("  successive trochoids do not intersect: no bite\n");
  }
  fmt::print("  at y = {:g} m: v_t = {:.4f} m/s, a_t = {:.3f} m/s², θα = {:.3f}° (printed arctan {:.3f}°), θγ = {:.3f}°, "
             "θβ = {:.3f}°, θδ = {:.3f}°\n",
             y, rotary::tip_speed_m_s(o.rotor, s, y), rotary::tip_accel_m_s2(o.rotor, s, y), deg(a.alpha),
             deg(a.alpha_as_printed), deg(a.gamma), deg(a.beta), deg(a.delta));
  fmt::print("  {}\n", reasons.empty() ? "feasible" : "not feasible:");
  for (const auto& r : reasons) fmt::print("    {}: {}\n", r.code, r.message);
  return kOk;
}

}  // namespace

Runner add_rotary(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("rotary", "The rotary tiller of seed 001: kinematics, bite, uncut ridge and checks");
  sub->add_option("--radius-m", o->rotor.radius_m, "Blade-tip radius r, m")->check(positive_finite(0.01, 2))->capture_default_str();
  sub->add_option("--blades-per-plane", o->rotor.blades_per_plane, "Blades cutting in one plane z")->check(CLI::Range(1, 12))->capture_default_str();
  sub->add_option("--speed-m-s", o->speed_m_s, "Forward speed v, m/s")->check(positive_finite(0.01, 50));
  sub->add_option("--rpm", o->rpm, "Rotor speed n, rev/min (default 375)")->check(positive_finite(1, 2000));
  sub->add_option("--pitch-m", o->pitch_m, "Tilling pitch p, m (default 0.08)")->check(positive_finite(0.001, 2));
  sub->add_option("--depth-m", o->depth_m, "Tilling depth h, m")->check(positive_finite(0.001, 1))->capture_default_str();
  sub->add_option("--y-m", o->y_m, "Height above the furrow bottom for the speeds and angles, m (default: the depth)")
      ->check(non_negative_finite(2));
  sub->add_option("--max-untilled-share", o->limits.max_untilled_share, "Limit on R/(p h)")->check(positive_finite(0, 1))->capture_default_str();
  sub->add_option("--relief-angle-deg", o->relief_angle_deg, "Blade relief angle for the blade-back check, °")
      ->check(positive_finite(0, 90))->capture_default_str();
  sub->add_option("--min-pitch-m", o->limits.min_pitch_m, "Pitch window, lower end, m")->check(non_negative_finite(2))->capture_default_str();
  sub->add_option("--max-pitch-m", o->limits.max_pitch_m, "Pitch window, upper end, m")->check(positive_finite(0, 2))->capture_default_str();
  sub->add_flag("--json", o->json, "Print one JSON object");
  sub->add_option("--grid", o->grid_path, "Write the book's §2.3 parameter grid (r × p × y × v) as CSV")
      ->check(output_path({"a grid", {".csv"}}))
      ->type_name("PATH");
  sub->add_option("--svg", o->svg_path, "Draw two successive blade paths, the bite and the uncut ridge, to scale")
      ->check(output_path({"a drawing", {".svg"}}))
      ->type_name("PATH");
  return [o] { return run(*o); };
}

}  // namespace tillsim::cli
