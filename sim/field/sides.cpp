// A traced boundary made drivable: its inside-only simplification (GEOS checks the result) and its
// corners and sides by the windowed turn (sides.hpp states the rule).
#include "tillsim/field/sides.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <utility>

#include "geos_handle.hpp"
#include "ring_contains.hpp"

namespace tillsim::field {

namespace {

using Eigen::Vector2d;
using Index = std::int64_t;  // a vertex counted on round the ring: vertex u mod n, one lap further

constexpr double kPi = std::numbers::pi;

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

double perimeter_m(const Polygon& v) {
  double l = 0;
  for (std::size_t k = 0; k < v.size(); ++k) l += (v[(k + 1) % v.size()] - v[k]).norm();
  return l;
}

bool finite(const Polygon& v) {
  return std::all_of(v.begin(), v.end(), [](const Vector2d& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); });
}

/// The vertices of a polygon in square cells, to find those near a chord without looking at all.
class VertexGrid {
 public:
  VertexGrid(const Polygon& v, double cell_m) : lo_(v[0]) {
    Vector2d hi = v[0];
    for (const auto& p : v) lo_ = lo_.cwiseMin(p), hi = hi.cwiseMax(p);
    cell_ = std::max(cell_m, (hi - lo_).maxCoeff() * 1e-6);  // at most a million cells across
    for (std::size_t k = 0; k < v.size(); ++k) cells_.emplace_back(key(v[k]), k);
    std::sort(cells_.begin(), cells_.end());
  }
  /// Every vertex within reach_m of the segment p–q (and some further), each once, ascending.
  [[nodiscard]] std::vector<std::size_t> near(const Vector2d& p, const Vector2d& q, double reach_m) const {
    const auto steps = static_cast<Index>(std::ceil((q - p).norm() / (cell_ / 2))) + 1;
    const auto r = static_cast<Index>(std::ceil(reach_m / cell_)) + 1;
    std::vector<std::uint64_t> keys;
    for (Index s = 0; s <= steps; ++s) {
      const auto [cx, cy] = cell(p + (q - p) * (static_cast<double>(s) / static_cast<double>(steps)));
      for (Index dx = -r; dx <= r; ++dx)
        for (Index dy = -r; dy <= r; ++dy) keys.push_back(pack(cx + dx, cy + dy));
    }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    std::vector<std::size_t> out;
    for (const auto k : keys)
      for (auto it = std::lower_bound(cells_.begin(), cells_.end(), std::pair<std::uint64_t, std::size_t>{k, 0});
           it != cells_.end() && it->first == k; ++it)
        out.push_back(it->second);
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  [[nodiscard]] std::pair<Index, Index> cell(const Vector2d& p) const {
    return {static_cast<Index>(std::floor((p.x() - lo_.x()) / cell_)), static_cast<Index>(std::floor((p.y() - lo_.y()) / cell_))};
  }
  [[nodiscard]] static std::uint64_t pack(Index cx, Index cy) {
    // Cells around the polygon's box stay within ±2^31 (a million across, a few beyond).
    return (static_cast<std::uint64_t>(cx + (Index{1} << 31)) << 32) | static_cast<std::uint64_t>(cy + (Index{1} << 31));
  }
  [[nodiscard]] std::uint64_t key(const Vector2d& p) const {
    const auto [cx, cy] = cell(p);
    return pack(cx, cy);
  }
  Vector2d lo_;
  double cell_ = 1.0;
  std::vector<std::pair<std::uint64_t, std::size_t>> cells_;
};

/// Whether x lies inside or on the pocket that the chain of vertices i … j (counted on round the
/// ring) and the chord from j back to i enclose.
bool in_pocket(const Polygon& v, std::size_t i, std::size_t j, const Vector2d& x) {
  return detail::ring_contains(j - i + 1, [&](std::size_t k) -> const Vector2d& { return v[(i + k) % v.size()]; }, x);
}

/// One pass of the inside-only Douglas–Peucker at `tol_m`: the vertices kept, ascending. A chain
/// whose vertices all lie outside its chord (to within a nanometre) and within tol_m of it is
/// replaced by the chord when no other vertex of the polygon lies in the pocket between them: then
/// no edge crosses the chord either (one that did would have to end in the pocket, as it cannot
/// cross the chain), so the chord lies inside the polygon and the result stays simple.
std::vector<std::size_t> inner_chords(const Polygon& v, double tol_m, double sigma, const VertexGrid& grid) {
  const std::size_t n = v.size();
  std::size_t a = 0;
  for (std::size_t k = 1; k < n; ++k)
    if (v[k].y() < v[a].y() || (v[k].y() == v[a].y() && v[k].x() < v[a].x())) a = k;
  std::size_t b = a;
  for (std::size_t k = 0; k < n; ++k)
    if ((v[k] - v[a]).squaredNorm() > (v[b] - v[a]).squaredNorm()) b = k;
  std::vector<char> keep(n, 0);
  keep[a] = keep[b] = 1;
  const std::size_t b_on = b > a ? b : b + n;  // the two chains a → b and b → a, counted on from a
  std::vector<std::pair<std::size_t, std::size_t>> chains{{a, b_on}, {b_on, a + n}};
  while (!chains.empty()) {
    const auto [i, j] = chains.back();
    chains.pop_back();
    if (j - i < 2) continue;
    const Vector2d& p = v[i % n];
    const Vector2d& q = v[j % n];
    const Vector2d d = q - p;
    const double len = d.norm();
    std::size_t far = 0, in = 0;  // 0: none (the chain's vertices lie strictly between i and j)
    double far_m = 0, in_m = 0;
    for (std::size_t u = i + 1; u < j; ++u) {
      const Vector2d& x = v[u % n];
      if (const double off = point_segment(x, p, q); off > far_m) far_m = off, far = u;
      // How far inside the chord (on the polygon's side of it): the chord would leave the polygon.
      if (const double inside_m = len > 0 ? sigma * cross(d, x - p) / len : 0.0; inside_m > in_m) in_m = inside_m, in = u;
    }
    std::size_t split = 0;
    if (far_m > tol_m || len == 0) {
      split = far;
    } else if (in_m > 1e-9) {
      split = in;
    } else {
      // Another part of the boundary in the pocket (all of which lies within tol_m of the chord)?
      for (const std::size_t k : grid.near(p, q, tol_m)) {
        if ((k + n - i % n) % n <= j - i) continue;  // the chain's own
        if (point_segment(v[k], p, q) <= tol_m + 1e-9 && in_pocket(v, i, j, v[k])) {
          split = far ? far : (i + j) / 2;
          break;
        }
      }
      if (split == 0) continue;  // the chord replaces the chain
    }
    if (split == 0) split = (i + j) / 2;
    keep[split % n] = 1;
    chains.emplace_back(i, split), chains.emplace_back(split, j);
  }
  std::vector<std::size_t> kept;
  for (std::size_t k = 0; k < n; ++k)
    if (keep[k]) kept.push_back(k);
  return kept;
}

// ---------------------------------------------------------------------------------------------

/// The boundary as a curve of arc length s: its edges' directions unwrapped into one continuous
/// angle φ(s) (one lap further on, φ is Θ = 2π more), and ∫φ ds, so that the mean direction over
/// any stretch, even over vertex 0, costs a binary search.
class Ring {
 public:
  explicit Ring(const Polygon& v) : v_(v), n_(v.size()), s_(n_ + 1, 0.0), phi_(n_, 0.0), integral_(n_ + 1, 0.0) {
    for (std::size_t k = 0; k < n_; ++k) s_[k + 1] = s_[k] + (v[(k + 1) % n_] - v[k]).norm();
    length_ = s_[n_];
    std::size_t first = 0;  // the first edge with a length (one has: the area is not 0)
    while (first < n_ && s_[first + 1] == s_[first]) ++first;
    // Unwrapped from edge `first` on; an edge of no length keeps the direction before it.
    std::vector<double> on(n_ + 1);
    double raw_before = std::atan2(v[(first + 1) % n_].y() - v[first].y(), v[(first + 1) % n_].x() - v[first].x());
    on[0] = raw_before;
    for (std::size_t j = 1; j <= n_; ++j) {
      const std::size_t k = (first + j) % n_;
      const Vector2d e = v[(k + 1) % n_] - v[k];
      if (e.squaredNorm() == 0) {
        on[j] = on[j - 1];
        continue;
      }
      const double raw = std::atan2(e.y(), e.x());
      on[j] = on[j - 1] + std::remainder(raw - raw_before, 2 * kPi);
      raw_before = raw;
    }
    total_turn_ = on[n_] - on[0];
    for (std::size_t k = 0; k < n_; ++k) phi_[k] = k >= first ? on[k - first] : on[k + n_ - first] - total_turn_;
    for (std::size_t k = 0; k < n_; ++k) integral_[k + 1] = integral_[k] + phi_[k] * (s_[k + 1] - s_[k]);
  }

  [[nodiscard]] double length_m() const { return length_; }
  [[nodiscard]] double total_turn() const { return total_turn_; }
  [[nodiscard]] static std::size_t wrap(Index u, std::size_t n) {
    const auto m = static_cast<Index>(n);
    return static_cast<std::size_t>(((u % m) + m) % m);
  }
  [[nodiscard]] const Vector2d& vertex(Index u) const { return v_[wrap(u, n_)]; }
  /// Arc length at vertex u, laps counted.
  [[nodiscard]] double s(Index u) const {
    const auto m = static_cast<Index>(n_);
    const Index lap = u >= 0 ? u / m : -((-u + m - 1) / m);
    return s_[wrap(u, n_)] + static_cast<double>(lap) * length_;
  }

  /// The mean direction over [a, b] (the direction at a when b ≤ a).
  [[nodiscard]] double mean_dir(double a, double b) const {
    if (b - a <= 1e-12) {
      const auto [lap, r] = split(a);
      return phi_[edge_at(r)] + static_cast<double>(lap) * total_turn_;
    }
    return (integral(b) - integral(a)) / (b - a);
  }
  /// The turn across the stretch [from, from + w]: its last third's mean direction less its first's.
  [[nodiscard]] double windowed(double from, double w) const {
    const double h = w / 3;
    return mean_dir(from + w - h, from + w) - mean_dir(from, from + h);
  }
  /// The vertices u … w (u ≤ w) as a polyline.
  [[nodiscard]] Polyline points(Index u, Index w) const {
    Polyline out;
    for (Index k = u; k <= w; ++k) out.push_back(vertex(k));
    return out;
  }

 private:
  [[nodiscard]] std::pair<Index, double> split(double x) const {
    const double lap = std::floor(x / length_);
    return {static_cast<Index>(lap), std::clamp(x - lap * length_, 0.0, length_)};
  }
  [[nodiscard]] std::size_t edge_at(double r) const {
    const auto it = std::upper_bound(s_.begin(), s_.end(), r);
    const std::size_t k = it == s_.begin() ? 0 : static_cast<std::size_t>(it - s_.begin()) - 1;
    return std::min(k, n_ - 1);
  }
  /// ∫φ from arc length 0 to x, any real x (laps before 0 or after L included).
  [[nodiscard]] double integral(double x) const {
    const auto [lap, r] = split(x);
    const double m = static_cast<double>(lap);
    const std::size_t k = edge_at(r);
    const double in_lap = integral_[k] + phi_[k] * (r - s_[k]);
    return m * integral_[n_] + total_turn_ * length_ * m * (m - 1) / 2 + in_lap + m * total_turn_ * r;
  }

  const Polygon& v_;
  std::size_t n_;
  double length_ = 0.0, total_turn_ = 0.0;
  std::vector<double> s_, phi_, integral_;
};

/// A run of vertices whose windowed turn makes a corner: [a, b], laps counted.
struct Core {
  Index a = 0, b = 0;
  double peak_turn = 0.0;  ///< the largest windowed turn of the run (signed)
};

/// A side's preliminary lines, fitted between two cores.
struct Gap {
  Tangent start, end;
  double fit_m = 0.0;  ///< the length they were fitted over
};

double off_line(const Vector2d& p, const Tangent& t) { return std::abs(cross(t.dir, p - t.point)); }
Tangent projected(const Vector2d& p, const Tangent& t) { return {t.point + t.dir * t.dir.dot(p - t.point), t.dir}; }

/// Where the lines meet, when they are at least 10° apart.
std::optional<Vector2d> meet(const Tangent& in, const Tangent& out) {
  const double c = cross(in.dir, out.dir);
  if (std::abs(c) < std::sin(10.0 * kPi / 180.0)) return std::nullopt;
  return in.point + in.dir * (cross(out.point - in.point, out.dir) / c);
}

/// The vertex of u … w whose arc length is nearest their middle.
Index middle(const Ring& ring, Index u, Index w) {
  const double mid = (ring.s(u) + ring.s(w)) / 2;
  Index best = u;
  for (Index k = u; k <= w; ++k)
    if (std::abs(ring.s(k) - mid) < std::abs(ring.s(best) - mid)) best = k;
  return best;
}

/// The largest turn (signed) within any window of `w_m` in [from, to]: windows from every vertex
/// of first … last that has room, and the one ending at `to`.
double largest_turn(const Ring& ring, Index first, Index last, double from, double to, double w_m) {
  const double w = std::min(w_m, to - from);
  if (!(w > 0)) return 0.0;
  double best = ring.windowed(to - w, w);
  for (Index k = first; k <= last; ++k)
    if (const double at = ring.s(k); at + w <= to)
      if (const double t = ring.windowed(at, w); std::abs(t) > std::abs(best)) best = t;
  return best;
}

}  // namespace

Simplified simplify(const Polygon& polygon, double tol_m) {
  const std::size_t n = polygon.size();
  Simplified unchanged{polygon, std::vector<std::size_t>(n), 0, 0.0};
  std::iota(unchanged.kept.begin(), unchanged.kept.end(), std::size_t{0});
  if (!(tol_m > 0) || !std::isfinite(tol_m) || n < 4 || !finite(polygon)) return unchanged;
  const double area = signed_area_m2(polygon);
  if (area == 0) return unchanged;
  GEOSContextHandle_t h = detail::geos();
  const detail::GeometryPtr original(detail::ring_polygon(polygon));
  if (!original || GEOSisValid_r(h, original.get()) != 1) return unchanged;
  double tol = tol_m;
  for (int attempt = 0; attempt < 4; ++attempt, tol /= 2) {
    // Cells of the tolerance, or of the mean edge where the vertices lie further apart.
    const VertexGrid grid(polygon, std::max(tol, perimeter_m(polygon) / static_cast<double>(n)));
    std::vector<std::size_t> kept = inner_chords(polygon, tol, area > 0 ? 1.0 : -1.0, grid);
    if (kept.size() >= n) return unchanged;
    if (kept.size() < 3) continue;
    Polygon out;
    for (const std::size_t k : kept) out.push_back(polygon[k]);
    // Each chord lies in the polygon (to the nanometre: GEOS's exact covers would refuse a chord
    // along a straight run whose vertices, in floating point, lie 1e-13 m off it); that the whole
    // is one simple polygon GEOS checks all the same.
    const detail::GeometryPtr result(detail::ring_polygon(out));
    if (!result || GEOSisValid_r(h, result.get()) != 1) continue;
    // Inside, so no more than the given area (rounding aside).
    const double removed = std::max(0.0, std::abs(area) - std::abs(signed_area_m2(out)));
    const std::size_t removed_vertices = n - kept.size();
    return {std::move(out), std::move(kept), removed_vertices, removed};
  }
  return unchanged;
}

Outline outline(const Polygon& v, double window_m, double corner_deg) {
  const std::size_t n = v.size();
  if (n < 3) throw std::invalid_argument("outline: a polygon needs at least 3 vertices");
  if (!finite(v)) throw std::invalid_argument("outline: a vertex is not finite");
  if (!(window_m > 0) || !std::isfinite(window_m)) throw std::invalid_argument("outline: window_m must be finite and > 0");
  if (!(corner_deg > 0 && corner_deg <= 180)) throw std::invalid_argument("outline: corner_deg must be in (0, 180]");
  if (!(signed_area_m2(v) > 0))
    throw std::invalid_argument("outline: the polygon's vertices must run counter-clockwise (field::Boundary's do)");
  const Ring ring(v);
  if (std::abs(ring.total_turn() - 2 * kPi) > 1e-6) throw std::invalid_argument("outline: the polygon is not simple");
  const double corner = corner_deg * kPi / 180;
  const double length = ring.length_m();
  const double w = std::min(window_m, length);
  const auto ni = static_cast<Index>(n);

  // The windowed turn at every vertex and along every edge longer than a sixth of the window
  // (there it falls to nothing between two corners a long edge apart, which the vertices alone
  // would not show), and the runs of it past half the corner angle.
  struct Sample {
    double turn = 0.0;
    Index vertex = -1;  // the vertex it is at, or −1 on an edge
  };
  std::vector<Sample> samples;
  const double step = std::max(w / 6, length * 1e-6);  // at most a million points on edges
  for (std::size_t k = 0; k < n; ++k) {
    const double at = ring.s(static_cast<Index>(k)), edge = ring.s(static_cast<Index>(k) + 1) - at;
    samples.push_back({ring.windowed(at - w / 2, w), static_cast<Index>(k)});
    const auto pieces = static_cast<Index>(std::ceil(edge / step));
    for (Index j = 1; j < pieces; ++j)
      samples.push_back({ring.windowed(at + edge * static_cast<double>(j) / static_cast<double>(pieces) - w / 2, w), -1});
  }
  const auto ns = static_cast<Index>(samples.size());
  const auto sample = [&](Index u) -> const Sample& { return samples[Ring::wrap(u, samples.size())]; };
  const auto sign = [&](Index u) {
    const double t = sample(u).turn;
    return t >= corner / 2 ? 1 : t <= -corner / 2 ? -1 : 0;
  };
  /// The vertex of sample u, laps counted (samples counted on round the ring likewise).
  const auto vertex_of = [&](Index u) {
    const Index lap = u >= 0 ? u / ns : -((-u + ns - 1) / ns);
    return sample(u).vertex + lap * ni;
  };
  Index start = 0;  // where a run begins: a sample whose sign differs from the one before
  while (start < ns && sign(start) == sign(start - 1)) ++start;
  std::vector<Core> cores;
  // A corner: the vertices of a run that reaches the corner angle (a run between two vertices,
  // holding none, is none: its turn is spread along a side).
  const auto add_run = [&](Index p, Index q) {
    Core c{0, -1, 0.0};
    bool any = false;
    for (Index u = p; u <= q; ++u) {
      if (std::abs(sample(u).turn) > std::abs(c.peak_turn)) c.peak_turn = sample(u).turn;
      if (sample(u).vertex < 0) continue;
      if (!any) c.a = vertex_of(u), any = true;
      c.b = vertex_of(u);
    }
    if (any && std::abs(c.peak_turn) >= corner) cores.push_back(c);
  };
  Outline out;
  if (start == ns) {  // one sign all round
    if (sign(0) != 0) add_run(0, ns - 1);
    if (!cores.empty()) {  // the whole ring turns: a field smaller than the window
      const Index mid = middle(ring, 0, ni - 1);
      out.corners.push_back({0, n - 1, n, length, ring.total_turn(), ring.vertex(mid), false, cores[0].peak_turn});
      return out;
    }
  } else {
    for (Index u = start; u < start + ns;) {
      Index e = u;
      while (e + 1 < start + ns && sign(e + 1) == sign(u)) ++e;
      if (sign(u) != 0) add_run(u, e);
      u = e + 1;
    }
  }

  if (cores.empty()) {  // one closed side from vertex 0
    Side side;
    side.points = ring.points(0, ni);
    side.first_edge = 0, side.edges = n, side.length_m = length, side.closed = true;
    const double fit = std::min(window_m / 2, length / 2);
    side.start = projected(v[0], fit_line(side.points, 0, fit));
    side.end = projected(v[0], fit_line(side.points, length - fit, length));
    side.turn_rad = 0;
    for (std::size_t k = 0; k < n; ++k)
      if (const double t = ring.windowed(ring.s(static_cast<Index>(k)), w); std::abs(t) > std::abs(side.turn_rad)) side.turn_rad = t;
    out.sides.push_back(std::move(side));
    return out;
  }

  // Each gap's lines, over its ends outside the cores: gap c from core c to core c + 1.
  const std::size_t count = cores.size();
  const auto core_after = [&](std::size_t c) {
    Core next = cores[(c + 1) % count];
    if (c + 1 == count) next.a += ni, next.b += ni;
    return next;
  };
  std::vector<Gap> gaps(count);
  for (std::size_t c = 0; c < count; ++c) {
    const Index from = cores[c].b, to = core_after(c).a;
    const Polyline pts = ring.points(from, to);
    const double len = ring.s(to) - ring.s(from);
    gaps[c].fit_m = std::min(window_m / 2, len);
    gaps[c].start = fit_line(pts, 0, gaps[c].fit_m);
    gaps[c].end = fit_line(pts, len - gaps[c].fit_m, len);
  }

  // Each core's bend: what the sides before and after it, run on into it, leave.
  struct Bend {
    Index first = 0, last = 0;
  };
  std::vector<Bend> bends(count);
  for (std::size_t c = 0; c < count; ++c) {
    const Core& core = cores[c];
    const Tangent& in = gaps[(c + count - 1) % count].end;
    const Tangent& out_line = gaps[c].start;
    Index first = core.a, last = core.b;
    for (Index k = core.a; k <= core.b && off_line(ring.vertex(k), in) <= kBendToleranceM; ++k) first = k;
    for (Index k = core.b; k >= core.a && off_line(ring.vertex(k), out_line) <= kBendToleranceM; --k) last = k;
    if (first > last) {  // both sides reach past each other: the corner is at one vertex
      Index pick = middle(ring, last, first);
      if (const auto x = meet(in, out_line)) {
        pick = last;
        for (Index k = last; k <= first; ++k)
          if ((ring.vertex(k) - *x).squaredNorm() < (ring.vertex(pick) - *x).squaredNorm()) pick = k;
      }
      first = last = pick;
    }
    bends[c] = {first, last};
  }

  std::vector<Corner> corners(count);
  std::vector<Side> sides(count);
  for (std::size_t c = 0; c < count; ++c) {
    const Bend& bend = bends[c];
    Bend next = bends[(c + 1) % count];
    if (c + 1 == count) next.first += ni, next.last += ni;
    Side& side = sides[c];
    side.points = ring.points(bend.last, next.first);
    side.first_edge = Ring::wrap(bend.last, n);
    side.edges = static_cast<std::size_t>(next.first - bend.last);
    side.length_m = ring.s(next.first) - ring.s(bend.last);
    side.start = projected(side.points.front(), gaps[c].start);
    side.end = projected(side.points.back(), gaps[c].end);
    side.turn_rad = largest_turn(ring, bend.last, next.first, ring.s(bend.last), ring.s(next.first), window_m);
  }
  for (std::size_t c = 0; c < count; ++c) {
    const Core& core = cores[c];
    const Bend& bend = bends[c];
    const Gap& before = gaps[(c + count - 1) % count];
    const Gap& after = gaps[c];
    Corner& k = corners[c];
    k.first_vertex = Ring::wrap(bend.first, n), k.last_vertex = Ring::wrap(bend.last, n);
    k.edges = static_cast<std::size_t>(bend.last - bend.first);
    k.length_m = ring.s(bend.last) - ring.s(bend.first);
    const Tangent& in = sides[(c + count - 1) % count].end;
    const Tangent& out_t = sides[c].start;
    // The angle between the lines, on the branch of the mean directions' difference over the
    // same stretches (which counts whole turns, as a hairpin's more than π would need).
    const double between = std::atan2(cross(in.dir, out_t.dir), in.dir.dot(out_t.dir));
    const double mean = ring.mean_dir(ring.s(core.b), ring.s(core.b) + after.fit_m) -
                        ring.mean_dir(ring.s(core.a) - before.fit_m, ring.s(core.a));
    k.turn_rad = between + 2 * kPi * std::round((mean - between) / (2 * kPi));
    k.peak_turn_rad = core.peak_turn;
    const Vector2d mid = ring.vertex(middle(ring, bend.first, bend.last));
    const auto x = meet(in, out_t);
    k.apex_meets = x && (*x - mid).norm() <= window_m + k.length_m;
    k.apex = k.apex_meets ? *x : mid;
  }

  // Corner 0 is the one whose bend starts first from vertex 0.
  std::size_t first = 0;
  for (std::size_t c = 1; c < count; ++c)
    if (corners[c].first_vertex < corners[first].first_vertex) first = c;
  std::rotate(corners.begin(), corners.begin() + static_cast<std::ptrdiff_t>(first), corners.end());
  std::rotate(sides.begin(), sides.begin() + static_cast<std::ptrdiff_t>(first), sides.end());
  out.corners = std::move(corners);
  out.sides = std::move(sides);
  return out;
}

double longest_side_angle_deg(const Polygon& vertices, double window_m, double corner_deg, double simplify_m) {
  Polygon ccw = simplify(vertices, simplify_m).polygon;
  if (signed_area_m2(ccw) < 0) std::reverse(ccw.begin(), ccw.end());
  Outline o;
  try {
    o = outline(ccw, window_m, corner_deg);
  } catch (const std::invalid_argument&) {
    return longest_edge_angle_deg(ccw);  // a boundary check refuses such a polygon first
  }
  const Side* best = nullptr;
  for (const auto& side : o.sides)
    if (!side.closed && (!best || side.length_m > best->length_m)) best = &side;
  if (!best) return longest_edge_angle_deg(ccw);
  if (best->points.size() == 2) return longest_edge_angle_deg(best->points);
  const Tangent t = fit_line(best->points, 0.0, best->length_m);
  double deg = std::atan2(t.dir.y(), t.dir.x()) * 180.0 / std::numbers::pi;
  deg = std::fmod(deg, 180.0);
  return deg < 0 ? deg + 180.0 : deg;
}

}  // namespace tillsim::field
