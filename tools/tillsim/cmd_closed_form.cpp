// `tillsim closed-form`: every method of the paper's closed-form model in every variant, for one field.
#include <memory>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "commands.hpp"
#include "tillsim/analytic/formulas.hpp"
#include "tillsim/core/tidy.hpp"

namespace tillsim::cli {
namespace {

using analytic::Method;
using analytic::Variant;
using json = nlohmann::ordered_json;
using core::tidy;

struct Options {
  analytic::Layout layout;
  analytic::Coefficients coefficients;
  bool json = false;
};

json variant_json(const analytic::MethodTotals& t) {
  json j;
  for (Method m : analytic::kAllMethods) j[std::string(analytic::name(m)) + "_s"] = tidy(t[m]);
  j["best"] = analytic::name(t.best);
  return j;
}

json optional_number(const std::optional<double>& v) { return v ? json(tidy(*v)) : json(nullptr); }

int run(const Options& o) {
  const auto problems = analytic::layout_problems(o.coefficients, o.layout);
  for (const auto& p : problems) usage_error("closed-form", option_name(p.member), p.message);
  if (!problems.empty()) return kUsageError;

  const auto& c = o.coefficients;
  const auto& f = o.layout;
  std::string why;
  const auto published = analytic::published_totals(c, f, &why);
  const auto exact = analytic::method_totals(c, f, Variant::exact);
  const auto repaired = analytic::method_totals(c, f, Variant::repaired);
  const double area_m2 = f.width_m * f.length_m;

  if (o.json) {
    json j;
    j["width_m"] = f.width_m;
    j["length_m"] = f.length_m;
    j["headland_m"] = f.headland_m;
    j["section_m"] = f.section_m;
    j["area_m2"] = area_m2;
    j["l_over_w"] = tidy(f.length_m / f.width_m);
    if (published) {
      j["published"] = {{"mixed_s", tidy(published->mixed_s)},
                        {"semi_continuous_s", tidy(published->semi_continuous_s)},
                        {"best", analytic::name(published->best)}};
    } else {
      j["published"] = nullptr;
      j["published_note"] = why;
    }
    j["exact"] = variant_json(exact);
    j["repaired"] = variant_json(repaired);
    j["crossover_width_m"] = {
        {"published", published ? json(tidy(analytic::crossover_width_published_m(f.length_m))) : json(nullptr)},
        {"exact", optional_number(analytic::crossover_width_m(c, f, Variant::exact))},
        {"repaired", optional_number(analytic::crossover_width_m(c, f, Variant::repaired))}};
    fmt::print("{}\n", j.dump(2));
    return kOk;
  }

  fmt::print("Ong & Lee closed-form model: field W {:g} m × L {:g} m ({:g} m², L/W {:.3g}), headland {:g} m, "
             "section {:g} m\n\n",
             f.width_m, f.length_m, area_m2, f.length_m / f.width_m, f.headland_m, f.section_m);
  fmt::print("{:<17}{:>17}{:>17}{:>17}{:>16}\n", "method", "published (s)", "exact (s)", "repaired (s)",
             "repaired s/10a");
  for (Method m : analytic::kAllMethods) {
    std::string pub = "-";
    if (published && m == Method::mixed) pub = fmt::format("{:.2f}", published->mixed_s);
    if (published && m == Method::semi_continuous) pub = fmt::format("{:.2f}", published->semi_continuous_s);
    fmt::print("{:<17}{:>17}{:>17.2f}{:>17.2f}{:>16.1f}\n", analytic::name(m), pub, exact[m], repaired[m],
               repaired[m] / (area_m2 / 1000.0));
  }
  fmt::print("{:<17}{:>17}{:>17}{:>17}\n", "best", published ? analytic::name(published->best) : "-",
             analytic::name(exact.best), analytic::name(repaired.best));
  if (!published) fmt::print("\npublished: not given: {}\n", why);
  fmt::print("\nmixed vs semi-continuous crossover (15) at this L: ");
  if (published) fmt::print("published W = {:.2f} m, ", analytic::crossover_width_published_m(f.length_m));
  const auto w_exact = analytic::crossover_width_m(c, f, Variant::exact);
  fmt::print("exact W = {}; repaired: {}\n", w_exact ? fmt::format("{:.2f} m", *w_exact) : "none",
             analytic::crossover_width_m(c, f, Variant::repaired) ? "crosses" : "mixed never wins (E9)");
  fmt::print("published = printed coefficients (Table 1); exact = exact arithmetic; repaired = exact with "
             "both mixed headland strips (E9)\n");
  return kOk;
}

}  // namespace

Runner add_closed_form(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("closed-form", "Evaluate the paper's closed-form model (1)-(15) for one field");
  sub->add_option("--width-m", o->layout.width_m, "Field width W, m")->check(positive_finite())->capture_default_str();
  sub->add_option("--length-m", o->layout.length_m, "Field length L (along the passes), m")
      ->check(positive_finite())
      ->capture_default_str();
  sub->add_option("--headland-m", o->layout.headland_m, "Headland width l, m")
      ->check(positive_finite(0, 1e3))
      ->capture_default_str();
  sub->add_option("--section-m", o->layout.section_m, "Unit turning section (land) width w, m")
      ->check(positive_finite())
      ->capture_default_str();
  sub->add_option("--plow-width-m", o->coefficients.plow_width_m, "Plow working width b, m")
      ->check(positive_finite(0.05, 50))
      ->capture_default_str();
  sub->add_option("--speed-m-s", o->coefficients.work_speed_m_s, "Straight plowing speed V1, m/s")
      ->check(positive_finite(0.01, 50))
      ->capture_default_str();
  sub->add_option("--turn-radius-m", o->coefficients.min_turn_radius_m,
                  "Minimum turning radius r (Ω below 2r, U above), m")
      ->check(positive_finite(0, 100))
      ->capture_default_str();
  sub->add_flag("--json", o->json, "Print one JSON object instead of the table");
  return [o] { return run(*o); };
}

}  // namespace tillsim::cli
