#include "tillsim/route/operation.hpp"

#include <array>

namespace tillsim::route {

const char* name(OpKind k) {
  static constexpr std::array<const char*, kOpKinds> names{"work", "turn", "reverse", "corner", "arc", "transfer"};
  return names[static_cast<int>(k)];
}

const char* name(Part p) {
  switch (p) {
    case Part::inner: return "inner";
    case Part::headland_strip: return "headland_strip";
    case Part::headland_corner: return "headland_corner";
    case Part::back_half: return "back_half";
    case Part::ring: return "ring";
    case Part::ring_corner: return "ring_corner";
  }
  return "?";
}

}  // namespace tillsim::route

namespace tillsim::route {

std::string label(const Operation& op) {
  std::string out = name(op.kind);
  if (op.turn_type) (out += ' ') += turn::name(*op.turn_type);
  if (op.driven_type) (out += " driven as ") += turn::name(*op.driven_type);
  return out;
}

}  // namespace tillsim::route
