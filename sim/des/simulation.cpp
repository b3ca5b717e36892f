#include "tillsim/des/simulation.hpp"

#include <algorithm>
#include <stdexcept>

namespace tillsim::des {

void Simulation::refuse(double) {
  throw std::invalid_argument("Simulation::schedule_at: time before now or not finite");
}

void Simulation::refuse_delay() { throw std::invalid_argument("Simulation::schedule: negative or NaN delay"); }

void Simulation::push(const EventInfo& info, Action action) {
  if (has_next_) {  // a second event pending: the waiting one joins the heap first
    has_next_ = false;
    push(next_.info, std::move(next_.action));
  }
  std::uint32_t slot;
  if (free_slots_.empty()) {
    slot = static_cast<std::uint32_t>(slots_.size());
    slots_.push_back({info, std::move(action)});
  } else {
    slot = free_slots_.back();
    free_slots_.pop_back();
    slots_[slot] = {info, std::move(action)};
  }
  queue_.push_back({info.time_s, info.seq, slot});
  std::push_heap(queue_.begin(), queue_.end(), Later{});
}

bool Simulation::step_queued() {
  if (queue_.empty()) return false;
  std::pop_heap(queue_.begin(), queue_.end(), Later{});
  const std::uint32_t slot = queue_.back().slot;
  queue_.pop_back();
  // Out of the slot before it runs: the action may schedule, which may reuse or grow the slots.
  const EventInfo info = slots_[slot].info;
  Action action = std::move(slots_[slot].action);
  free_slots_.push_back(slot);
  now_ = info.time_s;
  if (!observers_.empty()) notify(info);
  if (action) action(*this);
  return true;
}

void Simulation::notify(const EventInfo& info) const {
  for (const auto& o : observers_) o(info);
}

std::size_t Simulation::run() {
  std::size_t n = 0;
  while (step()) ++n;
  return n;
}

std::size_t Simulation::run_until(double t_s) {
  std::size_t n = 0;
  while (pending() > 0 && (has_next_ ? next_.info.time_s : queue_.front().time_s) <= t_s) {
    step();
    ++n;
  }
  if (t_s > now_) now_ = t_s;
  return n;
}

}  // namespace tillsim::des
