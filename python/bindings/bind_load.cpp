// Motion files of any known skeleton -> SMPL: load_bvh, load_amc, load_motion.
#include "io_common.h"
#include "sinc/load.h"

namespace sinc_py {

void bind_load(py::module_& mod) {
  mod.def("load_bvh", [](const py::object& path, double fps) {
    if (fps < 0) throw sinc::Error("fps: must be >= 0 (0 keeps the file's rate)");
    const std::string p = path_arg(path);
    py::gil_scoped_release release;
    return sinc::load_bvh_smpl(p, fps);
  }, py::arg("path"), py::arg("fps") = 0.0,
     "Reads a BVH: our SMPL skeleton converts directly, known mocap skeletons (Bandai-Namco, CMU CC_Base)\n"
     "are retargeted to SMPL-22. fps > 0 resamples; 0 keeps the file's rate.");
  mod.def("load_amc", [](const py::object& amc, const py::object& asf, double fps, double source_fps) {
    const std::string amc_path = path_arg(amc);
    const std::string asf_path = asf.is_none() ? sinc::find_asf_for_amc(amc_path) : path_arg(asf);
    py::gil_scoped_release release;
    return sinc::load_amc_smpl(asf_path, amc_path, fps, source_fps);
  }, py::arg("amc"), py::arg("asf") = py::none(), py::arg("fps") = 0.0, py::arg("source_fps") = 120.0,
     "Reads an ASF/AMC take (HDM05) retargeted to SMPL-22; the .asf is found beside the .amc when not given.");
  mod.def("load_motion", [](const py::object& path) {
    const std::string p = path_arg(path);
    py::gil_scoped_release release;
    return sinc::load_motion_file(p);
  }, py::arg("path"), "Any motion file by extension: .npz, .bvh or .amc.");
}

}  // namespace sinc_py
