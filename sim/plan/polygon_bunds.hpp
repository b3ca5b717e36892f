#pragma once
// The bunds of a field of any shape as the placement rule sees them: how far a ray runs before it
// meets one, and how far the machine, driven along a path, comes past clearance.margin_m from
// them, split into the bunds across the passes (the headlands' ends) and those along them (beside
// the passes), as the rectangle's four bunds are split. Private to the plan module.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "tillsim/path/path.hpp"
#include "tillsim/vehicle/footprint.hpp"

namespace tillsim::plan::detail {

class PolygonBunds {
 public:
  /// The boundary's vertices in order (either orientation; it is turned counter-clockwise).
  explicit PolygonBunds(const std::vector<Eigen::Vector2d>& vertices);

  /// The distance from p along unit d to the nearest bund (infinity when none lies that way).
  [[nodiscard]] double to_bund(const Eigen::Vector2d& p, const Eigen::Vector2d& d) const;
  /// The bund a ray from p along unit d meets first: its outward unit normal and a point on it;
  /// false when none.
  bool bund_ahead(const Eigen::Vector2d& p, const Eigen::Vector2d& d, Eigen::Vector2d* normal, Eigen::Vector2d* point) const;

  /// Signed distance from q to the boundary, positive inside, clamped to ±cap_m. `beside` says
  /// whether the nearest bund runs along the passes (more along y than along x), where one lies
  /// within the cap.
  [[nodiscard]] double signed_distance(const Eigen::Vector2d& q, bool* beside = nullptr, double cap_m = 4.0) const;

  /// How far the machine, its convex parts `fp` in the vehicle frame driven along `p`, comes past
  /// `margin_m` from the bunds (a reflex corner of the field poking into a part counts): the deepest overreach over the bunds beside the
  /// passes and over those across them, m; ≤ 0 where it keeps the margin. Exact to within
  /// `tol_m` where it matters (near 0): samples are refined where a bound on the motion between
  /// them does not clear.
  struct Over {
    double beside_m = -1e9, across_m = -1e9;
  };
  /// It returns as soon as one pose comes further than `stop_above_m` past the margin (the result
  /// then exceeds it, and is not the deepest): enough to say a path does not fit, or leaves more
  /// than another.
  [[nodiscard]] Over over(const path::Path& p, const vehicle::Footprint& fp, double body_m, double margin_m,
                          double stop_above_m = std::numeric_limits<double>::infinity(), double tol_m = 1e-3) const;

  [[nodiscard]] const std::vector<Eigen::Vector2d>& vertices() const { return v_; }

 private:
  [[nodiscard]] double pose_over(const path::Pose& pose, const vehicle::Footprint& fp, double margin_m, bool* beside) const;
  template <class Note>
  void straight_over(const path::Pose& a, const path::Pose& b, const vehicle::Footprint& fp, double margin_m, Note&& note) const;
  void cells_near(const Eigen::Vector2d& q, double r, std::vector<std::size_t>& edges) const;
  void build_fine_grid();

  std::vector<Eigen::Vector2d> v_;    ///< counter-clockwise
  std::vector<bool> beside_;          ///< edge k runs along the passes
  // A uniform grid of the edges: cell (i, j) lists the edges that pass within it.
  Eigen::Vector2d lo_{0, 0};
  double cell_m_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<std::size_t>> cells_;
  std::vector<signed char> inside_;   ///< whether each cell's centre is inside (1) or not (0)
  std::vector<std::vector<std::size_t>> reflex_cells_;  ///< the reflex vertices in each cell
  // A finer grid that answers most distance queries without an edge: for each of its cells, the
  // side it lies on and how many cells away (Chebyshev, capped) the nearest cell an edge passes is.
  double fine_m_ = 0.5;
  int fx_ = 1, fy_ = 1;
  std::vector<unsigned char> fine_rings_;
  std::vector<signed char> fine_inside_;
};

/// Poses this thread has tested against a polygon's bunds so far: a planner's work on such a field.
[[nodiscard]] std::uint64_t poses_tested();

/// The bunds of a polygon, built once per thread for the last polygon asked for (a headland search
/// plans one field at many widths).
[[nodiscard]] std::shared_ptr<const PolygonBunds> polygon_bunds(const std::vector<Eigen::Vector2d>& vertices);

}  // namespace tillsim::plan::detail
