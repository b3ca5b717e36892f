#pragma once
/// A parsed input document: maps, sequences and scalars, each with where it was written. The YAML
/// reader makes one from a file; any other front end (a dict of a scripting language, JSON) can
/// make one too, and the scenario and sweep readers walk it without knowing where it came from.

#include <string>
#include <vector>

namespace tillsim::scenario {

/// 1-based line and column of a node in its file (0 when unknown).
struct Mark {
  int line = 0;
  int col = 0;
};

struct MapEntry;

struct Node {
  enum class Kind { null, scalar, sequence, map };
  /// What a scalar was written as. YAML's scalars are `text`, read by each key's rule; a front end
  /// with typed values (a dict of a scripting language) says which, and a key then takes only its
  /// own type (a number key a number, an integer key an integer, a name a string).
  enum class Type { text, string, integer, real, boolean };
  Kind kind = Kind::null;
  Type type = Type::text;
  Mark mark;
  std::string scalar;            ///< a scalar's text
  std::vector<Node> items;       ///< a sequence's items
  std::vector<MapEntry> entries;  ///< a map's entries, in the order written (repeated keys kept)

  [[nodiscard]] bool is_null() const { return kind == Kind::null; }
  [[nodiscard]] bool is_scalar() const { return kind == Kind::scalar; }
  [[nodiscard]] bool is_sequence() const { return kind == Kind::sequence; }
  [[nodiscard]] bool is_map() const { return kind == Kind::map; }
  /// Items of a sequence or entries of a map.
  [[nodiscard]] std::size_t size() const;
};

struct MapEntry {
  Node key;
  Node value;
};

// Here, where MapEntry is complete (clang needs it for entries.size()).
inline std::size_t Node::size() const { return is_map() ? entries.size() : items.size(); }

}  // namespace tillsim::scenario
