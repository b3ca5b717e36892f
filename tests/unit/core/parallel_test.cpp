#include "tillsim/core/parallel.hpp"

#include <cstdlib>
#include <vector>

#include <gtest/gtest.h>

#include "../thread_room.hpp"

namespace tillsim::core {
namespace {

TEST(ForEachIndex, CallsEachIndexOnceOnAnyNumberOfThreads) {
  for (const unsigned jobs : {0U, 1U, 3U, 64U}) {
    std::vector<int> calls(100, 0);
    for_each_index(calls.size(), jobs, [&](std::size_t i) { ++calls[i]; });
    EXPECT_EQ(calls, std::vector<int>(100, 1)) << jobs;
  }
}

TEST(ForEachIndexDeathTest, ThreadsTheSystemCannotMakeAreDoneWithout) {
  if (!test_support::kAddressSpaceLimitHolds) GTEST_SKIP() << "a limited address space under AddressSanitizer";
  // Room for about two thread stacks, a thousand asked for: the calls are all made, on the threads
  // there are, and the process goes on (it ended in std::terminate).
  EXPECT_EXIT(
      {
        std::vector<int> calls(1000, 0);
        test_support::leave_room_for_threads(2, std::size_t{16} << 20);
        for_each_index(calls.size(), kMaxJobs, [&](std::size_t i) { ++calls[i]; });
        std::_Exit(calls == std::vector<int>(1000, 1) ? 0 : 2);
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace tillsim::core
