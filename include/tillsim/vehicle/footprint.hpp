#pragma once
/// The ground footprint of the tractor and its implement: convex polygons in the vehicle frame
/// (origin at the turning reference point, the rear-axle centre; x forward, y left; metres), and
/// the reference points the planners place the machine by.

#include <vector>

#include <Eigen/Core>

#include "tillsim/vehicle/vehicle.hpp"

namespace tillsim::vehicle {

/// Convex parts, each at most 8 vertices, counter-clockwise.
struct Footprint {
  std::vector<std::vector<Eigen::Vector2d>> parts;
};

/// The tractor rectangle and, when it has a length and a width, the implement rectangle behind
/// it, centred on the cut (implement.lateral_offset_m to the right).
[[nodiscard]] Footprint make_footprint(const TractorDef& tractor, const ImplementDef& implement);
/// A single point at the reference point (the path itself).
[[nodiscard]] Footprint point_footprint();

/// Where the machine's parts lie relative to the reference point (the rear-axle centre), m. A pass
/// works where the implement's working section passes while it is lowered: lowered with its rear
/// on the pass's start line, lifted with its front on the end line.
struct Reach {
  double front_m = 0.0;            ///< the tractor's front, ahead of the axle
  double rear_m = 0.0;             ///< the hindmost point, tractor or implement, behind the axle
  double implement_front_m = 0.0;  ///< the working section begins this far behind the axle…
  double implement_rear_m = 0.0;   ///< …and ends this far behind it
  double cut_offset_m = 0.0;       ///< the cut's centre, right of the centre line
  double right_of_cut_m = 0.0;     ///< how far the machine reaches right of the cut's centre (≥ half the cut)
  double left_of_cut_m = 0.0;      ///< how far it reaches left of it
};
[[nodiscard]] Reach reach(const TractorDef& tractor, const ImplementDef& implement);

}  // namespace tillsim::vehicle
