// Helpers shared by the io binding files: path arguments and methods added to sinc.Motion.
#pragma once
#include <string>
#include <utility>

#include "common.h"

namespace sinc_py {

// Attaches a C++ function as a method of the already registered Motion class.
template <typename F, typename... Extra>
void add_motion_method(py::module_& mod, const char* name, F&& f, const Extra&... extra) {
  auto cls = py::reinterpret_borrow<py::object>(mod.attr("Motion"));
  cls.attr(name) = py::cpp_function(std::forward<F>(f), py::name(name), py::is_method(cls),
                                    py::sibling(py::getattr(cls, name, py::none())), extra...);
}

// str or os.PathLike -> std::string.
inline std::string path_arg(const py::object& p) {
  return py::str(py::module_::import("os").attr("fspath")(p)).cast<std::string>();
}

}  // namespace sinc_py
