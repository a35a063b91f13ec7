// Amplitude-scaled clips: each body group's swing away from its first pose, the floor kept.
#include <gtest/gtest.h>

#include <cmath>

#include "sinc/amplitude.h"
#include "sinc/error.h"
#include "sinc/kinematics.h"
#include "sinc/rotations.h"
#include "sinc/skeleton.h"
#include "test_support.h"

namespace sinc {
namespace {

// Random poses (within 0.4 rad of rest per axis) standing on the Z-up floor, drifting in X.
Motion standing_motion(int frames, uint64_t seed) {
  Motion m = sinc_test::random_pose_motion(frames, 22, seed, 0.4);
  for (int t = 0; t < frames; ++t) {
    m.set_rotation(t, 0, y_up_to_z_up());
    m.set_translation(t, Vec3(0.02 * t, 0.0, 0.9));
  }
  return m;
}

// The angle between frame t's rotation and the reference motion's frame-0 rotation.
double swing_about(const Motion& m, int t, int j, const Motion& reference) {
  return rotation_angle_between(m.rotation(t, j), reference.rotation(0, j));
}

TEST(Amplitude, ScalesOfOneKeepTheMotion) {
  const Motion m = standing_motion(10, 1);
  const Motion same = amplitude_scaled(m, {1, 1, 1, 1});
  for (size_t k = 0; k < m.poses.size(); ++k) EXPECT_NEAR(same.poses[k], m.poses[k], 1e-12);
  for (size_t k = 0; k < m.trans.size(); ++k) EXPECT_NEAR(same.trans[k], m.trans[k], 1e-9);
}

TEST(Amplitude, AGroupsSwingFromItsStartGrowsByItsScaleAndTheOthersStay) {
  // The right elbow swings back and forth about a bent pose: +-0.3 rad about 1.0 rad.
  Motion m = standing_motion(21, 2);
  const int elbow = smpl_joint_index("right_elbow");
  for (int t = 0; t < m.frames(); ++t)
    m.set_axis_angle(t, elbow, Vec3(0, 0, 1.0 + 0.3 * std::sin(2 * M_PI * t / 20.0)));
  const Motion big = amplitude_scaled(m, {1, 1, 1, 2});
  // It starts at the bent pose; each frame's swing from there doubles (0.3 -> 0.6 rad at the peak).
  const int peak = 5;
  EXPECT_NEAR(big.axis_angle(peak, elbow).z(), 1.0 + 0.6, 1e-3);
  EXPECT_NEAR(big.axis_angle(15, elbow).z(), 1.0 - 0.6, 1e-3);
  for (int j = 0; j < kNumBodyJoints; ++j) {
    if (amplitude_group(j) == static_cast<int>(AmplitudeGroup::RightArm)) continue;
    for (int t = 0; t < m.frames(); ++t) EXPECT_LT(rotation_angle_between(big.rotation(t, j), m.rotation(t, j)), 1e-9) << j;
  }
  EXPECT_LT(rotation_angle_between(big.rotation(0, elbow), m.rotation(0, elbow)), 1e-12);  // the start stays
  // The legs did not move, so the root did not either.
  for (size_t k = 0; k < m.trans.size(); ++k) EXPECT_NEAR(big.trans[k], m.trans[k], 1e-9);
  EXPECT_GT(swing_about(big, peak, elbow, m), swing_about(m, peak, elbow, m));
}

TEST(Amplitude, TheLowestJointOfEachFrameKeepsItsHeightAndTheRootItsPathAndFacing) {
  const Motion m = standing_motion(16, 3);
  const Motion big = amplitude_scaled(m, {1.6, 1.3, 0.7, 1.2});
  const auto before = forward_kinematics(m), after = forward_kinematics(big);
  double moved = 0;
  for (int t = 0; t < m.frames(); ++t) {
    EXPECT_NEAR(lowest_joint_height(after, 22, t), lowest_joint_height(before, 22, t), 1e-9);
    EXPECT_NEAR(big.translation(t).x(), m.translation(t).x(), 1e-12);
    EXPECT_NEAR(big.translation(t).y(), m.translation(t).y(), 1e-12);
    EXPECT_LT(rotation_angle_between(big.rotation(t, 0), m.rotation(t, 0)), 1e-12);
    for (int j = 0; j < 22; ++j) moved = std::max(moved, (after[t * 22 + j] - before[t * 22 + j]).norm());
  }
  EXPECT_GT(moved, 0.05);  // the scaled swing moves the limbs by centimetres
}

TEST(Amplitude, BadScalesAreRefusedAndOneFrameIsKept) {
  const Motion m = standing_motion(4, 4);
  EXPECT_THROW(amplitude_scaled(m, {0, 1, 1, 1}), Error);
  EXPECT_THROW(amplitude_scaled(m, {1, 5, 1, 1}), Error);
  EXPECT_THROW(amplitude_scaled(m, {1, 1, std::nan(""), 1}), Error);
  const Motion one = m.slice(0, 1);
  EXPECT_EQ(amplitude_scaled(one, {2, 2, 2, 2}).poses, one.poses);
  EXPECT_EQ(amplitude_group(0), -1);
  EXPECT_EQ(amplitude_group(smpl_joint_index("left_wrist")), static_cast<int>(AmplitudeGroup::LeftArm));
  EXPECT_EQ(amplitude_group(smpl_joint_index("head")), static_cast<int>(AmplitudeGroup::Trunk));
  EXPECT_EQ(amplitude_group(smpl_joint_index("right_foot")), static_cast<int>(AmplitudeGroup::Legs));
}

}  // namespace
}  // namespace sinc
