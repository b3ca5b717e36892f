#pragma once
/// The 180° headland turn types and the policy that picks one for a turning interval x (the
/// distance between the finished pass and the next). Adding a type: extend TurnType, kTurnTypes,
/// name() and domain(); policies take it without change.

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tillsim::turn {

/// u, omega, figure8 and v are the paper's four measured types (tillsim's `v` is its ▽ turn, the
/// T-turn away); fishtail is the K-turn toward the next pass and rs_ccc the symmetric Reeds-Shepp
/// C|C|C turn; the hooks back round into the next pass, so that one side stays clear: the
/// reference point of hook_away (first arc away) reaches nothing beyond the next pass, that of
/// hook_toward (first arc toward) nothing beyond the finished one; the machine swings past by its
/// swing in a quarter arc, which a pass beside a bund keeps room for. They are the turns beside a
/// side bund (docs/formulas.md §2.4).
enum class TurnType { u, omega, figure8, v, fishtail, rs_ccc, hook_away, hook_toward };
inline constexpr std::array<TurnType, 8> kTurnTypes{TurnType::u,        TurnType::omega,     TurnType::figure8,
                                                    TurnType::v,        TurnType::fishtail,  TurnType::rs_ccc,
                                                    TurnType::hook_away, TurnType::hook_toward};

/// "u", "omega", "figure8", "v", "fishtail", "rs_ccc", "hook_away", "hook_toward".
[[nodiscard]] std::string_view name(TurnType t);
/// The type with this name, if any.
[[nodiscard]] std::optional<TurnType> turn_type_from_name(std::string_view s);

/// Intervals a turn can make with minimum radius r: [min_m, max_m] (max may be +inf).
struct Domain {
  double min_m = 0.0;
  double max_m = 0.0;
  [[nodiscard]] bool contains(double x) const;
};
/// U: x ≥ 2r; Ω, fishtail, rs_ccc: x ≤ 2r; figure-8: x ≤ 6r; V, hooks: any x ≥ 0.
[[nodiscard]] Domain domain(TurnType t, double radius_m);

/// What a policy may ask of a time model: the time of a type at an interval, or empty when the
/// model has none for that type. (Kept as a function so turn/ does not depend on timing/.)
struct TurnPricer {
  std::string model_name;
  std::function<std::optional<double>(TurnType, double)> time_s;
};

/// How a turn type is chosen (scenario key plan.turn_policy).
class TurnPolicy {
 public:
  /// "paper": Ω below 2r, U at or above (a feasibility rule, not the lower line); "fastest": the
  /// fastest type under the time model whose domain holds x; or one type's name.
  [[nodiscard]] static std::optional<TurnPolicy> from_name(std::string_view s);
  /// Every accepted name, for messages.
  [[nodiscard]] static std::vector<std::string> names();

  /// The type for interval x, or empty with the reason in *why when no allowed type can make it.
  [[nodiscard]] std::optional<TurnType> choose(double interval_m, double radius_m, const TurnPricer& price,
                                               std::string* why = nullptr) const;
  /// Intervals in (a, b) where the choice may change (for piecewise integration of turn times).
  [[nodiscard]] std::vector<double> breakpoints(double a_m, double b_m, double radius_m,
                                                const TurnPricer& price) const;
  [[nodiscard]] std::string name() const;

 private:
  enum class Kind { paper, fastest, fixed };
  Kind kind_ = Kind::paper;
  TurnType fixed_ = TurnType::u;
};

}  // namespace tillsim::turn
