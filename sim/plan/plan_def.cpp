#include "tillsim/plan/plan_def.hpp"

namespace tillsim::plan {

const char* name(PassRounding v) { return v == PassRounding::ceil ? "ceil" : "nearest"; }
const char* name(CornerDistance v) { return v == CornerDistance::headland ? "headland" : "physical"; }
const char* name(Accounting v) { return v == Accounting::discrete ? "discrete" : "fractional"; }
const char* name(FleetAssignment v) { return v == FleetAssignment::balanced ? "balanced" : "round_robin"; }

}  // namespace tillsim::plan
