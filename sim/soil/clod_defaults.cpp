#include "tillsim/soil/clod_defaults.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

#include <fmt/format.h>

#include "tillsim/core/csv.hpp"
#include "tillsim/core/diagnostic.hpp"
#include "tillsim/core/parse.hpp"

namespace tillsim::soil {

std::string_view name(Soil s) { return s == Soil::alluvial_paddy ? "alluvial_paddy" : "diluvial_upland"; }
std::string_view name(Layer l) { return l == Layer::upper ? "upper" : l == Layer::middle ? "middle" : "lower"; }

std::optional<Soil> soil_from_name(std::string_view s) {
  for (auto v : {Soil::alluvial_paddy, Soil::diluvial_upland})
    if (name(v) == s) return v;
  return std::nullopt;
}
std::optional<Layer> layer_from_name(std::string_view s) {
  for (auto v : {Layer::upper, Layer::middle, Layer::lower})
    if (name(v) == s) return v;
  return std::nullopt;
}

Layer layer_at_depth(double depth_m) { return depth_m < 0.05 ? Layer::upper : depth_m < 0.10 ? Layer::middle : Layer::lower; }

std::vector<ClodRow> parse_clod_table(std::string_view text, const std::string& file) {
  std::vector<core::Diagnostic> errors;
  std::vector<ClodRow> out;
  const char* header = "id,rotor,soil,layer,pitch_min_mm,pitch_max_mm,m,a_per_mm,b,mean_mm,sd_mm,role,source";
  for (const core::CsvRow& row : core::read_csv(text, header, 13, file, errors).rows) {
    const auto& f = row.fields;
    auto err = [&](int i, std::string msg) { errors.push_back(core::at(file, f[i], std::move(msg))); };
    auto num = [&](int i, bool required) -> std::optional<double> {
      if (f[i].text.empty()) {
        if (required) err(i, "a number is required");
        return std::nullopt;
      }
      const auto v = core::parse_number<double>(f[i].text);
      if (!v || !std::isfinite(*v)) err(i, fmt::format("'{}' is not a finite number", f[i].text));
      return v && std::isfinite(*v) ? v : std::nullopt;
    };
    ClodRow r;
    r.id = std::string(f[0].text);
    const auto rotor = rotor_type_from_name(f[1].text);
    const auto soil = soil_from_name(f[2].text);
    if (!rotor) err(1, "rotor: must be up_cut or down_cut");
    if (!soil) err(2, "soil: must be alluvial_paddy or diluvial_upland");
    if (f[3].text != "any") {
      r.layer = layer_from_name(f[3].text);
      if (!r.layer) err(3, "layer: must be upper, middle, lower or any");
    }
    const auto p0 = num(4, false), p1 = num(5, false);
    if (p0.has_value() != p1.has_value() || (p0 && (*p0 <= 0 || *p1 < *p0)))
      err(4, "pitch_min_mm, pitch_max_mm: both empty, or 0 < min ≤ max");
    const auto m = num(6, true), a = num(7, false), b = num(8, false), mean = num(9, false), sd = num(10, false);
    if (m && !(*m == 0.5 || *m == 1 || *m == 2)) err(6, "m: the thesis' shapes are 0.5, 1 and 2");
    const bool line = a && b && !mean && !sd, moments = mean && sd && !a && !b;
    if (!line && !moments) err(7, "give either a_per_mm and b, or mean_mm and sd_mm");
    if ((a && *a <= 0) || (sd && *sd <= 0)) err(a && *a <= 0 ? 7 : 10, "a_per_mm and sd_mm must be > 0");
    if (f[11].text != "default" && f[11].text != "example") err(11, "role: must be default or example");
    if (f[12].text.empty()) err(12, "source: every row names its source");
    if (rotor) r.rotor = *rotor;
    if (soil) r.soil = *soil;
    if (p0 && p1) r.pitch_min_m = *p0 / 1000, r.pitch_max_m = *p1 / 1000;
    if (m && line) r.weibull = {*m, *a, *b};
    if (m && moments && *sd > 0) r.weibull = Weibull::from_mean_sd(*m, *mean, *sd);
    r.is_default = f[11].text == "default";
    r.source = std::string(f[12].text);
    out.push_back(std::move(r));
  }
  core::sort_by_position(errors);
  if (!errors.empty()) throw core::InputError(std::move(errors));
  return out;
}

const std::vector<ClodRow>& clod_default_table() {
  static const std::vector<ClodRow> table = parse_clod_table(builtin_clod_defaults_csv(), "scenarios/soil/clod_defaults.csv");
  return table;
}

ClodDistribution clod_distribution(RotorType rotor, Soil soil, Layer layer, double pitch_m, const std::vector<ClodRow>& table) {
  if (!std::isfinite(pitch_m) || pitch_m <= 0) throw std::invalid_argument(fmt::format("clod_distribution: pitch {} m", pitch_m));
  ClodDistribution d;
  d.rotor = rotor, d.soil = soil, d.layer = layer, d.pitch_m = pitch_m;
  auto pick = [&](bool same_rotor) -> const ClodRow* {
    // The nearest row in pitch; among equals, one for this layer; then the table's order.
    const ClodRow* best = nullptr;
    std::tuple<double, bool> best_key{};
    for (const auto& r : table) {
      if (!r.is_default || r.soil != soil || (r.rotor == rotor) != same_rotor) continue;
      const double dist = !r.pitch_min_m ? std::numeric_limits<double>::infinity()
                          : pitch_m < *r.pitch_min_m ? *r.pitch_min_m - pitch_m
                          : pitch_m > *r.pitch_max_m ? pitch_m - *r.pitch_max_m
                                                     : 0.0;
      const std::tuple<double, bool> k{dist, r.layer != layer};
      if (!best || k < best_key) best = &r, best_key = k;
    }
    return best;
  };
  const ClodRow* row = pick(true);
  if (!row) {
    row = pick(false);
    d.flags.push_back("rotor_not_in_data");
  }
  if (!row) throw std::invalid_argument(fmt::format("clod_distribution: no default row for soil {}", name(soil)));
  if (!row->pitch_min_m) {
    d.flags.push_back("pitch_not_in_data");
    d.clamped = true;
  } else if (pitch_m < *row->pitch_min_m || pitch_m > *row->pitch_max_m) {
    d.flags.push_back("pitch_clamped");
    d.clamped = true;
  }
  if (row->layer != layer) d.flags.push_back("layer_not_in_data");
  d.weibull = row->weibull;
  d.mean_mm = d.weibull.mean_mm();
  d.sd_mm = d.weibull.sd_mm();
  d.x50_mm = d.weibull.x50_mm();
  d.passing_10mm_pct = 100 * d.weibull.passing(10);
  d.passing_20mm_pct = 100 * d.weibull.passing(20);
  d.row_id = row->id;
  d.source = row->source;
  return d;
}

std::vector<ClodDistribution> clod_layers(RotorType rotor, Soil soil, double pitch_m, const std::vector<ClodRow>& table) {
  std::vector<ClodDistribution> out;
  for (auto l : {Layer::upper, Layer::middle, Layer::lower}) out.push_back(clod_distribution(rotor, soil, l, pitch_m, table));
  return out;
}

}  // namespace tillsim::soil
