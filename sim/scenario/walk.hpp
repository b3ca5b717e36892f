#pragma once
// Private to the scenario module: reading a document tree (whatever front end made it) as a
// scenario or a sweep, the pieces both readers share.

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "tillsim/scenario/document.hpp"

namespace tillsim::scenario::detail {

using Pos = Mark;

/// How a node that is not the expected kind is shown in "(got ...)".
[[nodiscard]] std::string describe(const Node& n);
/// The one document of a YAML file, when it is a map of keys; otherwise nothing, and `add` has been
/// told why (a syntax error, an empty file, a scalar, a second document). `what` names the kind of
/// file in messages ("scenario", "sweep").
[[nodiscard]] std::optional<Node> document_root(std::string_view yaml, const char* what,
                                                const std::function<void(Pos, std::string)>& add);
/// A document that is a map of keys, else why not ("the top level must be a map of keys ...").
[[nodiscard]] std::optional<std::string> not_a_map(const Node& root);
/// A sweep file given where a scenario is read, or the other way round: one message that says which
/// command reads it; empty otherwise.
[[nodiscard]] std::string other_kind_of_file(const Node& root, bool want_sweep);
/// A sequence of scalars as a list key's text, the items joined with commas; nothing when an item
/// is not a scalar (or holds a comma itself).
[[nodiscard]] std::optional<std::string> joined(const Node& seq);
/// A list key's rejected sequence in "(got ...)".
[[nodiscard]] std::string list_shown(const std::optional<std::string>& joined_text);

/// A point [x, y] of a point list as the key's text reads it, "x y"; nothing when the item is not
/// a sequence of two numbers.
[[nodiscard]] std::optional<std::string> point_text(const Node& item);

struct Key;
/// Why `item` is no point of the point list `k` (two finite numbers, each at most k.max in size),
/// "must be a point [x, y] of two finite numbers of at most 10000000 m in size (got [.nan, 0])",
/// or nothing.
[[nodiscard]] std::optional<std::string> point_problem(const Key& k, const Node& item);
/// A typed front end's value that is not of the key's type (a string for a number, a real for an
/// integer, a string for a list): the key's rule and what was given; nothing for YAML's untyped
/// text, which the key's own rule judges.
[[nodiscard]] std::optional<std::string> wrong_type(const Key& k, const Node& value);

}  // namespace tillsim::scenario::detail
