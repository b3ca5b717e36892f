#pragma once
/// The two rotaries of seed 002 (Moriizumi, Table 3-1-2), shared by the clod-size defaults and the
/// transfer matrices.

#include <optional>
#include <string_view>

namespace tillsim::soil {

enum class RotorType {
  down_cut,  ///< 正転: the rotor turns as the wheels do (seed 001's rotor); §4.3's pitch series
  up_cut,    ///< 逆転, with rake: Tables 3-1-4, 3-3-8 and §4.2
};
[[nodiscard]] std::string_view name(RotorType t);  ///< "down_cut", "up_cut"
[[nodiscard]] std::optional<RotorType> rotor_type_from_name(std::string_view s);

}  // namespace tillsim::soil
