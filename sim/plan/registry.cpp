// The registries of peripheral methods and inner patterns; the built-ins are registered here, in
// one place. Entries sit in fixed slots and are never removed or moved, so a reader holds its
// pointers for good; the count is published after a slot is filled, so readers need no lock.
#include <atomic>
#include <array>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "planner_base.hpp"
#include "tillsim/plan/method.hpp"
#include "tillsim/plan/planner.hpp"

namespace tillsim::plan {

namespace detail {
std::unique_ptr<PeripheralMethod> make_mixed();
std::unique_ptr<PeripheralMethod> make_back();
std::unique_ptr<PeripheralMethod> make_semi_continuous();
std::unique_ptr<PeripheralMethod> make_continuous();
std::unique_ptr<InnerPattern> make_gathering();
std::unique_ptr<InnerPattern> make_casting();
}  // namespace detail

namespace {

template <class T>
class Registry {
 public:
  explicit Registry(const char* what) : what_(what) {}
  void add(std::unique_ptr<T> item) {
    if (!item) throw std::invalid_argument(fmt::format("register_{}: null", what_));
    const std::string name(item->name());
    if (name.empty() || name == kBest || name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
      throw std::invalid_argument(fmt::format("register_{}: '{}' is not a name of lower-case letters, digits and '_' (nor '{}')",
                                              what_, name, kBest));
    const std::lock_guard lock(mutex_);
    if (find(name)) throw std::invalid_argument(fmt::format("register_{}: '{}' is registered already", what_, name));
    const std::size_t n = count_.load(std::memory_order_relaxed);
    if (n == items_.size()) throw std::invalid_argument(fmt::format("register_{}: at most {} can be registered", what_, items_.size()));
    items_[n] = std::move(item);
    count_.store(n + 1, std::memory_order_release);
  }
  [[nodiscard]] std::vector<const T*> all() const {
    const std::size_t n = count_.load(std::memory_order_acquire);
    std::vector<const T*> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) out.push_back(items_[i].get());
    return out;
  }
  [[nodiscard]] const T* find(std::string_view name) const {
    const std::size_t n = count_.load(std::memory_order_acquire);
    for (std::size_t i = 0; i < n; ++i)
      if (items_[i]->name() == name) return items_[i].get();
    return nullptr;
  }

 private:
  const char* what_;
  std::mutex mutex_;
  std::array<std::unique_ptr<T>, 64> items_;
  std::atomic<std::size_t> count_{0};
};

Registry<PeripheralMethod>& method_registry() {
  static Registry<PeripheralMethod>& r = [] () -> Registry<PeripheralMethod>& {
    static Registry<PeripheralMethod> reg("method");
    // The paper's four methods, in its order.
    reg.add(detail::make_mixed());
    reg.add(detail::make_back());
    reg.add(detail::make_semi_continuous());
    reg.add(detail::make_continuous());
    return reg;
  }();
  return r;
}

Registry<InnerPattern>& pattern_registry() {
  static Registry<InnerPattern>& r = [] () -> Registry<InnerPattern>& {
    static Registry<InnerPattern> reg("inner_pattern");
    reg.add(detail::make_gathering());
    reg.add(detail::make_casting());
    return reg;
  }();
  return r;
}

}  // namespace

std::vector<const PeripheralMethod*> methods() { return method_registry().all(); }
const PeripheralMethod* find_method(std::string_view name) { return method_registry().find(name); }
void register_method(std::unique_ptr<PeripheralMethod> method) { method_registry().add(std::move(method)); }

std::vector<const InnerPattern*> inner_patterns() { return pattern_registry().all(); }
const InnerPattern* find_inner_pattern(std::string_view name) { return pattern_registry().find(name); }
void register_inner_pattern(std::unique_ptr<InnerPattern> pattern) { pattern_registry().add(std::move(pattern)); }

}  // namespace tillsim::plan
