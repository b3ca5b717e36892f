// `tillsim calibrate`: the paper's measurements fitted as its own lines and as the kinematic model.
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "commands.hpp"
#include "tillsim/core/diagnostic.hpp"
#include "tillsim/core/io.hpp"
#include "tillsim/core/tidy.hpp"
#include "tillsim/report/svg_plot.hpp"
#include "tillsim/timing/calibrate.hpp"
#include "tillsim/timing/time_model.hpp"

namespace tillsim::cli {
namespace {

using json = nlohmann::ordered_json;
using core::tidy;
using timing::Fit;
using timing::Measurement;

struct Options {
  std::string data_path;  // empty: built in
  double radius_m = 2.65;
  bool json = false;
  std::string svg_path;
};

json fit_json(const Fit& f) {
  json p = json::object();
  for (std::size_t i = 0; i < f.names.size(); ++i) p[f.names[i]] = {{"value", tidy(f.value[i])}, {"se", tidy(f.se[i])}};
  json res = json::array();
  for (double r : f.residuals) res.push_back(tidy(r));
  return {{"n", f.n}, {"parameters", p}, {"r2", tidy(f.r2)}, {"rms", tidy(f.rms)}, {"residuals", res}};
}

/// RMS of measured − line over the points.
double rms_of(const std::vector<Measurement>& pts, const core::LinearFit& line) {
  double ss = 0.0;
  for (const auto& m : pts) ss += std::pow(m.y - line(m.x_m), 2);
  return std::sqrt(ss / pts.size());
}

/// The paper's printed line of a series (the "paper line" column of docs/validation.md §4).
core::LinearFit paper_line(const std::string& s) {
  const timing::TimeModelDef d;
  if (s == "u") return d.turn_u;
  if (s == "omega") return d.turn_omega;
  if (s == "figure8") return d.turn_figure8;
  if (s == "v") return d.turn_v;
  if (s == "reverse_run") return d.reverse_run;
  if (s == "corner") return d.corner;
  return {0.0571, 0.590};  // arc_speed: no line printed; the least-squares refit (docs/validation.md §4)
}

/// Why a fitted time per metre is no tractor's speed (empty when it is one): times that do not grow
/// with the path length give a slope near 0 or below, a speed of 10¹⁵ m/s or a negative one.
std::optional<std::string> no_speed(std::string_view name, double s_per_m) {
  const double v = 1.0 / s_per_m;
  if (s_per_m > 0 && v >= timing::kMinFittedSpeed_m_s && v <= timing::kMaxFittedSpeed_m_s) return std::nullopt;
  return fmt::format("the fitted {} of {:.4g} s/m is no speed from {:g} to {:g} m/s (the times do not grow with the path "
                     "length as a tractor's do)",
                     name, s_per_m, timing::kMinFittedSpeed_m_s, timing::kMaxFittedSpeed_m_s);
}

/// "(lines 2, 3, 4)" for the rows of `pts`, the first five.
std::string lines_of(const std::vector<Measurement>& pts) {
  std::string s;
  for (std::size_t i = 0; i < pts.size() && i < 5; ++i) s += fmt::format("{}{}", i ? ", " : "", pts[i].line);
  return fmt::format("(line{} {}{})", pts.size() > 1 ? "s" : "", s, pts.size() > 5 ? ", …" : "");
}

int run(const Options& o) {
  const std::string file = o.data_path.empty() ? "<built-in appendix_measurements.csv>" : o.data_path;
  const std::string text = o.data_path.empty() ? std::string(timing::builtin_appendix_csv()) : core::read_input_file(o.data_path);
  int header_line = 1;
  const auto all = timing::parse_measurements(text, file, &header_line);
  std::map<std::string, std::vector<Measurement>> by;
  for (const auto& m : all) by[m.series].push_back(m);
  // The measurements of one series, none when the file has none (`by` keeps only the series given).
  const auto points_of = [&by, none = std::vector<Measurement>()](const std::string& s) -> const std::vector<Measurement>& {
    const auto it = by.find(s);
    return it == by.end() ? none : it->second;
  };
  std::vector<Measurement> turns;
  for (const auto& s : timing::turn_series())
    for (const auto& m : points_of(s)) turns.push_back(m);

  // Every fit stands alone: one that the data cannot support is reported as skipped, with why.
  std::optional<Fit> joint;
  std::string joint_skipped;
  try {
    joint = timing::fit_joint_kinematic(turns, o.radius_m);
    for (std::size_t i = 1; i <= 3 && joint; ++i)  // s per m on straights, arcs and in reverse
      if (const auto why = no_speed(joint->names[i], joint->value[i])) joint_skipped = *why, joint.reset();
  } catch (const std::invalid_argument& e) {
    joint_skipped = e.what();
  }
  vehicle::TractorDef fitted;
  fitted.min_turn_radius_m = o.radius_m;
  if (joint) fitted = timing::tractor_from(*joint, fitted);
  timing::TimeModelDef kinematic;
  kinematic.kind = "kinematic";
  const auto model = timing::make_time_model(kinematic, fitted, {});

  json out;
  out["radius_m"] = o.radius_m;
  json lines = json::object(), per_type = json::object(), lines_skipped = json::object();
  std::string text_out;
  text_out += fmt::format("Straight-line least-squares fits y = a·x + c of {}\n",
                          o.data_path.empty() ? "the paper's measurements (Appendices 1-4)" : o.data_path);
  text_out += fmt::format("{:<12} {:>3} {:>17} {:>17} {:>8} {:>16} {:>17} {:>17}\n", "series", "n", "slope a (se)",
                          "intercept c (se)", "R²", "paper line", "max|fit−paper|", "max|data−paper|");
  for (const auto& [series, pts] : by) {
    Fit f;
    try {
      if (pts.size() < 3) throw std::invalid_argument(fmt::format("a straight line needs 3 points, the series has {}", pts.size()));
      f = timing::fit_line(pts);
    } catch (const std::invalid_argument& e) {
      lines_skipped[series] = fmt::format("{} {}", e.what(), lines_of(pts));
      text_out += fmt::format("{:<12} skipped: {}\n", series, lines_skipped[series].get<std::string>());
      continue;
    }
    const auto p = paper_line(series);
    double dev = 0.0, data_dev = 0.0;
    for (const auto& m : pts) {
      dev = std::max(dev, std::abs(f.value[0] * m.x_m + f.value[1] - p(m.x_m)));
      data_dev = std::max(data_dev, std::abs(m.y - p(m.x_m)));
    }
    lines[series] = fit_json(f);
    text_out += fmt::format("{:<12} {:>3} {:>8.4f} ({:.4f}) {:>8.3f} ({:.3f}) {:>8.4f} {:>16} {:>17.2f} {:>17.2f}\n", series,
                            f.n, f.value[0], f.se[0], f.value[1], f.se[1], f.r2,
                            series == "arc_speed" ? std::string("(none printed)") : fmt::format("{:g}x{:+g}", p.slope, p.intercept),
                            dev, data_dev);
  }
  out["straight_lines"] = lines;
  out["straight_lines_skipped"] = lines_skipped;

  text_out += fmt::format("\nKinematic model per turn type at r = {:g} m: t = t0 + L(x)/v, L the type's path length\n", o.radius_m);
  text_out += fmt::format("{:<8} {:>3} {:>16} {:>18} {:>8} {:>13} {:>13} {:>13}\n", "type", "n", "t0 s (se)", "v m/s (se)", "R²",
                          "rms kin s", "rms joint s", "rms paper s");
  json joint_rms = json::object();
  json skipped = json::object();
  for (const auto& s : timing::turn_series()) {
    const auto& pts = points_of(s);
    const auto type = timing::turn_of_series(s);
    Fit f;
    try {
      if (pts.empty()) throw std::invalid_argument("no measurements of this series");
      f = timing::fit_turn_kinematic(type, pts, o.radius_m);
      if (const auto why = no_speed("time per metre", f.value[1])) throw std::invalid_argument(*why + " " + lines_of(pts));
    } catch (const std::invalid_argument& e) {
      skipped[s] = e.what();
      text_out += fmt::format("{:<8} skipped: {}\n", s, e.what());
      continue;
    }
    const double v = 1.0 / f.value[1], se_v = f.se[1] / (f.value[1] * f.value[1]);
    double ss = 0.0;
    for (const auto& m : pts) ss += std::pow(m.y - model->turn_s(type, m.x_m).value_or(m.y), 2);
    const double jrms = std::sqrt(ss / pts.size()), prms = rms_of(pts, paper_line(s));
    json j = fit_json(f);
    j["speed_m_s"] = tidy(v);
    j["rms_joint_s"] = joint ? json(tidy(jrms)) : json(nullptr);
    j["rms_paper_line_s"] = tidy(prms);
    per_type[s] = j;
    text_out += fmt::format("{:<8} {:>3} {:>7.2f} ({:5.2f}) {:>8.3f} ({:7.3f}) {:>8.4f} {:>13.3f} {:>13} {:>13.3f}\n", s, f.n,
                            f.value[0], f.se[0], v, se_v, f.r2, f.rms, joint ? fmt::format("{:.3f}", jrms) : "-", prms);
  }
  out["per_type"] = per_type;
  out["skipped"] = skipped;
  if (joint) {
    out["joint"] = fit_json(*joint);
    out["joint"]["tractor"] = {{"travel_speed_m_s", tidy(fitted.travel_speed_m_s)},
                               {"turn_speed_m_s", tidy(fitted.turn_speed_m_s)},
                               {"reverse_speed_m_s", tidy(fitted.reverse_speed_m_s)},
                               {"cusp_s", tidy(fitted.cusp_s)},
                               {"lift_lower_s", tidy(fitted.lift_lower_s)}};
    text_out += fmt::format("\nKinematic model over all {} turns at once (R² {:.4f}, rms {:.3f} s):\n", joint->n, joint->r2,
                            joint->rms);
    for (std::size_t i = 0; i < joint->names.size(); ++i)
      text_out += fmt::format("  {:<16} {:>9.4f} (se {:.4f})\n", joint->names[i], joint->value[i], joint->se[i]);
    text_out += fmt::format("  as a tractor: travel {:.3f} m/s, turning {:.3f} m/s, reverse {:.3f} m/s, cusp {:.2f} s, "
                            "lift + lower {:.2f} s\n",
                            fitted.travel_speed_m_s, fitted.turn_speed_m_s, fitted.reverse_speed_m_s, fitted.cusp_s,
                            fitted.lift_lower_s);
  } else {
    out["joint"] = nullptr;
    out["skipped"]["joint"] = joint_skipped;
    text_out += fmt::format("\nKinematic model over all turns at once: skipped: {}\n", joint_skipped);
  }

  // Data that support no fit at all are an error of the file, not a report of empty tables.
  if (lines.empty() && per_type.empty() && !joint) {
    std::vector<core::Diagnostic> errors;
    for (const auto& [series, why] : lines_skipped.items())
      errors.push_back({file, header_line, 1, fmt::format("no fit can be made: the straight line of {}: {}", series, why.get<std::string>())});
    for (const auto& [what, why] : skipped.items())
      errors.push_back({file, header_line, 1, fmt::format("no fit can be made: the kinematic fit of {}: {}", what, why.get<std::string>())});
    errors.push_back({file, header_line, 1, fmt::format("no fit can be made: the joint kinematic fit: {}", joint_skipped)});
    throw core::InputError(std::move(errors));
  }

  if (!o.svg_path.empty()) {
    report::Plot plot;
    plot.title = "Turn time against turning interval: Appendix 1, the paper's lines, the kinematic joint fit";
    plot.x_label = "turning interval x (m)";
    plot.y_label = "turn time (s)";
    const std::map<std::string, std::string> colour{{"u", "#1b9e77"}, {"omega", "#d95f02"}, {"figure8", "#7570b3"}, {"v", "#e7298a"}};
    for (const auto& s : timing::turn_series()) {
      const auto type = timing::turn_of_series(s);
      report::Series pts{s + " measured", colour.at(s), report::Series::Style::markers, {}};
      for (const auto& m : points_of(s)) pts.points.emplace_back(m.x_m, m.y);
      report::Series line{s + " paper line", colour.at(s), report::Series::Style::dashed, {}};
      report::Series kin{s + " kinematic (joint)", colour.at(s), report::Series::Style::solid, {}};
      const auto d = turn::domain(type, o.radius_m);
      const double lo = std::max(0.0, d.min_m), hi = std::min(14.0, d.max_m);
      for (int i = 0; i <= 100; ++i) {
        const double x = lo + (hi - lo) * i / 100.0;
        line.points.emplace_back(x, paper_line(s)(x));
        if (const auto t = model->turn_s(type, x)) kin.points.emplace_back(x, *t);
      }
      if (!pts.points.empty()) plot.series.push_back(std::move(pts));
      plot.series.push_back(std::move(line));
      if (joint) plot.series.push_back(std::move(kin));
    }
    core::write_file_atomically(o.svg_path, report::render_svg(plot));
  }
  if (o.json)
    fmt::print("{}\n", out.dump(2));
  else
    fmt::print("{}", text_out);
  return kOk;
}

}  // namespace

Runner add_calibrate(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("calibrate", "Fit the paper's measured times: its straight lines and the kinematic model");
  sub->add_option("--data", o->data_path, "Measurements (series,x_m,y); default: the paper's Appendices 1-4")
      ->check(input_path())
      ->type_name("FILE");
  sub->add_option("--radius-m", o->radius_m, "Turning radius r of the turn paths, m")
      ->check(positive_finite(0, 100))
      ->capture_default_str();
  sub->add_option("--svg", o->svg_path, "Also draw measured points, paper lines and the kinematic fit to PATH")
      ->check(output_path({"a chart", {".svg"}}))
      ->type_name("PATH");
  sub->add_flag("--json", o->json, "Print one JSON object");
  return [o] { return run(*o); };
}

}  // namespace tillsim::cli
