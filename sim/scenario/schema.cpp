// The schema: every key of a scenario, its rule, how it is set from text and read back.
#include "schema.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "tillsim/core/parse.hpp"
#include "tillsim/core/tidy.hpp"
#include "tillsim/core/utf8.hpp"
#include "tillsim/plan/method.hpp"
#include "tillsim/scenario/load.hpp"
#include "tillsim/soil/clod_defaults.hpp"
#include "tillsim/timing/time_model.hpp"
#include "tillsim/turn/turn_type.hpp"
#include "tillsim/vehicle/rotary_tiller.hpp"

namespace tillsim::scenario {
namespace detail {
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
  const std::string_view head = text.substr(0, n);
  for (std::size_t i = 0; i < head.size(); ++i) {
    const auto byte = static_cast<unsigned char>(head[i]);
    if (head[i] == '\n')
      s += "\\n";
    else if (byte < 0x20 || byte == 0x7F || (!utf8 && byte >= 0x80))
      s += fmt::format("\\x{:02x}", byte);
    else if (utf8 && byte == 0xC2 && i + 1 < head.size() && static_cast<unsigned char>(head[i + 1]) <= 0x9F)  // C1
      s += fmt::format("\\u{:04x}", static_cast<unsigned char>(head[++i]));
    else
      s += head[i];
  }
  if (n < text.size()) s += fmt::format("… ({} bytes)", text.size());
  return s;
}

std::optional<std::string> control_character(std::string_view text) {
  if (core::first_invalid_utf8(text)) return std::nullopt;  // the key's rule says what is wrong
  const auto c = core::first_control_character(text);
  if (!c) return std::nullopt;
  return fmt::format("must not hold control characters (got {} at byte {})", core::code_point_name(c->code_point), c->offset + 1);
}

// ---------------------------------------------------------------------------------------------
// The schema.


/// The rule and the rejected value, "must be a finite number > 0 (got -3)"; the caller prefixes the
/// key path (file) or the override ("--set field.width_m=-3: ...").
std::string rejection(const Key& k, std::string_view got) {
  if (const auto v = parse_number(got); v && std::isfinite(*v) && *v > k.max)
    return fmt::format("must be ≤ {:g} (got {})", k.max, got);
  if (const auto v = parse_number(got); v && *v > 0.0 && *v < k.min) return fmt::format("must be ≥ {:g} (got {})", k.min, got);
  return fmt::format("{} (got {})", k.expect_now ? k.expect_now() : k.expect, got);
}

std::optional<std::string> held_in(const Key& k, std::string_view text) {
  if (k.type != Key::Type::string || k.list || k.points) return std::nullopt;
  return control_character(text);
}

std::string refusal(const Key& k, std::string_view text) {
  if (auto held = held_in(k, text)) return *std::move(held);
  return rejection(k, shown(text));
}

enum class Bound { positive, non_negative, any };

/// A finite number; `ref` maps a Scenario (const or not) to the member.
template <class Ref>
Key number(std::string path, Ref ref, Bound bound, double max, bool required = false, double min = 0.0) {
  static constexpr std::array<const char*, 3> kExpect{"must be a finite number > 0", "must be a finite number ≥ 0",
                                                      "must be a finite number"};
  Key k{std::move(path), required, kExpect[static_cast<std::size_t>(bound)], {}, {}, max, min};
  k.type = Key::Type::number;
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
  k.address = [ref](const Scenario& s) -> const void* { return &ref(s); };
  return k;
}

/// An integer in [lo, hi].
template <class Ref>
Key integer(std::string path, Ref ref, int lo, int hi, std::string expect, bool required = false) {
  Key k{std::move(path), required, std::move(expect), {}, {}};
  k.type = Key::Type::integer;
  k.set = [ref, lo, hi](Scenario& s, std::string_view t) {
    const auto v = parse_int(t);
    if (!v || *v < lo || *v > hi) return false;
    ref(s) = *v;
    return true;
  };
  k.get = [ref](const Scenario& s) { return Value{ref(s)}; };
  k.address = [ref](const Scenario& s) -> const void* { return &ref(s); };
  return k;
}

/// Calls `item` with each comma-separated item of a list key's text, spaces trimmed; false when
/// `item` refuses one or the text ends in a comma.
template <class F>
bool for_each_item(std::string_view t, F&& item) {
  while (!t.empty()) {
    const auto comma = t.find(',');
    std::string_view one = t.substr(0, comma);
    while (!one.empty() && one.front() == ' ') one.remove_prefix(1);
    while (!one.empty() && one.back() == ' ') one.remove_suffix(1);
    if (!item(one)) return false;
    t = comma == std::string_view::npos ? std::string_view() : t.substr(comma + 1);
    if (comma != std::string_view::npos && t.empty()) return false;  // a trailing comma
  }
  return true;
}

/// A non-empty list of finite numbers > 0, at most `max` each and `max_items` in all.
template <class Ref>
Key positive_list(std::string path, Ref ref, double max, std::size_t max_items) {
  Key k{std::move(path), false, fmt::format("must be a list of 1 to {} finite numbers > 0 and ≤ {:g}", max_items, max), {}, {}};
  k.list = true;
  k.type = Key::Type::number;
  k.set = [ref, max, max_items](Scenario& s, std::string_view t) {
    std::vector<double> items;
    const bool read = for_each_item(t, [&](std::string_view item) {
      const auto v = parse_number(item);
      if (!v || !std::isfinite(*v) || !(*v > 0.0) || *v > max) return false;
      items.push_back(*v);
      return true;
    });
    if (!read || items.empty() || items.size() > max_items) return false;
    ref(s) = std::move(items);
    return true;
  };
  k.get = [ref](const Scenario& s) {
    std::string text;
    for (double v : ref(s)) text += fmt::format("{}{:g}", text.empty() ? "" : ",", v);
    return Value{text};
  };
  k.address = [ref](const Scenario& s) -> const void* { return &ref(s); };
  return k;
}

/// A list of points [x, y] in metres, each coordinate finite and at most `max` in size, at most
/// `max_items` points; the text form is "x y, x y, ...".
template <class Ref>
Key point_list(std::string path, Ref ref, double max, std::size_t max_items) {
  Key k{std::move(path), false,
        fmt::format("must be a list of 1 to {} points [x, y], finite numbers of at most {:.0f} m in size", max_items, max), {}, {}};
  k.points = true;
  k.type = Key::Type::number;
  k.max = max;  // each coordinate's (walk.cpp's point_problem names the vertex)
  k.set = [ref, max, max_items](Scenario& s, std::string_view t) {
    field::Polygon points;
    const bool read = for_each_item(t, [&](std::string_view item) {  // "x y"
      double xy[2];
      for (double& c : xy) {
        while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
        const auto end = std::min(item.find(' '), item.size());
        const auto v = parse_number(item.substr(0, end));
        if (!v || !std::isfinite(*v) || std::abs(*v) > max) return false;
        c = *v == 0.0 ? 0.0 : *v;  // -0 reads as 0
        item.remove_prefix(end);
      }
      if (!item.empty() || points.size() == max_items) return false;
      points.emplace_back(xy[0], xy[1]);
      return true;
    });
    if (!read || points.empty()) return false;  // no boundary at all is no field: give the rectangle instead
    ref(s) = std::move(points);
    return true;
  };
  k.get = [ref](const Scenario& s) {
    std::string text;
    for (const auto& p : ref(s)) text += fmt::format("{}{} {}", text.empty() ? "" : ", ", p.x(), p.y());
    return Value{text};
  };
  k.address = [ref](const Scenario& s) -> const void* { return &ref(s); };
  return k;
}

/// The longest text a name key takes: names head outputs and are echoed in every summary.
constexpr std::size_t kMaxTextBytes = 1000;

/// A string key that `accepts` allows; `expect` is the rule messages state.
template <class Ref>
Key string_key(std::string path, Ref ref, std::string expect, std::function<bool(std::string_view)> accepts) {
  Key k{std::move(path), false, std::move(expect), {}, {}};
  k.set = [ref, accepts = std::move(accepts)](Scenario& s, std::string_view t) {
    if (!accepts(t)) return false;
    ref(s) = std::string(t);
    return true;
  };
  k.get = [ref](const Scenario& s) { return Value{ref(s)}; };
  k.address = [ref](const Scenario& s) -> const void* { return &ref(s); };
  return k;
}

/// Any UTF-8 text of at most kMaxTextBytes bytes.
template <class Ref>
Key text(std::string path, Ref ref) {
  return string_key(std::move(path), ref, fmt::format("must be UTF-8 text of at most {} bytes", kMaxTextBytes),
                    [](std::string_view t) { return t.size() <= kMaxTextBytes && !core::first_invalid_utf8(t) && !control_character(t); });
}

/// Text that names something (`what`: "a file's path"), so that it cannot be empty: an empty
/// name would silently stand for the default.
template <class Ref>
Key name_text(std::string path, Ref ref, std::string_view what) {
  return string_key(std::move(path), ref, fmt::format("must be {}, of at most {} bytes", what, kMaxTextBytes),
                    [](std::string_view t) {
                      return !t.empty() && t.size() <= kMaxTextBytes && !core::first_invalid_utf8(t) && !control_character(t);
                    });
}

/// A file's path (read as the scenario is loaded, relative to the scenario's file).
template <class Ref>
Key file_path(std::string path, Ref ref) {
  return name_text(std::move(path), ref, "a file's path");
}

/// A string that `accepts` allows; `allowed` names the accepted values for the message.
template <class Ref>
Key choice(std::string path, Ref ref, const std::vector<std::string>& allowed,
           std::function<bool(std::string_view)> accepts) {
  return string_key(std::move(path), ref, must_be_one_of(allowed), std::move(accepts));
}

template <class Ref>
Key choice(std::string path, Ref ref, const std::vector<std::string>& allowed) {
  return choice(std::move(path), ref, allowed,
                [allowed](std::string_view t) { return std::find(allowed.begin(), allowed.end(), t) != allowed.end(); });
}

/// A name from a registry that can grow at run time (peripheral methods, inner patterns): the
/// allowed names are asked for at every check.
template <class Ref>
Key registered_name(std::string path, Ref ref, std::function<std::vector<std::string>()> names) {
  Key k = choice(std::move(path), ref, names(), [names](std::string_view t) {
    const auto all = names();
    return std::find(all.begin(), all.end(), t) != all.end();
  });
  k.expect_now = [names] { return must_be_one_of(names()); };
  return k;
}

/// The names of a registry's entries, in its order.
template <class T>
std::vector<std::string> names_in(const std::vector<const T*>& entries) {
  std::vector<std::string> out;
  for (const T* e : entries) out.emplace_back(e->name());
  return out;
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
  k.address = [ref](const Scenario& s) -> const void* { return &ref(s); };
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
core::Subject subject_at(const Scenario& s, const void* address) {
  const auto* at = static_cast<const char*>(address);
  struct Section {
    const void* begin;
    std::size_t size;
    const std::type_info& type;
  };
  const Section sections[] = {{&s.field, sizeof s.field, typeid(s.field)},
                              {&s.tractor, sizeof s.tractor, typeid(s.tractor)},
                              {&s.implement, sizeof s.implement, typeid(s.implement)},
                              {&s.plan, sizeof s.plan, typeid(s.plan)},
                              {&s.time_model, sizeof s.time_model, typeid(s.time_model)},
                              {&s.clearance, sizeof s.clearance, typeid(s.clearance)}};
  for (const Section& sec : sections) {
    const auto* b = static_cast<const char*>(sec.begin);
    if (at >= b && at < b + sec.size) return core::Subject::at(sec.type, static_cast<std::size_t>(at - b));
  }
  return core::Subject::at(typeid(Scenario), static_cast<std::size_t>(at - reinterpret_cast<const char*>(&s)));
}

const std::vector<core::Subject>& rotary_only_subjects() {
  static const std::vector<core::Subject> members = [] {
    auto m = vehicle::rotary_only_members();
    m.push_back(core::Subject::of(&field::FieldDef::soil));
    return m;
  }();
  return members;
}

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

  // The rectangle, or a boundary (either key below), which leaves out length_m and width_m.
  const std::vector<std::string> boundary_keys{"field.boundary_m", "field.boundary_file"};
  k.push_back(number(TILLSIM_KEY(field.length_m), Bound::positive, 1e4, true));
  k.back().unless_given = boundary_keys;
  k.push_back(number(TILLSIM_KEY(field.width_m), Bound::positive, 1e4, true));
  k.back().unless_given = boundary_keys;
  k.push_back(number(TILLSIM_KEY(field.headland_m), Bound::positive, 1e3));
  k.push_back(choice(TILLSIM_KEY(field.soil), names_of(std::array{soil::Soil::alluvial_paddy, soil::Soil::diluvial_upland})));
  // Boundary keys are echoed only when they hold something: a rectangle's echo (and hash) stays as it was.
  k.push_back(point_list(TILLSIM_KEY(field.boundary_m), 1e7, field::kMaxBoundaryVertices));  // UTM-sized coordinates
  k.back().applies = [](const Scenario& s) { return !s.field.boundary_m.empty(); };
  k.push_back(file_path(TILLSIM_KEY(field.boundary_file)));
  k.back().applies = [](const Scenario& s) { return !s.field.boundary_file.empty(); };
  // A parametric shape of length_m and width_m; echoed only when it is not the rectangle.
  k.push_back(choice(TILLSIM_KEY(field.shape), std::vector<std::string>{"rectangle", "parallelogram", "trapezoid"}));
  k.back().applies = [](const Scenario& s) { return s.field.shape != "rectangle"; };
  k.push_back(number(TILLSIM_KEY(field.skew_deg), Bound::any, 80));
  k.back().applies = [](const Scenario& s) { return was_given(s, &field::FieldDef::skew_deg); };
  k.push_back(number(TILLSIM_KEY(field.taper), Bound::positive, 100));
  k.back().applies = [](const Scenario& s) { return was_given(s, &field::FieldDef::taper); };
  k.push_back(name_text(TILLSIM_KEY(field.boundary_feature), "the name of a feature of the boundary file"));
  k.back().applies = [](const Scenario& s) { return !s.field.boundary_feature.empty(); };
  k.push_back(name_text(TILLSIM_KEY(field.crs), "a projected CRS GDAL knows (EPSG:5186, WKT, PROJ)"));
  k.back().applies = [](const Scenario& s) { return !s.field.crs.empty(); };
  // How a field of any shape but the rectangle is read for planning; echoed for such fields only.
  k.push_back(number(TILLSIM_KEY(field.simplify_m), Bound::non_negative, 10));
  k.back().applies = [](const Scenario& s) { return !s.field.boundary_m.empty() || s.field.shape != "rectangle"; };
  k.push_back(number(TILLSIM_KEY(field.corner_deg), Bound::positive, 180));
  k.back().applies = [](const Scenario& s) { return !s.field.boundary_m.empty() || s.field.shape != "rectangle"; };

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
  k.push_back(number(TILLSIM_KEY(implement.lateral_offset_m), Bound::any, 30));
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

  k.push_back(registered_name(TILLSIM_KEY(plan.inner_pattern), [] { return names_in(plan::inner_patterns()); }));
  k.push_back(number(TILLSIM_KEY(plan.section_m), Bound::positive, 1e4));
  k.push_back(enumeration(TILLSIM_KEY(plan.pass_rounding), std::array{PassRounding::ceil, PassRounding::nearest}));
  k.push_back(registered_name(TILLSIM_KEY(plan.peripheral), [] {
    auto names = names_in(plan::methods());
    names.emplace_back(plan::kBest);
    return names;
  }));
  k.push_back(choice(TILLSIM_KEY(plan.turn_policy), turn::TurnPolicy::names(),
                     [](std::string_view t) { return turn::TurnPolicy::from_name(t).has_value(); }));
  k.push_back(integer(TILLSIM_KEY(plan.mixed_headland_strips), 1, 2, "must be 1 or 2"));
  k.push_back(enumeration(TILLSIM_KEY(plan.corner_distance),
                          std::array{CornerDistance::headland, CornerDistance::physical}));
  k.push_back(number(TILLSIM_KEY(plan.arc_radius_m), Bound::positive, 100));
  k.push_back(number(TILLSIM_KEY(plan.driving_angle_deg), Bound::any, 360));
  {  // a number, or the word best
    Key& angle = k.back();
    angle.expect = "must be a finite number of degrees or best";
    angle.set = [number_set = angle.set](Scenario& s, std::string_view t) {
      s.plan.driving_angle_best = t == plan::kBest;
      if (s.plan.driving_angle_best) return (s.plan.driving_angle_deg = PlanDef{}.driving_angle_deg), true;
      return number_set(s, t);
    };
    angle.get = [](const Scenario& s) { return s.plan.driving_angle_best ? Value{std::string(plan::kBest)} : Value{s.plan.driving_angle_deg}; };
    angle.applies = [](const Scenario& s) { return was_given(s, &PlanDef::driving_angle_deg); };
  }

  k.push_back(enumeration(TILLSIM_KEY(plan.fleet_assignment), std::array{FleetAssignment::balanced, FleetAssignment::round_robin}));
  k.back().applies = [](const Scenario& s) { return !s.fleet.empty(); };
  k.push_back(number(TILLSIM_KEY(plan.fleet_entry_interval_s), Bound::non_negative, 1e5));
  k.back().applies = [](const Scenario& s) { return !s.fleet.empty(); };

  k.push_back(registered_name(TILLSIM_KEY(time_model.kind), timing::time_model_kinds));
  fit(k, TILLSIM_KEY(time_model.turn_u));
  fit(k, TILLSIM_KEY(time_model.turn_omega));
  fit(k, TILLSIM_KEY(time_model.turn_figure8));
  fit(k, TILLSIM_KEY(time_model.turn_v));
  fit(k, TILLSIM_KEY(time_model.reverse_run));
  fit(k, TILLSIM_KEY(time_model.corner));
  k.push_back(number(TILLSIM_KEY(time_model.arc_speed_m_s), Bound::positive, 50, false, 0.01));
  k.push_back(number(TILLSIM_KEY(time_model.transfer_speed_m_s), Bound::non_negative, 50, false, 0.01));
  {  // replications of the run with noisy manoeuvre times; every key means something only with replications
    const auto stochastic = [](const Scenario& s) { return s.time_model.stochastic.on(); };
    k.push_back(integer(TILLSIM_KEY(time_model.stochastic.replications), 1, timing::kMaxReplications,
                        fmt::format("must be a whole number from 1 to {}", timing::kMaxReplications)));
    k.back().applies = stochastic;
    k.push_back(integer(TILLSIM_KEY(time_model.stochastic.seed), 0, std::numeric_limits<int>::max(),
                        fmt::format("must be a whole number from 0 to {}", std::numeric_limits<int>::max())));
    k.back().applies = stochastic;
    k.push_back(enumeration(TILLSIM_KEY(time_model.stochastic.distribution),
                            std::array{timing::NoiseDistribution::residuals, timing::NoiseDistribution::normal}));
    k.back().applies = stochastic;
    k.push_back(file_path(TILLSIM_KEY(time_model.stochastic.data)));
    k.back().applies = [](const Scenario& s) { return s.time_model.stochastic.on() && !s.time_model.stochastic.data.empty(); };
  }

  k.push_back(enumeration(TILLSIM_KEY(accounting), std::array{Accounting::discrete, Accounting::fractional}));

  // `fleet:` is a list of machines, read by the file reader and echoed whole (scenario::echo_json);
  // fleet.count is the one key an override or a sweep axis gives it: the count of a fleet of one
  // entry, made when there is none.
  {
    Key count{"fleet.count", false, fmt::format("must be a whole number from 1 to {}, for a fleet of one entry", kMaxMachines), {}, {}};
    count.type = Key::Type::integer;
    count.set = [](Scenario& s, std::string_view t) {
      const auto v = parse_int(t);
      if (!v || *v < 1 || *v > kMaxMachines || s.fleet.size() > 1) return false;
      if (s.fleet.empty()) s.fleet.emplace_back();
      s.fleet.front().count = *v;
      return true;
    };
    count.get = [](const Scenario& s) { return Value{s.fleet.size() == 1 ? s.fleet.front().count : 0}; };
    count.address = [](const Scenario& s) -> const void* { return &s.fleet; };
    count.applies = [](const Scenario&) { return false; };
    k.push_back(std::move(count));
  }

  using check::ClearanceMode;
  k.push_back(enumeration(TILLSIM_KEY(clearance.mode),
                          std::array{ClearanceMode::off, ClearanceMode::report, ClearanceMode::error}));
  k.push_back(number(TILLSIM_KEY(clearance.step_m), Bound::positive, 10, false, 0.001));
  k.push_back(number(TILLSIM_KEY(clearance.margin_m), Bound::non_negative, 100));

  const Scenario probe;
  for (Key& key : k) key.subject = subject_at(probe, key.address(probe));
  const auto is = [](const Key& key, auto member) { return key.subject == core::Subject::of(member); };
  using vehicle::ImplementDef;
  for (Key& key : k) {
    const auto& only = rotary_only_subjects();
    if (std::find(only.begin(), only.end(), key.subject) != only.end())
      key.applies = [](const Scenario& s) { return vehicle::is_rotary(s.implement); };
    // The scenario as run: the PTO pair only when it set the rotor speed, the gears only when given.
    if (is(key, &ImplementDef::pto_rpm) || is(key, &ImplementDef::reduction_ratio))
      key.applies = [](const Scenario& s) { return vehicle::is_rotary(s.implement) && was_given(s, &ImplementDef::pto_rpm); };
    if (is(key, &ImplementDef::gears_m_s))
      key.applies = [](const Scenario& s) { return vehicle::is_rotary(s.implement) && !s.implement.gears_m_s.empty(); };
  }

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

/// Every leaf key path of the schema, for "did you mean".
std::vector<std::string> leaf_paths() {
  std::vector<std::string> out;
  for (const Key& k : Schema::get().keys()) out.push_back(k.path);
  return out;
}

/// Whether the key holds a number (ranges need one); integers also.
bool numeric(const Key& k) { return !std::holds_alternative<std::string>(k.get(Scenario{})); }
bool integral(const Key& k) { return std::holds_alternative<int>(k.get(Scenario{})); }

}  // namespace detail

std::string set_key(Scenario& s, std::string_view key_path, std::string_view text) {
  const detail::Key* k = detail::Schema::get().leaf(key_path);
  if (!k) return detail::unknown_key(key_path, detail::leaf_paths());
  if (!k->set(s, text)) return detail::refusal(*k, text);
  s.given.insert(k->subject);
  return {};
}

std::string key_path(const core::Subject& subject) { return detail::Schema::get().path_of(subject); }

std::vector<std::string> given_paths(const Scenario& s) {
  std::vector<std::string> out;
  for (const core::Subject& m : s.given) out.push_back(detail::Schema::get().leaf_path_of(m));
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<core::KeyProblem> key_problems(const std::vector<core::Problem>& problems) {
  std::vector<core::KeyProblem> out;
  for (const auto& p : problems) out.push_back({key_path(p.subject), p.message});
  return out;
}

std::vector<KeyValue> flatten(const Scenario& s) {
  std::vector<KeyValue> out;
  for (const detail::Key& k : detail::Schema::get().keys())
    if (!k.applies || k.applies(s)) out.push_back({k.path, k.get(s)});
  return out;
}

}  // namespace tillsim::scenario
