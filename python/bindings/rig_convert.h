// Rig results as Python dicts, shared by the retargeting and character bindings.
#pragma once
#include "common.h"
#include "sinc/rig_retarget.h"

namespace sinc_py {

// SMPL joint name -> bone name for the joints the map covers.
inline py::dict map_dict(const sinc::RigMap& map) {
  py::dict bones;
  for (int j = 0; j < sinc::kNumBodyJoints; ++j)
    if (!map.bones[j].empty()) bones[py::str(sinc::smpl_joint_names()[j])] = map.bones[j];
  return bones;
}

// A rig as the dict retarget_to_rig takes: names, parents, heads / tails (B, 3), rests (B, 3, 3)
// and to_world (3, 3), row-major.
inline py::dict rig_dict(const sinc::Rig& rig) {
  const auto n = static_cast<py::ssize_t>(rig.bones.size());
  std::vector<std::string> names;
  std::vector<int> parents;
  std::vector<double> heads, tails, rests, world;
  for (const auto& b : rig.bones) {
    names.push_back(b.name);
    parents.push_back(b.parent);
    for (int k = 0; k < 3; ++k) heads.push_back(b.head[k]), tails.push_back(b.tail[k]);
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) rests.push_back(b.rest(a, c));
  }
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) world.push_back(rig.to_world(a, c));
  py::dict out;
  out["names"] = names;
  out["parents"] = parents;
  out["heads"] = to_numpy(std::move(heads), {n, 3});
  out["tails"] = to_numpy(std::move(tails), {n, 3});
  out["rests"] = to_numpy(std::move(rests), {n, 3, 3});
  out["to_world"] = to_numpy(std::move(world), {3, 3});
  return out;
}

inline py::dict quality_dict(const sinc::RigRetargetQuality& q) {
  py::dict d;
  d["mean_angle_deg"] = q.mean_angle_deg;
  d["max_angle_deg"] = q.max_angle_deg;
  d["limb_mean_angle_deg"] = q.limb_mean_angle_deg;
  d["limb_max_angle_deg"] = q.limb_max_angle_deg;
  d["bones_compared"] = q.bones_compared;
  d["mean_lowest_foot"] = q.mean_lowest_foot;
  d["smpl_mean_lowest_foot"] = q.smpl_mean_lowest_foot;
  d["min_foot_height"] = q.min_foot_height;
  return d;
}

}  // namespace sinc_py
