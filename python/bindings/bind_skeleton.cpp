// SMPL skeleton facts: joint names, parents, rest offsets and positions.
#include "sinc/skeleton.h"

#include "common.h"

namespace sinc_py {

void bind_skeleton(py::module_& mod) {
  mod.attr("NUM_BODY_JOINTS") = sinc::kNumBodyJoints;
  mod.attr("NUM_SMPL_JOINTS") = sinc::kNumSmplJoints;
  mod.def("joint_names", [] {
    std::vector<std::string> out;
    for (const char* n : sinc::smpl_joint_names()) out.emplace_back(n);
    return out;
  }, "The 24 SMPL joint names (bone names of the armature), SMPL order.");
  mod.def("joint_parents", [] {
    const auto& p = sinc::smpl_parents();
    return std::vector<int>(p.begin(), p.end());
  }, "Parent index of each of the 24 joints (-1 for the pelvis).");
  mod.def("joint_index", [](const std::string& name) {
    const int j = sinc::smpl_joint_index(name);
    if (j < 0) throw sinc::Error("joint name: unknown SMPL joint '" + name + "'");
    return j;
  }, py::arg("name"), "Index of a joint by its SMPL name; raises SincError when unknown.");
  mod.def("rest_offsets", [] {
    std::vector<double> v;
    for (const auto& o : sinc::smpl_rest_offsets()) v.insert(v.end(), {o.x(), o.y(), o.z()});
    return to_numpy(std::move(v), {sinc::kNumSmplJoints, 3});
  }, "(24, 3) offset of each joint from its parent, SMPL rest frame (Y up), metres.");
  mod.def("rest_positions", [] {
    std::vector<double> v;
    for (const auto& o : sinc::smpl_rest_positions()) v.insert(v.end(), {o.x(), o.y(), o.z()});
    return to_numpy(std::move(v), {sinc::kNumSmplJoints, 3});
  }, "(24, 3) rest joint positions, Y up, pelvis at the origin, metres.");
}

}  // namespace sinc_py
