// Harness: a scenario as a typed front end (the Python module's scenario_from_dict) gives it: the
// input's bytes choose a nested tree of maps, sequences and typed scalars (strings, integers,
// reals, booleans, nulls) whose keys are the schema's own names, mostly in the right places and of
// every type; the tree is loaded with load_document and, when it loads, run.
#include <array>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "fuzz_support.hpp"

namespace {

using tillsim::scenario::Node;

/// The bytes of the input, read one choice at a time; zeros once they run out.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t next() { return at_ < size_ ? data_[at_++] : 0; }
  [[nodiscard]] bool done() const { return at_ >= size_; }
  template <class T>
  T raw() {
    std::array<std::uint8_t, sizeof(T)> b{};
    for (std::size_t i = 0; i < b.size(); ++i) b[i] = next();
    T v{};
    std::memcpy(&v, b.data(), sizeof(T));
    return v;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

/// The schema's key paths (flatten lists every key of a default scenario) split into sections and
/// names, and the names and values a key may take.
struct Words {
  std::vector<std::string> paths;
  std::vector<std::string> texts{"mixed", "back", "semi_continuous", "continuous", "best", "omega", "u", "v", "figure8",
                                 "paper", "kinematic", "report", "error", "off", "rotary_tiller", "plow", "residuals",
                                 "normal", "balanced", "round_robin", "", "7", "0.7", "abc", "é", "\n"};
  Words() {
    for (const auto& kv : tillsim::scenario::flatten(tillsim::scenario::Scenario{})) paths.push_back(kv.key_path);
    paths.emplace_back("fleet");
    paths.emplace_back("time_model.stochastic.replications");
    paths.emplace_back("field.boundary_m");
  }
};

const Words& words() {
  static const Words w;
  return w;
}

Node scalar(Node::Type type, std::string text) {
  Node n;
  n.kind = Node::Kind::scalar;
  n.type = type;
  n.scalar = std::move(text);
  return n;
}

Node value(Bytes& b, int depth);

/// A map whose keys are schema paths placed at their section (mostly), or stray names.
Node map(Bytes& b, int depth, const std::string& section) {
  Node n;
  n.kind = Node::Kind::map;
  const int entries = b.next() % 6;
  for (int i = 0; i < entries && !b.done(); ++i) {
    const auto& paths = words().paths;
    std::string name = paths[b.next() % paths.size()];
    if (!section.empty() && name.rfind(section + ".", 0) == 0) name = name.substr(section.size() + 1);
    const auto dot = name.find('.');
    const std::uint8_t how = b.next();
    tillsim::scenario::MapEntry e;
    if (dot != std::string::npos && how % 4 != 0) {  // the section, with the key under it
      e.key = scalar(Node::Type::string, name.substr(0, dot));
      const std::string sub = section.empty() ? name.substr(0, dot) : section + "." + name.substr(0, dot);
      e.value = map(b, depth + 1, sub);
    } else {
      e.key = how % 16 == 1 ? scalar(Node::Type::integer, "3") : scalar(Node::Type::string, name);
      e.value = value(b, depth + 1);
    }
    n.entries.push_back(std::move(e));
  }
  return n;
}

Node value(Bytes& b, int depth) {
  const std::uint8_t kind = depth > 6 ? b.next() % 5 : b.next() % 8;
  switch (kind) {
    case 0: return scalar(Node::Type::integer, fmt::format("{}", static_cast<std::int64_t>(b.raw<std::int32_t>()) * (b.next() % 2 ? 1 : 1000003)));
    case 1: {
      const double v = b.raw<double>();
      return scalar(Node::Type::real, fmt::format("{}", v));  // shortest exact, as Python's repr
    }
    case 2: return scalar(Node::Type::string, words().texts[b.next() % words().texts.size()]);
    case 3: return scalar(Node::Type::boolean, b.next() % 2 ? "true" : "false");
    case 4: return Node{};
    case 5: {
      Node n;
      n.kind = Node::Kind::sequence;
      const int items = b.next() % 5;
      for (int i = 0; i < items && !b.done(); ++i) n.items.push_back(value(b, depth + 1));
      return n;
    }
    case 6: return scalar(Node::Type::integer, fmt::format("{}", b.next() % 8));  // small whole numbers: counts, seeds
    default: return map(b, depth + 1, "");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tillsim;
  if (size > fuzz::kMaxInputBytes) return 0;
  Bytes b(data, size);
  Node root = map(b, 0, "");
  if (b.next() % 8 != 0) {  // mostly a scenario of schema 1, so the walk goes past the first check
    scenario::MapEntry version;
    version.key = scalar(Node::Type::string, "schema_version");
    version.value = scalar(Node::Type::integer, "1");
    root.entries.insert(root.entries.begin(), std::move(version));
  }
  fuzz::expect_documented_errors([&] {
    const scenario::Scenario s = scenario::load_document(root, "<dict>");
    fuzz::run_scenario(s, "<dict>");
  });
  return 0;
}
