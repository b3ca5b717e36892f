#pragma once
// Python values as the scenario readers' document tree: a dict is a map, a list or tuple a
// sequence, and each scalar keeps its Python type (str, int, float, bool), so that a key takes only
// its own type, as the schema says. NumPy's arrays are lists and its scalars (and 0-d arrays) their
// Python numbers.

#include <string>

#include <pybind11/pybind11.h>

#include "tillsim/scenario/document.hpp"

namespace tillsim::python {

/// The tree of `value`; throws pybind11::type_error for a value no key can take (an object, a set,
/// a complex number), naming where it is ("fleet[0].tractor") and the value's type, and for nesting
/// deeper than any scenario's; a ValueError for a str that UTF-8 cannot hold (a lone surrogate).
[[nodiscard]] scenario::Node to_document(pybind11::handle value, const std::string& where = "");

/// A Python type's name as a message names it: "float", "numpy.complex128".
[[nodiscard]] std::string type_name(pybind11::handle value);

/// The UTF-8 of a str; a ValueError "WHERE: the WHAT holds a lone surrogate (U+DCFF at 3), ..."
/// for one UTF-8 cannot hold.
[[nodiscard]] std::string utf8_of(pybind11::handle str, const std::string& where, const char* what = "str");

}  // namespace tillsim::python
