// The six body parts: names, joints, and conversion between part dicts and PartSet.
#include "sinc/parts.h"

#include "common.h"
#include "parts_convert.h"

namespace sinc_py {

void bind_parts(py::module_& mod) {
  mod.def("part_names", [] {
    std::vector<std::string> out;
    for (const char* n : sinc::part_names()) out.emplace_back(n);
    return out;
  }, "The six body parts in the reference order: global, torso, left_arm, right_arm, left_leg, right_leg.");
  mod.def("part_joints", [](const std::string& name) { return sinc::part_joints(sinc::part_from_name(name)); },
          py::arg("part"), "SMPL body joint indices (of the 22) that belong to a part.");
  mod.def("joint_part", [](int joint) {
    if (joint < 0 || joint >= 22) throw sinc::Error("joint: must be in [0, 22), got " + std::to_string(joint));
    return std::string(sinc::part_names()[sinc::joint_part(joint)]);
  }, py::arg("joint"), "Name of the part a body joint belongs to.");
  mod.def("normalize_parts", [](const py::object& parts) { return parts_to_dict(parts_from_object(parts, "parts")); },
          py::arg("parts"),
          "Checks a part selection (dict name -> bool, or an iterable of names) and returns the full dict.");
}

}  // namespace sinc_py
