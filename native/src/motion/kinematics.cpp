#include "sinc/kinematics.h"

#include <limits>

#include "sinc/error.h"
#include "sinc/skeleton.h"

namespace sinc {

std::vector<Mat3> global_rotations(const Motion& m, int t, int joints) {
  check(joints == 22 || joints == 24, "global_rotations: joints must be 22 or 24");
  const auto& parents = smpl_parents();
  const int t0 = t < 0 ? 0 : t, t1 = t < 0 ? m.frames() : t + 1;
  check(t < m.frames(), "global_rotations: frame out of range");
  std::vector<Mat3> out(static_cast<size_t>(t1 - t0) * joints);
  for (int f = t0; f < t1; ++f) {
    Mat3* G = &out[static_cast<size_t>(f - t0) * joints];
    for (int j = 0; j < joints; ++j) {
      const Mat3 L = j < m.num_joints ? m.rotation(f, j) : Mat3::Identity();
      G[j] = parents[j] < 0 ? L : Mat3(G[parents[j]] * L);
    }
  }
  return out;
}

std::vector<Vec3> forward_kinematics(const Motion& m, int joints) {
  check(joints == 22 || joints == 24, "forward_kinematics: joints must be 22 or 24");
  const auto& parents = smpl_parents();
  const auto& offsets = smpl_rest_offsets();
  const int T = m.frames();
  std::vector<Vec3> pos(static_cast<size_t>(T) * joints);
  std::vector<Mat3> G(joints);
  for (int t = 0; t < T; ++t) {
    Vec3* P = &pos[static_cast<size_t>(t) * joints];
    for (int j = 0; j < joints; ++j) {
      const Mat3 L = j < m.num_joints ? m.rotation(t, j) : Mat3::Identity();
      if (parents[j] < 0) {
        G[j] = L;
        P[j] = m.translation(t);
      } else {
        // Offsets are in the Y-up rest frame; the root's global rotation maps them to the Z-up world.
        G[j] = G[parents[j]] * L;
        P[j] = P[parents[j]] + G[parents[j]] * offsets[j];
      }
    }
  }
  return pos;
}

double lowest_joint_height(const std::vector<Vec3>& positions, int joints, int frame) {
  double low = std::numeric_limits<double>::infinity();
  for (int j = 0; j < std::min(joints, 22); ++j)
    low = std::min(low, positions[static_cast<size_t>(frame) * joints + j].z());
  return low;
}

}  // namespace sinc
