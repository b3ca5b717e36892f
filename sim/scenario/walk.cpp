#include "walk.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "schema.hpp"
#include "yaml_document.hpp"

namespace tillsim::scenario::detail {

/// How a node that is not the expected kind is shown in "(got ...)".
std::string describe(const Node& n) {
  switch (n.kind) {
    case Node::Kind::map: return "a map";
    case Node::Kind::sequence: return "a sequence";
    case Node::Kind::scalar:
      switch (n.type) {
        case Node::Type::string: return fmt::format("the string '{}'", shown(n.scalar));
        case Node::Type::integer: return fmt::format("the integer {}", shown(n.scalar));
        case Node::Type::real: return fmt::format("the real number {}", shown(n.scalar));
        case Node::Type::boolean: return fmt::format("the boolean {}", n.scalar);
        default: return shown(n.scalar);
      }
    default: return "no value";
  }
}

std::optional<std::string> point_text(const Node& item) {
  const bool pair = item.is_sequence() && item.items.size() == 2 && item.items[0].is_scalar() && item.items[1].is_scalar() &&
                    parse_number(item.items[0].scalar) && parse_number(item.items[1].scalar);
  if (!pair) return std::nullopt;
  return item.items[0].scalar + " " + item.items[1].scalar;
}

std::optional<std::string> point_problem(const Key& k, const Node& item) {
  bool good = point_text(item).has_value();
  for (std::size_t i = 0; good && i < 2; ++i) {
    const auto v = parse_number(item.items[i].scalar);
    good = std::isfinite(*v) && std::abs(*v) <= k.max;
  }
  if (good) return std::nullopt;
  // The point as written, where it is a list of values; else what it is.
  std::string got = describe(item);
  if (item.is_sequence() && std::all_of(item.items.begin(), item.items.end(), [](const Node& c) { return c.is_scalar(); })) {
    got.clear();
    for (const Node& c : item.items) got += (got.empty() ? "" : ", ") + c.scalar;
    got = "[" + shown(got) + "]";
  }
  return fmt::format("must be a point [x, y] of two finite numbers of at most {:.0f} m in size (got {})", k.max, got);
}

namespace {
/// Whether a typed scalar may stand for one value of type `want`.
bool fits(Key::Type want, const Node& n) {
  if (!n.is_scalar() || n.type == Node::Type::text) return true;
  switch (want) {
    case Key::Type::number: return n.type == Node::Type::integer || n.type == Node::Type::real;
    case Key::Type::integer: return n.type == Node::Type::integer;
    default: return n.type == Node::Type::string;
  }
}
}  // namespace

std::optional<std::string> wrong_type(const Key& k, const Node& value) {
  const auto refuse = [&](const std::string& got) { return fmt::format("{} (got {})", k.expect_now ? k.expect_now() : k.expect, got); };
  if (k.list || k.points) {
    if (value.is_scalar() && value.type != Node::Type::text) return refuse(describe(value));  // "0.3,0.45" is YAML's text only
    if (!value.is_sequence()) return std::nullopt;
    for (const Node& item : value.items) {
      if (k.points && item.is_sequence()) {
        for (const Node& c : item.items)
          if (!fits(k.type, c)) return refuse(fmt::format("a point holding {}", describe(c)));
      } else if (!fits(k.type, item)) {
        return refuse(fmt::format("a list holding {}", describe(item)));
      }
    }
    return std::nullopt;
  }
  if (!fits(k.type, value)) return refuse(describe(value));
  return std::nullopt;
}

/// The one document of a file, when it is a map of keys; otherwise nothing, and `add` has
/// been told why (a syntax error, an empty file, a scalar, a second document). `what` names the
/// kind of file in messages ("scenario", "sweep").
std::optional<Node> document_root(std::string_view yaml, const char* what,
                                  const std::function<void(Pos, std::string)>& add) {
  bool failed = false;
  // Two documents with content are enough to know that there is a second one.
  std::vector<Node> docs = read_yaml(yaml, 2, [&](Pos p, std::string m) {
    failed = true;
    add(p, std::move(m));
  });
  if (failed) return std::nullopt;
  if (docs.empty() || docs.front().is_null()) {
    add({}, fmt::format("empty {}: expected a map of keys starting with 'schema_version: 1'", what));
    return std::nullopt;
  }
  Node& root = docs.front();
  if (const auto why = not_a_map(root)) {
    Pos p = root.mark;
    if (p.line == 0) p = {1, 1};
    add(p, *why);
    return std::nullopt;
  }
  // A later document with content is an error; empty ones (a trailing `---`) are harmless.
  if (const auto more = std::find_if(docs.begin() + 1, docs.end(), [](const Node& d) { return !d.is_null(); });
      more != docs.end()) {
    Pos p = more->mark;
    if (p.line == 0) p = {1, 1};
    add(p, fmt::format("a {} file holds one YAML document (found a second one)", what));
  }
  return std::move(root);
}

/// The top-level key of `root` named `name`, or null.
static const MapEntry* top_key(const Node& root, std::string_view name) {
  for (const MapEntry& e : root.entries)
    if (e.key.is_scalar() && e.key.scalar == name) return &e;
  return nullptr;
}

/// A sweep file given where a scenario is read, or the other way round, is one error that says
/// which command reads it (rather than a dozen unknown and missing keys); empty otherwise.
std::string other_kind_of_file(const Node& root, bool want_sweep) {
  if (!want_sweep && top_key(root, "axes") && !top_key(root, "field"))
    return "this is a sweep file (it has 'axes'), not a scenario: run it with 'tillsim sweep FILE --out RESULT.csv'";
  if (want_sweep && !top_key(root, "axes") && top_key(root, "field"))
    return "this is a scenario file (it has 'field'), not a sweep: run it with 'tillsim run FILE'; a sweep names it "
           "with 'scenario: FILE' and varies keys under 'axes'";
  return {};
}

std::optional<std::string> not_a_map(const Node& root) {
  if (root.is_map()) return std::nullopt;
  return fmt::format("the top level must be a map of keys (got {})", describe(root));
}

/// A sequence of scalars as a list key's text, the items joined with commas; nothing when an item
/// is not a scalar (or holds a comma itself).
std::optional<std::string> joined(const Node& seq) {
  std::string t;
  for (const auto& item : seq.items) {
    if (!item.is_scalar() || item.scalar.find(',') != std::string::npos) return std::nullopt;
    t += (t.empty() ? "" : ",") + item.scalar;
  }
  return t;
}

/// A list key's rejected sequence in "(got ...)".
std::string list_shown(const std::optional<std::string>& joined_text) {
  return joined_text ? "[" + *joined_text + "]" : "a list with an item that is not a number";
}

}  // namespace tillsim::scenario::detail
