#pragma once
/// How much a cylindrical sampler and the layer separators lower the measured mass-mean clod
/// diameter: the equal-sphere model of Moriizumi §3.2 (docs/soil-clods.md), in exact geometry
/// (sphere ∩ cylinder volumes by integration over slices, spherical caps), not a port of the BASIC.
/// Sizes in mm, as the thesis' tables.

#include <array>
#include <string_view>

namespace tillsim::soil {

/// Fig. 3-2-1: the square lattice (格子状分布) and the close packing (最密分布: rows √3·PR apart,
/// alternate rows shifted by PR).
enum class Arrangement { lattice, close_packed };
[[nodiscard]] std::string_view name(Arrangement a);  ///< "lattice", "close_packed"

/// The three clod-diameter definitions of §3.2.2.2, in this order: 3-axis (D + A1 + A2)/3,
/// equal-volume sphere, sieve diameter (Fig. 3-2-3).
inline constexpr std::array<std::string_view, 3> kDiameterDefinitions{"three_axis", "equal_volume", "sieve"};

/// One definition: the mass-mean diameter (eq. 15) averaged over the positions, its sample SD over
/// the positions, and the effect (PD − mean)/PD·100 % (eq. 16).
struct CutEffect {
  double mean_mm = 0, sd_mm = 0, effect_pct = 0;
};
using CutEffects = std::array<CutEffect, 3>;

/// The largest sampler-to-clod diameter ratio SD/PD sampler_cut accepts: the work grows as SD/PD (only
/// the clods the sampler wall cuts are integrated; those wholly inside are counted column by column),
/// and the thesis' grid goes to 250. Larger ratios throw std::invalid_argument.
inline constexpr double kMaxSamplerRatio = 1000;
/// The largest mesh of sampler positions (steps per clod radius; the thesis: 10) and number of
/// separator phases (the thesis: 20) accepted, and the largest SPL/PD (the work grows as their
/// product); beyond, std::invalid_argument before any work.
inline constexpr int kMaxSamplerSteps = 100, kMaxSeparatorPositions = 1000;
inline constexpr double kMaxSeparatorRatio = 1e6;

/// Sampler cut only (§3.2.3, SANPCUT1): the sampler centre visits an (steps+1)² mesh over one clod
/// radius in x and y (the thesis: 10 steps, 121 positions). Requires 0 < PD < SD, SD/PD ≤ kMaxSamplerRatio,
/// 1 ≤ steps ≤ kMaxSamplerSteps.
[[nodiscard]] CutEffects sampler_cut(Arrangement arrangement, double clod_diameter_mm, double sampler_diameter_mm,
                                     int steps = 10);

/// Separator cut only (SEPACUT2): the layer between two separators SPL apart, the lower separator at
/// `positions` phases over one row period (the thesis: 20). Requires 0 < PD < SPL, SPL/PD ≤
/// kMaxSeparatorRatio, 1 ≤ positions ≤ kMaxSeparatorPositions.
[[nodiscard]] CutEffects separator_cut(Arrangement arrangement, double clod_diameter_mm, double separator_spacing_mm,
                                       int positions = 20);

/// Volume of a sphere of radius r whose centre is at horizontal distance d from the axis of a
/// cylinder of radius R, inside the cylinder (exact up to the integration, relative error < 2e-5).
[[nodiscard]] double sphere_in_cylinder_volume(double r, double R, double d);

}  // namespace tillsim::soil
