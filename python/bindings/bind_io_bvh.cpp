// BVH on the SMPL skeleton: save_bvh, bvh_text, Motion.save_bvh (reading is in bind_load.cpp).
#include "io_common.h"
#include "sinc/io_bvh.h"

namespace sinc_py {

void bind_io_bvh(py::module_& mod) {
  mod.def("save_bvh", [](const sinc::Motion& m, const py::object& path) {
    const std::string p = path_arg(path);
    py::gil_scoped_release release;
    sinc::save_bvh(m, p);
  }, py::arg("motion"), py::arg("path"), "Writes a BVH on the SMPL skeleton (position channels on the root only).");
  mod.def("bvh_text", [](const sinc::Motion& m) {
    py::gil_scoped_release release;
    return sinc::bvh_write_text(m);
  }, py::arg("motion"), "The BVH text save_bvh would write.");
  add_motion_method(mod, "save_bvh", [](const sinc::Motion& m, const py::object& path) {
    const std::string p = path_arg(path);
    py::gil_scoped_release release;
    sinc::save_bvh(m, p);
  }, py::arg("path"), "Writes this motion as BVH on the SMPL skeleton.");
}

}  // namespace sinc_py
