#pragma once

#include <pybind11/pybind11.h>

#include <string>

namespace hypark::python {

/// Whether `v` is a Python bool or numpy.bool_: a number to Python, but True
/// as a coordinate or a count is a mistake, not 1.
inline bool isBool(const pybind11::handle& v) {
  return PyBool_Check(v.ptr()) || std::string(pybind11::str(pybind11::type::of(v).attr("__name__"))) == "bool_";
}

/// A whole number: int or a numpy integer (what operator.index takes), not a bool.
inline bool isWholeNumber(const pybind11::handle& v) { return PyIndex_Check(v.ptr()) && !isBool(v); }

/// A real number: int, float or a numpy number (what float() takes without
/// parsing text), not a bool and not a complex.
inline bool isRealNumber(const pybind11::handle& v) {
  return (PyFloat_Check(v.ptr()) || isWholeNumber(v) || (PyNumber_Check(v.ptr()) && !PyComplex_Check(v.ptr()))) &&
         !isBool(v) && !PyUnicode_Check(v.ptr());
}

}  // namespace hypark::python
