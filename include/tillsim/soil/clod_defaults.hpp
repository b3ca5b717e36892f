#pragma once
/// Per-layer clod-size distributions of one rotary pass from a shipped table of Weibull rows built
/// from the values Moriizumi (seed 002) reports (Tables 3-1-5, 3-3-9, 3-3-10; docs/soil-clods.md).
/// EMPIRICAL DEFAULTS: the thesis has no model from tillage settings to clods, only these few
/// measured distributions; every result says so and names its source row (docs/soil-clods.md).
///
/// Lookup keys: rotor type, soil, layer (the thesis' three 5 cm layers) and tilling pitch — the
/// settings the thesis links to clod size (§3.3.3). Moisture is not a key: the thesis gives no numbers.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tillsim/soil/rotor_type.hpp"
#include "tillsim/soil/weibull.hpp"

namespace tillsim::soil {

/// The soils with clod data: the alluvial paddy (SiC, gray lowland soil, Kawasato) and the diluvial
/// upland (CL–LiC, light-coloured Andosol, Ami) of Table 3-1-1. The diluvial paddy has no distribution
/// printed (only means, §3.3.3.2), so it is not offered.
enum class Soil { alluvial_paddy, diluvial_upland };
/// The three sampling layers of §3.3 / Fig. 5-3-1: 0–5, 5–10 and 10–15 cm.
enum class Layer { upper, middle, lower };

[[nodiscard]] std::string_view name(Soil s);       ///< "alluvial_paddy", "diluvial_upland"
[[nodiscard]] std::string_view name(Layer l);      ///< "upper", "middle", "lower"
[[nodiscard]] std::optional<Soil> soil_from_name(std::string_view s);
[[nodiscard]] std::optional<Layer> layer_from_name(std::string_view s);
/// The layer holding depth d below the surface: < 0.05 m upper, < 0.10 m middle, else lower.
[[nodiscard]] Layer layer_at_depth(double depth_m);

/// One row of the table.
struct ClodRow {
  std::string id;
  RotorType rotor{};
  Soil soil{};
  std::optional<Layer> layer;                 ///< empty: the thesis does not state the layer
  std::optional<double> pitch_min_m, pitch_max_m;  ///< empty: the pitch is not reported
  Weibull weibull;
  bool is_default = false;  ///< looked up by clod_distribution; otherwise kept for reference
  std::string source;
};

/// The shipped table (scenarios/soil/clod_defaults.csv, built in).
[[nodiscard]] std::string_view builtin_clod_defaults_csv();
/// Parses a table in that format; throws core::InputError with every problem at once.
[[nodiscard]] std::vector<ClodRow> parse_clod_table(std::string_view text, const std::string& file_name);
/// The built-in table, parsed once.
[[nodiscard]] const std::vector<ClodRow>& clod_default_table();

/// A looked-up distribution and how far the data back it.
struct ClodDistribution {
  RotorType rotor{};
  Soil soil{};
  Layer layer{};
  double pitch_m = 0;
  Weibull weibull;
  double mean_mm = 0, sd_mm = 0, x50_mm = 0;          ///< mass-weighted (Table 3-1-14)
  double passing_10mm_pct = 0, passing_20mm_pct = 0;  ///< 砕土率 (upland 10 mm, paddy 20 mm)
  bool empirical_default = true;  ///< always: these are the thesis' few measurements, not a model
  /// The pitch lies outside the row's reported pitch range, or the row reports none: the nearest
  /// row is used unchanged (no extrapolation).
  bool clamped = false;
  /// "pitch_clamped", "pitch_not_in_data", "layer_not_in_data" (the row is for another or an
  /// unstated layer; the thesis gives no per-layer numbers), "rotor_not_in_data" (no row for this
  /// rotor on this soil: the other rotor's row is used).
  std::vector<std::string> flags;
  std::string row_id, source;
};

/// The distribution for one layer after one pass. Throws std::invalid_argument for a pitch that is
/// not finite and > 0.
[[nodiscard]] ClodDistribution clod_distribution(RotorType rotor, Soil soil, Layer layer, double pitch_m,
                                                 const std::vector<ClodRow>& table = clod_default_table());
/// The three layers, upper first.
[[nodiscard]] std::vector<ClodDistribution> clod_layers(RotorType rotor, Soil soil, double pitch_m,
                                                        const std::vector<ClodRow>& table = clod_default_table());

}  // namespace tillsim::soil
