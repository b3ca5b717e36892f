// Reading a scenario: a document tree walked against the schema, every problem at once, then the
// checks across keys, then the command line's overrides.
#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "field_shape.hpp"
#include "noise_data.hpp"
#include "schema.hpp"
#include "tillsim/core/io.hpp"
#include "tillsim/scenario/load.hpp"
#include "tillsim/vehicle/rotary_tiller.hpp"
#include "walk.hpp"
#include "yaml_document.hpp"

namespace tillsim::scenario {
namespace {

using namespace detail;

class FileReader {
 public:
  explicit FileReader(const std::string& file) : file_(file) {}

  /// Reads the document into scenario_, collecting diagnostics.
  void read(std::string_view yaml) {
    const auto root = document_root(yaml, "scenario", [this](Pos p, std::string m) { add(p, std::move(m)); });
    if (root) read(*root);
  }

  /// Reads a document tree (from YAML or any other front end) into scenario_.
  void read(const Node& root) {
    if (const auto why = not_a_map(root)) {
      add(root.mark.line > 0 ? root.mark : Pos{1, 1}, *why);
      return;
    }
    if (const std::string other = other_kind_of_file(root, false); !other.empty()) {
      add({1, 1}, other);
      return;
    }
    structured_ = true;
    walk(root, "");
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
    diagnostics_.push_back({file_, p.line, p.col, path.empty() ? message : fmt::format("{}: {}", shown(path), message), path});
    bad_.insert(path);
  }
  /// Where a value is, for a problem of what it holds: the value itself, else its key `key_at`
  /// (a front end that gives no positions).
  static Pos value_at(const Node& value, Pos key_at) { return value.mark.line > 0 ? value.mark : key_at; }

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
        add(at, path, fmt::format("duplicate key '{}' (first at line {})", shown(name), seen->second));
        continue;
      }
      if (path == "fleet") {
        marks_.emplace(path, at);
        read_fleet(value, at);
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
        scenario_.given.insert(k->subject);
        if (const auto why = wrong_type(*k, value)) {
          add(at, path, *why);
        } else if (k->points && value.is_sequence()) {
          read_points(*k, path, value);
        } else if (k->list && value.is_sequence()) {
          if (const auto t = joined(value); !t || !k->set(scenario_, *t)) add(at, path, rejection(*k, list_shown(t)));
        } else if (value.is_map() || value.is_sequence()) {
          add(at, path, rejection(*k, describe(value)));
        } else if (const std::string t = value.is_scalar() ? value.scalar : std::string(); !k->set(scenario_, t)) {
          add(held_in(*k, t) ? value_at(value, at) : at, path, refusal(*k, t));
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

  /// `fleet:`, a list of machines: each a map of `count` and `tractor` and `implement` sections
  /// whose keys are checked as the scenario's own are; problems are named fleet[K].KEY.
  void read_fleet(const Node& seq, Pos at) {
    if (seq.is_sequence() && seq.items.empty()) {
      add(at, "fleet", "must list at least one machine, each a map of count, tractor and implement (got an empty list)");
      return;
    }
    if (!seq.is_sequence()) {
      add(at, "fleet", fmt::format("must be a list of machines, each a map of count, tractor and implement (got {})", describe(seq)));
      return;
    }
    int machines = 0;
    for (std::size_t i = 0; i < seq.items.size(); ++i) {
      const Node& item = seq.items[i];
      const std::string entry_path = fmt::format("fleet[{}]", i);
      marks_.emplace(entry_path, item.mark);
      FleetEntry entry;
      if (!item.is_map()) {
        add(item.mark, entry_path, fmt::format("must be a map of count, tractor and implement (got {})", describe(item)));
        continue;
      }
      std::set<std::string> seen;
      for (const auto& e : item.entries) {
        const std::string name = e.key.is_scalar() ? e.key.scalar : std::string();
        const std::string path = entry_path + "." + name;
        marks_.emplace(path, e.key.mark);
        if (!seen.insert(name).second) {
          add(e.key.mark, path, fmt::format("duplicate key '{}'", shown(name)));
        } else if (name == "count") {
          // Its type as fleet.count's (an integer); its range and message are an entry's own.
          const bool integer = !wrong_type(*Schema::get().leaf("fleet.count"), e.value);
          const auto v = e.value.is_scalar() && integer ? parse_int(e.value.scalar) : std::nullopt;
          if (!v || *v < 1 || *v > kMaxMachines)
            add(e.key.mark, path, fmt::format("must be a whole number from 1 to {} (got {})", kMaxMachines, describe(e.value)));
          else
            entry.count = *v;
        } else if (name == "tractor" || name == "implement") {
          read_machine_section(e.value, e.key.mark, name, entry_path, entry);
        } else {
          add(e.key.mark, path, unknown_key(name, {"count", "tractor", "implement"}));
        }
      }
      machines += entry.count;
      scenario_.fleet.push_back(std::move(entry));
    }
    if (machines > kMaxMachines)
      add(at, "fleet", fmt::format("holds {} machines; a fleet may hold at most {}", machines, kMaxMachines));
  }

  /// An entry's tractor or implement section: its keys as the scenario's section takes them.
  void read_machine_section(const Node& map, Pos at, const std::string& section, const std::string& entry_path, FleetEntry& entry) {
    const std::string section_path = entry_path + "." + section;
    if (!map.is_map()) {
      add(at, section_path, fmt::format("must be a map of keys (got {})", describe(map)));
      return;
    }
    const Schema& schema = Schema::get();
    for (const auto& e : map.entries) {
      const std::string name = e.key.is_scalar() ? e.key.scalar : std::string();
      const std::string key = section + "." + name;
      const std::string path = entry_path + "." + key;
      marks_.emplace(path, e.key.mark);
      const Key* k = schema.leaf(key);
      if (!k) {
        add(e.key.mark, path, unknown_key(name, schema.children(section)));
        continue;
      }
      if (const auto why = wrong_type(*k, e.value)) {
        add(e.key.mark, path, *why);
        continue;
      }
      std::optional<std::string> text;
      if (e.value.is_scalar() || e.value.is_null()) text = e.value.is_scalar() ? e.value.scalar : std::string();
      else if (k->list && e.value.is_sequence()) text = joined(e.value);
      Scenario probe;  // the key's own rule, judged as the scenario's section would judge it
      if (!text || !k->set(probe, *text)) {
        const bool held = text && held_in(*k, *text);
        add(held ? value_at(e.value, e.key.mark) : e.key.mark, path, text ? refusal(*k, *text) : rejection(*k, describe(e.value)));
        continue;
      }
      entry.keys.emplace_back(key, *text);
    }
  }

  /// A list of [x, y] points: each item located, so that a problem of a vertex (a bad pair here, a
  /// crossing found later) points at it as PATH[K].
  void read_points(const Key& k, const std::string& path, const Node& seq) {
    std::string text;
    bool good = true;
    for (std::size_t i = 0; i < seq.items.size(); ++i) {
      const Node& item = seq.items[i];
      const std::string at_path = fmt::format("{}[{}]", path, i);
      marks_.emplace(at_path, item.mark);
      if (const auto why = point_problem(k, item)) {
        add(item.mark, at_path, *why);
        good = false;
        continue;
      }
      text += (text.empty() ? "" : ", ") + *point_text(item);
    }
    if (good && !k.set(scenario_, text)) add(marks_.at(path), path, rejection(k, fmt::format("{} points", seq.items.size())));
  }

  /// A required key absent from the file, at its section's key (1:1 for a top-level key or a
  /// missing section). Nothing is said under a section already reported as not a map.
  void report_missing_required() {
    for (const Key& k : Schema::get().keys()) {
      if (!k.required || marks_.count(k.path) != 0) continue;
      if (std::any_of(k.unless_given.begin(), k.unless_given.end(), [&](const std::string& p) { return marks_.count(p) != 0; }))
        continue;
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
// Overrides: applied after the file is found valid; what they break is theirs.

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
  if (!k.set(s, o.value)) bad_override(o, refusal(k, o.value));
  s.given.insert(k.subject);
}

/// derive() then check(): every problem of the scenario as it would run.
std::vector<core::KeyProblem> derive_and_check(Scenario& s) {
  auto problems = derive(s);
  for (auto& p : check(s)) problems.push_back(std::move(p));
  return problems;
}

/// The scenario a reader read, checked across keys, with the overrides applied.
Scenario finish(const FileReader& reader, const std::string& file_name, const std::vector<Override>& overrides,
               const Prepare& prepare = {}) {
  std::vector<core::Diagnostic> in_file = reader.diagnostics();

  // The file must stand on its own: its problems are the file's (exit 3), all of them at once, so
  // the checks across keys run too (skipping keys already reported, whose defaults stand in) ...
  Scenario s = reader.scenario();
  const auto file_problems = [&](const std::vector<core::KeyProblem>& problems) {
    for (const core::KeyProblem& p : problems) {
      const Pos at = reader.position_of(p.key_path);
      in_file.push_back({file_name, at.line, at.col, fmt::format("{}: {}", p.key_path, p.message), p.key_path});
    }
  };
  if (!s.field.boundary_file.empty() && !reader.reported("field.boundary_file")) file_problems(read_boundary(s, file_name));
  if (!s.time_model.stochastic.data.empty() && !reader.reported(kNoiseDataKey)) file_problems(read_noise_data(s, file_name));
  // What the command sets itself, on the scenario as derived (a boundary's frame gives its sides).
  const auto prepared = [&prepare](Scenario& x) {
    if (!prepare) return std::vector<core::KeyProblem>{};
    Scenario derived = x;
    if (!derive(derived).empty()) return std::vector<core::KeyProblem>{};  // derive_and_check reports those
    auto problems = prepare(derived);
    x = std::move(derived);
    return problems;
  };
  if (in_file.empty() || reader.checkable()) {
    if (const auto problems = prepared(s); !problems.empty()) {
      file_problems(problems);
      core::sort_by_position(in_file);
      throw core::InputError(std::move(in_file));
    }
    const auto& rotary_only = rotary_only_subjects();
    const auto rotary_key = [&](const std::string& path) {
      return std::any_of(rotary_only.begin(), rotary_only.end(), [&](const core::Subject& m) { return key_path(m) == path; });
    };
    for (const core::KeyProblem& p : derive_and_check(s)) {
      if (reader.reported(p.key_path)) continue;
      // A rejected kind leaves the tiller's keys unjudged (not "a rotary tiller's key" each).
      if (reader.reported(key_path(core::Subject::of(&vehicle::ImplementDef::kind))) && rotary_key(p.key_path)) continue;
      const Pos at = reader.position_of(p.key_path);
      in_file.push_back({file_name, at.line, at.col,
                         p.key_path.empty() ? p.message : fmt::format("{}: {}", p.key_path, p.message), p.key_path});
    }
  }
  if (!in_file.empty()) {
    core::sort_by_position(in_file);
    throw core::InputError(std::move(in_file));
  }
  if (overrides.empty()) return s;

  // ... and whatever the overrides break is theirs (exit 2).
  for (const Override& o : overrides) apply(s, o);
  // An override of what a file is read by (the boundary file, its feature, the CRS; the noise's
  // data) reads that file again, relative to the scenario file.
  const auto reread = [&](auto reads_the_file, bool given, auto read) {
    const auto by = std::find_if(overrides.rbegin(), overrides.rend(), [&](const Override& o) { return reads_the_file(resolve(o).path); });
    if (by == overrides.rend() || !given) return;
    if (const auto problems = read(); !problems.empty())
      throw core::UsageError(fmt::format("--set {}: {}", shown(by->text), problems.front().message));
  };
  reread(reads_the_boundary_file, !s.field.boundary_file.empty(), [&] {
    s.field.boundary_m.clear();
    return read_boundary(s, file_name);
  });
  reread([](std::string_view key) { return key == kNoiseDataKey; }, !s.time_model.stochastic.data.empty(),
         [&] { return read_noise_data(s, file_name); });
  auto problems = prepared(s);
  if (problems.empty()) problems = derive_and_check(s);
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

}  // namespace

Override parse_override(std::string_view text) {
  const auto eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw core::UsageError(fmt::format("--set {}: expected key.path=value", text.empty() ? std::string() : shown(text)));
  return {std::string(text.substr(0, eq)), std::string(text.substr(eq + 1)), std::string(text)};
}

Override make_override(const std::string& key_path, const Node& value) {
  const Key* k = Schema::get().leaf(key_path);
  const auto refuse = [&](const std::string& why) { return core::UsageError(fmt::format("--set {}: {}", shown(key_path), why)); };
  if (k)
    if (const auto why = wrong_type(*k, value)) throw refuse(*why);
  std::string text;
  if (value.is_scalar()) {
    text = value.scalar;
  } else if (value.is_sequence() && k && k->points) {
    for (const Node& p : value.items) {
      if (const auto why = point_problem(*k, p)) throw refuse(*why);
      text += (text.empty() ? "" : ", ") + *point_text(p);
    }
  } else if (value.is_sequence()) {
    const auto t = joined(value);
    if (!t) throw refuse(k ? rejection(*k, list_shown(t)) : "must be a list of values");
    text = *t;
  } else if (!value.is_null()) {
    throw refuse(fmt::format("must be a value (got {})", describe(value)));
  }
  return {key_path, text, key_path + "=" + text};
}

Scenario load_string(std::string_view yaml, const std::string& file_name, const std::vector<Override>& overrides) {
  FileReader reader(file_name);
  reader.read(yaml);
  return finish(reader, file_name, overrides);
}

Scenario load_file(const std::string& path, const std::vector<Override>& overrides) {
  return load_string(core::read_input_file(path, kMaxYamlBytes), path, overrides);
}

Scenario load_file(const std::string& path, const std::vector<Override>& overrides, const Prepare& prepare) {
  FileReader reader(path);
  reader.read(core::read_input_file(path, kMaxYamlBytes));
  return finish(reader, path, overrides, prepare);
}

Scenario load_document(const Node& root, const std::string& name, const std::vector<Override>& overrides) {
  FileReader reader(name);
  reader.read(root);
  return finish(reader, name, overrides);
}

}  // namespace tillsim::scenario
