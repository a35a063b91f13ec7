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
