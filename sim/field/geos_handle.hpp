#pragma once
// The GEOS context of the calling thread: the reentrant API keeps threads apart, and one handle a
// thread serves every geometry it builds (sweeps plan field after field on one thread).
#include <geos_c.h>

namespace tillsim::field::detail {

[[nodiscard]] GEOSContextHandle_t geos();

}  // namespace tillsim::field::detail
