// SMPL body skeleton facts: 22 body joints (+2 hands = 24), parents, rest offsets.
// Rest offsets are in SMPL's own frame (Y up, facing +Z, left = +X), metres.
// The world is Z up; a motion's global orientation (joint 0) carries the
// Y-up-rest -> Z-up-world rotation, as in AMASS files.
#pragma once
#include <Eigen/Core>
#include <array>
#include <string>

namespace sinc {

constexpr int kNumBodyJoints = 22;   // what the model uses
constexpr int kNumSmplJoints = 24;   // + left_hand, right_hand (armature)

enum SmplJoint {
  SMPL_PELVIS = 0, SMPL_LEFT_HIP, SMPL_RIGHT_HIP, SMPL_SPINE1, SMPL_LEFT_KNEE, SMPL_RIGHT_KNEE,
  SMPL_SPINE2, SMPL_LEFT_ANKLE, SMPL_RIGHT_ANKLE, SMPL_SPINE3, SMPL_LEFT_FOOT, SMPL_RIGHT_FOOT,
  SMPL_NECK, SMPL_LEFT_COLLAR, SMPL_RIGHT_COLLAR, SMPL_HEAD, SMPL_LEFT_SHOULDER,
  SMPL_RIGHT_SHOULDER, SMPL_LEFT_ELBOW, SMPL_RIGHT_ELBOW, SMPL_LEFT_WRIST, SMPL_RIGHT_WRIST,
  SMPL_LEFT_HAND, SMPL_RIGHT_HAND
};

// Joint names as the public SMPL-X Blender add-on names its bones.
const std::array<const char*, kNumSmplJoints>& smpl_joint_names();
// Parent index per joint, -1 for the pelvis.
const std::array<int, kNumSmplJoints>& smpl_parents();
// Offset of each joint from its parent in the rest pose (Y up), metres; pelvis = 0.
const std::array<Eigen::Vector3d, kNumSmplJoints>& smpl_rest_offsets();
// Rest-pose joint positions in SMPL's Y-up frame with the pelvis at the origin.
std::array<Eigen::Vector3d, kNumSmplJoints> smpl_rest_positions();
// Rotation taking SMPL's Y-up rest frame to the Z-up world (x, y, z) -> (x, -z, y).
Eigen::Matrix3d y_up_to_z_up();
// Index of a joint by name, -1 if unknown.
int smpl_joint_index(const std::string& name);

}  // namespace sinc
