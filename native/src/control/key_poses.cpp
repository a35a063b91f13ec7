// Key poses (sinc/control.h): the key's joint positions fitted to SMPL rotations; the motion's
// difference from them at the key's frame is blended in and out around its time.
#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "sinc/control.h"
#include "sinc/easing.h"
#include "sinc/error.h"
#include "sinc/kinematics.h"
#include "sinc/retarget.h"
#include "sinc/skeleton.h"

namespace sinc {
namespace {

// SMPL joints as a mocap skeleton of their own: each SMPL joint is its own point.
const JointMap& smpl_joint_map() {
  static const JointMap map = [] {
    JointMap m;
    m.name = "smpl";
    for (int j = 0; j < kNumBodyJoints; ++j) m.joints[j].a = smpl_joint_names()[j];
    return m;
  }();
  return map;
}

// The key's pose as SMPL rotations (one frame; its translation is the fitter's, unused).
Motion fitted(const KeyPose& key, double fps) {
  SourceMotion sm;
  sm.path = "key pose at " + std::to_string(key.time) + " s";
  sm.fps = fps;
  sm.frames = 1;
  for (int j = 0; j < kNumBodyJoints; ++j) {
    sm.skeleton.names.push_back(smpl_joint_names()[j]);
    sm.skeleton.parents.push_back(smpl_parents()[j]);
    sm.positions.push_back(y_up_to_z_up().transpose() * key.joints[j]);  // the fitter reads Y up
  }
  return retarget_to_smpl(sm, smpl_joint_map()).motion;
}

Mat3 slerp(const Mat3& a, const Mat3& b, double w) {
  return Eigen::Quaterniond(a).slerp(w, Eigen::Quaterniond(b)).toRotationMatrix();
}

}  // namespace

void validate_key_poses(const std::vector<KeyPose>& keys, double seconds) {
  for (size_t i = 0; i < keys.size(); ++i) {
    const KeyPose& k = keys[i];
    const std::string name = "keys: key " + std::to_string(i);
    check(k.joints.size() == static_cast<size_t>(kNumBodyJoints),
          name + " has " + std::to_string(k.joints.size()) + " joints, needs 22 (SMPL body joints, Z up)");
    check(std::isfinite(k.time), name + "'s time is not a finite number");
    for (const Vec3& p : k.joints) check(p.allFinite(), name + " has a non-finite joint position");
    check(k.time >= -1e-9 && k.time <= seconds + 1e-9,
          name + " at " + std::to_string(k.time) + " s is outside the clip (0 to " + std::to_string(seconds) + " s)");
  }
}

Motion hold_key_poses(const Motion& m, const std::vector<KeyPose>& keys, double blend_seconds, std::vector<double>* error) {
  m.validate("hold_key_poses");
  check(m.num_joints >= kNumBodyJoints, "hold_key_poses: the motion needs 22 joints");
  check(std::isfinite(blend_seconds) && blend_seconds > 0, "hold_key_poses: blend_seconds must be positive");
  validate_key_poses(keys, m.frames() / m.fps);
  Motion out = m;
  if (error) error->assign(keys.size(), 0.0);
  const int T = m.frames();
  for (size_t i = 0; i < keys.size(); ++i) {
    const KeyPose& key = keys[i];
    const Motion pose = fitted(key, m.fps);
    const int at = std::clamp(static_cast<int>(std::lround(key.time * m.fps)), 0, T - 1);
    // Offsets, not targets: each joint's rotation from the motion's at the key's frame to the
    // key's (and the pelvis' move), applied in part around it. The motion keeps moving through
    // the key (slerping towards the key's fixed pose froze it there: a walk in-between lost 4 cm
    // of joint error to slerp that way, docs/CONTROL.md).
    std::vector<Mat3> offset(kNumBodyJoints);
    for (int j = 0; j < kNumBodyJoints; ++j) offset[j] = pose.rotation(0, j) * out.rotation(at, j).transpose();
    const Vec3 move = key.world ? Vec3(key.joints[0] - out.translation(at)) : Vec3::Zero();
    for (int t = 0; t < T; ++t) {
      const double w = smoothstep(1.0 - std::abs(t - at) / (blend_seconds * m.fps));  // 1 at the key
      if (w <= 0) continue;
      for (int j = 0; j < kNumBodyJoints; ++j)
        out.set_rotation(t, j, slerp(Mat3::Identity(), offset[j], w) * out.rotation(t, j));
      out.set_translation(t, out.translation(t) + w * move);
    }
    if (error) {
      const auto got = forward_kinematics(out, kNumBodyJoints);
      const Vec3* p = &got[static_cast<size_t>(at) * kNumBodyJoints];
      for (int j = 0; j < kNumBodyJoints; ++j)
        (*error)[i] = std::max((*error)[i], ((p[j] - p[0]) - (key.joints[j] - key.joints[0])).norm());
    }
  }
  return out;
}

}  // namespace sinc
