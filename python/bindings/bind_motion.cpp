// sinc.Motion: the native motion, with numpy views of poses (T, J, 3) and trans (T, 3).
#include "sinc/motion.h"

#include <cstring>

#include "common.h"
#include "sinc/skeleton.h"

namespace sinc_py {

using sinc::Motion;

namespace {

// Accepts (T, J, 3) or AMASS-flat (T, J*3) axis-angle poses, J in {22, 24}.
void set_poses(Motion& m, const py::handle& obj, bool allow_new_length) {
  CArray<double> a = CArray<double>::ensure(obj);
  if (!a) throw sinc::Error("poses: expected a numeric array of shape (T, 22, 3) or (T, 24, 3)");
  int joints = 0;
  if (a.ndim() == 3 && a.shape(2) == 3) joints = static_cast<int>(a.shape(1));
  else if (a.ndim() == 2 && a.shape(1) % 3 == 0) joints = static_cast<int>(a.shape(1) / 3);
  if (joints != sinc::kNumBodyJoints && joints != sinc::kNumSmplJoints)
    throw sinc::Error("poses: expected shape (T, 22, 3) or (T, 24, 3) (or flat (T, 66) / (T, 72))");
  const int frames = static_cast<int>(a.shape(0));
  if (!allow_new_length && frames != m.frames())
    throw sinc::Error("poses: has " + std::to_string(frames) + " frames but trans has " + std::to_string(m.frames()) +
                      "; build a new Motion to change the length");
  m.num_joints = joints;
  m.poses.assign(a.data(), a.data() + a.size());
}

void set_trans(Motion& m, const py::handle& obj, bool allow_new_length) {
  CArray<double> a = require_array<double>(obj, "trans", {-1, 3});
  if (!allow_new_length && a.shape(0) != m.frames())
    throw sinc::Error("trans: has " + std::to_string(a.shape(0)) + " frames but poses has " +
                      std::to_string(m.frames()) + "; build a new Motion to change the length");
  m.trans.assign(a.data(), a.data() + a.size());
}

py::array_t<double> poses_array(const Motion& m) {
  // A copy: a view would dangle once the Motion is resized or freed.
  std::vector<double> copy = m.poses;
  return to_numpy(std::move(copy), {m.frames(), m.num_joints, 3});
}

}  // namespace

void bind_motion(py::module_& mod) {
  py::class_<Motion>(mod, "Motion", py::dynamic_attr(), R"doc(
A motion on the SMPL skeleton (Z-up world, metres).

poses: (T, J, 3) axis-angle local joint rotations, J = 22 body joints or 24 with hands,
       SMPL joint order; joint 0 is the global orientation (AMASS convention).
trans: (T, 3) root translation; the pelvis world position equals trans.
fps:   frames per second.
Arrays read from a Motion are copies; assign to poses/trans to change it.
Other attributes may be set freely (generate() sets `text`, compose() reads it).
)doc")
      .def(py::init([](const py::object& poses, const py::object& trans, double fps) {
             Motion m;
             m.fps = fps;
             set_poses(m, poses, true);
             set_trans(m, trans, true);
             const size_t pose_frames = m.poses.size() / (static_cast<size_t>(m.num_joints) * 3);
             if (pose_frames != static_cast<size_t>(m.frames()))
               throw sinc::Error("trans: has " + std::to_string(m.frames()) + " frames but poses has " + std::to_string(pose_frames));
             if (m.frames() < 1) throw sinc::Error("poses: need at least one frame");
             if (!(fps > 0) || fps > 10000) throw sinc::Error("fps: must be in (0, 10000], got " + std::to_string(fps));
             m.validate("Motion");
             return m;
           }),
           py::arg("poses"), py::arg("trans"), py::arg("fps") = 20.0,
           "Builds a motion from poses (T, J, 3) or (T, J*3), trans (T, 3) and fps; checks sizes and values.")
      .def_static("rest", [](int frames, double fps, int joints) {
            if (frames < 1) throw sinc::Error("frames: must be >= 1");
            if (joints != 22 && joints != 24) throw sinc::Error("joints: must be 22 or 24");
            Motion m(frames, fps, joints);
            m.validate("Motion.rest");
            return m;
          }, py::arg("frames"), py::arg("fps") = 20.0, py::arg("joints") = 22,
          "A motion of identity rotations and zero translation.")
      .def_property("poses", &poses_array,
                    [](Motion& m, const py::object& v) { Motion copy = m; set_poses(copy, v, false); copy.validate("poses"); m = std::move(copy); },
                    "(T, J, 3) float64 axis-angle rotations (a copy).")
      .def_property("trans",
                    [](const Motion& m) { std::vector<double> c = m.trans; return to_numpy(std::move(c), {m.frames(), 3}); },
                    [](Motion& m, const py::object& v) { Motion copy = m; set_trans(copy, v, false); copy.validate("trans"); m = std::move(copy); },
                    "(T, 3) float64 root translation in metres (a copy).")
      .def_property("fps", [](const Motion& m) { return m.fps; },
                    [](Motion& m, double fps) {
                      if (!(fps > 0) || fps > 10000) throw sinc::Error("fps: must be in (0, 10000], got " + std::to_string(fps));
                      m.fps = fps;
                    }, "Frames per second.")
      .def_property_readonly("frames", &Motion::frames, "Number of frames T.")
      .def_property_readonly("num_joints", [](const Motion& m) { return m.num_joints; }, "22 or 24.")
      .def_property_readonly("seconds", &Motion::seconds, "Duration: frames / fps.")
      .def("__len__", &Motion::frames)
      .def("validate", [](const Motion& m) { m.validate("Motion"); }, "Raises SincError when sizes or values are invalid.")
      .def("slice", [](const Motion& m, int begin, int end) {
             if (begin < 0 || end > m.frames() || begin >= end)
               throw sinc::Error("slice: need 0 <= begin < end <= " + std::to_string(m.frames()));
             return m.slice(begin, end);
           }, py::arg("begin"), py::arg("end"), "Frames [begin, end) as a new Motion.")
      .def("with_joints", [](const Motion& m, int n) {
             if (n != 22 && n != 24) throw sinc::Error("with_joints: n must be 22 or 24");
             return m.with_joints(n);
           }, py::arg("n"), "The same motion with 22 or 24 joints (added hands are identity).")
      .def("copy", [](const Motion& m) { return Motion(m); })
      .def("__copy__", [](const Motion& m) { return Motion(m); })
      .def("__deepcopy__", [](const Motion& m, py::dict) { return Motion(m); }, py::arg("memo"))
      .def(py::pickle(
          [](const Motion& m) { return py::make_tuple(poses_array(m), to_numpy(std::vector<double>(m.trans), {m.frames(), 3}), m.fps); },
          [](const py::tuple& t) {
            if (t.size() != 3) throw sinc::Error("Motion pickle: expected 3 fields");
            Motion m;
            m.fps = t[2].cast<double>();
            set_poses(m, t[0], true);
            set_trans(m, t[1], true);
            m.validate("Motion (unpickled)");
            return m;
          }))
      .def("__repr__", [](const Motion& m) {
        return "<sinc.Motion " + std::to_string(m.frames()) + " frames, " + std::to_string(m.num_joints) + " joints, " +
               py::str(py::float_(m.fps)).cast<std::string>() + " fps>";
      });
}

}  // namespace sinc_py
