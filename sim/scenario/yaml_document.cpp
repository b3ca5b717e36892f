/// The YAML reader: yaml-cpp's event parser builds tillsim's own Node tree. This is the only file
/// of tillsim that includes yaml-cpp; everything after it walks Node.

#include "yaml_document.hpp"

#include <algorithm>
#include <cstddef>
#include <map>
#include <optional>
#include <sstream>
#include <utility>

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include "tillsim/core/utf8.hpp"

namespace tillsim::scenario {
namespace {

Mark mark_of(const YAML::Mark& m) {
  if (m.is_null() || m.line < 0) return {};
  return {m.line + 1, m.column + 1};
}

/// Stops the parse from inside an event: the message and where.
struct Stop {
  Mark at;
  std::string message;
};

/// Builds one document's tree from yaml-cpp's events.
class TreeBuilder : public YAML::EventHandler {
 public:
  explicit TreeBuilder(std::size_t& nodes) : nodes_(nodes) {}

  /// The document just read; reset for the next.
  Node take() {
    Node n = std::move(root_);
    root_ = Node{};
    return n;
  }
  /// Where the document just read started.
  [[nodiscard]] const YAML::Mark& start() const { return start_; }

  void OnDocumentStart(const YAML::Mark& mark) override {
    start_ = mark;
    anchors_.clear();
    open_.clear();
  }
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    Node n;
    n.mark = mark_of(mark);
    finish(std::move(n), anchor);
  }
  void OnScalar(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor,
                const std::string& value) override {
    // An escape ("\ud800") can make what the raw text check let through.
    if (const auto bad = core::first_invalid_utf8(value))
      throw Stop{mark_of(mark), fmt::format("the text holds byte 0x{:02x}, which is not UTF-8 (after escapes, at byte {})",
                                            static_cast<unsigned char>(value[*bad]), *bad + 1)};
    Node n;
    n.kind = Node::Kind::scalar;
    n.mark = mark_of(mark);
    n.scalar = value;
    finish(std::move(n), anchor);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const auto it = anchors_.find(anchor);
    if (it == anchors_.end())  // still open: the alias is inside the node it names
      throw Stop{mark_of(mark), "an alias cannot stand inside the node its anchor names"};
    tally(it->second.size, mark_of(mark));
    Node copy = it->second.node;
    copy.mark = mark_of(mark);
    finish(std::move(copy), 0);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value /*style*/) override {
    open(Node::Kind::sequence, mark, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value /*style*/) override {
    open(Node::Kind::map, mark, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Open {
    Node node;
    YAML::anchor_t anchor = 0;
    std::optional<Node> key;  ///< a map's key waiting for its value
  };

  static std::size_t size_of(const Node& n) {
    std::size_t s = 1;
    for (const Node& i : n.items) s += size_of(i);
    for (const MapEntry& e : n.entries) s += size_of(e.key) + size_of(e.value);
    return s;
  }
  void tally(std::size_t more, Mark at) {
    nodes_ += more;
    if (nodes_ > kMaxYamlNodes)
      throw Stop{at, fmt::format("the document holds more than {} nodes (aliases included): refused", kMaxYamlNodes)};
  }

  void open(Node::Kind kind, const YAML::Mark& mark, YAML::anchor_t anchor) {
    tally(1, mark_of(mark));
    Open o;
    o.node.kind = kind;
    o.node.mark = mark_of(mark);
    o.anchor = anchor;
    open_.push_back(std::move(o));
  }
  void close() {
    Open o = std::move(open_.back());
    open_.pop_back();
    finish(std::move(o.node), o.anchor);
  }

  /// A complete node: remembered under its anchor, then put where it belongs.
  void finish(Node n, YAML::anchor_t anchor) {
    if (n.kind == Node::Kind::null || n.kind == Node::Kind::scalar) tally(1, n.mark);
    if (anchor != 0) anchors_[anchor] = {n, size_of(n)};
    if (open_.empty()) {
      root_ = std::move(n);
      return;
    }
    Open& parent = open_.back();
    if (parent.node.kind == Node::Kind::sequence) {
      parent.node.items.push_back(std::move(n));
    } else if (!parent.key) {
      parent.key = std::move(n);
    } else {
      parent.node.entries.push_back({std::move(*parent.key), std::move(n)});
      parent.key.reset();
    }
  }

  std::size_t& nodes_;
  Node root_;
  std::vector<Open> open_;
  struct Anchored {
    Node node;
    std::size_t size = 0;  ///< nodes in it, counted again at every alias
  };
  std::map<YAML::anchor_t, Anchored> anchors_;
  YAML::Mark start_;
};

/// " (YAML indents with spaces: line N starts with a tab)" when a line up to `line` is indented
/// with a tab, the usual cause of yaml-cpp's "illegal map value" and friends.
std::string tab_hint(std::string_view text, int line) {
  int n = 1;
  for (std::size_t at = 0; at < text.size() && (line <= 0 || n <= line); ++n) {
    const auto end = text.find('\n', at);
    const std::string_view l = text.substr(at, end == std::string_view::npos ? std::string_view::npos : end - at);
    const auto first = l.find_first_not_of(" \t");
    if (l.substr(0, first).find('\t') != std::string_view::npos && first != std::string_view::npos)
      return fmt::format(" (YAML indents with spaces, not tabs: line {} starts with a tab)", n);
    if (end == std::string_view::npos) break;
    at = end + 1;
  }
  return {};
}

}  // namespace

std::vector<Node> read_yaml(std::string_view text, std::size_t max_documents,
                            const std::function<void(Mark, std::string)>& add) {
  std::vector<Node> docs;
  // YAML is Unicode text: a byte that is not UTF-8 is located before the parser sees it.
  if (const auto bad = core::first_invalid_utf8(text)) {
    const std::string_view before = text.substr(0, *bad);
    const auto nl = before.rfind('\n');
    const int line = 1 + static_cast<int>(std::count(before.begin(), before.end(), '\n'));
    const int col = 1 + static_cast<int>(nl == std::string_view::npos ? *bad : *bad - nl - 1);
    add({line, col}, fmt::format("byte 0x{:02x} is not UTF-8: scenario and sweep files are UTF-8 text",
                                 static_cast<unsigned char>(text[*bad])));
    return {};
  }
  std::size_t nodes = 0;
  std::istringstream in{std::string(text)};
  try {
    YAML::Parser parser(in);
    TreeBuilder builder(nodes);
    std::optional<int> last_start;
    std::size_t with_content = 0;
    while (parser.HandleNextDocument(builder)) {
      Node doc = builder.take();
      // yaml-cpp 0.7 does not consume a token it cannot start a node with (a ',' outside [ ] or
      // { }): it hands out the same empty document for ever. A document that starts where the last
      // one did has made no progress.
      if (last_start && *last_start == builder.start().pos) {
        const auto pos = static_cast<std::size_t>(builder.start().pos);
        const char c = pos < text.size() ? text[pos] : ' ';
        add(mark_of(builder.start()), c == ',' ? "syntax error: unexpected ',' (a comma separates items only inside [ ] or { })"
                                               : fmt::format("syntax error: unexpected '{}'", c));
        return {};
      }
      last_start = builder.start().pos;
      const bool content = !doc.is_null();
      docs.push_back(std::move(doc));
      if (content && ++with_content >= max_documents) break;
    }
  } catch (const Stop& s) {
    add(s.at, s.message);
    return {};
  } catch (const YAML::Exception& e) {
    const Mark at = mark_of(e.mark);
    add(at, "syntax error: " + e.msg + tab_hint(text, at.line));
    return {};
  }
  return docs;
}

}  // namespace tillsim::scenario
