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

/// One column of clod centres of a horizontal row: x fixed, y = y0 + j·step for every integer j.
struct Column {
  double x, y0, step;
};

/// The columns of one horizontal row of clods, i-th column for every integer i (no storage: the
/// caller asks for the columns it needs).
/// Lattice: centres at half-integer multiples of PD (SANPCUT1). Close packing: hexagonal in the plane,
/// nearest neighbours PD apart, the next row shifted by PR (BOTHCUT2).
struct RowLayout {
  Arrangement a;
  double pd;
  bool second_row;
  [[nodiscard]] double pitch() const { return a == Arrangement::lattice ? pd : pd / 2; }  // column spacing
  [[nodiscard]] double x_offset() const { return a == Arrangement::lattice ? pd / 2 : (second_row ? pd / 2 : 0.0); }
  [[nodiscard]] Column column(long long i) const {
    const double pr = pd / 2;
    if (a == Arrangement::lattice) return {(static_cast<double>(i) + 0.5) * pd, 0.5 * pd, pd};
    return {static_cast<double>(i) * pr + (second_row ? pr : 0.0), (i % 2 != 0) ? kSqrt3 * pr : 0.0, 2 * kSqrt3 * pr};
  }
};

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
  if (!(pd > 0 && pd < sd) || steps < 1 || steps > kMaxSamplerSteps)
    throw std::invalid_argument(fmt::format("sampler_cut: need 0 < PD {} < SD {} and 1 ≤ steps {} ≤ {}", pd, sd, steps, kMaxSamplerSteps));
  if (sd / pd > kMaxSamplerRatio)
    throw std::invalid_argument(fmt::format("sampler_cut: SD/PD {} exceeds {}", sd / pd, kMaxSamplerRatio));
  const double pr = pd / 2, sr = sd / 2, stu = pr / steps, vl = 4.0 / 3 * kPi * pr * pr * pr;
  const double r_in = sr - pr, r_out = sr + pr;
  const int rows = arrangement == Arrangement::lattice ? 1 : 2;  // every row alike in the lattice
  std::vector<std::array<double, 3>> per_position;
  for (int ix = 0; ix <= steps; ++ix)
    for (int iy = 0; iy <= steps; ++iy) {
      const double px = ix * stu, py = iy * stu;
      Sums sums;
      long long whole = 0;  // clods wholly inside, counted column by column (never stored)
      // One clod centre: wholly inside, cut (SANPSETUKEI: radial extent D, vertical A1, tangential A2,
      // Fig. 3-2-2) or outside.
      auto visit = [&](double cx, double cy) {
        const double xi = std::hypot(cx - px, cy - py);
        if (xi <= r_in) {
          ++whole;
          return;
        }
        if (xi >= r_out) return;
        const double vs = sphere_in_cylinder_volume(pr, sr, xi);
        const double D = sr + pr - xi;
        const double a1 = D >= pr ? pd : 2 * std::sqrt(std::max(0.0, pr * pr - (D - pr) * (D - pr)));
        const double xa = (sr * sr - pr * pr + xi * xi) / (2 * xi);  // sampler centre to the common chord
        const double xb = xa - xi, yb = std::sqrt(std::max(0.0, sr * sr - xa * xa));
        const double a2 = xa > xi ? pd : 2 * yb;
        sums.add(vs, {(D + a1 + a2) / 3, equal_volume_diameter(vs), sieve_diameter(pd, xb, yb)});
      };
      for (int row = 0; row < rows; ++row) {
        const RowLayout layout{arrangement, pd, row == 1};
        const double pitch = layout.pitch(), x0 = layout.x_offset();
        // Only the columns within SR + PR of the sampler centre can hold a clod that meets it; one
        // column of margin each side, the exact test decides.
        const auto ilo = static_cast<long long>(std::floor((px - r_out - x0) / pitch)) - 1;
        const auto ihi = static_cast<long long>(std::ceil((px + r_out - x0) / pitch)) + 1;
        for (long long i = ilo; i <= ihi; ++i) {
          const Column c = layout.column(i);
          const double dx = c.x - px;
          if (std::abs(dx) >= r_out) continue;
          const double wo = std::sqrt(r_out * r_out - dx * dx);
          const auto jlo = static_cast<long long>(std::floor((py - wo - c.y0) / c.step)) - 1;
          const auto jhi = static_cast<long long>(std::ceil((py + wo - c.y0) / c.step)) + 1;
          // Centres a whole step inside the disc of radius SR − PR are surely whole clods: counted
          // without visiting; the rest of the column (the annulus and the margins) by the exact test.
          long long klo = jhi + 1, khi = jhi;  // empty
          if (std::abs(dx) < r_in) {
            const double wi = std::sqrt(r_in * r_in - dx * dx);
            klo = static_cast<long long>(std::ceil((py - wi - c.y0) / c.step)) + 1;
            khi = static_cast<long long>(std::floor((py + wi - c.y0) / c.step)) - 1;
          }
          if (klo <= khi) {
            whole += khi - klo + 1;
            for (long long j = jlo; j < klo; ++j) visit(c.x, c.y0 + static_cast<double>(j) * c.step);
            for (long long j = khi + 1; j <= jhi; ++j) visit(c.x, c.y0 + static_cast<double>(j) * c.step);
          } else {
            for (long long j = jlo; j <= jhi; ++j) visit(c.x, c.y0 + static_cast<double>(j) * c.step);
          }
        }
      }
      const double wv = static_cast<double>(whole) * vl;
      sums.v += wv;
      for (int k = 0; k < 3; ++k) sums.vd[k] += wv * pd;
      per_position.push_back({sums.vd[0] / sums.v, sums.vd[1] / sums.v, sums.vd[2] / sums.v});
    }
  return summarise(pd, per_position);
}

CutEffects separator_cut(Arrangement arrangement, double pd, double spl, int positions) {
  if (!(pd > 0 && pd < spl) || !(spl / pd <= kMaxSeparatorRatio) || positions < 1 || positions > kMaxSeparatorPositions)
    throw std::invalid_argument(fmt::format("separator_cut: need 0 < PD {} < SPL {}, SPL/PD ≤ {:g} and 1 ≤ positions {} ≤ {}", pd,
                                            spl, kMaxSeparatorRatio, positions, kMaxSeparatorPositions));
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
