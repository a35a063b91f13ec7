#include "sinc/skeleton.h"

namespace sinc {

const std::array<const char*, kNumSmplJoints>& smpl_joint_names() {
  static const std::array<const char*, kNumSmplJoints> names = {
      "pelvis",     "left_hip",       "right_hip",      "spine1",      "left_knee",   "right_knee",
      "spine2",     "left_ankle",     "right_ankle",    "spine3",      "left_foot",   "right_foot",
      "neck",       "left_collar",    "right_collar",   "head",        "left_shoulder", "right_shoulder",
      "left_elbow", "right_elbow",    "left_wrist",     "right_wrist", "left_hand",   "right_hand"};
  return names;
}

const std::array<int, kNumSmplJoints>& smpl_parents() {
  static const std::array<int, kNumSmplJoints> parents = {
      -1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19, 20, 21};
  return parents;
}

const std::array<Eigen::Vector3d, kNumSmplJoints>& smpl_rest_offsets() {
  // Mean neutral shape (data README), metres, Y up, facing +Z, left = +X.
  static const std::array<Eigen::Vector3d, kNumSmplJoints> offsets = {
      Eigen::Vector3d(0, 0, 0),
      Eigen::Vector3d(0.05858, -0.08228, -0.01766),
      Eigen::Vector3d(-0.06031, -0.09051, -0.01354),
      Eigen::Vector3d(0.00444, 0.12440, -0.03839),
      Eigen::Vector3d(0.04345, -0.38647, 0.00804),
      Eigen::Vector3d(-0.04326, -0.38369, -0.00484),
      Eigen::Vector3d(0.00449, 0.13796, 0.02682),
      Eigen::Vector3d(-0.01479, -0.42687, -0.03743),
      Eigen::Vector3d(0.01906, -0.42005, -0.03456),
      Eigen::Vector3d(-0.00226, 0.05603, 0.00286),
      Eigen::Vector3d(0.04105, -0.06029, 0.12204),
      Eigen::Vector3d(-0.03484, -0.06211, 0.13032),
      Eigen::Vector3d(-0.01339, 0.21164, -0.03347),
      Eigen::Vector3d(0.07170, 0.11400, -0.01890),
      Eigen::Vector3d(-0.08295, 0.11247, -0.02371),
      Eigen::Vector3d(0.01011, 0.08894, 0.05041),
      Eigen::Vector3d(0.12292, 0.04521, -0.01905),
      Eigen::Vector3d(-0.11323, 0.04685, -0.00847),
      Eigen::Vector3d(0.25533, -0.01565, -0.02295),
      Eigen::Vector3d(-0.26013, -0.01437, -0.03127),
      Eigen::Vector3d(0.26571, 0.01270, -0.00737),
      Eigen::Vector3d(-0.26911, 0.00679, -0.00603),
      Eigen::Vector3d(0.0867, -0.0106, -0.0156),
      Eigen::Vector3d(-0.0888, -0.0087, -0.0101)};
  return offsets;
}

std::array<Eigen::Vector3d, kNumSmplJoints> smpl_rest_positions() {
  std::array<Eigen::Vector3d, kNumSmplJoints> pos;
  const auto& parents = smpl_parents();
  const auto& offsets = smpl_rest_offsets();
  for (int j = 0; j < kNumSmplJoints; ++j)
    pos[j] = parents[j] < 0 ? offsets[j] : Eigen::Vector3d(pos[parents[j]] + offsets[j]);
  return pos;
}

Eigen::Matrix3d y_up_to_z_up() {
  // (x, y, z)_yup -> (x, -z, y)_zup: a +90 degree rotation about X.
  Eigen::Matrix3d R;
  R << 1, 0, 0,
       0, 0, -1,
       0, 1, 0;
  return R;
}

int smpl_joint_index(const std::string& name) {
  const auto& names = smpl_joint_names();
  for (int j = 0; j < kNumSmplJoints; ++j)
    if (name == names[j]) return j;
  return -1;
}

}  // namespace sinc
