// Retargeting onto user armatures: a rig is given as arrays read off the armature (names,
// parents, rest heads/tails/frames, the armature -> world matrix).
#include "sinc/load.h"
#include "sinc/rig_retarget.h"

#include "common.h"
#include "rig_convert.h"

namespace sinc_py {
namespace {

sinc::Rig rig_from_arrays(const std::vector<std::string>& names, const std::vector<int>& parents,
                          const py::object& heads, const py::object& tails, const py::object& rests,
                          const py::object& to_world) {
  const auto n = static_cast<py::ssize_t>(names.size());
  if (static_cast<py::ssize_t>(parents.size()) != n) throw sinc::Error("rig: names and parents differ in length");
  auto h = require_array<double>(heads, "heads", {n, 3});
  auto t = require_array<double>(tails, "tails", {n, 3});
  auto r = require_array<double>(rests, "rests", {n, 3, 3});
  auto w = require_array<double>(to_world, "to_world", {3, 3});
  sinc::Rig rig;
  for (py::ssize_t i = 0; i < n; ++i) {
    sinc::RigBone b;
    b.name = names[i];
    b.parent = parents[i];
    b.head = sinc::Vec3(h.at(i, 0), h.at(i, 1), h.at(i, 2));
    b.tail = sinc::Vec3(t.at(i, 0), t.at(i, 1), t.at(i, 2));
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) b.rest(a, c) = r.at(i, a, c);
    rig.bones.push_back(std::move(b));
  }
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) rig.to_world(a, c) = w.at(a, c);
  return rig;
}

}  // namespace

void bind_rig_retarget(py::module_& mod) {
  mod.def("retarget_to_rig", [](const sinc::Motion& motion, const std::vector<std::string>& names,
                                const std::vector<int>& parents, const py::object& heads, const py::object& tails,
                                const py::object& rests, const py::object& to_world,
                                const std::map<std::string, std::string>& overrides, bool with_quality) {
    const sinc::Rig rig = rig_from_arrays(names, parents, heads, tails, rests, to_world);
    std::vector<std::pair<std::string, std::string>> extra(overrides.begin(), overrides.end());
    sinc::RigMap map;
    sinc::RigMotion r;
    sinc::RigRetargetQuality q;
    {
      py::gil_scoped_release release;
      map = sinc::detect_rig_map(rig, extra);
      r = sinc::retarget_to_rig(motion, rig, map);
      if (with_quality) q = sinc::rig_retarget_quality(motion, rig, map, r);
    }
    const py::ssize_t T = r.frames, B = static_cast<py::ssize_t>(names.size());
    py::dict out;
    out["map"] = map.name;
    out["bones"] = map_dict(map);
    out["root_bone"] = r.root_bone;
    out["quaternions"] = to_numpy(std::move(r.quaternions), {T, B, 4});
    out["root_location"] = to_numpy(std::move(r.root_location), {T, 3});
    out["scale"] = r.scale;
    out["facing_deg"] = r.facing_deg;
    out["quality"] = with_quality ? py::object(quality_dict(q)) : py::object(py::none());
    return out;
  }, py::arg("motion"), py::arg("names"), py::arg("parents"), py::arg("heads"), py::arg("tails"), py::arg("rests"),
     py::arg("to_world"), py::arg("overrides") = std::map<std::string, std::string>(), py::arg("quality") = true,
     "Retargets an SMPL motion onto an armature given at rest (bones parent-first: names, parent\n"
     "indices (-1 root), heads/tails (B, 3) and rest frames (B, 3, 3) in armature space, to_world (3, 3)\n"
     "armature -> Z-up world). overrides: SMPL joint name -> bone name. Returns a dict: map, bones\n"
     "(SMPL joint -> bone), root_bone, quaternions (T, B, 4) pose rotations (w, x, y, z), root_location\n"
     "(T, 3) of the root bone, scale, facing_deg, quality (None unless quality: the SMPL motion's bone\n"
     "directions and foot heights compared with the rig's, by forward kinematics of every frame).\n"
     "SincError names missing bones.");
  mod.def("skeleton_rig", [](const std::string& path, int frame) {
    sinc::Rig rig;
    {
      py::gil_scoped_release release;
      rig = sinc::rig_from_skeleton_file(path, frame);
    }
    return rig_dict(rig);
  }, py::arg("path"), py::arg("frame") = 0,
     "A mocap file's skeleton (.bvh, .asf, or .amc with its .asf) as a rig dict for retarget_to_rig, in\n"
     "the pose of `frame` (an .asf: its rest pose): one bone per joint, head at the joint, tail at its\n"
     "first child, Y up metres (to_world turns it Z up).");
  mod.def("rig_map_missing", [](const std::vector<std::string>& names, const std::string& map_name, bool required_only) {
    sinc::Rig rig;  // only the names matter here
    for (const auto& n : names) rig.bones.push_back(sinc::RigBone{n, -1, sinc::Vec3::Zero(), sinc::Vec3::Zero(), sinc::Mat3::Identity()});
    for (const auto& m : sinc::builtin_rig_maps())
      if (m.name == map_name) return sinc::rig_map_missing(m, rig, required_only);
    throw sinc::Error("rig_map_missing: unknown map '" + map_name + "'");
  }, py::arg("names"), py::arg("map"), py::arg("required_only") = false,
     "SMPL joints the named bones lack for a built-in map: the required ones, then (unless\n"
     "required_only) the optional ones.");
  mod.def("rig_map_names", [] {
    std::vector<std::string> out;
    for (const auto& m : sinc::builtin_rig_maps()) out.push_back(m.name);
    return out;
  }, "Names of the built-in bone maps.");
}

}  // namespace sinc_py
