#pragma once
/// Input diagnostics in the GCC style editors and CI annotators understand: FILE:LINE:COL: message.

#include <stdexcept>
#include <string>
#include <vector>

namespace tillsim::core {

/// One problem in an input file; line and col are 1-based (0 when unknown).
struct Diagnostic {
  std::string file;
  int line = 0;
  int col = 0;
  std::string message;
  /// The scenario key the problem is about ("field.width_m"; empty when it is not one key's). The
  /// message names it too.
  std::string key{};
  /// "file:line:col: message" (or "file: message" without a position).
  [[nodiscard]] std::string str() const;
};

/// Puts diagnostics in file order (line, then column), keeping the order of equal positions.
void sort_by_position(std::vector<Diagnostic>& ds);

/// Bad user input: every problem found in one file, thrown once (the CLI exits 3).
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics);
  [[nodiscard]] const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

/// A problem with one value, named by its dotted scenario key ("field.width_m"); the scenario
/// loader turns it into a Diagnostic at that key's position.
struct KeyProblem {
  std::string key_path;
  std::string message;
};

/// A bad command-line argument (the CLI exits 2); the message is one line naming the argument.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace tillsim::core
