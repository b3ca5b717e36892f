/// The scenario loader: YAML text -> Scenario, with every problem of a file reported at once.
/// It walks the document tree the YAML reader (yaml_document.cpp) makes.
///
/// The schema is one table (schema() below): every leaf key with its dotted path, what it accepts,
/// how it is set from text and how it is read back. The YAML walk, `--set` and flatten all use it,
/// so a key added there is known to all three.

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "tillsim/core/io.hpp"
#include "tillsim/core/parse.hpp"
#include "tillsim/core/tidy.hpp"
#include "tillsim/core/utf8.hpp"

#include "tillsim/scenario/load.hpp"
#include "tillsim/timing/time_model.hpp"
#include "tillsim/soil/clod_defaults.hpp"
#include "tillsim/turn/turn_type.hpp"
#include "tillsim/vehicle/rotary_tiller.hpp"
#include "yaml_document.hpp"

namespace tillsim::scenario {
namespace {

using Value = std::variant<double, int, std::string>;

// ---------------------------------------------------------------------------------------------
// Value parsers. Each accepts the value's text (a YAML scalar, or the text after '=' of --set);
// empty text is "no value" (a YAML null such as `width_m:` reads as empty text).

/// A decimal number as YAML writes it ("3", "-0.6", "+1.5", "1e3"); nullopt for anything else.
std::optional<double> parse_number(std::string_view t) { return core::parse_number<double>(t); }

std::optional<int> parse_int(std::string_view t) { return core::parse_number<int>(t); }

std::string join(const std::vector<std::string>& items, std::string_view sep) {
  std::string s;
  for (const auto& item : items) {
    if (!s.empty()) s += sep;
    s += item;
  }
  return s;
}

/// "must be X" for one allowed value, "must be one of X, Y, Z" for several.
std::string must_be_one_of(const std::vector<std::string>& allowed) {
  if (allowed.size() == 1) return "must be " + allowed.front();
  return "must be one of " + join(allowed, ", ");
}

/// What a rejected value was, for "(got ...)"; line breaks are shown as \n to keep messages one line.
std::string shown(std::string_view text) {
  if (text.empty()) return "no value";
  // Messages quote at most this much of a value, and never a byte that is not UTF-8.
  constexpr std::size_t kShownBytes = 80;
  const bool utf8 = !core::first_invalid_utf8(text);
  std::size_t n = std::min(text.size(), kShownBytes);
  while (utf8 && n < text.size() && n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;  // whole characters
  std::string s;
  for (const char ch : text.substr(0, n)) {
    const auto byte = static_cast<unsigned char>(ch);
    if (ch == '\n')
      s += "\\n";
    else if (byte < 0x20 || (!utf8 && byte >= 0x80))
      s += fmt::format("\\x{:02x}", byte);
    else
      s += ch;
  }
  if (n < text.size()) s += fmt::format("… ({} bytes)", text.size());
  return s;
}

// ---------------------------------------------------------------------------------------------
// The schema.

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
  /// Whether the key means anything for this scenario (flatten leaves it out otherwise); null: always.
  bool (*applies)(const Scenario&) = nullptr;
  /// A key in other units (speed_km_h) sets the SI key named here; the scenario records that key
  /// as given and echoes only it.
  std::string si_path;
  [[nodiscard]] const std::string& given_path() const { return si_path.empty() ? path : si_path; }
};

/// The rule and the rejected value, "must be a finite number > 0 (got -3)"; the caller prefixes the
/// key path (file) or the override ("--set field.width_m=-3: ...").
std::string rejection(const Key& k, std::string_view got) {
  if (const auto v = parse_number(got); v && std::isfinite(*v) && *v > k.max)
    return fmt::format("must be ≤ {:g} (got {})", k.max, got);
  if (const auto v = parse_number(got); v && *v > 0.0 && *v < k.min) return fmt::format("must be ≥ {:g} (got {})", k.min, got);
  return fmt::format("{} (got {})", k.expect, got);
}

enum class Bound { positive, non_negative, any };

/// A finite number; `ref` maps a Scenario (const or not) to the member.
template <class Ref>
Key number(std::string path, Ref ref, Bound bound, double max, bool required = false, double min = 0.0) {
  static constexpr std::array<const char*, 3> kExpect{"must be a finite number > 0", "must be a finite number ≥ 0",
                                                      "must be a finite number"};
  Key k{std::move(path), required, kExpect[static_cast<std::size_t>(bound)], {}, {}, max, min};
  k.set = [ref, bound, max, min](Scenario& s, std::string_view t) {
    const auto v = parse_number(t);
    if (!v || !std::isfinite(*v) || *v > max || (bound == Bound::any && *v < -max)) return false;
    if (*v > 0.0 && *v < min) return false;
    if (bound == Bound::positive && !(*v > 0.0)) return false;
    if (bound == Bound::non_negative && !(*v >= 0.0)) return false;
    ref(s) = *v == 0.0 ? 0.0 : *v;  // -0 reads as 0
    return true;
  };
  k.get = [ref](const Scenario& s) { return Value{ref(s)}; };
  return k;
}

/// An integer in [lo, hi].
template <class Ref>
Key integer(std::string path, Ref ref, int lo, int hi, std::string expect, bool required = false) {
  Key k{std::move(path), required, std::move(expect), {}, {}};
  k.set = [ref, lo, hi](Scenario& s, std::string_view t) {
    const auto v = parse_int(t);
    if (!v || *v < lo || *v > hi) return false;
    ref(s) = *v;
    return true;
  };
  k.get = [ref](const Scenario& s) { return Value{ref(s)}; };
  return k;
}

/// A non-empty list of finite numbers > 0, at most `max` each and `max_items` in all.
template <class Ref>
Key positive_list(std::string path, Ref ref, double max, std::size_t max_items) {
  Key k{std::move(path), false, fmt::format("must be a list of 1 to {} finite numbers > 0 and ≤ {:g}", max_items, max), {}, {}};
  k.list = true;
  k.set = [ref, max, max_items](Scenario& s, std::string_view t) {
    std::vector<double> items;
    while (!t.empty()) {
      const auto comma = t.find(',');
      std::string_view item = t.substr(0, comma);
      while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
      while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
      const auto v = parse_number(item);
      if (!v || !std::isfinite(*v) || !(*v > 0.0) || *v > max) return false;
      items.push_back(*v);
      t = comma == std::string_view::npos ? std::string_view() : t.substr(comma + 1);
      if (comma != std::string_view::npos && t.empty()) return false;  // a trailing comma
    }
    if (items.empty() || items.size() > max_items) return false;
    ref(s) = std::move(items);
    return true;
  };
  k.get = [ref](const Scenario& s) {
    std::string text;
    for (double v : ref(s)) text += fmt::format("{}{:g}", text.empty() ? "" : ",", v);
    return Value{text};
  };
  return k;
}

/// The longest text a name key takes: names head outputs and are echoed in every summary.
constexpr std::size_t kMaxTextBytes = 1000;

/// Any UTF-8 text of at most kMaxTextBytes bytes.
template <class Ref>
Key text(std::string path, Ref ref) {
  Key k{std::move(path), false, fmt::format("must be UTF-8 text of at most {} bytes", kMaxTextBytes), {}, {}};
  k.set = [ref](Scenario& s, std::string_view t) {
    if (t.size() > kMaxTextBytes || core::first_invalid_utf8(t)) return false;
    ref(s) = std::string(t);
    return true;
  };
  k.get = [ref](const Scenario& s) { return Value{ref(s)}; };
  return k;
}

/// A string that `accepts` allows; `allowed` names the accepted values for the message.
template <class Ref>
Key choice(std::string path, Ref ref, const std::vector<std::string>& allowed,
           std::function<bool(std::string_view)> accepts) {
  Key k{std::move(path), false, must_be_one_of(allowed), {}, {}};
  k.set = [ref, accepts = std::move(accepts)](Scenario& s, std::string_view t) {
    if (!accepts(t)) return false;
    ref(s) = std::string(t);
    return true;
  };
  k.get = [ref](const Scenario& s) { return Value{ref(s)}; };
  return k;
}

template <class Ref>
Key choice(std::string path, Ref ref, const std::vector<std::string>& allowed) {
  return choice(std::move(path), ref, allowed,
                [allowed](std::string_view t) { return std::find(allowed.begin(), allowed.end(), t) != allowed.end(); });
}

/// The scenario names of some enumerators, by their name() overloads (plan::name, soil::name, ...)
/// found by ADL.
template <class E, std::size_t N>
std::vector<std::string> names_of(const std::array<E, N>& values) {
  std::vector<std::string> out;
  for (E v : values) out.emplace_back(name(v));
  return out;
}

/// An enumerator named by its name() overload.
template <class E, std::size_t N, class Ref>
Key enumeration(std::string path, Ref ref, const std::array<E, N>& values) {
  Key k{std::move(path), false, must_be_one_of(names_of(values)), {}, {}};
  k.set = [ref, values](Scenario& s, std::string_view t) {
    for (E v : values)
      if (t == name(v)) {
        ref(s) = v;
        return true;
      }
    return false;
  };
  k.get = [ref](const Scenario& s) { return Value{std::string(name(ref(s)))}; };
  return k;
}

/// A fitted line y = slope·x + intercept: two keys, PATH.slope_s_per_m and PATH.intercept_s.
template <class Ref>
void fit(std::vector<Key>& keys, const std::string& path, Ref ref) {
  keys.push_back(number(path + ".slope_s_per_m", [ref](auto& s) -> auto& { return ref(s).slope; }, Bound::any, 1e4));
  keys.push_back(number(path + ".intercept_s", [ref](auto& s) -> auto& { return ref(s).intercept; }, Bound::any, 1e4));
}

/// The same speed (or list of speeds) in km/h: "tractor.turn_speed_km_h" beside
/// "tractor.turn_speed_m_s". It converts to m/s and lets the m/s key judge the value, so both
/// spellings accept the same speeds.
Key in_km_h(const Key& m_s) {
  constexpr double kKmH = 3.6;  // km/h per m/s
  Key k = m_s;
  k.path = m_s.path.substr(0, m_s.path.size() - 4) + "_km_h";
  k.si_path = m_s.path;
  k.required = false;
  k.applies = [](const Scenario&) { return false; };
  k.max = m_s.max * kKmH;
  k.min = m_s.min * kKmH;
  const auto to_m_s = [](std::string_view t) -> std::optional<std::string> {
    std::string out;
    while (true) {
      const auto comma = t.find(',');
      std::string_view item = t.substr(0, comma);
      while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
      while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
      const auto v = parse_number(item);
      if (!v || !std::isfinite(*v)) return std::nullopt;
      out += fmt::format("{}{}", out.empty() ? "" : ",", *v / kKmH);
      if (comma == std::string_view::npos) return out;
      t.remove_prefix(comma + 1);
    }
  };
  k.expect = m_s.expect;
  if (const auto at = k.expect.find("≤ "); at != std::string::npos) k.expect = fmt::format("{}≤ {:g}", k.expect.substr(0, at), k.max);
  k.set = [set = m_s.set, to_m_s](Scenario& s, std::string_view t) {
    const auto v = to_m_s(t);
    return v && set(s, *v);
  };
  return k;
}

// The key path is the member path, written once: KEY(field.width_m) gives "field.width_m" and an
// accessor of s.field.width_m usable on a const or a mutable Scenario.
#define TILLSIM_KEY(member) #member, [](auto& s) -> auto& { return s.member; }

std::vector<Key> make_keys() {
  using namespace plan;
  std::vector<Key> k;
  k.push_back(integer(TILLSIM_KEY(schema_version), 1, 1, "must be 1", true));
  k.push_back(text(TILLSIM_KEY(name)));

  k.push_back(number(TILLSIM_KEY(field.length_m), Bound::positive, 1e4, true));
  k.push_back(number(TILLSIM_KEY(field.width_m), Bound::positive, 1e4, true));
  k.push_back(number(TILLSIM_KEY(field.headland_m), Bound::positive, 1e3));
  k.push_back(choice(TILLSIM_KEY(field.soil), names_of(std::array{soil::Soil::alluvial_paddy, soil::Soil::diluvial_upland})));

  k.push_back(text(TILLSIM_KEY(tractor.name)));
  k.push_back(number(TILLSIM_KEY(tractor.min_turn_radius_m), Bound::positive, 100));
  k.push_back(number(TILLSIM_KEY(tractor.travel_speed_m_s), Bound::positive, 50, false, 0.01));
  k.push_back(number(TILLSIM_KEY(tractor.turn_speed_m_s), Bound::positive, 50, false, 0.01));
  k.push_back(number(TILLSIM_KEY(tractor.reverse_speed_m_s), Bound::positive, 50, false, 0.01));
  k.push_back(number(TILLSIM_KEY(tractor.reverse_turn_speed_m_s), Bound::positive, 50, false, 0.01));
  k.push_back(number(TILLSIM_KEY(tractor.cusp_s), Bound::non_negative, 1e3));
  k.push_back(number(TILLSIM_KEY(tractor.lift_lower_s), Bound::non_negative, 1e3));
  k.push_back(number(TILLSIM_KEY(tractor.working_arc_speed_m_s), Bound::positive, 50, false, 0.01));
  k.push_back(number(TILLSIM_KEY(tractor.length_m), Bound::positive, 30, false, 0.01));
  k.push_back(number(TILLSIM_KEY(tractor.width_m), Bound::positive, 30, false, 0.01));
  k.push_back(number(TILLSIM_KEY(tractor.rear_overhang_m), Bound::non_negative, 30));

  k.push_back(choice(TILLSIM_KEY(implement.kind), {"moldboard_plow", "rotary_tiller"}));
  k.push_back(number(TILLSIM_KEY(implement.width_m), Bound::positive, 50, false, 0.01));
  k.push_back(number(TILLSIM_KEY(implement.speed_m_s), Bound::positive, 50, false, 0.01));
  k.push_back(number(TILLSIM_KEY(implement.hitch_offset_m), Bound::non_negative, 30));
  k.push_back(number(TILLSIM_KEY(implement.length_m), Bound::non_negative, 30));
  k.push_back(number(TILLSIM_KEY(implement.body_width_m), Bound::non_negative, 30));
  // Rotary tiller only (vehicle::rotary_only_keys; refused for a plow, and left out of its flatten).
  k.push_back(number(TILLSIM_KEY(implement.radius_m), Bound::positive, 2, false, 0.01));
  k.push_back(integer(TILLSIM_KEY(implement.blades_per_plane), 1, 12, "must be an integer from 1 to 12"));
  k.push_back(number(TILLSIM_KEY(implement.rotor_rpm), Bound::positive, 2000, false, 1));
  k.push_back(number(TILLSIM_KEY(implement.pto_rpm), Bound::positive, 3000, false, 1));
  k.push_back(number(TILLSIM_KEY(implement.reduction_ratio), Bound::positive, 100, false, 0.01));
  k.push_back(number(TILLSIM_KEY(implement.depth_m), Bound::positive, 1));
  k.push_back(number(TILLSIM_KEY(implement.pitch_m), Bound::positive, 2, false, 0.001));
  k.push_back(positive_list(TILLSIM_KEY(implement.gears_m_s), 50, 32));
  k.push_back(number(TILLSIM_KEY(implement.max_untilled_share), Bound::positive, 1));
  k.push_back(number(TILLSIM_KEY(implement.relief_angle_deg), Bound::positive, 90));
  k.push_back(number(TILLSIM_KEY(implement.min_pitch_m), Bound::non_negative, 2));
  k.push_back(number(TILLSIM_KEY(implement.max_pitch_m), Bound::positive, 2));
  k.push_back(choice(TILLSIM_KEY(implement.rotor_type), names_of(std::array{soil::RotorType::down_cut, soil::RotorType::up_cut})));
  for (Key& key : k)
    if (const auto& only = vehicle::rotary_only_keys(); std::find(only.begin(), only.end(), key.path) != only.end())
      key.applies = [](const Scenario& s) { return vehicle::is_rotary(s.implement); };
  // The scenario as run: the PTO pair only when it set the rotor speed, the gears only when given.
  for (Key& key : k) {
    if (key.path == "implement.pto_rpm" || key.path == "implement.reduction_ratio")
      key.applies = [](const Scenario& s) { return vehicle::is_rotary(s.implement) && s.given.count("implement.pto_rpm") != 0; };
    if (key.path == "implement.gears_m_s")
      key.applies = [](const Scenario& s) { return vehicle::is_rotary(s.implement) && !s.implement.gears_m_s.empty(); };
  }

  k.push_back(enumeration(TILLSIM_KEY(plan.inner_pattern), std::array{InnerPattern::gathering, InnerPattern::casting}));
  k.push_back(number(TILLSIM_KEY(plan.section_m), Bound::positive, 1e4));
  k.push_back(enumeration(TILLSIM_KEY(plan.pass_rounding), std::array{PassRounding::ceil, PassRounding::nearest}));
  k.push_back(enumeration(TILLSIM_KEY(plan.peripheral),
                          std::array{Peripheral::mixed, Peripheral::back, Peripheral::semi_continuous,
                                     Peripheral::continuous, Peripheral::best}));
  k.push_back(choice(TILLSIM_KEY(plan.turn_policy), turn::TurnPolicy::names(),
                     [](std::string_view t) { return turn::TurnPolicy::from_name(t).has_value(); }));
  k.push_back(integer(TILLSIM_KEY(plan.mixed_headland_strips), 1, 2, "must be 1 or 2"));
  k.push_back(enumeration(TILLSIM_KEY(plan.corner_distance),
                          std::array{CornerDistance::headland, CornerDistance::physical}));
  k.push_back(number(TILLSIM_KEY(plan.arc_radius_m), Bound::positive, 100));

  k.push_back(choice(TILLSIM_KEY(time_model.kind), timing::time_model_kinds()));
  fit(k, TILLSIM_KEY(time_model.turn_u));
  fit(k, TILLSIM_KEY(time_model.turn_omega));
  fit(k, TILLSIM_KEY(time_model.turn_figure8));
  fit(k, TILLSIM_KEY(time_model.turn_v));
  fit(k, TILLSIM_KEY(time_model.reverse_run));
  fit(k, TILLSIM_KEY(time_model.corner));
  k.push_back(number(TILLSIM_KEY(time_model.arc_speed_m_s), Bound::positive, 50, false, 0.01));
  k.push_back(number(TILLSIM_KEY(time_model.transfer_speed_m_s), Bound::non_negative, 50, false, 0.01));

  k.push_back(enumeration(TILLSIM_KEY(accounting), std::array{Accounting::discrete, Accounting::fractional}));

  using check::ClearanceMode;
  k.push_back(enumeration(TILLSIM_KEY(clearance.mode),
                          std::array{ClearanceMode::off, ClearanceMode::report, ClearanceMode::error}));
  k.push_back(number(TILLSIM_KEY(clearance.step_m), Bound::positive, 10, false, 0.001));

  // Every speed also in km/h, right after its m/s key.
  for (std::size_t i = 0; i < k.size(); ++i) {
    const std::string& path = k[i].path;
    if (path.size() <= 4 || path.compare(path.size() - 4, 4, "_m_s") != 0) continue;
    Key twin = in_km_h(k[i]);
    k.insert(k.begin() + static_cast<std::ptrdiff_t>(i + 1), std::move(twin));
    ++i;
  }
  return k;
}

#undef TILLSIM_KEY

std::string parent_of(std::string_view path) {
  const auto dot = path.rfind('.');
  return dot == std::string_view::npos ? std::string() : std::string(path.substr(0, dot));
}

std::string child_path(std::string_view section, std::string_view name) {
  return section.empty() ? std::string(name) : fmt::format("{}.{}", section, name);
}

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

 private:
  Schema() : keys_(make_keys()) {
    children_[""];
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
};

// ---------------------------------------------------------------------------------------------
// "Did you mean": optimal string alignment distance (Levenshtein plus adjacent transpositions, so
// "widht" is one edit from "width").

std::size_t edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

/// The closest candidate when it is close: at most max(1, len/3) edits (len of the candidate);
/// ties go to the earlier candidate.
std::optional<std::string> closest(std::string_view name, const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  constexpr std::size_t kLongest = 64;  // no key is longer; the distance table grows as the product
  if (name.size() > kLongest) return best;
  std::size_t best_d = 0;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(name, c);
    if (d > std::max<std::size_t>(1, c.size() / 3)) continue;
    if (!best || d < best_d) {
      best = c;
      best_d = d;
    }
  }
  return best;
}

/// A key without its unit: "speed" for speed_m_s and speed_km_h, so a key written without its
/// unit (or with another) finds the keys it meant.
std::string_view stem(std::string_view key) {
  static constexpr std::array<std::string_view, 10> kUnits{"_s_per_m", "_km_h", "_m_s", "_deg", "_rpm",
                                                           "_m2",      "_ha",   "_mm",  "_m",   "_s"};
  for (const std::string_view u : kUnits)
    if (key.size() > u.size() && key.ends_with(u)) return key.substr(0, key.size() - u.size());
  return key;
}

/// "unknown key 'widht_m' (did you mean 'width_m'?)", "unknown key 'speed' (did you mean
/// 'speed_m_s' or 'speed_km_h'?)"
std::string unknown_key(std::string_view name, const std::vector<std::string>& candidates) {
  std::vector<std::string> same_stem;
  for (const auto& c : candidates)
    if (stem(c) == stem(name)) same_stem.push_back("'" + c + "'");
  if (!same_stem.empty()) return fmt::format("unknown key '{}' (did you mean {}?)", shown(name), join(same_stem, " or "));
  if (const auto c = closest(name, candidates)) return fmt::format("unknown key '{}' (did you mean '{}'?)", shown(name), *c);
  return fmt::format("unknown key '{}'", shown(name));
}

// ---------------------------------------------------------------------------------------------
// The YAML walk.

using Pos = Mark;

/// How a node that is not the expected kind is shown in "(got ...)".
std::string describe(const Node& n) {
  switch (n.kind) {
    case Node::Kind::map: return "a map";
    case Node::Kind::sequence: return "a sequence";
    case Node::Kind::scalar: return shown(n.scalar);
    default: return "no value";
  }
}

/// The one document of a file, when it is a map of keys; otherwise nothing, and `add` has
/// been told why (a syntax error, an empty file, a scalar, a second document). `what` names the
/// kind of file in messages ("scenario", "sweep").
std::optional<Node> document_root(std::string_view yaml, const char* what,
                                  const std::function<void(Pos, std::string)>& add) {
  bool failed = false;
  // Two documents with content are enough to know that there is a second one.
  std::vector<Node> docs = read_yaml(yaml, 2, [&](Pos p, std::string m) {
    failed = true;
    add(p, std::move(m));
  });
  if (failed) return std::nullopt;
  if (docs.empty() || docs.front().is_null()) {
    add({}, fmt::format("empty {}: expected a map of keys starting with 'schema_version: 1'", what));
    return std::nullopt;
  }
  Node& root = docs.front();
  if (!root.is_map()) {
    Pos p = root.mark;
    if (p.line == 0) p = {1, 1};
    add(p, fmt::format("the top level must be a map of keys (got {})", describe(root)));
    return std::nullopt;
  }
  // A later document with content is an error; empty ones (a trailing `---`) are harmless.
  if (const auto more = std::find_if(docs.begin() + 1, docs.end(), [](const Node& d) { return !d.is_null(); });
      more != docs.end()) {
    Pos p = more->mark;
    if (p.line == 0) p = {1, 1};
    add(p, fmt::format("a {} file holds one YAML document (found a second one)", what));
  }
  return std::move(root);
}

/// The top-level key of `root` named `name`, or null.
const MapEntry* top_key(const Node& root, std::string_view name) {
  for (const MapEntry& e : root.entries)
    if (e.key.is_scalar() && e.key.scalar == name) return &e;
  return nullptr;
}

/// A sweep file given where a scenario is read, or the other way round, is one error that says
/// which command reads it (rather than a dozen unknown and missing keys); empty otherwise.
std::string other_kind_of_file(const Node& root, bool want_sweep) {
  if (!want_sweep && top_key(root, "axes") && !top_key(root, "field"))
    return "this is a sweep file (it has 'axes'), not a scenario: run it with 'tillsim sweep FILE --out RESULT.csv'";
  if (want_sweep && !top_key(root, "axes") && top_key(root, "field"))
    return "this is a scenario file (it has 'field'), not a sweep: run it with 'tillsim run FILE'; a sweep names it "
           "with 'scenario: FILE' and varies keys under 'axes'";
  return {};
}

/// A sequence of scalars as a list key's text, the items joined with commas; nothing when an item
/// is not a scalar (or holds a comma itself).
std::optional<std::string> joined(const Node& seq) {
  std::string t;
  for (const auto& item : seq.items) {
    if (!item.is_scalar() || item.scalar.find(',') != std::string::npos) return std::nullopt;
    t += (t.empty() ? "" : ",") + item.scalar;
  }
  return t;
}

/// A list key's rejected sequence in "(got ...)".
std::string list_shown(const std::optional<std::string>& joined_text) {
  return joined_text ? "[" + *joined_text + "]" : "a list with an item that is not a number";
}

class FileReader {
 public:
  explicit FileReader(const std::string& file) : file_(file) {}

  /// Reads the document into scenario_, collecting diagnostics.
  void read(std::string_view yaml) {
    const auto root = document_root(yaml, "scenario", [this](Pos p, std::string m) { add(p, std::move(m)); });
    if (!root) return;
    if (const std::string other = other_kind_of_file(*root, false); !other.empty()) {
      add({1, 1}, other);
      return;
    }
    structured_ = true;
    walk(*root, "");
    report_missing_required();
  }

  [[nodiscard]] std::vector<core::Diagnostic> diagnostics() const {
    auto ds = diagnostics_;
    core::sort_by_position(ds);
    return ds;
  }
  [[nodiscard]] const Scenario& scenario() const { return scenario_; }
  /// True when the file was a map whose required keys are all there, so the scenario read from it
  /// (defaults standing in for values that were rejected) is worth checking across keys.
  [[nodiscard]] bool checkable() const { return structured_ && !missing_required_; }
  /// Whether `path` already has a diagnostic of its own.
  [[nodiscard]] bool reported(const std::string& path) const { return bad_.count(path) != 0; }

  /// Where `path` (a key or section) is best pointed at: its key in the file, else the nearest
  /// enclosing section's key, else 1:1.
  [[nodiscard]] Pos position_of(std::string path) const {
    while (!path.empty()) {
      if (const auto it = marks_.find(path); it != marks_.end()) return it->second;
      path = parent_of(path);
    }
    return {1, 1};
  }

 private:
  void add(Pos p, std::string message) { diagnostics_.push_back({file_, p.line, p.col, std::move(message)}); }
  void add(Pos p, const std::string& path, const std::string& message) {
    add(p, path.empty() ? message : fmt::format("{}: {}", path, message));
    bad_.insert(path);
  }

  void walk(const Node& map, const std::string& section) {
    const Schema& schema = Schema::get();
    std::map<std::string, int> first_line;
    // The range-for keeps each entry alive; `it->first` would be a member of a temporary proxy.
    for (const auto& entry : map.entries) {
      const Node key = entry.key;
      const Node value = entry.value;
      const Pos at = key.mark;
      if (!key.is_scalar()) {
        add(at, section, fmt::format("a key must be a name (got {})", describe(key)));
        continue;
      }
      const std::string& name = key.scalar;
      const std::string path = child_path(section, name);
      if (const auto [seen, fresh] = first_line.emplace(name, at.line); !fresh) {
        add(at, path, fmt::format("duplicate key '{}' (first at line {})", name, seen->second));
        continue;
      }
      if (const Key* k = schema.leaf(path)) {
        // A value in other units names the same SI key: only one of the two may be given.
        if (const auto other = given_as_.find(k->given_path()); other != given_as_.end()) {
          add(at, path, fmt::format("gives the same value as {} (line {}): give only one of them", other->second.first,
                                    other->second.second.line));
          continue;
        }
        given_as_.emplace(k->given_path(), std::pair{path, at});
        marks_.emplace(path, at);
        marks_.emplace(k->given_path(), at);
        scenario_.given.insert(k->given_path());
        if (k->list && value.is_sequence()) {
          if (const auto t = joined(value); !t || !k->set(scenario_, *t)) add(at, path, rejection(*k, list_shown(t)));
        } else if (value.is_map() || value.is_sequence()) {
          add(at, path, rejection(*k, describe(value)));
        } else if (const std::string t = value.is_scalar() ? value.scalar : std::string(); !k->set(scenario_, t)) {
          add(at, path, rejection(*k, shown(t)));
        }
      } else if (schema.is_section(path)) {
        marks_.emplace(path, at);
        if (value.is_map()) {
          walk(value, path);
        } else {
          add(at, path, fmt::format("must be a map of keys (got {})", describe(value)));
          broken_sections_.insert(path);
        }
      } else {
        add(at, path, unknown_key(name, schema.children(section)));
      }
    }
  }

  /// A required key absent from the file, at its section's key (1:1 for a top-level key or a
  /// missing section). Nothing is said under a section already reported as not a map.
  void report_missing_required() {
    for (const Key& k : Schema::get().keys()) {
      if (!k.required || marks_.count(k.path) != 0) continue;
      bool under_broken = false;
      for (std::string p = parent_of(k.path); !p.empty(); p = parent_of(p)) under_broken |= broken_sections_.count(p) != 0;
      if (under_broken) continue;
      add(position_of(k.path), k.path, "required key is missing");
      missing_required_ = true;
    }
  }

  const std::string& file_;
  Scenario scenario_;
  std::vector<core::Diagnostic> diagnostics_;
  std::map<std::string, Pos> marks_;  ///< every key of the file (first occurrence), by path
  std::map<std::string, std::pair<std::string, Pos>> given_as_;  ///< SI key path -> the key that gave it
  std::set<std::string> broken_sections_;
  std::set<std::string> bad_;  // key paths with a diagnostic
  bool structured_ = false;    // the document was a map of keys
  bool missing_required_ = false;
};

// ---------------------------------------------------------------------------------------------
// Overrides.

[[noreturn]] void bad_override(const Override& o, std::string_view message) {
  throw core::UsageError(fmt::format("--set {}: {}", shown(o.text), message));
}

/// The leaf key an override names; a UsageError naming the override otherwise.
const Key& resolve(const Override& o) {
  const Schema& schema = Schema::get();
  std::string section;
  std::string_view rest = o.key_path;
  while (true) {
    const auto dot = rest.find('.');
    const std::string_view name = rest.substr(0, dot);
    const std::string path = child_path(section, name);
    const auto& names = schema.children(section);
    if (std::find(names.begin(), names.end(), name) == names.end()) bad_override(o, unknown_key(name, names));
    const bool last = dot == std::string_view::npos;
    if (const Key* k = schema.leaf(path)) {
      if (!last) bad_override(o, fmt::format("'{}' is a key, not a section", path));
      return *k;
    }
    if (last)
      bad_override(o, fmt::format("'{}' is a section, not a key (its keys: {})", path, join(schema.children(path), ", ")));
    section = path;
    rest.remove_prefix(dot + 1);
  }
}

void apply(Scenario& s, const Override& o) {
  const Key& k = resolve(o);
  if (!k.set(s, o.value)) bad_override(o, rejection(k, shown(o.value)));
  s.given.insert(k.given_path());
}

/// derive() then check(): every problem of the scenario as it would run.
std::vector<core::KeyProblem> derive_and_check(Scenario& s) {
  auto problems = derive(s);
  for (auto& p : check(s)) problems.push_back(std::move(p));
  return problems;
}

Scenario load(std::string_view yaml, const std::string& file_name, const std::vector<Override>& overrides) {
  FileReader reader(file_name);
  reader.read(yaml);
  std::vector<core::Diagnostic> in_file = reader.diagnostics();

  // The file must stand on its own: its problems are the file's (exit 3), all of them at once, so
  // the checks across keys run too (skipping keys already reported, whose defaults stand in) ...
  Scenario s = reader.scenario();
  if (in_file.empty() || reader.checkable()) {
    const auto& rotary_keys = vehicle::rotary_only_keys();
    for (const core::KeyProblem& p : derive_and_check(s)) {
      if (reader.reported(p.key_path)) continue;
      // A rejected kind leaves the tiller's keys unjudged (not "a rotary tiller's key" each).
      if (reader.reported("implement.kind") && std::find(rotary_keys.begin(), rotary_keys.end(), p.key_path) != rotary_keys.end())
        continue;
      const Pos at = reader.position_of(p.key_path);
      in_file.push_back(
          {file_name, at.line, at.col, p.key_path.empty() ? p.message : fmt::format("{}: {}", p.key_path, p.message)});
    }
  }
  if (!in_file.empty()) {
    core::sort_by_position(in_file);
    throw core::InputError(std::move(in_file));
  }
  if (overrides.empty()) return s;

  // ... and whatever the overrides break is theirs (exit 2).
  for (const Override& o : overrides) apply(s, o);
  const auto problems = derive_and_check(s);
  if (problems.empty()) return s;
  std::vector<std::string> all_texts;
  for (const Override& o : overrides) all_texts.push_back("--set " + shown(o.text));
  std::vector<std::string> lines;
  for (const core::KeyProblem& p : problems) {
    // The last override that set this key (or a key under this section) is the one to blame;
    // a problem in a key no override touched is the combination's.
    const Override* by = nullptr;
    for (const Override& o : overrides) {
      const std::string& set = resolve(o).given_path();
      if (!p.key_path.empty() && (set == p.key_path || set.rfind(p.key_path + ".", 0) == 0)) by = &o;
    }
    if (by)
      lines.push_back(fmt::format("--set {}: {}", shown(by->text), p.message));
    else
      lines.push_back(fmt::format("{}: {}: {}", join(all_texts, " "), p.key_path, p.message));
  }
  throw core::UsageError(join(lines, "\n"));
}

// ---------------------------------------------------------------------------------------------
// Sweeps.

/// Every leaf key path of the schema, for "did you mean".
std::vector<std::string> leaf_paths() {
  std::vector<std::string> out;
  for (const Key& k : Schema::get().keys()) out.push_back(k.path);
  return out;
}

/// Whether the key holds a number (ranges need one); integers also.
bool numeric(const Key& k) { return !std::holds_alternative<std::string>(k.get(Scenario{})); }
bool integral(const Key& k) { return std::holds_alternative<int>(k.get(Scenario{})); }

/// Where each key of one map was first seen, and the message for a repeat of it.
class SeenKeys {
 public:
  std::optional<std::string> repeat(const std::string& name, Pos at) {
    const auto [it, fresh] = first_line_.try_emplace(name, at.line);
    if (fresh) return std::nullopt;
    return fmt::format("duplicate key '{}' (first at line {})", name, it->second);
  }

 private:
  std::map<std::string, int> first_line_;
};

class SweepReader {
 public:
  explicit SweepReader(const std::string& file) : file_(file) {}

  SweepDef read(std::string_view yaml) {
    SweepDef d;
    d.file = file_;
    d.base.clearance.mode = check::ClearanceMode::off;  // sweeps time fields; `set` may ask for clearance
    const auto root = document_root(yaml, "sweep", [this](Pos p, std::string m) { add(p, std::move(m)); });
    if (!root) return d;
    if (const std::string other = other_kind_of_file(*root, true); !other.empty()) {
      add({1, 1}, other);
      return d;
    }
    static const std::vector<std::string> kTop{"schema_version", "name", "scenario", "set", "axes", "outputs"};
    std::map<std::string, std::pair<Node, Pos>> top;
    for (const auto& entry : root->entries) {
      const Node key = entry.key;
      const Pos at = key.mark;
      if (!key.is_scalar()) {
        add(at, fmt::format("a key must be a name (got {})", describe(key)));
        continue;
      }
      const std::string& name = key.scalar;
      if (std::find(kTop.begin(), kTop.end(), name) == kTop.end()) {
        add(at, unknown_key(name, kTop));
      } else if (const auto [seen, fresh] = top.try_emplace(name, entry.value, at); !fresh) {
        add(at, fmt::format("duplicate key '{}' (first at line {})", name, seen->second.second.line));
      }
    }
    if (const auto v = top.find("schema_version"); v == top.end())
      add({1, 1}, "schema_version: required key is missing");
    else if (!v->second.first.is_scalar() || v->second.first.scalar != "1")
      add(v->second.second, fmt::format("schema_version: must be 1 (got {})", describe(v->second.first)));
    if (const auto v = top.find("name"); v != top.end()) d.name = scalar_or_report(v->second, "name");
    if (const auto v = top.find("scenario"); v != top.end()) read_base(d, v->second);
    if (const auto v = top.find("set"); v != top.end()) read_set(d, v->second);
    if (const auto v = top.find("axes"); v != top.end())
      read_axes(d, v->second);
    else
      add({1, 1}, "axes: required key is missing");
    read_outputs(d, top.count("outputs") ? &top.at("outputs") : nullptr);
    if (const auto v = top.find("axes"); v != top.end() && base_diagnostics_.empty()) check_conflicts(d, v->second.second);
    return d;
  }

  [[nodiscard]] std::vector<core::Diagnostic> diagnostics() const {
    auto ds = diagnostics_;
    core::sort_by_position(ds);
    ds.insert(ds.end(), base_diagnostics_.begin(), base_diagnostics_.end());
    return ds;
  }

 private:
  using Entry = std::pair<Node, Pos>;

  void add(Pos p, std::string message) { diagnostics_.push_back({file_, p.line, p.col, std::move(message)}); }

  std::string scalar_or_report(const Entry& e, const char* key) {
    if (e.first.is_scalar()) return e.first.scalar;
    add(e.second, fmt::format("{}: must be a string (got {})", key, describe(e.first)));
    return {};
  }

  void read_base(SweepDef& d, const Entry& e) {
    const std::string path = scalar_or_report(e, "scenario");
    if (path.empty()) return;
    std::filesystem::path p(path);
    if (p.is_relative()) p = std::filesystem::path(file_).parent_path() / p;
    d.scenario_path = p.lexically_normal().string();
    try {
      const auto mode = d.base.clearance.mode;
      d.base = load_file(d.scenario_path);
      d.base.clearance.mode = mode;
    } catch (const core::InputError& err) {
      base_diagnostics_ = err.diagnostics();
    }
  }

  /// Keys that clash whatever their values (a rotary setting over-determined by the base, `set`
  /// and the axes together) would skip every point: an error of the sweep file instead.
  void check_conflicts(const SweepDef& d, Pos axes_at) {
    Scenario probe = d.base;
    for (const auto& a : d.axes) probe.given.insert(Schema::get().leaf(a.key) ? Schema::get().leaf(a.key)->given_path() : a.key);
    if (!vehicle::is_rotary(probe.implement)) return;
    for (const auto& p : vehicle::setting_conflicts(probe.implement, given_key(probe)))
      add(axes_at, fmt::format("{}: {} (the scenario, set and axes give these keys at every point)", p.key_path, p.message));
  }

  void read_set(SweepDef& d, const Entry& e) {
    if (!e.first.is_map()) {
      add(e.second, fmt::format("set: must be a map of scenario keys to values (got {})", describe(e.first)));
      return;
    }
    SeenKeys seen;
    for (const auto& entry : e.first.entries) {
      const Pos at = entry.key.mark;
      const std::string key = entry.key.is_scalar() ? entry.key.scalar : std::string();
      const Key* k = Schema::get().leaf(key);
      if (!k) {
        add(at, fmt::format("set: {}", unknown_key(key, leaf_paths())));
        continue;
      }
      if (const auto dup = seen.repeat(key, at)) {
        add(at, fmt::format("set: {}", *dup));
        continue;
      }
      const bool is_list = k->list && entry.value.is_sequence();
      const auto list = is_list ? joined(entry.value) : std::nullopt;
      const std::string text = list ? *list : entry.value.is_scalar() ? entry.value.scalar : std::string();
      if (is_list && !list)
        add(entry.value.mark, fmt::format("set.{}: {}", key, rejection(*k, list_shown(list))));
      else if (!is_list && !entry.value.is_scalar() && !entry.value.is_null())
        add(entry.value.mark, fmt::format("set.{}: {}", key, rejection(*k, describe(entry.value))));
      else if (!k->set(d.base, text))
        add(entry.value.mark, fmt::format("set.{}: {}", key, rejection(*k, shown(text))));
      d.base.given.insert(k->given_path());
    }
  }

  /// The rule a value of axis `key` breaks, or empty.
  std::string check_value(const std::string& key, const std::string& text) {
    // A value is a CSV field of every row: one line each, so part files can be read back.
    if (text.find_first_of("\r\n") != std::string::npos) return "must not hold a line break";
    if (key == kRatioAxis || key == kAreaAxis) {
      const auto v = parse_number(text);
      return v && std::isfinite(*v) && *v > 0 && *v <= 1e8 ? std::string()
                                                            : fmt::format("must be a finite number > 0 (got {})", shown(text));
    }
    Scenario scratch;
    const Key& k = *Schema::get().leaf(key);
    return k.set(scratch, text) ? std::string() : rejection(k, shown(text));
  }

  void read_axes(SweepDef& d, const Entry& e) {
    if (!e.first.is_map() || e.first.size() == 0) {
      add(e.second, fmt::format("axes: must be a map of keys to values or ranges (got {})", describe(e.first)));
      return;
    }
    std::map<std::string, Pos> seen;
    double points = 1;
    for (const auto& entry : e.first.entries) {
      const Pos at = entry.key.mark;
      const std::string key = entry.key.is_scalar() ? entry.key.scalar : std::string();
      const bool special = key == kRatioAxis || key == kAreaAxis;
      const Key* k = special ? nullptr : Schema::get().leaf(key);
      if (!special && !k) {
        auto names = leaf_paths();
        names.insert(names.begin(), {kRatioAxis, kAreaAxis});
        add(at, fmt::format("axes: {}", unknown_key(key, names)));
        continue;
      }
      if (const auto [it, fresh] = seen.try_emplace(key, at); !fresh) {
        add(at, fmt::format("axes: duplicate key '{}' (first at line {})", key, it->second.line));
        continue;
      }
      Axis axis{key, {}};
      const Node& v = entry.value;
      if (v.is_sequence() && v.size() > 0) {
        for (const auto& item : v.items) {
          const std::string text = item.is_scalar() ? item.scalar : std::string();
          const std::string why = item.is_scalar() ? check_value(key, text) : fmt::format("must be a value (got {})", describe(item));
          if (!why.empty())
            add(item.mark, fmt::format("axes.{}: {}", key, why));
          else
            axis.values.push_back(text);
        }
      } else if (v.is_map()) {
        if (!special && !numeric(*k)) {
          add(at, fmt::format("axes.{}: a range needs a number key; list the values instead", key));
          continue;
        }
        read_range(axis, v, at, !special && integral(*k));
      } else {
        add(at, fmt::format("axes.{}: must be a list of values or a range {{from, to, step or count}} (got {})", key,
                            describe(v)));
        continue;
      }
      if (axis.values.empty()) continue;
      points *= static_cast<double>(axis.values.size());
      d.axes.push_back(std::move(axis));
    }
    const bool shape = seen.count(kRatioAxis) || seen.count(kAreaAxis);
    for (const char* side : {"field.width_m", "field.length_m"})
      if (shape && seen.count(side))
        add(seen.at(side), fmt::format("axes.{}: cannot be varied with ratio or area_m2, which set it", side));
    constexpr double kMaxPoints = 1e8;
    if (points > kMaxPoints) add(e.second, fmt::format("axes: {:.4g} points; a sweep holds at most {:g}", points, kMaxPoints));
  }

  void read_range(Axis& axis, const Node& v, Pos at, bool whole) {
    std::map<std::string, std::pair<double, Pos>> got;
    SeenKeys seen;
    bool repeated = false;
    for (const auto& entry : v.entries) {
      const std::string name = entry.key.is_scalar() ? entry.key.scalar : std::string();
      const Pos p = entry.key.mark;
      static const std::vector<std::string> kRange{"from", "to", "step", "count"};
      if (std::find(kRange.begin(), kRange.end(), name) == kRange.end()) {
        add(p, fmt::format("axes.{}: {}", axis.key, unknown_key(name, kRange)));
        continue;
      }
      if (const auto dup = seen.repeat(name, p)) {
        add(p, fmt::format("axes.{}: {}", axis.key, *dup));
        repeated = true;
        continue;
      }
      const auto x = entry.value.is_scalar() ? parse_number(entry.value.scalar) : std::nullopt;
      if (!x || !std::isfinite(*x)) {
        add(entry.value.mark, fmt::format("axes.{}.{}: must be a finite number (got {})", axis.key, name,
                                                    describe(entry.value)));
        continue;
      }
      got[name] = {*x, entry.value.mark};
    }
    const bool bad_parts = repeated || got.size() != v.size();
    for (const char* need : {"from", "to"})
      if (!got.count(need)) add(at, fmt::format("axes.{}: a range needs '{}'", axis.key, need));
    if (got.count("step") == got.count("count"))
      add(at, fmt::format("axes.{}: a range needs exactly one of 'step' and 'count'", axis.key));
    if (bad_parts || !got.count("from") || !got.count("to") || got.count("step") == got.count("count")) return;
    const double from = got["from"].first, to = got["to"].first;
    if (to < from) {
      add(got["to"].second, fmt::format("axes.{}.to: must be ≥ from = {:g} (got {:g})", axis.key, from, to));
      return;
    }
    constexpr double kMaxValues = 1e7;
    std::vector<double> xs;
    if (got.count("step")) {
      const double step = got["step"].first;
      if (!(step > 0)) {
        add(got["step"].second, fmt::format("axes.{}.step: must be > 0 (got {:g})", axis.key, step));
        return;
      }
      const double n = std::floor((to - from) / step + 1e-9) + 1;
      if (n > kMaxValues) {
        add(got["step"].second, fmt::format("axes.{}.step: gives {:.4g} values; an axis holds at most {:g}", axis.key, n, kMaxValues));
        return;
      }
      for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) xs.push_back(from + static_cast<double>(i) * step);
    } else {
      const double count = got["count"].first;
      if (count < 1 || count != std::floor(count) || count > kMaxValues) {
        add(got["count"].second, fmt::format("axes.{}.count: must be a whole number from 1 to {:g} (got {:g})", axis.key,
                                             kMaxValues, count));
        return;
      }
      const auto n = static_cast<std::int64_t>(count);
      if (n == 1 && to != from) {
        add(got["count"].second, fmt::format("axes.{}.count: 1 value cannot span from {:g} to {:g}", axis.key, from, to));
        return;
      }
      for (std::int64_t i = 0; i < n; ++i)
        xs.push_back(n == 1 ? from : from + (to - from) * static_cast<double>(i) / static_cast<double>(n - 1));
    }
    // 12 significant digits: 0.1 + 2·0.1 is 0.3, not 0.30000000000000004.
    for (double x : xs) {
      if (whole && std::abs(x - std::round(x)) > 1e-9) {
        add(at, fmt::format("axes.{}: an integer key takes whole values (the range gives {:g})", axis.key, x));
        axis.values.clear();
        return;
      }
      const std::string text = whole ? fmt::format("{}", std::llround(x)) : fmt::format("{}", core::tidy(x));
      if (const std::string why = check_value(axis.key, text); !why.empty()) {
        add(at, fmt::format("axes.{}: {}", axis.key, why));
        axis.values.clear();
        return;
      }
      axis.values.push_back(text);
    }
  }

  void read_outputs(SweepDef& d, const Entry* e) {
    std::set<std::string> want;
    if (!e) {
      want = {"totals", "breakdown", "closed_form", "efficiency", "methods"};
    } else if (!e->first.is_sequence()) {
      add(e->second, fmt::format("outputs: must be a list of groups (got {})", describe(e->first)));
    } else {
      const std::vector<std::string> groups(std::begin(kOutputGroups), std::end(kOutputGroups));
      for (const auto& item : e->first.items) {
        const std::string name = item.is_scalar() ? item.scalar : std::string();
        if (std::find(groups.begin(), groups.end(), name) == groups.end())
          add(item.mark, fmt::format("outputs: unknown group '{}' (groups: {})", name, join(groups, ", ")));
        else
          want.insert(name);
      }
    }
    if (want.count("clearance") && d.base.clearance.mode == check::ClearanceMode::off)
      add(e ? e->second : Pos{1, 1}, "outputs: 'clearance' needs set: {clearance.mode: report} (sweeps check no clearance otherwise)");
    for (const char* g : kOutputGroups)
      if (want.count(g)) d.outputs.emplace_back(g);
  }

  const std::string& file_;
  std::vector<core::Diagnostic> diagnostics_;
  std::vector<core::Diagnostic> base_diagnostics_;  ///< the base scenario's own, in its file order
};

}  // namespace

Override parse_override(std::string_view text) {
  const auto eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw core::UsageError(fmt::format("--set {}: expected key.path=value", text.empty() ? std::string() : shown(text)));
  return {std::string(text.substr(0, eq)), std::string(text.substr(eq + 1)), std::string(text)};
}

Scenario load_string(std::string_view yaml, const std::string& file_name, const std::vector<Override>& overrides) {
  return load(yaml, file_name, overrides);
}

Scenario load_file(const std::string& path, const std::vector<Override>& overrides) {
  return load(core::read_input_file(path, kMaxYamlBytes), path, overrides);
}

SweepDef load_sweep_string(std::string_view yaml, const std::string& file_name) {
  SweepReader reader(file_name);
  SweepDef d = reader.read(yaml);
  if (auto ds = reader.diagnostics(); !ds.empty()) throw core::InputError(std::move(ds));
  return d;
}

SweepDef load_sweep_file(const std::string& path) {
  return load_sweep_string(core::read_input_file(path, kMaxYamlBytes), path);
}

std::string set_key(Scenario& s, std::string_view key_path, std::string_view text) {
  const Key* k = Schema::get().leaf(key_path);
  if (!k) return unknown_key(key_path, leaf_paths());
  if (!k->set(s, text)) return rejection(*k, shown(std::string(text)));
  s.given.insert(k->given_path());
  return {};
}

std::vector<KeyValue> flatten(const Scenario& s) {
  std::vector<KeyValue> out;
  for (const Key& k : Schema::get().keys())
    if (!k.applies || k.applies(s)) out.push_back({k.path, k.get(s)});
  return out;
}

}  // namespace tillsim::scenario
