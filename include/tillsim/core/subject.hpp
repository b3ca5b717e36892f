#pragma once
/// What a problem is about: one member of a definition struct (FieldDef::width_m,
/// PlanDef::turn_policy, ...). Domain code names members, never scenario key strings; the scenario
/// layer maps a member to its key path and to where the file wrote it.

#include <cstddef>
#include <functional>
#include <string>
#include <typeindex>
#include <typeinfo>

namespace tillsim::core {

/// A member of a definition struct, by its struct's type and its offset in it. Two subjects are
/// equal when they name the same member; a member of a member (a fit's slope) has the offset of
/// its place in the outer struct.
class Subject {
 public:
  Subject() = default;
  /// The member `m` of Owner, e.g. Subject::of(&field::FieldDef::width_m). Owner must be
  /// default-constructible (every definition struct is).
  template <class Owner, class T>
  [[nodiscard]] static Subject of(T Owner::*m) {
    return member<Owner>(m);
  }
  /// A member that Owner has from a base struct: Subject::member<timing::TimeModelDef>(&TimeModelDef::turn_u).
  template <class Owner, class Base, class T>
  [[nodiscard]] static Subject member(T Base::*m) {
    static const Owner probe{};
    const auto* base = reinterpret_cast<const char*>(&probe);
    const auto* at = reinterpret_cast<const char*>(&(probe.*m));
    return Subject(typeid(Owner), static_cast<std::size_t>(at - base));
  }
  /// A member at `offset` bytes into an Owner (the scenario layer's table uses it).
  [[nodiscard]] static Subject at(const std::type_info& owner, std::size_t offset) { return Subject(owner, offset); }

  [[nodiscard]] bool empty() const { return owner_ == std::type_index(typeid(void)); }
  [[nodiscard]] std::type_index owner() const { return owner_; }
  [[nodiscard]] std::size_t offset() const { return offset_; }
  // The offset first: it is an integer compare, and subjects that share one are few, so the
  // comparison of types (which may compare their names) is rarely reached.
  friend bool operator==(const Subject& a, const Subject& b) { return a.offset_ == b.offset_ && a.owner_ == b.owner_; }
  friend bool operator<(const Subject& a, const Subject& b) {
    return a.offset_ != b.offset_ ? a.offset_ < b.offset_ : a.owner_ < b.owner_;
  }

 private:
  Subject(const std::type_info& owner, std::size_t offset) : owner_(owner), offset_(offset) {}
  std::type_index owner_ = std::type_index(typeid(void));
  std::size_t offset_ = 0;
};

/// A problem with one setting, named by its member; the scenario layer turns it into a diagnostic
/// at that key's position. An empty subject blames the combination of settings.
struct Problem {
  Subject subject;
  std::string message;
};

}  // namespace tillsim::core
