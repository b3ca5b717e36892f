#pragma once
/// Work spread over threads whose answer does not depend on how many there are.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace tillsim::core {

/// The most threads a caller may ask for (the command line's -j, the Python module's jobs; at
/// least 1): more than any machine's cores, and few enough that their stacks fit any process.
inline constexpr unsigned kMaxJobs = 1024;

/// Calls f(i) once for every i in [0, n), on up to `jobs` threads (0: one a core), the calling
/// thread among them. Each call should write only its own slot i, so the result is the same on
/// any number of threads. The first exception a call throws stops further calls from starting
/// and is rethrown here once every thread has stopped. A thread the system cannot make (its limit on
/// threads or memory reached) is done without: the others, this one at least, do its share.
template <class F>
void for_each_index(std::size_t n, unsigned jobs, F&& f) {
  if (jobs == 0) jobs = std::max(1u, std::thread::hardware_concurrency());
  std::atomic<std::size_t> next{0};
  std::exception_ptr failed;
  std::mutex failed_mutex;
  auto work = [&] {
    try {
      for (std::size_t i = next++; i < n; i = next++) f(i);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failed_mutex);
      if (!failed) failed = std::current_exception();
      next = n;
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t j = 1; j < std::min<std::size_t>(jobs, n); ++j) {
    try {
      pool.emplace_back(work);
    } catch (const std::system_error&) {
      break;  // unwinding here would destroy the threads made, still running: std::terminate
    }
  }
  work();
  for (auto& t : pool) t.join();
  if (failed) std::rethrow_exception(failed);
}

}  // namespace tillsim::core
