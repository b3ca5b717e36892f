// An include upwards: plan may not see run, which lies above it.
#include "tillsim/plan/plan.hpp"
#include "tillsim/run/run.hpp"
