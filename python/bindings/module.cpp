// sinc._native: pybind11 bindings of the C++ core, one bind_<header>() per binding file.
// Errors: sinc::Error becomes sinc.SincError, a ValueError (bad input, corrupt files, bad text).
#include <pybind11/pybind11.h>

#include "sinc/error.h"

namespace py = pybind11;

#define SINC_BIND(name) void name(py::module_&)

namespace sinc_py {
SINC_BIND(bind_log);
SINC_BIND(bind_paths);
SINC_BIND(bind_skeleton);
SINC_BIND(bind_parts);
SINC_BIND(bind_rotations);
SINC_BIND(bind_motion);
SINC_BIND(bind_kinematics);
SINC_BIND(bind_gait);
SINC_BIND(bind_armature);
SINC_BIND(bind_features);
SINC_BIND(bind_text);
SINC_BIND(bind_resample);
SINC_BIND(bind_io_npz);
SINC_BIND(bind_io_bvh);
SINC_BIND(bind_load);
SINC_BIND(bind_labeler);
SINC_BIND(bind_compose);
SINC_BIND(bind_render);
SINC_BIND(bind_dataset);
SINC_BIND(bind_model);
SINC_BIND(bind_timeline);
SINC_BIND(bind_rig_retarget);
SINC_BIND(bind_character);
SINC_BIND(bind_control);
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
  bind_gait(m);
  bind_armature(m);
  bind_resample(m);
  bind_features(m);
  bind_text(m);
  bind_io_npz(m);
  bind_io_bvh(m);
  bind_load(m);
  bind_labeler(m);
  bind_compose(m);
  bind_render(m);
  bind_dataset(m);
  bind_model(m);
  bind_timeline(m);
  bind_rig_retarget(m);
  bind_character(m);
  bind_control(m);
}
