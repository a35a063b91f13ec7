// Rotation conversions over arrays of rotations (the add-on and users never do this maths in Python).
#include "sinc/rotations.h"

#include "common.h"

namespace sinc_py {

namespace {

template <typename F>
py::array_t<double> map_rows(const py::object& in, const std::string& name, int in_dim, int out_dim, F f,
                             std::vector<py::ssize_t> out_tail) {
  CArray<double> a = CArray<double>::ensure(in);
  if (!a || a.ndim() < 1 || a.shape(a.ndim() - 1) != in_dim)
    throw sinc::Error(name + ": expected an array whose last dimension is " + std::to_string(in_dim));
  const py::ssize_t n = a.size() / in_dim;
  std::vector<double> out(static_cast<size_t>(n) * out_dim);
  const double* src = a.data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < n; ++i) f(src + i * in_dim, out.data() + i * out_dim);
  }
  std::vector<py::ssize_t> shape(a.shape(), a.shape() + a.ndim() - 1);
  shape.insert(shape.end(), out_tail.begin(), out_tail.end());
  return to_numpy(std::move(out), shape);
}

}  // namespace

void bind_rotations(py::module_& mod) {
  mod.def("axis_angle_to_quat", [](const py::object& aa) {
    return map_rows(aa, "axis_angle", 3, 4, [](const double* s, double* d) {
      const sinc::Quat q = sinc::axis_angle_to_quat(sinc::Vec3(s[0], s[1], s[2]));
      d[0] = q.w(); d[1] = q.x(); d[2] = q.y(); d[3] = q.z();
    }, {4});
  }, py::arg("axis_angle"), "(..., 3) axis-angle -> (..., 4) unit quaternions (w, x, y, z).");
  mod.def("quat_to_axis_angle", [](const py::object& q) {
    return map_rows(q, "quaternion", 4, 3, [](const double* s, double* d) {
      const sinc::Vec3 v = sinc::quat_to_axis_angle(sinc::Quat(s[0], s[1], s[2], s[3]));
      d[0] = v.x(); d[1] = v.y(); d[2] = v.z();
    }, {3});
  }, py::arg("quaternion"), "(..., 4) quaternions (w, x, y, z) -> (..., 3) axis-angle.");
  mod.def("axis_angle_to_matrix", [](const py::object& aa) {
    return map_rows(aa, "axis_angle", 3, 9, [](const double* s, double* d) {
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> out(d);
      out = sinc::axis_angle_to_matrix(sinc::Vec3(s[0], s[1], s[2]));
    }, {3, 3});
  }, py::arg("axis_angle"), "(..., 3) axis-angle -> (..., 3, 3) rotation matrices.");
}

}  // namespace sinc_py
