// Canonicalisation and the 135-d model features.
#include "common.h"
#include "sinc/features.h"
#include "sinc/model.h"

namespace sinc_py {

namespace {
sinc::RootVelocityFrame frame_named(const std::string& name) {
  return sinc::root_velocity_frame_from_name(name, "root_velocity");
}
}  // namespace

void bind_features(py::module_& mod) {
  mod.attr("FEATURE_DIM") = sinc::kFeatureDim;
  mod.def("canonicalize", [](const sinc::Motion& m) {
    py::gil_scoped_release release;
    m.validate("motion");
    return sinc::canonicalize(m);
  }, py::arg("motion"), "Heading of frame 0 turned to the reference direction, trajectory starting at the xy origin.");
  mod.def("motion_to_features", [](const sinc::Motion& m, const std::string& root_velocity) {
    const auto frame = frame_named(root_velocity);
    std::vector<float> f;
    {
      py::gil_scoped_release release;
      m.validate("motion");
      f = sinc::motion_to_features(m, frame);
    }
    return to_numpy(std::move(f), {m.frames(), sinc::kFeatureDim});
  }, py::arg("motion"), py::arg("root_velocity") = "world",
     "(T, 135) float32 model features of the canonicalised motion; the root velocity in the "
     "canonical world frame ('world') or each frame's heading frame ('heading').");
  mod.def("features_to_motion", [](const py::object& features, double fps, const std::string& root_velocity) {
    const auto frame = frame_named(root_velocity);
    auto f = require_array<float>(features, "features", {-1, sinc::kFeatureDim});
    if (!(fps > 0)) throw sinc::Error("fps: must be > 0");
    const float* data = f.data();
    const int frames = static_cast<int>(f.shape(0));
    py::gil_scoped_release release;
    return sinc::features_to_motion(data, frames, fps, frame);
  }, py::arg("features"), py::arg("fps"), py::arg("root_velocity") = "world", "Inverse of motion_to_features.");
}

}  // namespace sinc_py
