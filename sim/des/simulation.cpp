#include "tillsim/des/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tillsim::des {

std::uint64_t Simulation::schedule_at(double t_s, int agent, const char* tag, std::int64_t ref, Action action) {
  if (!std::isfinite(t_s) || t_s < now_) throw std::invalid_argument("Simulation::schedule_at: time before now or not finite");
  const std::uint64_t seq = next_seq_++;
  std::uint32_t slot;
  if (free_slots_.empty()) {
    slot = static_cast<std::uint32_t>(slots_.size());
    slots_.push_back({EventInfo{t_s, seq, agent, tag, ref}, std::move(action)});
  } else {
    slot = free_slots_.back();
    free_slots_.pop_back();
    slots_[slot] = {EventInfo{t_s, seq, agent, tag, ref}, std::move(action)};
  }
  queue_.push_back({t_s, seq, slot});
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
  const std::uint32_t slot = queue_.back().slot;
  queue_.pop_back();
  // Out of the slot before it runs: the action may schedule, which may reuse or grow the slots.
  const EventInfo info = slots_[slot].info;
  Action action = std::move(slots_[slot].action);
  free_slots_.push_back(slot);
  now_ = info.time_s;
  for (const auto& o : observers_) o(info);
  if (action) action(*this);
  return true;
}

std::size_t Simulation::run() {
  std::size_t n = 0;
  while (step()) ++n;
  return n;
}

std::size_t Simulation::run_until(double t_s) {
  std::size_t n = 0;
  while (!queue_.empty() && queue_.front().time_s <= t_s) {
    step();
    ++n;
  }
  if (t_s > now_) now_ = t_s;
  return n;
}

}  // namespace tillsim::des
