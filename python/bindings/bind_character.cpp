// Skinned characters (sinc/character.h, sinc/io_character.h): the shipped mannequin or any
// converted glTF, and its pose under a retargeted SMPL motion.
#include "sinc/character.h"
#include "sinc/io_character.h"
#include "sinc/kinematics.h"

#include "common.h"
#include "rig_convert.h"

namespace sinc_py {
namespace {

std::string character_path(const std::string& path) { return path.empty() ? sinc::default_character_path() : path; }

}  // namespace

void bind_character(py::module_& mod) {
  mod.def("default_character_path", &sinc::default_character_path,
          "The shipped character: <models>/characters/mannequin.sincchar.");
  mod.def("load_character", [](const std::string& path) {
    sinc::Character c;
    {
      py::gil_scoped_release release;
      c = sinc::read_character(character_path(path));
    }
    const auto V = static_cast<py::ssize_t>(c.vertex_count()), F = static_cast<py::ssize_t>(c.triangle_count());
    py::list materials;
    for (const auto& m : c.materials) materials.append(py::make_tuple(m.name, py::make_tuple(m.colour[0], m.colour[1], m.colour[2], m.colour[3])));
    py::dict out = rig_dict(c.rig);
    out["name"] = c.name;
    out["source"] = c.source;
    out["licence"] = c.licence;
    out["vertices"] = to_numpy(std::move(c.vertices), {V, 3});
    out["triangles"] = to_numpy(std::move(c.triangles), {F, 3});
    out["triangle_material"] = to_numpy(std::move(c.triangle_material), {F});
    out["materials"] = materials;
    out["skin_bones"] = to_numpy(std::move(c.skin_bones), {V, sinc::kSkinInfluences});
    out["skin_weights"] = to_numpy(std::move(c.skin_weights), {V, sinc::kSkinInfluences});
    return out;
  }, py::arg("path") = "",
     "A character file (.sincchar; empty: the shipped mannequin) as a dict: name, source, licence, the\n"
     "rig as retarget_to_rig takes it (names, parents, heads, tails, rests, to_world; Z up, metres),\n"
     "vertices (V, 3), triangles (F, 3), triangle_material (F,), materials [(name, rgba)], skin_bones\n"
     "and skin_weights (V, 4). SincError names a missing, truncated or corrupt file.");
  mod.def("pose_character", [](const sinc::Motion& motion, const std::string& path, bool with_vertices) {
    std::vector<double> heads, smpl, vertices;
    sinc::Character c;
    sinc::RigMap map;
    sinc::RigMotion r;
    sinc::RigRetargetQuality q;
    {
      py::gil_scoped_release release;
      c = sinc::read_character(character_path(path));
      map = sinc::detect_rig_map(c.rig);
      r = sinc::retarget_to_rig(motion, c.rig, map);
      q = sinc::rig_retarget_quality(motion, c.rig, map, r);
      const sinc::RigPose pose = sinc::rig_pose(c.rig, r);
      for (const auto& h : pose.heads) heads.insert(heads.end(), {h.x(), h.y(), h.z()});
      for (const auto& j : sinc::forward_kinematics(motion, sinc::kNumBodyJoints)) smpl.insert(smpl.end(), {j.x(), j.y(), j.z()});
      if (with_vertices)
        for (int t = 0; t < r.frames; ++t)
          for (const auto& v : sinc::skin_vertices(c, pose, t)) vertices.insert(vertices.end(), {v.x(), v.y(), v.z()});
    }
    const py::ssize_t T = r.frames, B = static_cast<py::ssize_t>(c.rig.bones.size());
    py::dict out;
    out["map"] = map.name;
    out["bones"] = map_dict(map);
    out["names"] = [&] { std::vector<std::string> n; for (const auto& b : c.rig.bones) n.push_back(b.name); return n; }();
    out["root_bone"] = r.root_bone;
    out["quaternions"] = to_numpy(std::move(r.quaternions), {T, B, 4});
    out["root_location"] = to_numpy(std::move(r.root_location), {T, 3});
    out["scale"] = r.scale;
    out["facing_deg"] = r.facing_deg;
    out["quality"] = quality_dict(q);
    out["heads"] = to_numpy(std::move(heads), {T, B, 3});
    out["smpl_joints"] = to_numpy(std::move(smpl), {T, sinc::kNumBodyJoints, 3});
    out["vertices"] = with_vertices ? py::object(to_numpy(std::move(vertices), {T, static_cast<py::ssize_t>(c.vertex_count()), 3}))
                                    : py::object(py::none());
    return out;
  }, py::arg("motion"), py::arg("path") = "", py::arg("vertices") = false,
     "The motion retargeted onto a character (empty path: the mannequin): retarget_to_rig's channels\n"
     "and quality, plus heads (T, B, 3) of every bone in the world, smpl_joints (T, 22, 3) of the motion,\n"
     "and with vertices=True the skinned mesh (T, V, 3) (linear blend skinning, as Blender's armature\n"
     "modifier).");
  mod.def("write_character_gltf", [](const sinc::Motion& motion, const std::string& out, const std::string& path,
                                     const std::string& animation) {
    py::gil_scoped_release release;
    const sinc::Character c = sinc::read_character(character_path(path));
    const sinc::RigMotion r = sinc::retarget_to_rig(motion, c.rig, sinc::detect_rig_map(c.rig));
    sinc::write_character_gltf(c, r, out, animation);
  }, py::arg("motion"), py::arg("out"), py::arg("path") = "", py::arg("animation") = "SINC",
     "Writes the motion retargeted onto a character (empty path: the mannequin) as glTF 2.0: .glb, or\n"
     ".gltf with its buffer embedded; a skinned mesh, its joints and one animation (Y up).");
}

}  // namespace sinc_py
