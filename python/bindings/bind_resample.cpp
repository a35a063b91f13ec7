// Frame-rate conversion: resample(), Motion.resample().
#include "common.h"
#include "sinc/resample.h"

namespace sinc_py {

void bind_resample(py::module_& mod) {
  auto motion = py::reinterpret_borrow<py::object>(mod.attr("Motion"));
  auto resample = [](const sinc::Motion& m, double fps) {
    if (!(fps > 0) || fps > 1000) throw sinc::Error("fps: must be in (0, 1000], got " + std::to_string(fps));
    py::gil_scoped_release release;
    m.validate("motion");
    return sinc::resample(m, fps);
  };
  mod.def("resample", resample, py::arg("motion"), py::arg("fps"),
          "The motion at another frame rate (slerp rotations, lerp translation), same duration.");
  motion.attr("resample") = py::cpp_function(resample, py::name("resample"), py::is_method(motion), py::arg("fps"),
                                             "This motion at another frame rate, same duration.");
}

}  // namespace sinc_py
