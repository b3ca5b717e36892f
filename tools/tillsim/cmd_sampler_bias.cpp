// `tillsim sampler-bias`: the cutting bias of a cylindrical sampler and layer separators on the
// mass-mean clod diameter, by the equal-sphere model of seed 002 §3.2 in exact geometry.
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "commands.hpp"
#include "tillsim/core/tidy.hpp"
#include "tillsim/soil/sampler_bias.hpp"

namespace tillsim::cli {
namespace {

using json = nlohmann::ordered_json;
using core::tidy;

struct Options {
  std::string arrangement = "lattice";
  double clod_mm = 16, sampler_mm = 200, separator_mm = 50;
  bool sampler_only = false, separator_only = false, json = false, table = false;
};

constexpr const char* kSumNote =
    "sampler and separator together: the sum of the two effects (the thesis finds them about additive below "
    "16 mm; for the sieve diameter at PD >= 16 mm its doubly cut pieces make the real effect larger, Table 3-2-6)";

json effects_json(const soil::CutEffects& e) {
  json j = json::object();
  for (int k = 0; k < 3; ++k)
    j[std::string(soil::kDiameterDefinitions[k])] = {
        {"mean_mm", tidy(e[k].mean_mm)}, {"sd_mm", tidy(e[k].sd_mm)}, {"effect_pct", tidy(e[k].effect_pct)}};
  return j;
}

int print_table(soil::Arrangement a) {
  fmt::print("cutting effect (PD − mean)/PD, % (eq. 16), {} arrangement; columns PD = 2 … 128 mm\n", soil::name(a));
  const char* defs[] = {"3-axis", "equal-volume", "sieve"};
  for (int sd : {100, 200, 300, 400, 500})
    for (int k = 0; k < 3; ++k) {
      fmt::print("  sampler SD {:>3} {:<12}", sd, defs[k]);
      for (int pd = 2; pd <= 128; pd *= 2)
        fmt::print(" {:>6}", pd < sd ? fmt::format("{:.2f}", soil::sampler_cut(a, pd, sd)[k].effect_pct) : std::string("—"));
      fmt::print("\n");
    }
  for (int spl : {50, 100, 150})
    for (int k = 0; k < 3; ++k) {
      fmt::print("  separator {:>3} {:<12}", spl, defs[k]);
      for (int pd = 2; pd <= 128; pd *= 2)
        fmt::print(" {:>6}", pd < spl ? fmt::format("{:.2f}", soil::separator_cut(a, pd, spl)[k].effect_pct) : std::string("—"));
      fmt::print("\n");
    }
  return kOk;
}

int run(const Options& o) {
  const auto a = o.arrangement == "lattice" ? soil::Arrangement::lattice : soil::Arrangement::close_packed;
  if (o.table) return print_table(a);
  if (o.sampler_only && o.separator_only) {
    usage_error("sampler-bias", "--separator-only", "give at most one of --sampler-only and --separator-only");
    return kUsageError;
  }
  const bool do_sampler = !o.separator_only, do_separator = !o.sampler_only;
  if (do_sampler && o.clod_mm >= o.sampler_mm) {
    usage_error("sampler-bias", "--clod-mm", "the clod diameter must be smaller than the sampler diameter");
    return kUsageError;
  }
  if (do_sampler && o.sampler_mm / o.clod_mm > soil::kMaxSamplerRatio) {
    usage_error("sampler-bias", "--sampler-mm",
                fmt::format("the sampler diameter may be at most {:g} clod diameters (SD/PD = {:g})",
                            soil::kMaxSamplerRatio, o.sampler_mm / o.clod_mm));
    return kUsageError;
  }
  if (do_separator && o.clod_mm >= o.separator_mm) {
    usage_error("sampler-bias", "--clod-mm", "the clod diameter must be smaller than the separator spacing");
    return kUsageError;
  }
  std::optional<soil::CutEffects> s, p;
  if (do_sampler) s = soil::sampler_cut(a, o.clod_mm, o.sampler_mm);
  if (do_separator) p = soil::separator_cut(a, o.clod_mm, o.separator_mm);
  const char* defs[] = {"3-axis", "equal-volume", "sieve"};
  if (o.json) {
    json j{{"arrangement", soil::name(a)}, {"clod_diameter_mm", tidy(o.clod_mm)}};
    if (s) j["sampler_diameter_mm"] = tidy(o.sampler_mm);
    if (p) j["separator_spacing_mm"] = tidy(o.separator_mm);
    if (s) j["sampler"] = effects_json(*s);
    if (p) j["separator"] = effects_json(*p);
    if (s && p) {
      json sum = json::object();
      for (int k = 0; k < 3; ++k) sum[std::string(soil::kDiameterDefinitions[k])] = {{"effect_pct", tidy((*s)[k].effect_pct + (*p)[k].effect_pct)}};
      j["both_sum"] = sum;
      j["both_note"] = kSumNote;
    }
    fmt::print("{}\n", j.dump(2));
    return kOk;
  }
  fmt::print("cutting bias of the mass-mean clod diameter, equal spheres PD = {:g} mm, {} arrangement\n", o.clod_mm, soil::name(a));
  auto show = [&](const char* what, const soil::CutEffects& e) {
    fmt::print("  {}\n", what);
    for (int k = 0; k < 3; ++k)
      fmt::print("    {:<13} mean {:>9.4f} mm  SD over positions {:>7.4f} mm  effect {:>6.2f} %\n", defs[k], e[k].mean_mm,
                 e[k].sd_mm, e[k].effect_pct);
  };
  if (s) show(fmt::format("sampler, inner diameter {:g} mm (121 positions):", o.sampler_mm).c_str(), *s);
  if (p) show(fmt::format("separators {:g} mm apart (20 positions):", o.separator_mm).c_str(), *p);
  if (s && p) {
    fmt::print("  both: {}\n", kSumNote);
    for (int k = 0; k < 3; ++k) fmt::print("    {:<13} effect {:>6.2f} %\n", defs[k], (*s)[k].effect_pct + (*p)[k].effect_pct);
  }
  return kOk;
}

}  // namespace

Runner add_sampler_bias(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("sampler-bias", "Sampler and separator cutting bias of the mass-mean clod diameter (seed 002 §3.2)");
  sub->add_option("--arrangement", o->arrangement, "Clod arrangement")->check(CLI::IsMember({"lattice", "close_packed"}))->capture_default_str();
  sub->add_option("--clod-mm", o->clod_mm, "Clod (sphere) diameter PD, mm")->check(positive_finite(0.01, 1000))->capture_default_str();
  sub->add_option("--sampler-mm", o->sampler_mm, "Sampler inner diameter SD, mm")->check(positive_finite(1, 5000))->capture_default_str();
  sub->add_option("--separator-mm", o->separator_mm, "Separator spacing SPL, mm")->check(positive_finite(1, 5000))->capture_default_str();
  sub->add_flag("--sampler-only", o->sampler_only, "The sampler cut alone");
  sub->add_flag("--separator-only", o->separator_only, "The separator cut alone");
  sub->add_flag("--table", o->table, "Print the thesis' grid (Tables 3-2-3/3-2-4 and 3-2-5) for the arrangement");
  sub->add_flag("--json", o->json, "Print one JSON object");
  return [o] { return run(*o); };
}

}  // namespace tillsim::cli
