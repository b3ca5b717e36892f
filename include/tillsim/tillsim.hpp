#pragma once
/// tillsim's public facade: load a scenario, run it in a world, read the result.
///
///   #include <tillsim/tillsim.hpp>
///   const tillsim::Scenario s = tillsim::load_scenario("field.yaml");
///   tillsim::World world(s);
///   world.run();
///   std::cout << world.result().method << " " << world.result().total_s << "\n";
///
/// Errors in the file are thrown at once as tillsim::InputError: its what() is the command line's
/// "FILE:LINE:COL: key: message" lines, and problems() gives each one's file, line, column, key and
/// message. Nothing here needs a third-party header but Eigen's.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tillsim/core/diagnostic.hpp"
#include "tillsim/run/run.hpp"
#include "tillsim/run/world.hpp"
#include "tillsim/scenario/load.hpp"
#include "tillsim/scenario/scenario.hpp"

namespace tillsim {

using scenario::Scenario;

/// Every problem of an input file at once (each a core::Diagnostic: file, line, col, key, message).
class InputError : public core::InputError {
 public:
  explicit InputError(const core::InputError& e) : core::InputError(e) {}
  [[nodiscard]] const std::vector<core::Diagnostic>& problems() const { return diagnostics(); }
};

/// Reads and checks a scenario file, then applies `set` ("field.width_m=35", as --set does).
/// Throws tillsim::InputError for the file's problems, core::UsageError for a bad override.
[[nodiscard]] Scenario load_scenario(const std::string& path, const std::vector<std::string>& set = {});

/// What a run came to: the chosen method, its total and its breakdown by kind of operation, and the
/// whole result (every method simulated, records, accounts, clearance) in `detail`.
struct Result {
  std::string method;
  double total_s = 0.0;
  std::map<std::string, double> breakdown_s;
  run::RunResult detail;
};

/// A method's time by kind of operation (work, turn, corner, ...), s.
[[nodiscard]] std::map<std::string, double> breakdown_s(const run::MethodResult& m);

/// A scenario's world, stepped or run to its end (run::World, which it wraps). The scenario must
/// outlive the world.
class World {
 public:
  explicit World(const Scenario& s, const run::Options& options = {});
  World(Scenario&&, const run::Options& = {}) = delete;  // the scenario must outlive the world
  World(const Scenario&&, const run::Options& = {}) = delete;
  /// Fires the next event (see run::World::step); false when the run is over.
  bool step();
  void run();
  [[nodiscard]] double now_s() const;
  [[nodiscard]] bool done() const;
  /// The result; complete once done().
  [[nodiscard]] const Result& result();

 private:
  run::World world_;
  Result result_;
  bool result_made_ = false;
};

}  // namespace tillsim
