#include "tillsim/soil/sampler_bias.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

namespace tillsim::soil {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSqrt2 = std::numbers::sqrt2;
constexpr double kSqrt3 = std::numbers::sqrt3;

/// Area of the intersection of two discs (radii R, r, centres d apart).
double lens_area(double R, double r, double d) {
  if (d >= R + r) return 0.0;
  if (d <= std::abs(R - r)) return kPi * std::min(R, r) * std::min(R, r);
  const double a1 = std::acos(std::clamp((d * d + r * r - R * R) / (2 * d * r), -1.0, 1.0));
  const double a2 = std::acos(std::clamp((d * d + R * R - r * r) / (2 * d * R), -1.0, 1.0));
  const double k = std::sqrt(std::max(0.0, (-d + r + R) * (d + r - R) * (d - r + R) * (d + r + R)));
  return r * r * a1 + R * R * a2 - k / 2;
}

double equal_volume_diameter(double v) { return v > 0 ? 2 * std::cbrt(3 * v / (4 * kPi)) : 0.0; }

/// Running sums of eq. (15): Σ VS·CD(K) and Σ VS.
struct Sums {
  std::array<double, 3> vd{};
  double v = 0;
  void add(double vs, const std::array<double, 3>& cd) {
    for (int k = 0; k < 3; ++k) vd[k] += vs * cd[k];
    v += vs;
  }
};

/// The sieve diameter of a cut piece from the signed distance XB of the cutting chord (plane) from the
/// clod centre and its half-length YB (SANPSETUKEI / SEPASETUKEI, Fig. 3-2-3).
double sieve_diameter(double pd, double xb, double yb) {
  const double pr = pd / 2, tp = pr * std::cos(kPi / 4);
  if (xb <= -tp) return yb * kSqrt2;
  if (xb < tp) return (pd + (xb + yb) * kSqrt2) / 2;
  return pd;
}

CutEffects summarise(double pd, const std::vector<std::array<double, 3>>& per_position) {
  CutEffects out;
  const auto n = static_cast<double>(per_position.size());
  for (int k = 0; k < 3; ++k) {
    double s = 0, ss = 0;
    for (const auto& p : per_position) s += p[k];
    const double mean = s / n;
    for (const auto& p : per_position) ss += (p[k] - mean) * (p[k] - mean);
    out[k] = {mean, n > 1 ? std::sqrt(ss / (n - 1)) : 0.0, (pd - mean) / pd * 100};  // eq. (16)
  }
  return out;
}

/// Clod centres of one horizontal row of clods covering a disc of radius `reach` about the origin.
std::vector<std::array<double, 2>> row_centres(Arrangement a, double pd, double reach, bool second_row) {
  std::vector<std::array<double, 2>> c;
  const double pr = pd / 2;
  if (a == Arrangement::lattice) {  // centres at half-integer multiples of PD (SANPCUT1)
    const int n = static_cast<int>(reach / pd) + 2;
    for (int i = -n; i <= n; ++i)
      for (int j = -n; j <= n; ++j) c.push_back({(i + 0.5) * pd, (j + 0.5) * pd});
  } else {  // hexagonal in the plane, nearest neighbours PD apart; the next row shifted by PR (BOTHCUT2)
    const int n = static_cast<int>(reach / pr) + 3, m = static_cast<int>(reach / (2 * kSqrt3 * pr)) + 2;
    for (int i = -n; i <= n; ++i)
      for (int j = -m; j <= m; ++j)
        c.push_back({i * pr + (second_row ? pr : 0.0), j * 2 * kSqrt3 * pr + ((i % 2 != 0) ? kSqrt3 * pr : 0.0)});
  }
  return c;
}

}  // namespace

std::string_view name(Arrangement a) { return a == Arrangement::lattice ? "lattice" : "close_packed"; }

double sphere_in_cylinder_volume(double r, double R, double d) {
  if (d + r <= R) return 4.0 / 3 * kPi * r * r * r;
  if (d >= R + r) return 0.0;
  // Slices z = r·sin t (dense where the slice radius changes fast), Simpson's rule on t ∈ [0, π/2], doubled.
  const int n = 240;  // even; the error at the tangency kinks is below 2e-5 relative (tested)
  const double h = (kPi / 2) / n;
  double s = 0;
  for (int i = 0; i <= n; ++i) {
    const double t = i * h, rho = r * std::cos(t);
    const double f = lens_area(R, rho, d) * r * std::cos(t);
    s += f * (i == 0 || i == n ? 1 : i % 2 ? 4 : 2);
  }
  return 2 * s * h / 3;
}

CutEffects sampler_cut(Arrangement arrangement, double pd, double sd, int steps) {
  if (!(pd > 0 && pd < sd) || steps < 1) throw std::invalid_argument(fmt::format("sampler_cut: need 0 < PD {} < SD {}", pd, sd));
  const double pr = pd / 2, sr = sd / 2, stu = pr / steps, vl = 4.0 / 3 * kPi * pr * pr * pr;
  const int rows = arrangement == Arrangement::lattice ? 1 : 2;  // every row alike in the lattice
  std::vector<std::vector<std::array<double, 2>>> centres;
  for (int row = 0; row < rows; ++row) centres.push_back(row_centres(arrangement, pd, sr + 2 * pd, row == 1));
  std::vector<std::array<double, 3>> per_position;
  for (int ix = 0; ix <= steps; ++ix)
    for (int iy = 0; iy <= steps; ++iy) {
      Sums sums;
      for (const auto& row : centres)
        for (const auto& c : row) {
          const double xi = std::hypot(c[0] - ix * stu, c[1] - iy * stu);
          if (xi <= sr - pr) {
            sums.add(vl, {pd, pd, pd});
            continue;
          }
          if (xi >= sr + pr) continue;
          // The cut piece (SANPSETUKEI): radial extent D, vertical A1, tangential A2 (Fig. 3-2-2).
          const double vs = sphere_in_cylinder_volume(pr, sr, xi);
          const double D = sr + pr - xi;
          const double a1 = D >= pr ? pd : 2 * std::sqrt(std::max(0.0, pr * pr - (D - pr) * (D - pr)));
          const double xa = (sr * sr - pr * pr + xi * xi) / (2 * xi);  // sampler centre to the common chord
          const double xb = xa - xi, yb = std::sqrt(std::max(0.0, sr * sr - xa * xa));
          const double a2 = xa > xi ? pd : 2 * yb;
          sums.add(vs, {(D + a1 + a2) / 3, equal_volume_diameter(vs), sieve_diameter(pd, xb, yb)});
        }
      per_position.push_back({sums.vd[0] / sums.v, sums.vd[1] / sums.v, sums.vd[2] / sums.v});
    }
  return summarise(pd, per_position);
}

CutEffects separator_cut(Arrangement arrangement, double pd, double spl, int positions) {
  if (!(pd > 0 && pd < spl) || positions < 1)
    throw std::invalid_argument(fmt::format("separator_cut: need 0 < PD {} < SPL {}", pd, spl));
  const double pr = pd / 2, vl = 4.0 / 3 * kPi * pr * pr * pr;
  // One vertical column of clods: centres PD apart in the lattice, √3·PR in the close packing.
  const double period = arrangement == Arrangement::lattice ? pd : kSqrt3 * pr;
  std::vector<std::array<double, 3>> per_position;
  for (int z = 0; z < positions; ++z) {
    const double lo = z * period / positions, hi = lo + spl;
    Sums sums;
    const int n = static_cast<int>(spl / period) + 3;
    for (int k = -2; k <= n; ++k) {
      const double c = pr + k * period;
      if (c - pr >= lo && c + pr <= hi) {
        sums.add(vl, {pd, pd, pd});
        continue;
      }
      if (c + pr <= lo || c - pr >= hi) continue;
      const double ls = c - pr < lo ? c + pr - lo : hi - (c - pr);  // the cap inside the layer (SEPASETUKEI)
      const double vs = kPi * (ls * ls * pr - ls * ls * ls / 3);
      const double a1 = ls >= pr ? pd : 2 * std::sqrt(std::max(0.0, pr * pr - (pr - ls) * (pr - ls)));
      const double yb = std::sqrt(std::max(0.0, pr * pr - (pr - ls) * (pr - ls))), xb = ls - pr;
      sums.add(vs, {(2 * a1 + ls) / 3, equal_volume_diameter(vs), sieve_diameter(pd, xb, yb)});
    }
    per_position.push_back({sums.vd[0] / sums.v, sums.vd[1] / sums.v, sums.vd[2] / sums.v});
  }
  return summarise(pd, per_position);
}

}  // namespace tillsim::soil
