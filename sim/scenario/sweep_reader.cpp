// Reading a sweep file: its base scenario, the keys it sets, its axes (lists or ranges of values)
// and its outputs, every problem of the file and of its base at once.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "field_shape.hpp"
#include "noise_data.hpp"
#include "schema.hpp"
#include "tillsim/core/io.hpp"
#include "tillsim/core/tidy.hpp"
#include "tillsim/scenario/load.hpp"
#include "tillsim/vehicle/rotary_tiller.hpp"
#include "walk.hpp"
#include "yaml_document.hpp"

namespace tillsim::scenario {
namespace {

using namespace detail;

/// Where each key of one map was first seen, and the message for a repeat of it.
class SeenKeys {
 public:
  std::optional<std::string> repeat(const std::string& name, Pos at) {
    const auto [it, fresh] = first_line_.try_emplace(name, at.line);
    if (fresh) return std::nullopt;
    return fmt::format("duplicate key '{}' (first at line {})", shown(name), it->second);
  }

 private:
  std::map<std::string, int> first_line_;
};

class SweepReader {
 public:
  explicit SweepReader(const std::string& file) : file_(file) {}

  SweepDef read(std::string_view yaml) {
    const auto root = document_root(yaml, "sweep", [this](Pos p, std::string m) { add(p, std::move(m)); });
    if (!root) {
      SweepDef d;
      d.file = file_;
      return d;
    }
    return read(*root);
  }

  /// Reads a document tree (from YAML or any other front end).
  SweepDef read(const Node& root_node) {
    SweepDef d;
    d.file = file_;
    d.base.clearance.mode = check::ClearanceMode::off;  // sweeps time fields; `set` may ask for clearance
    if (const auto why = not_a_map(root_node)) {
      add(root_node.mark.line > 0 ? root_node.mark : Pos{1, 1}, *why);
      return d;
    }
    const Node* root = &root_node;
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
        add(at, fmt::format("duplicate key '{}' (first at line {})", shown(name), seen->second.second.line));
      }
    }
    if (const auto v = top.find("schema_version"); v == top.end())
      add({1, 1}, "schema_version: required key is missing");
    else if (!v->second.first.is_scalar() || v->second.first.scalar != "1")
      add(v->second.second, fmt::format("schema_version: must be 1 (got {})", describe(v->second.first)));
    if (const auto v = top.find("name"); v != top.end()) {
      d.name = scalar_or_report(v->second, "name");
      // The name goes into every part's meta.json, which is read back within a limit.
      if (constexpr std::size_t kMaxNameBytes = 1000; d.name.size() > kMaxNameBytes)
        add(v->second.second, fmt::format("name: must be at most {} bytes (got {})", kMaxNameBytes, d.name.size()));
    }
    if (const auto v = top.find("scenario"); v != top.end()) read_base(d, v->second);
    if (const auto v = top.find("set"); v != top.end()) read_set(d, v->second);
    if (const auto v = top.find("axes"); v != top.end())
      read_axes(d, v->second);
    else
      add({1, 1}, "axes: required key is missing");
    read_outputs(d, top.count("outputs") ? &top.at("outputs") : nullptr);
    if (const auto v = top.find("axes"); v != top.end() && base_diagnostics_.empty() && !base_unread_)
      check_conflicts(d, v->second.second);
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

  /// A text value of the sweep itself (its name, its scenario's path); empty, and reported, when it
  /// is not one or holds a control character.
  std::string scalar_or_report(const Entry& e, const char* key) {
    if (!e.first.is_scalar()) {
      add(e.second, fmt::format("{}: must be a string (got {})", key, describe(e.first)));
      return {};
    }
    if (const auto held = control_character(e.first.scalar)) {
      add(e.first.mark.line > 0 ? e.first.mark : e.second, fmt::format("{}: {}", key, *held));
      return {};
    }
    return e.first.scalar;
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
      // A base that cannot be read at all is this file's error, at the `scenario:` value.
      for (const auto& diag : err.diagnostics()) {
        if (diag.line != 0 || diag.file != d.scenario_path) {
          base_diagnostics_.push_back(diag);
          continue;
        }
        base_unread_ = true;
        add(e.first.mark,
            fmt::format("scenario: {}: {}{}", d.scenario_path, diag.message, open_reason(d.scenario_path, diag.message)));
      }
    }
  }

  /// Why the system cannot open `path` (": No such file or directory"), unless `message` says it.
  static std::string open_reason(const std::string& path, const std::string& message) {
    // By the input rule itself: opening a FIFO here to ask would block.
    const std::string why = core::input_file_problem(path).value_or("");
    return why.empty() || message.find(why) != std::string::npos ? std::string() : ": " + why;
  }

  /// Keys that clash whatever their values (a rotary setting over-determined by the base, `set`
  /// and the axes together) would skip every point: an error of the sweep file instead.
  void check_conflicts(const SweepDef& d, Pos axes_at) {
    Scenario probe = d.base;
    for (const auto& a : d.axes)
      if (const Key* k = Schema::get().leaf(a.key)) probe.given.insert(k->subject);  // the others are no rotary keys
    if (!vehicle::is_rotary(probe.implement)) return;
    for (const auto& p : key_problems(vehicle::setting_conflicts(probe.implement, given_key(probe))))
      add(axes_at, fmt::format("{}: {} (the scenario, set and axes give these keys at every point)", p.key_path, p.message));
  }

  /// Keys read once, with the base scenario (a boundary file is read and projected as the scenario
  /// loads): a sweep cannot vary them; empty for every other key.
  static std::string read_with_the_scenario(const std::string& key) {
    if (key == kNoiseDataKey)
      return "is read with the scenario (its file read once) and cannot be set by a sweep: give it in the scenario";
    if (!reads_the_boundary_file(key)) return {};
    return "is read with the scenario (its file read and projected once) and cannot be set by a sweep: give it in the "
           "scenario, one sweep per boundary file";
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
      if (const auto why = read_with_the_scenario(key); !why.empty()) {
        add(at, fmt::format("set.{}: {}", key, why));
        continue;
      }
      if (const auto why = wrong_type(*k, entry.value)) {
        add(entry.value.mark, fmt::format("set.{}: {}", key, *why));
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
        add(entry.value.mark, fmt::format("set.{}: {}", key, refusal(*k, text)));
      d.base.given.insert(k->subject);
    }
  }

  /// The rule a value of axis `key` breaks, or empty.
  std::string check_value(const std::string& key, const std::string& text) {
    // A value is a CSV field of every row: one line each, so part files can be read back.
    if (text.find_first_of("\r\n") != std::string::npos) return "must not hold a line break";
    // Rows stay short enough to be read back (resume, merge).
    if (constexpr std::size_t kMaxValueBytes = 200; text.size() > kMaxValueBytes)
      return fmt::format("must be at most {} bytes (got {})", kMaxValueBytes, text.size());
    if (key == kRatioAxis || key == kAreaAxis || key == kAreaHaAxis) {
      const auto v = parse_number(text);
      const double max = key == kAreaHaAxis ? 1e4 : 1e8;  // 10⁸ m² either way
      return v && std::isfinite(*v) && *v > 0 && *v <= max
                 ? std::string()
                 : fmt::format("must be a finite number > 0 and ≤ {} (got {})", static_cast<long long>(max), shown(text));
    }
    if (auto why = read_with_the_scenario(key); !why.empty()) return why;
    const Key& k = *Schema::get().leaf(key);
    return k.set(scratch_, text) ? std::string() : refusal(k, text);
  }

  /// A count as messages state it: whole up to 10¹⁵, so that 10⁷ + 1 is not shown as 1e+07.
  static std::string count_text(double n) { return n < 1e15 ? fmt::format("{:.0f}", n) : fmt::format("{:.4g}", n); }

  void read_axes(SweepDef& d, const Entry& e) {
    if (!e.first.is_map() || e.first.size() == 0) {
      add(e.second, fmt::format("axes: must be a map of keys to values or ranges (got {})", describe(e.first)));
      return;
    }
    std::map<std::string, Pos> seen;
    // Each axis with its count; a range's values are made only once the product is known to be
    // within the limit (three ranges of 10⁷ values would be 3·10⁷ values made to refuse 10²¹ points).
    std::vector<std::pair<Axis, std::optional<Range>>> found;
    double points = 1;
    for (const auto& entry : e.first.entries) {
      const Pos at = entry.key.mark;
      const std::string key = entry.key.is_scalar() ? entry.key.scalar : std::string();
      const bool special = key == kRatioAxis || key == kAreaAxis || key == kAreaHaAxis;
      const Key* k = special ? nullptr : Schema::get().leaf(key);
      if (!special && !k) {
        auto names = leaf_paths();
        names.insert(names.begin(), {kRatioAxis, kAreaAxis, kAreaHaAxis});
        add(at, fmt::format("axes: {}", unknown_key(key, names)));
        continue;
      }
      if (const auto [it, fresh] = seen.try_emplace(key, at); !fresh) {
        add(at, fmt::format("axes: duplicate key '{}' (first at line {})", shown(key), it->second.line));
        continue;
      }
      Axis axis{key, {}};
      const Node& v = entry.value;
      if (v.is_sequence() && v.size() > 0) {
        for (const auto& item : v.items) {
          const std::string text = item.is_scalar() ? item.scalar : std::string();
          const auto typed = k ? wrong_type(*k, item) : std::nullopt;
          const std::string why = typed                ? *typed
                                  : item.is_scalar()   ? check_value(key, text)
                                                       : fmt::format("must be a value (got {})", describe(item));
          if (!why.empty())
            add(item.mark, fmt::format("axes.{}: {}", key, why));
          else
            axis.values.push_back(text);
        }
        if (axis.values.empty()) continue;
        points *= static_cast<double>(axis.values.size());
        found.emplace_back(std::move(axis), std::nullopt);
      } else if (v.is_map()) {
        if (!special && !numeric(*k)) {
          add(at, fmt::format("axes.{}: a range needs a number key; list the values instead", key));
          continue;
        }
        auto range = range_of(key, v, at, !special && integral(*k));
        if (!range) continue;
        points *= static_cast<double>(range->n);
        found.emplace_back(std::move(axis), std::move(range));
      } else {
        add(at, fmt::format("axes.{}: must be a list of values or a range {{from, to, step or count}} (got {})", key,
                            describe(v)));
      }
    }
    const bool shape = seen.count(kRatioAxis) || seen.count(kAreaAxis) || seen.count(kAreaHaAxis);
    for (const char* side : {"field.width_m", "field.length_m"})
      if (shape && seen.count(side))
        add(seen.at(side), fmt::format("axes.{}: cannot be varied with ratio, area_m2 or area_ha, which set it", side));
    if (seen.count(kAreaAxis) && seen.count(kAreaHaAxis)) {
      // The one given second is the error.
      const bool ha_second = seen.at(kAreaAxis).line < seen.at(kAreaHaAxis).line;
      const char* first = ha_second ? kAreaAxis : kAreaHaAxis;
      const char* second = ha_second ? kAreaHaAxis : kAreaAxis;
      add(seen.at(second),
          fmt::format("axes.{}: the area is given once, in m² or in ha (also {} at line {})", second, first, seen.at(first).line));
    }
    constexpr auto kMaxPoints = static_cast<double>(kMaxSweepPoints);
    if (points > kMaxPoints) {
      add(e.second, fmt::format("axes: {} points; a sweep holds at most {:g}", count_text(points), kMaxPoints));
      return;
    }
    // A file already refused makes no large range's values (up to 10⁷ each): they are judged once
    // the problems said are put right.
    const bool refused = !diagnostics_.empty();
    for (auto& [axis, range] : found) {
      if (range && (!refused || range->n <= kMaxValuesJudgedWhenRefused)) fill(axis, *range);
      if (!axis.values.empty()) d.axes.push_back(std::move(axis));
    }
  }

  static constexpr std::int64_t kMaxValuesJudgedWhenRefused = 100000;

  /// A range before its values are made: where they start, their spacing (or, for a count, where
  /// they end) and how many there are.
  struct Range {
    double from = 0, to = 0;
    std::optional<double> step;  ///< none: `count` values spaced evenly from `from` to `to`
    std::int64_t n = 0;
    Pos at;
    bool whole = false;  ///< an integer key's: every value must be whole
  };

  /// A range's parts checked and its count worked out from them, with no value made; nothing (and
  /// each problem reported) when they make no range or more values than an axis holds.
  std::optional<Range> range_of(const std::string& key, const Node& v, Pos at, bool whole) {
    std::map<std::string, std::pair<double, Pos>> got;
    SeenKeys seen;
    bool repeated = false;
    for (const auto& entry : v.entries) {
      const std::string name = entry.key.is_scalar() ? entry.key.scalar : std::string();
      const Pos p = entry.key.mark;
      static const std::vector<std::string> kRange{"from", "to", "step", "count"};
      if (std::find(kRange.begin(), kRange.end(), name) == kRange.end()) {
        add(p, fmt::format("axes.{}: {}", key, unknown_key(name, kRange)));
        continue;
      }
      if (const auto dup = seen.repeat(name, p)) {
        add(p, fmt::format("axes.{}: {}", key, *dup));
        repeated = true;
        continue;
      }
      const auto x = entry.value.is_scalar() ? parse_number(entry.value.scalar) : std::nullopt;
      if (!x || !std::isfinite(*x)) {
        add(entry.value.mark, fmt::format("axes.{}.{}: must be a finite number (got {})", key, name, describe(entry.value)));
        continue;
      }
      got[name] = {*x, entry.value.mark};
    }
    const bool bad_parts = repeated || got.size() != v.size();
    for (const char* need : {"from", "to"})
      if (!got.count(need)) add(at, fmt::format("axes.{}: a range needs '{}'", key, need));
    if (got.count("step") == got.count("count"))
      add(at, fmt::format("axes.{}: a range needs exactly one of 'step' and 'count'", key));
    if (bad_parts || !got.count("from") || !got.count("to") || got.count("step") == got.count("count")) return std::nullopt;
    Range r;
    r.from = got["from"].first, r.to = got["to"].first, r.at = at, r.whole = whole;
    if (r.to < r.from) {
      add(got["to"].second, fmt::format("axes.{}.to: must be ≥ from = {:g} (got {:g})", key, r.from, r.to));
      return std::nullopt;
    }
    constexpr double kMaxValues = 1e7;
    if (got.count("step")) {
      const double step = got["step"].first;
      if (!(step > 0)) {
        add(got["step"].second, fmt::format("axes.{}.step: must be > 0 (got {:g})", key, step));
        return std::nullopt;
      }
      const double n = std::floor((r.to - r.from) / step + 1e-9) + 1;
      if (n > kMaxValues) {
        add(got["step"].second, fmt::format("axes.{}.step: gives {} values; an axis holds at most {:g}", key, count_text(n), kMaxValues));
        return std::nullopt;
      }
      r.step = step, r.n = static_cast<std::int64_t>(n);
    } else {
      const double count = got["count"].first;
      if (count < 1 || count != std::floor(count) || count > kMaxValues) {
        add(got["count"].second,
            fmt::format("axes.{}.count: must be a whole number from 1 to {:g} (got {:g})", key, kMaxValues, count));
        return std::nullopt;
      }
      r.n = static_cast<std::int64_t>(count);
      if (r.n == 1 && r.to != r.from) {
        add(got["count"].second, fmt::format("axes.{}.count: 1 value cannot span from {:g} to {:g}", key, r.from, r.to));
        return std::nullopt;
      }
    }
    return r;
  }

  /// A range's values, each judged by its key's rule; none (and the first refused reported) when
  /// one is refused.
  void fill(Axis& axis, const Range& r) {
    axis.values.reserve(static_cast<std::size_t>(r.n));
    for (std::int64_t i = 0; i < r.n; ++i) {
      const auto at = static_cast<double>(i);
      const double x = r.step ? r.from + at * *r.step : r.n == 1 ? r.from : r.from + (r.to - r.from) * at / static_cast<double>(r.n - 1);
      if (r.whole && std::abs(x - std::round(x)) > 1e-9) {
        add(r.at, fmt::format("axes.{}: an integer key takes whole values (the range gives {:g})", axis.key, x));
        axis.values.clear();
        return;
      }
      // 12 significant digits: 0.1 + 2·0.1 is 0.3, not 0.30000000000000004.
      const std::string text = r.whole ? fmt::format("{}", std::llround(x)) : fmt::format("{}", core::tidy(x));
      if (const std::string why = check_value(axis.key, text); !why.empty()) {
        add(r.at, fmt::format("axes.{}: {}", axis.key, why));
        axis.values.clear();
        return;
      }
      axis.values.push_back(text);
    }
  }

  void read_outputs(SweepDef& d, const Entry* e) {
    // Clearance is checked where `set` or an axis asks for it.
    bool clearance = d.base.clearance.mode != check::ClearanceMode::off;
    for (const auto& a : d.axes)
      if (a.key == "clearance.mode")
        clearance = clearance || std::any_of(a.values.begin(), a.values.end(), [](const std::string& v) { return v != "off"; });
    // Replications are run where the base (or `set`) asks for them.
    const bool stochastic = d.base.time_model.stochastic.on();
    std::set<std::string> want;
    if (!e) {
      want = {"totals", "breakdown", "closed_form", "efficiency", "methods"};
      if (clearance) want.insert("clearance");
      if (stochastic) want.insert("replications");
    } else if (!e->first.is_sequence()) {
      add(e->second, fmt::format("outputs: must be a list of groups (got {})", describe(e->first)));
    } else {
      const std::vector<std::string> groups(std::begin(kOutputGroups), std::end(kOutputGroups));
      for (const auto& item : e->first.items) {
        const std::string name = item.is_scalar() ? item.scalar : std::string();
        if (std::find(groups.begin(), groups.end(), name) == groups.end())
          add(item.mark, fmt::format("outputs: unknown group '{}' (groups: {})", shown(name), join(groups, ", ")));
        else
          want.insert(name);
      }
    }
    if (want.count("clearance") && !clearance)
      add(e ? e->second : Pos{1, 1},
          "outputs: 'clearance' needs set: {clearance.mode: report} or an axis clearance.mode (sweeps check no clearance otherwise)");
    if (want.count("replications") && !stochastic)
      add(e ? e->second : Pos{1, 1}, "outputs: 'replications' needs time_model.stochastic.replications in the scenario or in set");
    for (const char* g : kOutputGroups)
      if (want.count(g)) d.outputs.emplace_back(g);
  }

  const std::string& file_;
  std::vector<core::Diagnostic> diagnostics_;
  std::vector<core::Diagnostic> base_diagnostics_;  ///< the base scenario's own, in its file order
  bool base_unread_ = false;                        ///< the base scenario could not be read
  /// What an axis's values are set on to judge them: one for all (a default Scenario costs more to
  /// make than the value to judge, and a range may hold 10⁷ values).
  Scenario scratch_;
};

}  // namespace

namespace {
template <class Input>
SweepDef read_sweep(const Input& input, const std::string& file_name) {
  SweepReader reader(file_name);
  SweepDef d = reader.read(input);
  if (auto ds = reader.diagnostics(); !ds.empty()) throw core::InputError(std::move(ds));
  return d;
}
}  // namespace

SweepDef load_sweep_string(std::string_view yaml, const std::string& file_name) { return read_sweep(yaml, file_name); }

SweepDef load_sweep_document(const Node& root, const std::string& name) { return read_sweep(root, name); }

SweepDef load_sweep_file(const std::string& path) {
  return load_sweep_string(core::read_input_file(path, kMaxYamlBytes), path);
}

}  // namespace tillsim::scenario
