#include "tillsim/core/memory.hpp"

#include <malloc.h>

namespace tillsim::core {

void keep_freed_memory() {
  // Trim only above 256 MiB free at the top; allocate with brk up to 64 MiB blocks (a plan is far
  // smaller), so a freed plan's memory serves the next one.
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
}

}  // namespace tillsim::core
