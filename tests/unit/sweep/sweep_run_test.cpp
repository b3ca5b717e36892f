// sweep::run's pool of workers: every way out of it joins them, so that neither a thread the
// system cannot make nor an exception from the sink ends the process.
#include "tillsim/sweep/sweep.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "tillsim/core/parallel.hpp"
#include "tillsim/scenario/load.hpp"
#include "../thread_room.hpp"

namespace tillsim::sweep {
namespace {

/// 320 points (20 blocks of 16) of a 20 m × 30 m field (quick to run), the paper's machine.
scenario::SweepDef small_sweep() {
  return scenario::load_sweep_string("schema_version: 1\n"
                                     "scenario: " TILLSIM_SOURCE_DIR "/scenarios/paper/mixed.yaml\n"
                                     "set: {field.length_m: 30}\n"
                                     "axes: {field.width_m: {from: 20, to: 51.9, step: 0.1}}\n",
                                     "small.yaml");
}

std::string rows(const scenario::SweepDef& d, unsigned jobs) {
  std::string out;
  RunOptions o;
  o.jobs = jobs;
  (void)run(d, o, [&](std::string_view text) { out.append(text); });
  return out;
}

TEST(SweepRun, ASinkThatThrowsStopsTheWorkersAndTheErrorReachesTheCaller) {
  const auto d = small_sweep();
  ASSERT_EQ(d.points(), 320U);
  RunOptions o;
  o.jobs = 4;
  int batches = 0;
  EXPECT_THROW((void)run(d, o,
                         [&](std::string_view) {
                           if (++batches == 2) throw std::runtime_error("disk full");
                         }),
               std::runtime_error);
  EXPECT_EQ(batches, 2);
}

TEST(SweepRunDeathTest, ThreadsTheSystemCannotMakeAreDoneWithout) {
  if (!test_support::kAddressSpaceLimitHolds) GTEST_SKIP() << "a limited address space under AddressSanitizer";
  const auto d = small_sweep();
  const std::string want = rows(d, 1);
  // Room for about two workers' stacks, 1024 asked for: the same rows (it ended in std::terminate).
  EXPECT_EXIT(
      {
        test_support::leave_room_for_threads(2, std::size_t{32} << 20);
        std::_Exit(rows(d, core::kMaxJobs) == want ? 0 : 2);
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace tillsim::sweep
