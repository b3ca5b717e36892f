#pragma once
// Python values as the scenario readers' document tree: a dict is a map, a list or tuple a
// sequence, and each scalar keeps its Python type (str, int, float, bool), so that a key takes only
// its own type, as the schema says.

#include <string>

#include <pybind11/pybind11.h>

#include "tillsim/scenario/document.hpp"

namespace tillsim::python {

/// The tree of `value`; throws pybind11::type_error for a value no key can take (an object, a set),
/// naming where it is ("fleet[0].tractor"), and for nesting deeper than any scenario's.
[[nodiscard]] scenario::Node to_document(pybind11::handle value, const std::string& where = "");

}  // namespace tillsim::python
