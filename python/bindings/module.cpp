// sinc._native: pybind11 bindings of the C++ core, one bind_<header>() per binding file.
// Errors: sinc::Error becomes sinc.SincError, a ValueError (bad input, corrupt files, bad text).
#include <pybind11/pybind11.h>

#include "sinc/error.h"

namespace py = pybind11;

// Registration functions of parts of the core that may land later (model, labeler, ...) are
// weak: a binding file that is not compiled in leaves its function null and its names absent,
// so the Python layer can say "not available yet" instead of the module failing to link.
#define SINC_BIND(name) void name(py::module_&)
#define SINC_BIND_OPTIONAL(name) __attribute__((weak)) void name(py::module_&)

namespace sinc_py {
SINC_BIND(bind_log);
SINC_BIND(bind_paths);
SINC_BIND(bind_skeleton);
SINC_BIND(bind_parts);
SINC_BIND(bind_rotations);
SINC_BIND(bind_motion);
SINC_BIND(bind_kinematics);
SINC_BIND(bind_armature);
SINC_BIND(bind_features);
SINC_BIND(bind_text);
SINC_BIND(bind_resample);
SINC_BIND_OPTIONAL(bind_io_npz);
SINC_BIND_OPTIONAL(bind_io_bvh);
SINC_BIND_OPTIONAL(bind_load);
SINC_BIND_OPTIONAL(bind_labeler);
SINC_BIND_OPTIONAL(bind_compose);
SINC_BIND_OPTIONAL(bind_render);
SINC_BIND_OPTIONAL(bind_dataset);
SINC_BIND_OPTIONAL(bind_model);
}  // namespace sinc_py

PYBIND11_MODULE(_native, m) {
  m.doc() = "Native core of SINC (C++17, Eigen, LibTorch). Use the `sinc` package, not this module.";
  py::register_exception<sinc::Error>(m, "SincError", PyExc_ValueError);
  using namespace sinc_py;
  bind_log(m);
  bind_paths(m);
  bind_skeleton(m);
  bind_parts(m);
  bind_rotations(m);
  bind_motion(m);  // before every binding that takes or returns Motion
  bind_kinematics(m);
  bind_armature(m);
  bind_resample(m);
  bind_features(m);
  bind_text(m);
  py::list available;
  for (auto [name, fn] : {std::pair{"io_npz", bind_io_npz}, {"io_bvh", bind_io_bvh}, {"load", bind_load},
                          {"labeler", bind_labeler}, {"compose", bind_compose},
                          {"render", bind_render}, {"dataset", bind_dataset}, {"model", bind_model}}) {
    if (fn == nullptr) continue;
    fn(m);
    available.append(name);
  }
  m.attr("AVAILABLE") = available;
}
