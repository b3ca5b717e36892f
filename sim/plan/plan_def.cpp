#include "tillsim/plan/plan_def.hpp"

namespace tillsim::plan {

const char* name(InnerPattern v) { return v == InnerPattern::gathering ? "gathering" : "casting"; }
const char* name(PassRounding v) { return v == PassRounding::ceil ? "ceil" : "nearest"; }
const char* name(Peripheral v) {
  switch (v) {
    case Peripheral::mixed: return "mixed";
    case Peripheral::back: return "back";
    case Peripheral::semi_continuous: return "semi_continuous";
    case Peripheral::continuous: return "continuous";
    case Peripheral::best: return "best";
  }
  return "?";
}
const char* name(CornerDistance v) { return v == CornerDistance::headland ? "headland" : "physical"; }
const char* name(Accounting v) { return v == Accounting::discrete ? "discrete" : "fractional"; }

}  // namespace tillsim::plan
