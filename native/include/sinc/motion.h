// A motion on the SMPL skeleton: local joint rotations + root translation at a frame rate.
// poses: T x J x 3 axis-angle (J = 22 body joints, or 24 with hands), SMPL joint order;
//        joint 0 is the global orientation and includes the Y-up -> Z-up rotation (AMASS).
// trans: T x 3, Z-up world, metres; pelvis world position = trans (rest pelvis at origin).
#pragma once
#include <string>
#include <vector>

#include "sinc/rotations.h"

namespace sinc {

struct Motion {
  double fps = 20.0;
  int num_joints = 22;
  std::vector<double> poses;  // frames * num_joints * 3
  std::vector<double> trans;  // frames * 3

  Motion() = default;
  Motion(int frames, double fps, int num_joints = 22);  // identity rotations, zero translation

  int frames() const { return static_cast<int>(trans.size() / 3); }
  double seconds() const { return frames() / fps; }
  Vec3 axis_angle(int t, int j) const;
  Mat3 rotation(int t, int j) const;
  void set_rotation(int t, int j, const Mat3& R);
  void set_axis_angle(int t, int j, const Vec3& aa);
  Vec3 translation(int t) const;
  void set_translation(int t, const Vec3& v);
  // Throws sinc::Error when sizes disagree, values are not finite or fps <= 0.
  void validate(const std::string& what = "motion") const;
  // Frames [begin, end).
  Motion slice(int begin, int end) const;
  // Same motion restricted/extended to n joints (extra joints identity).
  Motion with_joints(int n) const;
};

}  // namespace sinc
