#pragma once
/// `plan.driving_angle_deg: best`: the direction of the passes that makes the run fastest.

#include "tillsim/scenario/scenario.hpp"

namespace tillsim::run {

/// The rule of the search, as the outputs state it.
inline constexpr const char* kAngleSearchRule =
    "every whole degree from 0 to 179, then a golden-section search to 0.01° within 1° of the fastest; "
    "each angle is run without the clearance check and is scored by the total of the method the "
    "scenario asks for (the fastest complete one for peripheral: best)";

/// Settles `best`: tries the angles (kAngleSearchRule), on up to `jobs` threads (0: one a core),
/// and leaves `s` driven at the fastest, its frame derived again and frame.angles_tried set. The
/// answer does not depend on `jobs`: each angle is scored alone and ties go to the smaller angle.
/// Does nothing when the angle is not `best`. Throws Unworkable when no angle can be worked.
void settle_driving_angle(scenario::Scenario& s, unsigned jobs = 0);

}  // namespace tillsim::run
