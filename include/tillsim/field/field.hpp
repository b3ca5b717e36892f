#pragma once
/// The rectangular field: L × W with headlands of width l at both ends (and a ring of width l for
/// the ring methods). Field frame: origin at the lower-left corner, x across (0…W), y along the
/// passes (0…L), metres.

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace tillsim::field {

/// Scenario section `field`.
struct FieldDef {
  double length_m = 200.0;  ///< L, along the inner passes
  double width_m = 50.0;    ///< W, across the passes
  double headland_m = 7.0;  ///< l, headland width (both ends) and ring width
  /// The soil, for a rotary pass's soil outcomes (seed 002, soil::Soil): alluvial_paddy (SiC, the
  /// thesis' Kawasato paddy) or diluvial_upland (CL–LiC Andosol).
  std::string soil = "alluvial_paddy";
};

/// An axis-aligned rectangle in the field frame, m.
struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  [[nodiscard]] double width() const { return x1 - x0; }
  [[nodiscard]] double height() const { return y1 - y0; }
  [[nodiscard]] double area() const { return width() * height(); }
};

/// The whole field.
[[nodiscard]] inline Rect bounds(const FieldDef& f) { return {0.0, 0.0, f.width_m, f.length_m}; }

/// The bunds as a closed counter-clockwise polygon: (0,0), (W,0), (W,L), (0,L). Edge k runs from
/// corner k to corner k+1: 0 south (y = 0), 1 east (x = W), 2 north (y = L), 3 west (x = 0).
[[nodiscard]] std::vector<Eigen::Vector2d> bunds(const FieldDef& f);
/// "south", "east", "north", "west" for edge 0…3 of bunds(); the two ends of the passes are
/// south and north.
[[nodiscard]] const char* bund_name(std::size_t edge);

/// Number of strips of width `strip_m` that cover `extent_m`: rounded up (`ceil`, the last strip
/// narrower) or to the nearest whole number (at least 1). Robust to floating-point noise:
/// 21 m at 0.7 m is 30 strips, not 31.
[[nodiscard]] int strip_count(double extent_m, double strip_m, bool round_up);

}  // namespace tillsim::field
