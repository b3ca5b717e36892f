#pragma once
/// Process-wide allocator tuning for programs that simulate many fields in a row.

namespace tillsim::core {

/// Tells glibc's malloc to keep freed memory for reuse instead of returning the top of the heap
/// to the kernel after every field (which costs page faults on the next one: a third of the time
/// of `best` on one field, measured with perf). Call once, first thing in main.
void keep_freed_memory();

}  // namespace tillsim::core
