// Shared helpers of the binding files: numpy in (checked, C-contiguous, forced dtype) and
// numpy out (zero-copy: the array owns the moved std::vector through a capsule).
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "sinc/error.h"

namespace sinc_py {

namespace py = pybind11;

template <typename T>
using CArray = py::array_t<T, py::array::c_style | py::array::forcecast>;

// "(T, 22, 3)"-style text of a shape; -1 means any size.
inline std::string shape_text(const std::vector<py::ssize_t>& shape) {
  std::string s = "(";
  for (size_t i = 0; i < shape.size(); ++i) {
    s += shape[i] < 0 ? std::string(i == 0 ? "T" : "N") : std::to_string(shape[i]);
    if (i + 1 < shape.size()) s += ", ";
  }
  return s + (shape.size() == 1 ? ",)" : ")");
}

// Converts obj to a C-contiguous array of T and checks its shape against `expected`
// (-1 = any size). Throws sinc::Error naming the argument, so Python sees sinc.SincError.
template <typename T>
CArray<T> require_array(const py::handle& obj, const std::string& name, const std::vector<py::ssize_t>& expected) {
  CArray<T> a;
  try {
    a = CArray<T>::ensure(obj);
  } catch (const py::error_already_set&) {
    a = CArray<T>();
  }
  if (!a) throw sinc::Error(name + ": expected a numeric array of shape " + shape_text(expected));
  bool ok = a.ndim() == static_cast<py::ssize_t>(expected.size());
  for (size_t i = 0; ok && i < expected.size(); ++i) ok = expected[i] < 0 || a.shape(i) == expected[i];
  if (!ok) {
    std::string got = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) got += std::to_string(a.shape(i)) + (i + 1 < a.ndim() ? ", " : "");
    throw sinc::Error(name + ": expected shape " + shape_text(expected) + ", got " + got + (a.ndim() == 1 ? ",)" : ")"));
  }
  return a;
}

// Moves v into a numpy array of the given shape without copying.
template <typename T>
py::array_t<T> to_numpy(std::vector<T>&& v, const std::vector<py::ssize_t>& shape) {
  auto* owned = new std::vector<T>(std::move(v));
  py::capsule free_when_done(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(shape, owned->data(), free_when_done);
}

}  // namespace sinc_py
