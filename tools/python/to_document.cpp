#include "to_document.hpp"

#include <fmt/format.h>

namespace py = pybind11;

namespace tillsim::python {

std::string type_name(py::handle value) {
  const py::handle type = py::type::handle_of(value);
  const auto name = py::str(type.attr("__qualname__")).cast<std::string>();
  const auto module = py::str(type.attr("__module__")).cast<std::string>();
  return module == "builtins" ? name : module + "." + name;
}

std::string utf8_of(py::handle str, const std::string& where, const char* what) {
  Py_ssize_t size = 0;
  if (const char* bytes = PyUnicode_AsUTF8AndSize(str.ptr(), &size)) return {bytes, static_cast<std::size_t>(size)};
  PyErr_Clear();  // the UnicodeEncodeError, said again with the place
  const Py_ssize_t n = PyUnicode_GetLength(str.ptr());
  Py_ssize_t at = 0;
  while (at < n && !(PyUnicode_ReadChar(str.ptr(), at) >= 0xD800 && PyUnicode_ReadChar(str.ptr(), at) <= 0xDFFF)) ++at;
  const auto c = at < n ? PyUnicode_ReadChar(str.ptr(), at) : 0;
  throw py::value_error(fmt::format("{}: the {} holds a lone surrogate (U+{:04X} at {}), which UTF-8 cannot hold", where, what, c, at));
}

namespace {

// A scenario nests four deep (fleet → entry → tractor → key); a sweep's range five. Anything
// deeper is refused before it can exhaust the stack.
constexpr int kMaxDepth = 32;

std::string child(const std::string& where, const std::string& name) { return where.empty() ? name : where + "." + name; }
std::string place(const std::string& where) { return where.empty() ? "the dict" : where; }

scenario::Node scalar(scenario::Node::Type type, std::string text) {
  scenario::Node n;
  n.kind = scenario::Node::Kind::scalar;
  n.type = type;
  n.scalar = std::move(text);
  return n;
}

[[noreturn]] void refuse_type(const std::string& where, const std::string& named) {
  throw py::type_error(fmt::format("{}: a value must be a dict, list, tuple, str, int, float, bool, None, or a NumPy array or "
                                   "number (got {})",
                                   place(where), named));
}

/// str(x) as UTF-8, whatever it holds (a lone surrogate is shown escaped).
std::string shown_str(py::handle x) {
  const py::str s(x);
  const auto bytes = py::reinterpret_steal<py::bytes>(PyUnicode_AsEncodedString(s.ptr(), "utf-8", "backslashreplace"));
  if (!bytes) throw py::error_already_set();
  return bytes.cast<std::string>();
}

/// The current Python error (from a value's own __index__ or __float__) as a TypeError that names
/// the place, with it as the cause.
[[noreturn]] void refuse_number(py::handle v, const std::string& where) {
  py::error_already_set why;
  const auto message = fmt::format("{}: a {} could not be read as a number: {}", place(where), type_name(v), shown_str(why.value()));
  py::raise_from(why, PyExc_TypeError, message.c_str());
  throw py::error_already_set();
}

scenario::Node real(double x) { return scalar(scenario::Node::Type::real, py::repr(py::float_(x)).cast<std::string>()); }  // repr: shortest exact

/// An int's decimal text; Python prints no int of more than sys.get_int_max_str_digits() digits,
/// and no key takes one.
scenario::Node integer(const py::handle exact_int, const std::string& where) {
  PyObject* text = PyObject_Str(exact_int.ptr());
  if (!text) {
    py::error_already_set why;
    const auto bits = py::reinterpret_borrow<py::object>(exact_int).attr("bit_length")().cast<long long>();
    const auto message = fmt::format("{}: an int of {} bits, too long to print, is beyond every key's range", place(where), bits);
    py::raise_from(why, PyExc_ValueError, message.c_str());
    throw py::error_already_set();
  }
  return scalar(scenario::Node::Type::integer, py::reinterpret_steal<py::str>(text).cast<std::string>());
}

class Converter {
 public:
  Converter() {
    // NumPy's types, when NumPy is loaded (a value can be NumPy's only if it is).
    if (PyObject* np = PyImport_GetModule(py::str("numpy").ptr())) {
      const auto numpy = py::reinterpret_steal<py::object>(np);
      ndarray_ = numpy.attr("ndarray");
      generic_ = numpy.attr("generic");
    } else if (PyErr_Occurred()) {
      throw py::error_already_set();
    }
  }

  scenario::Node convert(py::handle v, const std::string& where, int depth) const {
    using Type = scenario::Node::Type;
    if (depth > kMaxDepth) throw py::type_error(fmt::format("{}: nested deeper than {} levels", place(where), kMaxDepth));
    if (v.is_none()) return {};
    // bool before int: Python's bool is an int.
    if (PyBool_Check(v.ptr())) return scalar(Type::boolean, v.ptr() == Py_True ? "true" : "false");
    if (ndarray_ && (py::isinstance(v, ndarray_) || py::isinstance(v, generic_))) return numpy_value(v, where, depth);
    if (PyUnicode_Check(v.ptr())) return scalar(Type::string, utf8_of(v, place(where)));
    if (PyFloat_Check(v.ptr())) return real(PyFloat_AsDouble(v.ptr()));
    if (PyLong_Check(v.ptr())) return integer(py::reinterpret_steal<py::object>(PyNumber_Index(v.ptr())), where);
    if (py::isinstance<py::dict>(v)) {
      scenario::Node n;
      n.kind = scenario::Node::Kind::map;
      for (const auto item : py::reinterpret_borrow<py::dict>(v)) {
        scenario::MapEntry e;
        e.key = PyUnicode_Check(item.first.ptr()) ? scalar(Type::string, utf8_of(item.first, place(where), "key"))
                                                  : convert(item.first, where, depth + 1);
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
    // Numbers of other libraries: an integer type has __index__, a real one __float__ (Decimal,
    // Fraction). bytes is refused: it is no number, whatever its methods.
    if (PyIndex_Check(v.ptr())) {
      PyObject* i = PyNumber_Index(v.ptr());
      if (!i) refuse_number(v, where);
      return integer(py::reinterpret_steal<py::object>(i), where);
    }
    if (Py_TYPE(v.ptr())->tp_as_number && Py_TYPE(v.ptr())->tp_as_number->nb_float && !PyBytes_Check(v.ptr())) {
      const double x = PyFloat_AsDouble(v.ptr());
      if (x == -1.0 && PyErr_Occurred()) refuse_number(v, where);
      return real(x);
    }
    refuse_type(where, type_name(v));
  }

 private:
  /// A NumPy array is the list of its elements, a NumPy scalar or 0-d array its Python value; of
  /// NumPy's kinds, booleans, integers, reals, text and objects (converted one by one) are taken:
  /// a complex number would lose its imaginary part, a date or bytes stand for no number.
  scenario::Node numpy_value(py::handle v, const std::string& where, int depth) const {
    const py::object dtype = v.attr("dtype");
    const auto kind = py::str(dtype.attr("kind")).cast<std::string>();
    const bool array = py::isinstance(v, ndarray_);
    if (kind.size() != 1 || std::string_view("biufUO").find(kind[0]) == std::string_view::npos)
      refuse_type(where, array ? "numpy.ndarray of " + py::str(dtype.attr("name")).cast<std::string>() : type_name(v));
    // One level deeper each time: a NumPy object holding itself stops at the nesting bound.
    if (array && v.attr("ndim").cast<int>() > 0) return convert(v.attr("tolist")(), where, depth + 1);
    // A real as a double (a long double's item() is itself, not a Python float).
    if (kind == "f") {
      const double x = PyFloat_AsDouble(v.ptr());
      if (x == -1.0 && PyErr_Occurred()) refuse_number(v, where);
      return real(x);
    }
    return convert(v.attr("item")(), where, depth + 1);
  }

  py::object ndarray_, generic_;
};

}  // namespace

scenario::Node to_document(py::handle value, const std::string& where) { return Converter().convert(value, where, 0); }

}  // namespace tillsim::python
