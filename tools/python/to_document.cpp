#include "to_document.hpp"

#include <fmt/format.h>

namespace py = pybind11;

namespace tillsim::python {
namespace {

// A scenario nests four deep (fleet → entry → tractor → key); a sweep's range five. Anything
// deeper is refused before it can exhaust the stack.
constexpr int kMaxDepth = 32;

std::string child(const std::string& where, const std::string& name) { return where.empty() ? name : where + "." + name; }

scenario::Node scalar(scenario::Node::Type type, std::string text) {
  scenario::Node n;
  n.kind = scenario::Node::Kind::scalar;
  n.type = type;
  n.scalar = std::move(text);
  return n;
}

scenario::Node convert(py::handle v, const std::string& where, int depth) {
  using Type = scenario::Node::Type;
  if (depth > kMaxDepth) throw py::type_error(fmt::format("{}: nested deeper than {} levels", where.empty() ? "the dict" : where, kMaxDepth));
  if (v.is_none()) return {};
  // bool before int: Python's bool is an int.
  if (py::isinstance<py::bool_>(v)) return scalar(Type::boolean, v.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::str>(v)) return scalar(Type::string, v.cast<std::string>());
  if (py::isinstance<py::float_>(v)) return scalar(Type::real, py::repr(v).cast<std::string>());  // repr: shortest exact
  // int and NumPy's integers (which have __index__ but are not int).
  if (py::hasattr(v, "__index__")) return scalar(Type::integer, py::str(py::reinterpret_steal<py::object>(PyNumber_Index(v.ptr()))).cast<std::string>());
  if (py::hasattr(v, "__float__") && !py::isinstance<py::bytes>(v))
    return scalar(Type::real, py::repr(py::float_(py::reinterpret_borrow<py::object>(v))).cast<std::string>());
  if (py::isinstance<py::dict>(v)) {
    scenario::Node n;
    n.kind = scenario::Node::Kind::map;
    for (const auto item : py::reinterpret_borrow<py::dict>(v)) {
      scenario::MapEntry e;
      e.key = convert(item.first, where, depth + 1);
      const std::string name = e.key.is_scalar() ? e.key.scalar : std::string("?");
      e.value = convert(item.second, child(where, name), depth + 1);
      n.entries.push_back(std::move(e));
    }
    return n;
  }
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    scenario::Node n;
    n.kind = scenario::Node::Kind::sequence;
    std::size_t i = 0;
    for (const auto item : py::reinterpret_borrow<py::sequence>(v))
      n.items.push_back(convert(item, fmt::format("{}[{}]", where, i++), depth + 1));
    return n;
  }
  throw py::type_error(fmt::format("{}: a value must be a dict, list, tuple, str, int, float, bool or None (got {})",
                                   where.empty() ? "the dict" : where, py::str(py::type::handle_of(v).attr("__name__")).cast<std::string>()));
}

}  // namespace

scenario::Node to_document(py::handle value, const std::string& where) { return convert(value, where, 0); }

}  // namespace tillsim::python
