// Forward kinematics on the SMPL skeleton.
#pragma once
#include <vector>

#include "sinc/motion.h"

namespace sinc {

// World joint positions (Z up, metres), frames * joints, for the first `joints` joints
// (22 or 24; hands use identity rotation when the motion has 22 joints).
std::vector<Vec3> forward_kinematics(const Motion& m, int joints = 22);
// World rotation of every joint at frame t (frames * joints when t < 0).
std::vector<Mat3> global_rotations(const Motion& m, int t, int joints = 22);
// Lowest joint height over the first frame's 22 joints (for floor placement).
double lowest_joint_height(const std::vector<Vec3>& positions, int joints, int frame);

}  // namespace sinc
