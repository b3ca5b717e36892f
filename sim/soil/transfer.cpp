#include "tillsim/soil/transfer.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "tillsim/core/parse.hpp"
#include "tillsim/soil/movement.hpp"

namespace tillsim::soil {

std::string_view builtin_pitch_series_csv();  // pitch_series_data.cpp.in

std::string_view name(RotorType t) { return t == RotorType::down_cut ? "down_cut" : "up_cut"; }

std::optional<RotorType> rotor_type_from_name(std::string_view s) {
  for (auto r : {RotorType::down_cut, RotorType::up_cut})
    if (name(r) == s) return r;
  return std::nullopt;
}

namespace {
// Table 4-2-7, mean over b2–b4 (up-cut with rake, pitch 32 mm, linear method), per cent.
constexpr double kUpCutTable427[3][3] = {{40.9, 36.8, 22.3}, {35.3, 33.4, 31.3}, {28.8, 29.7, 41.5}};
constexpr double kUpCutPitch_m = 0.032;
// "32 mm" as printed (Table 4-2-1) covers 31.5–32.5 mm.
constexpr double kUpCutHalfWidth_m = 0.0005;

/// The pitch in the case name "A-pitch-20.8mm" of the shipped file (Table 4-3-2).
double pitch_of(const std::string& case_name) {
  const auto at = case_name.find("-pitch-");
  const auto mm = case_name.rfind("mm");
  const auto v = at == std::string::npos || mm == std::string::npos
                     ? std::nullopt
                     : core::parse_number<double>(std::string_view(case_name).substr(at + 7, mm - at - 7));
  if (!v) throw std::logic_error("built-in pitch series: case without '-pitch-<mm>mm': " + case_name);
  return *v / 1000;
}
}  // namespace

const std::vector<PitchRow>& down_cut_pitch_rows() {
  static const std::vector<PitchRow> rows = [] {
    const auto cases = parse_movement_csv(builtin_pitch_series_csv(), "scenarios/soil/movement_pitch_series.csv");
    std::vector<PitchRow> out;
    for (const Case& c : cases) {
      // Fig. 4-3-3's method: EC sums corrected, then the midpoints of (24)–(26).
      const CaseResult r = analyse(c, true);
      const auto& mid = *r.R_midpoint[0];
      out.push_back({pitch_of(c.name), Eigen::RowVector3d(mid[0], mid[1], mid[2])});
    }
    return out;
  }();
  return rows;
}

Eigen::Matrix3d complete_circulant(const Eigen::RowVector3d& r) {
  Eigen::Matrix3d R;
  R << r(0), r(1), r(2),
       r(2), r(0), r(1),
       r(1), r(2), r(0);
  return R;
}

TransferMatrix transfer_matrix(RotorType rotor, double pitch_m) {
  if (!std::isfinite(pitch_m) || pitch_m <= 0) throw std::invalid_argument("transfer_matrix: pitch must be a finite number > 0 m");
  TransferMatrix t;
  t.rotor = rotor;
  t.pitch_m = pitch_m;
  t.flags.push_back("empirical default: single-pass plot data of one field (Ibaraki Univ., Andosol), seed 002");
  if (rotor == RotorType::up_cut) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) t.R(i, j) = kUpCutTable427[i][j] / 100;
    t.pitch_used_m = kUpCutPitch_m;
    t.pitch_clamped = std::abs(pitch_m - kUpCutPitch_m) > kUpCutHalfWidth_m;
    t.source = "Moriizumi (1990) Table 4-2-7, mean of b2-b4 (up-cut with rake, pitch 32 mm, linear method (23))";
    if (t.pitch_clamped)
      t.flags.push_back(fmt::format("pitch {:.1f} mm outside the data (32 mm only): the 32 mm matrix is used", pitch_m * 1000));
    return t;
  }
  const auto& rows = down_cut_pitch_rows();
  const double lo = rows.front().pitch_m, hi = rows.back().pitch_m;
  t.pitch_used_m = std::clamp(pitch_m, lo, hi);
  t.pitch_clamped = t.pitch_used_m != pitch_m;
  // The midpoints of (24)–(26) sum to 1 only to ~1e-4 (docs/soil-movement.md §4): each plot's row is
  // scaled to sum 1, then interpolated (convex, so the shares stay ≥ 0 and sum to 1).
  auto unit = [](const Eigen::RowVector3d& r) -> Eigen::RowVector3d { return r / r.sum(); };
  Eigen::RowVector3d row = unit(rows.back().row);
  for (std::size_t k = 0; k + 1 < rows.size(); ++k)
    if (t.pitch_used_m <= rows[k + 1].pitch_m) {
      const double w = (t.pitch_used_m - rows[k].pitch_m) / (rows[k + 1].pitch_m - rows[k].pitch_m);
      row = (1 - w) * unit(rows[k].row) + w * unit(rows[k + 1].row);
      break;
    }
  t.R = complete_circulant(row);
  t.row_completed = {false, true, true};
  t.source = "Moriizumi (1990) Tables 4-3-3 and 4-3-4 (down-cut, 160 rpm; upper row by EC-sum correction and the midpoints "
             "of (24)-(26), linear in pitch); rows 2-3 completed";
  t.flags.push_back("rows 2 and 3 (pre-tillage middle and lower) are not data: circulant completion of the upper row");
  if (t.pitch_clamped)
    t.flags.push_back(fmt::format("pitch {:.1f} mm outside the data ({:.1f}-{:.1f} mm): clamped to {:.1f} mm", pitch_m * 1000,
                                  lo * 1000, hi * 1000, t.pitch_used_m * 1000));
  return t;
}

LayerComposition layer_composition(const Eigen::Matrix3d& R, int passes) {
  if (passes < 0 || passes > kMaxPasses)
    throw std::invalid_argument(fmt::format("layer_composition: passes must be from 0 to {} (got {})", kMaxPasses, passes));
  LayerComposition c;
  c.passes = passes;
  for (int k = 0; k < passes; ++k) c.moved = c.moved * R;  // one pass more: where layer j's soil goes, by R
  c.composition = c.moved;
  for (int j = 0; j < 3; ++j) c.composition.col(j) /= c.moved.col(j).sum();
  c.extrapolated = passes > 1;
  if (c.extrapolated)
    c.flags.push_back(fmt::format("{} passes: R applied {} times, an extrapolation (the thesis measured single passes)", passes,
                                  passes));
  return c;
}

LayerComposition layer_composition(const TransferMatrix& t, int passes) {
  LayerComposition c = layer_composition(t.R, passes);
  c.flags.insert(c.flags.begin(), t.flags.begin(), t.flags.end());
  return c;
}

}  // namespace tillsim::soil
