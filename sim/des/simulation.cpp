#include "tillsim/des/simulation.hpp"

#include <cmath>
#include <stdexcept>

namespace tillsim::des {

std::uint64_t Simulation::schedule_at(double t_s, int agent, std::string tag, std::int64_t ref, Action action) {
  if (!std::isfinite(t_s) || t_s < now_) throw std::invalid_argument("Simulation::schedule_at: time before now or not finite");
  const std::uint64_t seq = next_seq_++;
  queue_.push({EventInfo{t_s, seq, agent, std::move(tag), ref}, std::move(action)});
  return seq;
}

std::uint64_t Simulation::schedule(double delay_s, int agent, std::string tag, std::int64_t ref, Action action) {
  if (!(delay_s >= 0.0)) throw std::invalid_argument("Simulation::schedule: negative or NaN delay");
  return schedule_at(now_ + delay_s, agent, std::move(tag), ref, std::move(action));
}

bool Simulation::step() {
  if (queue_.empty()) return false;
  Entry e = queue_.top();  // priority_queue::top is const: copy, then pop
  queue_.pop();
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
  while (!queue_.empty() && queue_.top().info.time_s <= t_s) {
    step();
    ++n;
  }
  if (t_s > now_) now_ = t_s;
  return n;
}

}  // namespace tillsim::des
