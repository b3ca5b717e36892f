#pragma once
/// A small, general discrete-event kernel: a clock, an event queue ordered by (time, insertion
/// sequence) so that equal times fire first-in first-out, and observers that see every event.
/// Deterministic by construction; it knows nothing of tractors, so several agents can share it.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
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

/// Runs when the event fires; may schedule further events. A callable of up to 16 bytes that is
/// trivially copyable (a lambda capturing a pointer and an index) is stored inline and moved as
/// plain bytes, so scheduling it neither allocates nor calls anything; others go through a
/// std::function on the heap. Move-only.
class Action {
 public:
  Action() = default;
  Action(std::nullptr_t) {}  // NOLINT: an event without an action, as with std::function
  template <class F, class D = std::decay_t<F>,
            class = std::enable_if_t<!std::is_same_v<D, Action> && !std::is_same_v<D, std::nullptr_t> &&
                                     std::is_invocable_v<D&, Simulation&>>>
  Action(F&& f) {  // NOLINT: implicit, like std::function
    if constexpr (sizeof(D) <= kInline && alignof(D) <= alignof(std::max_align_t) && std::is_trivially_copyable_v<D>) {
      ::new (static_cast<void*>(buf_)) D(std::forward<F>(f));
      call_ = [](void* b, Simulation& s) { (*std::launder(static_cast<D*>(b)))(s); };
    } else {
      heap_ = std::make_unique<std::function<void(Simulation&)>>(std::forward<F>(f));
    }
  }
  Action(Action&&) noexcept = default;
  Action& operator=(Action&&) noexcept = default;
  Action(const Action&) = delete;
  Action& operator=(const Action&) = delete;

  explicit operator bool() const { return call_ || heap_; }
  void operator()(Simulation& s) {
    if (call_) call_(buf_, s);
    else if (heap_) (*heap_)(s);
  }

 private:
  static constexpr std::size_t kInline = 16;
  alignas(std::max_align_t) unsigned char buf_[kInline]{};
  void (*call_)(void*, Simulation&) = nullptr;
  std::unique_ptr<std::function<void(Simulation&)>> heap_;
};
/// Sees every event just before its action runs.
using Observer = std::function<void(const EventInfo&)>;

class Simulation {
 public:
  /// Current simulation time, s.
  [[nodiscard]] double now() const { return now_; }
  /// Schedules `action` at absolute time t ≥ now(); returns its sequence number. `tag` must
  /// outlive the simulation (a string literal).
  std::uint64_t schedule_at(double t_s, int agent, const char* tag, std::int64_t ref, Action action) {
    // The negated test also refuses NaN; infinity is refused apart, out of line.
    if (!(t_s >= now_) || t_s == kInfinity) refuse(t_s);
    const std::uint64_t seq = next_seq_++;
    if (!has_next_ && queue_.empty()) {
      next_.info = EventInfo{t_s, seq, agent, tag, ref};
      next_.action = std::move(action);
      has_next_ = true;
    } else {
      push(EventInfo{t_s, seq, agent, tag, ref}, std::move(action));
    }
    return seq;
  }
  /// Schedules `action` delay_s ≥ 0 after now().
  std::uint64_t schedule(double delay_s, int agent, const char* tag, std::int64_t ref, Action action) {
    if (!(delay_s >= 0.0)) refuse_delay();
    return schedule_at(now_ + delay_s, agent, tag, ref, std::move(action));
  }
  /// Fires the next event; false when none is left.
  bool step() {
    if (!has_next_) return step_queued();
    // Out of its place before it runs: the action may schedule the next event there.
    has_next_ = false;
    Action action = std::move(next_.action);
    now_ = next_.info.time_s;
    if (!observers_.empty()) notify(next_.info);
    if (action) action(*this);
    return true;
  }
  /// Fires events until none is left; returns how many fired.
  std::size_t run();
  /// Fires every event with time ≤ t_s, then sets the clock to t_s; returns how many fired.
  std::size_t run_until(double t_s);
  /// Adds an observer of every event.
  void observe(Observer observer) { observers_.push_back(std::move(observer)); }
  /// Events still queued.
  [[nodiscard]] std::size_t pending() const { return queue_.size() + (has_next_ ? 1 : 0); }

 private:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();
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
  [[noreturn]] static void refuse(double t_s);
  [[noreturn]] static void refuse_delay();
  void push(const EventInfo& info, Action action);
  bool step_queued();
  void notify(const EventInfo& info) const;

  double now_ = 0.0;
  std::uint64_t next_seq_ = 0;
  // The common case is one agent's chain of events, each scheduling the next: then at most one
  // event is pending, and it waits here, never in the heap. When a second one is scheduled, both
  // go to the heap, which orders them; so the firing order is the heap's in every case.
  bool has_next_ = false;  // then queue_ is empty
  Slot next_;
  std::vector<Key> queue_;  // a binary heap (std::push_heap/pop_heap) on (time, seq)
  std::vector<Slot> slots_;
  std::vector<std::uint32_t> free_slots_;
  std::vector<Observer> observers_;
};

}  // namespace tillsim::des
