#pragma once
/// The one rule every command-line option that names an output is checked by, before any work:
/// the path must name something, and a file of a fixed format must say so by its extension; and
/// its counterpart for the options that name an input.

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace tillsim::core {

/// What an output option writes.
struct OutputKind {
  /// "a chart", "a report": how messages name it.
  std::string_view what;
  /// The endings a file of its format may have (".svg", ".png"); none: the option names a directory.
  std::vector<std::string_view> extensions;
  /// Whether "-" names standard output (else it is refused: it would make a file named "-").
  bool standard_output = false;
};

/// Why `path` cannot name the output `kind` describes, as a sentence ending in "(got 'PATH')";
/// empty when it can. Refused: an empty path; "-" unless `kind.standard_output`; for a file, a
/// path without one of its extensions or one that is an existing directory; for a directory, an
/// existing path that is not one. Only these: whether the file can be written is the writer's
/// question (its reason, when it cannot, is the system's).
[[nodiscard]] std::string output_path_problem(const std::string& path, const OutputKind& kind);

/// Why `path` cannot name an input file, as output_path_problem words it; empty when it can. Only
/// an empty path is refused here (where an option has a default it was taken as "not given"):
/// whether the file can be read is the reader's question, with the system's reason.
[[nodiscard]] std::string input_path_problem(const std::string& path);

}  // namespace tillsim::core
