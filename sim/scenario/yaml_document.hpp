#pragma once
/// YAML text -> Node trees. The one file of tillsim that includes yaml-cpp is its implementation.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "tillsim/scenario/document.hpp"

namespace tillsim::scenario {

/// Limits that keep a document's tree bounded whatever the text: aliases copy the node they name,
/// so a few lines of anchors could otherwise expand to billions of nodes.
inline constexpr std::size_t kMaxYamlNodes = 200'000;
/// The largest scenario or sweep file read (the shipped ones are under 2 KiB).
inline constexpr std::size_t kMaxYamlBytes = std::size_t{4} << 20;

/// The documents of a YAML stream, in order. Every problem goes to `add` (position, message) and
/// then reading stops: a syntax error, a stream the parser cannot get past (yaml-cpp 0.7 loops for
/// ever on a stray ',' at the start of a document; it is detected and reported here), an alias
/// inside the node it names, or more than kMaxYamlNodes nodes. Aliases are resolved to copies whose
/// root carries the alias's own position, so a repeated key written as an alias is reported where
/// it is written. Reading stops after `max_documents` documents with content.
[[nodiscard]] std::vector<Node> read_yaml(std::string_view text, std::size_t max_documents,
                                          const std::function<void(Mark, std::string)>& add);

}  // namespace tillsim::scenario
