#pragma once
// Tests of thread pools under a process's limits: making threads fails past them, as it does in a
// container whose limits are reached.

#include <sys/resource.h>
#include <unistd.h>

#include <cstddef>
#include <fstream>

namespace tillsim::test_support {

// AddressSanitizer maps its shadow memory as it goes: a process whose address space is limited
// fails in it, not where the test looks.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressSpaceLimitHolds = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kAddressSpaceLimitHolds = false;
#else
inline constexpr bool kAddressSpaceLimitHolds = true;
#endif
#else
inline constexpr bool kAddressSpaceLimitHolds = true;
#endif

/// Leaves this process address space for about `threads` more thread stacks and `work_bytes` to
/// work in, so that making more threads than that fails (std::system_error).
inline void leave_room_for_threads(std::size_t threads, std::size_t work_bytes) {
  rlimit stack{};
  getrlimit(RLIMIT_STACK, &stack);
  const std::size_t stack_bytes = stack.rlim_cur == RLIM_INFINITY ? std::size_t{8} << 20 : stack.rlim_cur;
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0;
  statm >> pages;
  const rlim_t bytes = pages * static_cast<std::size_t>(sysconf(_SC_PAGESIZE)) + threads * stack_bytes + work_bytes;
  const rlimit as{bytes, bytes};
  setrlimit(RLIMIT_AS, &as);
}

}  // namespace tillsim::test_support
