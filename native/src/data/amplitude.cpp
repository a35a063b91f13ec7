// Amplitude-scaled clips (see amplitude.h).
#include "sinc/amplitude.h"

#include <cmath>

#include "sinc/error.h"
#include "sinc/kinematics.h"
#include "sinc/skeleton.h"

namespace sinc {

int amplitude_group(int joint) {
  // SMPL-22 order: 1/2 hips, 4/5 knees, 7/8 ankles, 10/11 feet; 3/6/9 spine, 12 neck, 15 head;
  // 13/16/18/20 left collar, shoulder, elbow, wrist; 14/17/19/21 the right ones.
  static constexpr int kGroup[kNumBodyJoints] = {-1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0,
                                                 0,  1, 2, 3, 1, 2, 3, 2, 3, 2, 3};
  return joint >= 0 && joint < kNumBodyJoints ? kGroup[joint] : -1;
}

Motion amplitude_scaled(const Motion& m, const AmplitudeScales& scales) {
  m.validate("amplitude_scaled");
  for (double s : scales)
    if (!(s > 0 && s <= 4)) throw Error("amplitude_scaled: each scale must be in (0, 4], got " + std::to_string(s));
  if (m.frames() < 2) return m;
  Motion out = m;
  for (int j = 1; j < kNumBodyJoints; ++j) {
    const double s = scales[amplitude_group(j)];
    if (s == 1.0) continue;
    const Mat3 start = m.rotation(0, j);
    for (int t = 1; t < m.frames(); ++t) {
      const Vec3 swing = matrix_to_axis_angle(start.transpose() * m.rotation(t, j));
      out.set_rotation(t, j, start * axis_angle_to_matrix(s * swing));
    }
  }
  // Whatever touched the floor (or was lowest in the air) in each frame stays at that height.
  const auto before = forward_kinematics(m), after = forward_kinematics(out);
  for (int t = 0; t < m.frames(); ++t) {
    Vec3 root = out.translation(t);
    root.z() += lowest_joint_height(before, kNumBodyJoints, t) - lowest_joint_height(after, kNumBodyJoints, t);
    out.set_translation(t, root);
  }
  return out;
}

}  // namespace sinc
