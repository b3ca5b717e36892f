#pragma once
/// Loading scenarios and sweeps. The YAML reader (sim/scenario/yaml_document.cpp, the one file that
/// includes yaml-cpp) makes a document tree; the schema (sim/scenario/schema.cpp) and the readers of
/// scenarios and sweeps walk it. Every problem of a file is reported at once, each as
/// FILE:LINE:COL: message naming the key.

#include <functional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "tillsim/core/diagnostic.hpp"
#include "tillsim/core/subject.hpp"
#include "tillsim/scenario/document.hpp"
#include "tillsim/scenario/scenario.hpp"
#include "tillsim/scenario/sweep_def.hpp"

namespace tillsim::scenario {

/// One command-line override, `--set key.path=value`.
struct Override {
  std::string key_path;
  std::string value;
  std::string text;  ///< the argument as given, for messages
};

/// Parses "key.path=value"; throws core::UsageError ("--set X: expected key.path=value").
[[nodiscard]] Override parse_override(std::string_view text);
/// An override from a typed front end's value (a scalar, or a sequence for a list key); throws
/// core::UsageError when the value is not of the key's type.
[[nodiscard]] Override make_override(const std::string& key_path, const Node& value);

/// Reads and validates a scenario file, then applies the overrides in order.
/// Throws core::InputError with every problem of the file (the CLI exits 3), or core::UsageError
/// for a bad override, one line naming it:
///   --set field.widht_m=3: unknown key 'widht_m' (did you mean 'width_m'?)
[[nodiscard]] Scenario load_file(const std::string& path, const std::vector<Override>& overrides = {});
/// What a command sets in a scenario itself instead of reading it from the file: called on the
/// scenario as read and derived (when it derives), before the checks across keys, and again after
/// the overrides; the problems it returns, by key, are the file's (exit 3), or the overrides'
/// (exit 2) once they applied. `tillsim headland` sets the headland so (it chooses the headland:
/// the file's field.headland_m is not read).
using Prepare = std::function<std::vector<core::KeyProblem>(Scenario&)>;
/// load_file, with what the command sets itself.
[[nodiscard]] Scenario load_file(const std::string& path, const std::vector<Override>& overrides, const Prepare& prepare);
/// The same from text; `file_name` is used in diagnostics.
[[nodiscard]] Scenario load_string(std::string_view yaml, const std::string& file_name,
                                   const std::vector<Override>& overrides = {});
/// The same from a document tree that another front end made (a dict of a scripting language):
/// the same schema, checks and messages; `name` stands for the file in diagnostics.
[[nodiscard]] Scenario load_document(const Node& root, const std::string& name, const std::vector<Override>& overrides = {});

/// Sets what follows from the keys given: a rotary tiller's speed, pitch or rotor speed
/// (vehicle::resolve_rotary), and the time model when none is given (paper for a plow; kinematic
/// for a rotary tiller, since the paper's regressions were measured with a plow). Every derived
/// value not given is first reset to its default, so deriving again after a key changes is
/// exact. Returns the problems by key path. load_file and sweeps call it before check().
[[nodiscard]] std::vector<core::KeyProblem> derive(Scenario& s);

/// Checks across keys that no single key's range can express (W − 2l ≥ b, a turn policy that
/// cannot make the plan's intervals, ...), by key path. Empty when the scenario can run.
[[nodiscard]] std::vector<core::KeyProblem> check(const Scenario& s);

/// One machine of a scenario: its tractor and implement as run, and the fleet entry it is of.
struct Machine {
  int entry = 0;  ///< its fleet entry (0 without a fleet)
  int copy = 0;   ///< which of the entry's `count`
  vehicle::TractorDef tractor;
  vehicle::ImplementDef implement;
  /// The time model it is priced by: the scenario's, its kind derived for this machine's implement
  /// when not given (a rotary tiller's kinematic, as a lone tiller's).
  timing::TimeModelDef time_model;
};
/// The scenario as fleet entry `entry`'s machine sees it: the fleet left out, the entry's keys set
/// and derived. What its keys cannot make is added to `problems` (named fleet[K].KEY) when given.
[[nodiscard]] Scenario machine_scenario(const Scenario& s, std::size_t entry, std::vector<core::KeyProblem>* problems = nullptr);
/// The scenario's machines, in fleet order (each entry's count in turn): the scenario's tractor and
/// implement with the entry's keys set over them and derived; the scenario's own one without a
/// fleet. What an entry's keys cannot make is added to `problems` (named fleet[K].KEY) when given.
[[nodiscard]] std::vector<Machine> machines(const Scenario& s, std::vector<core::KeyProblem>* problems = nullptr);

/// Reads and validates a sweep file and its base scenario: every problem of both at once, as
/// FILE:LINE:COL: message (core::InputError, exit 3).
[[nodiscard]] SweepDef load_sweep_file(const std::string& path);
/// The same from text; `file_name` is used in diagnostics and to resolve `scenario:`.
[[nodiscard]] SweepDef load_sweep_string(std::string_view yaml, const std::string& file_name);
/// The same from a document tree another front end made; `name` stands for the file in
/// diagnostics, and `scenario:` is resolved against its folder (the working folder for a bare name).
[[nodiscard]] SweepDef load_sweep_document(const Node& root, const std::string& name);

/// Sets one key (a leaf of the schema) from its text as a scenario file would; the message of
/// the rule it breaks ("must be a finite number > 0 (got -3)"), or empty when it was set.
[[nodiscard]] std::string set_key(Scenario& s, std::string_view key_path, std::string_view text);

/// The key path of a definition struct's member ("field.width_m"; "time_model.turn_u" for a
/// whole fit), or empty for a member no key sets.
[[nodiscard]] std::string key_path(const core::Subject& subject);
/// Problems by member as problems by key path.
[[nodiscard]] std::vector<core::KeyProblem> key_problems(const std::vector<core::Problem>& problems);
/// The same for `s`: a problem of the boundary is the key's that gave it (field.boundary_file for
/// a file's boundary, which has no field.boundary_m in the file).
[[nodiscard]] std::vector<core::KeyProblem> key_problems(const Scenario& s, const std::vector<core::Problem>& problems);
/// The SI key paths of the members `s` gave, sorted.
[[nodiscard]] std::vector<std::string> given_paths(const Scenario& s);

/// One warning line for each reason why keys `s` gives change nothing, naming them and what would
/// read them; empty when every key given is read:
/// - keys its time model does not read but the other built-in model does (the tractor's speeds and
///   times under `paper`, time_model.transfer_speed_m_s under `kinematic`; the measured
///   regressions also set the closed form beside either);
/// - field.boundary_feature and field.crs without field.boundary_file;
/// - plan.fleet_assignment and plan.fleet_entry_interval_s without a fleet of two machines or more;
/// - a method's own keys under another method (plan.mixed_headland_strips: mixed;
///   plan.corner_distance: semi_continuous, and continuous on a field other than the rectangle;
///   plan.arc_radius_m and time_model.arc_speed_m_s: continuous), `best` reading them all;
/// - clearance.step_m with clearance.mode: off.
/// `more_keys` are key paths given besides the scenario's own (a sweep's axes); an axis of what
/// decides whether a key is read (time_model.kind, or implement.kind when the kind of model is
/// not given; fleet.count; plan.peripheral; clearance.mode) makes it read at some point, so
/// nothing is said of it.
[[nodiscard]] std::vector<std::string> unread_keys_warnings(const Scenario& s, const std::vector<std::string>& more_keys = {});

/// One line when the CRS a boundary file was projected to scales the field's area by more than
/// field::kMaxAreaDistortion (field.crs: EPSG:3857, a UTM zone far from the field): by how much,
/// against the area on the ellipsoid. Empty otherwise.
[[nodiscard]] std::string boundary_crs_warning(const Scenario& s);

/// Every warning of `s` to tell its user (unread_keys_warnings, boundary_crs_warning), each one
/// line starting "warning: ".
[[nodiscard]] std::vector<std::string> warnings(const Scenario& s, const std::vector<std::string>& more_keys = {});

/// One key of the schema with its value: the scenario as run, in schema order.
struct KeyValue {
  std::string key_path;
  std::variant<double, int, std::string> value;
};
/// Every key of the schema (defaults included) with its value in `s`.
[[nodiscard]] std::vector<KeyValue> flatten(const Scenario& s);

}  // namespace tillsim::scenario
