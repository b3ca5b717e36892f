#pragma once
/// Does a manoeuvre stay inside the field? The footprint is swept along a path and its distance to
/// the boundary (the bunds) measured, exactly: in closed form in a convex field, through the
/// boundary index (check/boundary_index.hpp) in any other. The sampled Box2D checker
/// (sim/check/box2d_clearance.cpp is the only file that includes Box2D) and an Eigen brute force
/// are the test oracles.

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "tillsim/field/field.hpp"
#include "tillsim/path/path.hpp"
#include "tillsim/turn/turn_type.hpp"
#include "tillsim/vehicle/footprint.hpp"

namespace tillsim::check {

/// Scenario section `clearance`: whether `tillsim run` sweeps the footprint along every manoeuvre.
/// off: no check (bulk runs); report: measure and report; error: a manoeuvre that leaves the field
/// fails the run (exit 4).
enum class ClearanceMode { off, report, error };
/// "off", "report", "error".
[[nodiscard]] const char* name(ClearanceMode m);

struct ClearanceDef {
  ClearanceMode mode = ClearanceMode::report;
  /// Sample spacing along a path, m, of the sampled checks: a fleet's separation, and the Box2D
  /// checker (a test oracle). The clearance check of a run is exact and does not read it.
  double step_m = 0.1;
  /// How close to a bund any part of the tractor or implement may come, m. The planners place the
  /// machine so that it keeps this distance where it can; an operation that comes closer does not fit.
  double margin_m = 0.0;
};

/// The field's boundary (its bunds), as it is: convex or not.
using Boundary = field::Boundary;

struct Clearance {
  /// Smallest distance from the footprint to the boundary over the path, m; negative when the
  /// footprint leaves the field: minus how far its furthest vertex lies outside.
  double min_clearance_m = 0.0;
  path::Pose worst;       ///< the pose where it occurs
  double s_m = 0.0;       ///< how far along the path it occurs, m
  std::size_t edge = 0;   ///< the boundary edge it is measured to: from field[edge] to field[edge + 1]
  bool crosses = false;   ///< some pose puts part of the footprint outside
  /// Steps between two samples that reach the boundary (found by the time-of-impact sweep, or an
  /// end over it) and could hold a pose deeper than the deepest sample, and which were therefore
  /// searched finely; 0 for checkers without a sweep.
  int swept_contacts = 0;
};

/// Measures the footprint's clearance along the path. An empty path is checked at its start pose.
/// Threading: implementations may be called from several threads; the Box2D one serialises its
/// calls behind a mutex because Box2D 2.4 bumps global profiling counters on every query, the
/// others need no lock.
class ClearanceChecker {
 public:
  virtual ~ClearanceChecker() = default;
  [[nodiscard]] virtual Clearance check(const path::Path& p, const vehicle::Footprint& fp, const Boundary& field) const = 0;
};

/// The Box2D checker: b2Distance (no radii) between each footprint part and each nearby boundary
/// edge at every sample, and b2TimeOfImpact over every step between samples that could come
/// within Box2D's contact distance (b2_linearSlop, 5 mm) of the boundary. A step that does (or
/// that ends on or over it) and could hold a pose deeper than the deepest sample is searched by
/// sampling 32 times finer around the best pose found, round after round, to 0.1 mm of path. An arc step is swept as a rotation about the turn centre, so the
/// continuous sweep follows the true path, not its chord.
[[nodiscard]] std::unique_ptr<ClearanceChecker> make_box2d_checker(double step_m = 0.05);

/// The gap between two footprints at their poses, m: the least distance between their parts, or,
/// when they overlap, minus the least push along an edge normal that parts them (separating axes).
/// Exact for the convex parts a Footprint has. A fleet's separation report reads it.
[[nodiscard]] double footprint_gap(const vehicle::Footprint& a, const path::Pose& pose_a, const vehicle::Footprint& b,
                                   const path::Pose& pose_b);

/// The checker runs use, exact and without sampling: in a convex field every footprint vertex
/// against every edge's line, in closed form along straights and arcs (sim/check/
/// analytic_clearance.cpp); in any other the polygon checker (make_polygon_checker,
/// check/boundary_index.hpp). Its worst pose is the first pose of the path where the clearance is
/// least (to 0.01 mm over the bund, where a deepest stretch is searched).
[[nodiscard]] std::unique_ptr<ClearanceChecker> make_checker();
/// The same measure by brute force with Eigen (vertex-to-segment distances): the test oracle.
[[nodiscard]] Clearance brute_force_clearance(const path::Path& p, const vehicle::Footprint& fp, const Boundary& field,
                                              double step_m = 0.05);

/// The smallest headland width in which a 180° turn of `type` at interval x (between the reference
/// point's lines) stays inside the field (bisection on the checker, to `tol_m`), for a field that is
/// wide enough on both sides. The turn starts `lift_ahead_m` past the headland's inner edge (where
/// the implement lifts with its front on the edge: its offset behind the axle). Empty outside the
/// type's domain.
[[nodiscard]] std::optional<double> min_headland_m(const ClearanceChecker& checker, turn::TurnType type, double radius_m,
                                                   double interval_m, const vehicle::Footprint& fp,
                                                   double lift_ahead_m = 0.0, double tol_m = 1e-3);

}  // namespace tillsim::check
