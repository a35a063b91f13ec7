// Forward kinematics: world joint positions of a motion (Motion.joints()).
#include "sinc/kinematics.h"

#include "common.h"

namespace sinc_py {

namespace {

py::array_t<double> joints_of(const sinc::Motion& m, int joints) {
  if (joints != 22 && joints != 24) throw sinc::Error("joints: must be 22 or 24, got " + std::to_string(joints));
  std::vector<sinc::Vec3> pos;
  {
    py::gil_scoped_release release;
    m.validate("motion");
    pos = sinc::forward_kinematics(m, joints);
  }
  std::vector<double> flat(pos.size() * 3);
  for (size_t i = 0; i < pos.size(); ++i)
    for (int k = 0; k < 3; ++k) flat[i * 3 + k] = pos[i][k];
  return to_numpy(std::move(flat), {m.frames(), joints, 3});
}

}  // namespace

void bind_kinematics(py::module_& mod) {
  auto motion = py::reinterpret_borrow<py::object>(mod.attr("Motion"));
  motion.attr("joints") = py::cpp_function(&joints_of, py::name("joints"), py::is_method(motion),
                                           py::sibling(py::getattr(motion, "joints", py::none())),
                                           py::arg("joints") = 22,
                                           "(T, joints, 3) world joint positions (Z up, metres) by forward kinematics.");
  mod.def("forward_kinematics", &joints_of, py::arg("motion"), py::arg("joints") = 22,
          "(T, joints, 3) world joint positions (Z up, metres); joints is 22 or 24.");
}

}  // namespace sinc_py
