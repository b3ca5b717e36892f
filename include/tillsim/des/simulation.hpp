#pragma once
/// A small, general discrete-event kernel: a clock, an event queue ordered by (time, insertion
/// sequence) so that equal times fire first-in first-out, and observers that see every event.
/// Deterministic by construction; it knows nothing of tractors, so several agents can share it.

#include <cstdint>
#include <functional>
#include <vector>

namespace tillsim::des {

class Simulation;

/// What observers see of an event as it fires.
struct EventInfo {
  double time_s = 0.0;
  std::uint64_t seq = 0;  ///< insertion sequence: the tie-break at equal times
  int agent = 0;          ///< who scheduled it (a tractor id, ...)
  const char* tag = "";   ///< what it is, for logs ("op_start", "op_end", ...): a string with static storage
  std::int64_t ref = -1;  ///< the agent's own reference (an operation index, ...)
};

/// Runs when the event fires; may schedule further events. Captures of up to two pointers fit
/// std::function's inline buffer, so scheduling such an action allocates nothing.
using Action = std::function<void(Simulation&)>;
/// Sees every event just before its action runs.
using Observer = std::function<void(const EventInfo&)>;

class Simulation {
 public:
  /// Current simulation time, s.
  [[nodiscard]] double now() const { return now_; }
  /// Schedules `action` at absolute time t ≥ now(); returns its sequence number. `tag` must
  /// outlive the simulation (a string literal).
  std::uint64_t schedule_at(double t_s, int agent, const char* tag, std::int64_t ref, Action action);
  /// Schedules `action` delay_s ≥ 0 after now().
  std::uint64_t schedule(double delay_s, int agent, const char* tag, std::int64_t ref, Action action);
  /// Fires the next event; false when none is left.
  bool step();
  /// Fires events until none is left; returns how many fired.
  std::size_t run();
  /// Fires every event with time ≤ t_s, then sets the clock to t_s; returns how many fired.
  std::size_t run_until(double t_s);
  /// Adds an observer of every event.
  void observe(Observer observer) { observers_.push_back(std::move(observer)); }
  /// Events still queued.
  [[nodiscard]] std::size_t pending() const { return queue_.size(); }

 private:
  /// The heap holds small, trivially copyable keys; each event's info and action wait in a slot
  /// (reused through a free list), so sifting the heap never moves a std::function.
  struct Key {
    double time_s;
    std::uint64_t seq;
    std::uint32_t slot;
  };
  struct Later {
    bool operator()(const Key& a, const Key& b) const {
      return a.time_s != b.time_s ? a.time_s > b.time_s : a.seq > b.seq;
    }
  };
  struct Slot {
    EventInfo info;
    Action action;
  };
  double now_ = 0.0;
  std::uint64_t next_seq_ = 0;
  std::vector<Key> queue_;  // a binary heap (std::push_heap/pop_heap) on (time, seq)
  std::vector<Slot> slots_;
  std::vector<std::uint32_t> free_slots_;
  std::vector<Observer> observers_;
};

}  // namespace tillsim::des
