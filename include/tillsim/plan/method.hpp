#pragma once
/// The strategies of planning, each behind an interface and registered by name: peripheral methods
/// (how the headlands are worked; each built-in is one file of sim/plan/methods/) and inner
/// patterns (the order of the passes in a land; sim/plan/patterns/). The built-ins are registered
/// in one place (sim/plan/registry.cpp); others are added at run time with register_method or
/// register_inner_pattern, before any scenario that names them is loaded or run. The method list of
/// `best`, the schema's allowed names, the sweep's columns and the figures all read these registries.

#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tillsim::plan {

class Planner;

/// Where the inner block lies: between the headlands at the two ends of the passes (the headland
/// methods work the full width there), or inside a ring of headland all round (the ring methods).
enum class InnerBlock { between_end_headlands, inside_ring };

/// One way of working the periphery after the inner block.
class PeripheralMethod {
 public:
  virtual ~PeripheralMethod() = default;
  /// The scenario name (plan.peripheral), also the sweep's column prefix: letters, digits and '_'.
  [[nodiscard]] virtual std::string_view name() const = 0;
  [[nodiscard]] virtual InnerBlock inner_block() const = 0;
  /// Works the periphery of a field of any shape: asks the planner for its end headlands' strips and
  /// reverse runs, or rings of laps, which it turns into operations under the plan's accounting.
  /// May call Planner::infeasible.
  virtual void plan_periphery(Planner& p) const = 0;
};

/// One order of the passes of a block worked in lands.
class InnerPattern {
 public:
  virtual ~InnerPattern() = default;
  /// The scenario name (plan.inner_pattern).
  [[nodiscard]] virtual std::string_view name() const = 0;
  /// (slot, land) in working order for `passes` slots (slot 0 at the block's low edge) in lands of
  /// `per_land` slots; every slot exactly once.
  [[nodiscard]] virtual std::vector<std::pair<int, int>> order(int passes, int per_land) const = 0;
};

/// Every registered method, built-ins first (mixed, back, semi_continuous, continuous), then in
/// the order registered. Safe to call from any thread.
[[nodiscard]] std::vector<const PeripheralMethod*> methods();
/// The method of that name, or null.
[[nodiscard]] const PeripheralMethod* find_method(std::string_view name);
/// Adds a method. Throws std::invalid_argument for a name that is taken, is `best`, or is not of
/// letters, digits and '_'.
void register_method(std::unique_ptr<PeripheralMethod> method);

[[nodiscard]] std::vector<const InnerPattern*> inner_patterns();
[[nodiscard]] const InnerPattern* find_inner_pattern(std::string_view name);
void register_inner_pattern(std::unique_ptr<InnerPattern> pattern);

}  // namespace tillsim::plan
