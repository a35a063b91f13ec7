// The Blender armature convention: rest heads, per-frame bone channels, the mannequin mesh.
#include "sinc/armature.h"

#include "common.h"
#include "sinc/skeleton.h"

namespace sinc_py {

void bind_armature(py::module_& mod) {
  mod.def("armature_rest_heads", [] { return to_numpy(sinc::armature_rest_heads(), {sinc::kNumSmplJoints, 3}); },
          "(24, 3) bone heads of the SMPL armature in the Z-up world (every bone along +Z, roll 0).");
  mod.def("armature_bone_lengths", [] { return to_numpy(sinc::armature_bone_lengths(), {sinc::kNumSmplJoints}); },
          "(24,) bone lengths for the tails (head + (0, 0, length)).");
  mod.def("armature_channels", [](const sinc::Motion& m) {
    sinc::ArmatureChannels c;
    {
      py::gil_scoped_release release;
      c = sinc::armature_channels(m);
    }
    const int T = c.frames, B = c.bones;
    return py::make_tuple(to_numpy(std::move(c.quaternions), {T, B, 4}), to_numpy(std::move(c.root_location), {T, 3}));
  }, py::arg("motion"),
     "(quaternions (T, 24, 4) float32 w,x,y,z sign-continuous, root_location (T, 3) float32): the pose-bone\n"
     "rotation_quaternion of every bone and the pelvis pose-bone location, per frame.");
  mod.def("motion_from_armature_channels", [](const py::object& quaternions, const py::object& root_location, double fps, int joints) {
    auto q = require_array<float>(quaternions, "quaternions", {-1, sinc::kNumSmplJoints, 4});
    auto l = require_array<float>(root_location, "root_location", {q.shape(0), 3});
    sinc::ArmatureChannels c;
    c.frames = static_cast<int>(q.shape(0));
    c.bones = sinc::kNumSmplJoints;
    c.quaternions.assign(q.data(), q.data() + q.size());
    c.root_location.assign(l.data(), l.data() + l.size());
    py::gil_scoped_release release;
    return sinc::motion_from_armature_channels(c, fps, joints);
  }, py::arg("quaternions"), py::arg("root_location"), py::arg("fps"), py::arg("joints") = 24,
     "Inverse of armature_channels: bone channels read from an armature back to a Motion.");
  mod.def("mannequin_mesh", [] {
    sinc::MannequinMesh mesh = sinc::mannequin_mesh();
    const py::ssize_t nv = static_cast<py::ssize_t>(mesh.vertex_bone.size());
    const py::ssize_t nf = static_cast<py::ssize_t>(mesh.face_part.size());
    py::dict out;
    out["vertices"] = to_numpy(std::move(mesh.vertices), {nv, 3});
    out["faces"] = to_numpy(std::move(mesh.faces), {nf, 4});
    out["vertex_bone"] = to_numpy(std::move(mesh.vertex_bone), {nv});
    out["face_part"] = to_numpy(std::move(mesh.face_part), {nf});
    return out;
  }, "Low-poly mannequin in the armature's rest pose: dict of vertices (N, 3), faces (M, 4) quads,\n"
     "vertex_bone (N,) SMPL joint index each vertex follows, face_part (M,) body part index.");
}

}  // namespace sinc_py
