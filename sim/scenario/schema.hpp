#pragma once
// Private to the scenario module: the schema, one table of every key with its dotted path, what it
// accepts, how it is set from text and read back. The document walk, --set, sweeps, flatten and
// any other front end (a dict of a scripting language) all read it, so a key added to make_keys()
// is known to every one. Nothing here sees YAML.

#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <typeinfo>
#include <unordered_map>
#include <variant>
#include <vector>

#include "tillsim/core/subject.hpp"
#include "tillsim/scenario/scenario.hpp"

namespace tillsim::scenario::detail {

using Value = std::variant<double, int, std::string>;

/// A decimal number as YAML writes it ("3", "-0.6", "+1.5", "1e3"); nullopt for anything else.
[[nodiscard]] std::optional<double> parse_number(std::string_view t);
/// A whole number as YAML writes it; nullopt for anything else.
[[nodiscard]] std::optional<int> parse_int(std::string_view t);
[[nodiscard]] std::string join(const std::vector<std::string>& items, std::string_view sep);
/// "must be one of a, b, c"
[[nodiscard]] std::string must_be_one_of(const std::vector<std::string>& allowed);
/// A value as messages quote it: at most 80 bytes, line breaks, control characters and bytes that
/// are not UTF-8 escaped (\n, \x1b, \u0085), so that none reaches a terminal as it is.
[[nodiscard]] std::string shown(std::string_view text);
/// "must not hold control characters (got U+001B at byte 3)" when UTF-8 `text` holds one (C0, DEL,
/// C1; core::first_control_character); nothing otherwise. Every text value of a scenario or a sweep
/// (names, features, paths, names of choices) is held to it, whichever front end gave it.
[[nodiscard]] std::optional<std::string> control_character(std::string_view text);

/// One leaf key of the schema.
struct Key {
  std::string path;   ///< dotted key path, "field.width_m"
  bool required = false;
  std::string expect;  ///< the rule, "must be a finite number > 0"; messages add " (got TEXT)"
  std::function<bool(Scenario&, std::string_view)> set;  ///< false: the text is not allowed
  std::function<Value(const Scenario&)> get;
  /// Numbers: the largest value allowed. Sizes are capped so that pass counts, times and memory
  /// stay finite and bounded (a 10 km field at 0.1 m is 10⁵ passes).
  double max = std::numeric_limits<double>::infinity();
  /// Numbers: the smallest positive value allowed (speeds: times must stay finite); 0 stays allowed
  /// where the bound is non_negative.
  double min = 0.0;
  /// A list: a YAML sequence of scalars, or as text the items joined with commas ("0.3,0.45").
  bool list = false;
  /// A list of points: a YAML sequence of [x, y] pairs, or as text "x y, x y, ...".
  bool points = false;
  /// What a typed front end must give (a list's items, a point's coordinates): a number (an
  /// integer or a real), an integer, or a string.
  enum class Type { number, integer, string };
  Type type = Type::string;
  /// Required unless one of these keys is given (the rectangle's sides, unless a boundary is).
  std::vector<std::string> unless_given{};
  /// Whether the key means anything for this scenario (flatten leaves it out otherwise); null: always.
  bool (*applies)(const Scenario&) = nullptr;
  /// A key in other units (speed_km_h) sets the SI key named here; the scenario records that key
  /// as given and echoes only it.
  std::string si_path{};
  [[nodiscard]] const std::string& given_path() const { return si_path.empty() ? path : si_path; }
  /// The member the key sets, in a given Scenario (its Subject is found from it).
  std::function<const void*(const Scenario&)> address{};
  /// That member (a twin in other units: its SI key's member); what Scenario::given holds.
  core::Subject subject{};
  /// The rule as it stands now, for a key whose allowed values can grow (registered names).
  std::function<std::string()> expect_now{};
};

/// The rule and the rejected value, "must be a finite number > 0 (got -3)"; the caller prefixes the
/// key path (file) or the override ("--set field.width_m=-3: ...").
[[nodiscard]] std::string rejection(const Key& k, std::string_view got);
/// For a text key (Key::Type::string), the control character its value holds, as
/// control_character() words it: what a reader locates at the value rather than at its key.
[[nodiscard]] std::optional<std::string> held_in(const Key& k, std::string_view text);
/// Why key `k` refused the value `text`: the control character it holds (held_in), else the key's
/// rule and the value shown (rejection).
[[nodiscard]] std::string refusal(const Key& k, std::string_view text);

/// Every leaf key of the schema, in its order.
[[nodiscard]] std::vector<Key> make_keys();
/// The member at `address` of `s` as a Subject: a member of the section struct that holds it, else
/// of the Scenario itself.
[[nodiscard]] core::Subject subject_at(const Scenario& s, const void* address);
/// The members only a rotary tiller reads: the implement's (vehicle::rotary_only_members) and the
/// field's soil, which only its soil outcomes read.
[[nodiscard]] const std::vector<core::Subject>& rotary_only_subjects();
[[nodiscard]] std::string parent_of(std::string_view path);
[[nodiscard]] std::string child_path(std::string_view section, std::string_view name);

/// The schema table with lookups derived from it: leaves by path, and each section's children.
class Schema {
 public:
  static const Schema& get() {
    static const Schema schema;
    return schema;
  }

  [[nodiscard]] const std::vector<Key>& keys() const { return keys_; }
  /// The leaf key with this path, or null.
  [[nodiscard]] const Key* leaf(std::string_view path) const {
    const auto it = leaves_.find(std::string(path));
    return it == leaves_.end() ? nullptr : &keys_[it->second];
  }
  /// Whether `path` names a section ("" is the top level).
  [[nodiscard]] bool is_section(const std::string& path) const { return children_.count(path) != 0; }
  /// Names directly under a section, in schema order.
  [[nodiscard]] const std::vector<std::string>& children(const std::string& section) const {
    return children_.at(section);
  }
  /// The key path of a member ("field.width_m"; "time_model.turn_u" for a whole fit), or empty.
  [[nodiscard]] std::string path_of(const core::Subject& subject) const {
    const auto it = paths_.find(subject);
    return it == paths_.end() ? std::string() : it->second;
  }
  /// The SI leaf key that sets a member ("time_model.turn_u.intercept_s"), or empty.
  [[nodiscard]] std::string leaf_path_of(const core::Subject& subject) const {
    const auto it = leaf_paths_.find(subject);
    return it == leaf_paths_.end() ? std::string() : it->second;
  }

 private:
  Schema() : keys_(make_keys()) {
    children_[""];
    for (const Key& k : keys_) {
      if (!k.si_path.empty()) continue;  // a twin in other units names its SI key's member
      // A fit's slope sits where the fit does: the fit (its section) is what a problem names.
      const std::string_view slope = ".slope_s_per_m";
      const bool fit_slope = k.path.size() > slope.size() && k.path.ends_with(slope);
      paths_.emplace(k.subject, fit_slope ? parent_of(k.path) : k.path);
      leaf_paths_.emplace(k.subject, k.path);
    }
    for (std::size_t i = 0; i < keys_.size(); ++i) {
      const std::string& path = keys_[i].path;
      leaves_.emplace(path, i);
      // Register every prefix as a section and each component under its parent.
      std::string child = path;
      while (true) {
        const std::string parent = parent_of(child);
        auto& names = children_[parent];
        const std::string name = parent.empty() ? child : child.substr(parent.size() + 1);
        if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
        if (parent.empty()) break;
        child = parent;
      }
    }
  }

  std::vector<Key> keys_;
  std::unordered_map<std::string, std::size_t> leaves_;
  std::map<std::string, std::vector<std::string>> children_;
  std::map<core::Subject, std::string> paths_, leaf_paths_;
};

/// "unknown key 'widht_m' (did you mean 'width_m'?)"; suggestions by unit-less stem, then by edits.
[[nodiscard]] std::string unknown_key(std::string_view name, const std::vector<std::string>& candidates);
/// Every leaf key path of the schema, for "did you mean".
[[nodiscard]] std::vector<std::string> leaf_paths();
/// Whether the key holds a number (ranges need one); integers also.
[[nodiscard]] bool numeric(const Key& k);
[[nodiscard]] bool integral(const Key& k);

}  // namespace tillsim::scenario::detail
