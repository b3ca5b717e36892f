#include "tillsim/des/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tillsim::des {

std::uint64_t Simulation::schedule_at(double t_s, int agent, const char* tag, std::int64_t ref, Action action) {
  if (!std::isfinite(t_s) || t_s < now_) throw std::invalid_argument("Simulation::schedule_at: time before now or not finite");
  const std::uint64_t seq = next_seq_++;
  queue_.push_back({EventInfo{t_s, seq, agent, tag, ref}, std::move(action)});
  std::push_heap(queue_.begin(), queue_.end(), Later{});
  return seq;
}

std::uint64_t Simulation::schedule(double delay_s, int agent, const char* tag, std::int64_t ref, Action action) {
  if (!(delay_s >= 0.0)) throw std::invalid_argument("Simulation::schedule: negative or NaN delay");
  return schedule_at(now_ + delay_s, agent, tag, ref, std::move(action));
}

bool Simulation::step() {
  if (queue_.empty()) return false;
  std::pop_heap(queue_.begin(), queue_.end(), Later{});
  Entry e = std::move(queue_.back());
  queue_.pop_back();
  now_ = e.info.time_s;
  for (const auto& o : observers_) o(e.info);
  if (e.action) e.action(*this);
  return true;
}

std::size_t Simulation::run() {
  std::size_t n = 0;
  while (step()) ++n;
  return n;
}

std::size_t Simulation::run_until(double t_s) {
  std::size_t n = 0;
  while (!queue_.empty() && queue_.front().info.time_s <= t_s) {
    step();
    ++n;
  }
  if (t_s > now_) now_ = t_s;
  return n;
}

}  // namespace tillsim::des
