// AMASS-style .npz: load_npz, save_npz, Motion.save_npz.
#include "io_common.h"
#include "sinc/io_npz.h"

namespace sinc_py {

void bind_io_npz(py::module_& mod) {
  mod.def("load_npz", [](const py::object& path) {
    const std::string p = path_arg(path);
    py::gil_scoped_release release;
    return sinc::load_npz(p);
  }, py::arg("path"), "Reads an AMASS-style .npz (poses (T, >=66), trans (T, 3), mocap_framerate).");
  mod.def("save_npz", [](const sinc::Motion& m, const py::object& path) {
    const std::string p = path_arg(path);
    py::gil_scoped_release release;
    sinc::save_npz(m, p);
  }, py::arg("motion"), py::arg("path"), "Writes an AMASS-style .npz.");
  add_motion_method(mod, "save_npz", [](const sinc::Motion& m, const py::object& path) {
    const std::string p = path_arg(path);
    py::gil_scoped_release release;
    sinc::save_npz(m, p);
  }, py::arg("path"), "Writes this motion as an AMASS-style .npz.");
}

}  // namespace sinc_py
