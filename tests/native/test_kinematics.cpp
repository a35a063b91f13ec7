#include <gtest/gtest.h>

#include "sinc/kinematics.h"
#include "sinc/parts.h"
#include "sinc/skeleton.h"

using namespace sinc;

TEST(Skeleton, TablesAreConsistent) {
  EXPECT_STREQ(smpl_joint_names()[0], "pelvis");
  EXPECT_STREQ(smpl_joint_names()[21], "right_wrist");
  EXPECT_EQ(smpl_joint_index("right_hand"), 23);
  EXPECT_EQ(smpl_joint_index("nope"), -1);
  for (int j = 1; j < kNumSmplJoints; ++j) EXPECT_LT(smpl_parents()[j], j);
  // Pelvis sits ~0.956 m above the lowest foot joint in the rest pose (data README).
  const auto rest = smpl_rest_positions();
  double low = 0;
  for (const auto& p : rest) low = std::min(low, p.y());
  EXPECT_NEAR(-low, 0.956, 0.01);
}

TEST(Skeleton, PartsCoverEveryBodyJointOnce) {
  int seen[22] = {0};
  for (int p = 0; p < kNumParts; ++p)
    for (int j : part_joints(static_cast<BodyPart>(p))) seen[j]++;
  for (int j = 0; j < 22; ++j) EXPECT_EQ(seen[j], 1) << j;
  EXPECT_EQ(joint_part(21), PART_RIGHT_ARM);
  EXPECT_EQ(part_from_name("Left arm"), PART_LEFT_ARM);
  EXPECT_THROW(part_from_name("tail"), std::runtime_error);
  PartSet s = part_set_from_names({"global", "left_leg"});
  EXPECT_EQ(s.count(), 2);
  EXPECT_TRUE(s.disjoint(part_set_from_names({"torso"})));
}

TEST(Kinematics, RestPoseStandsUprightInZUpWorld) {
  Motion m(1, 20.0);
  m.set_rotation(0, 0, y_up_to_z_up());
  m.set_translation(0, Vec3(1.0, 2.0, 0.95));
  const auto P = forward_kinematics(m, 24);
  const auto rest = smpl_rest_positions();
  for (int j = 0; j < 24; ++j) {
    const Vec3 expected = Vec3(1.0, 2.0, 0.95) + y_up_to_z_up() * rest[j];
    EXPECT_NEAR((P[j] - expected).norm(), 0.0, 1e-12) << j;
  }
  EXPECT_GT(P[SMPL_HEAD].z(), P[SMPL_PELVIS].z() + 0.4);
  // SMPL faces +Z (Y up) -> faces -Y in the Z-up world; left stays +X.
  EXPECT_GT(P[SMPL_LEFT_SHOULDER].x(), 0.1);
  EXPECT_GT(P[SMPL_LEFT_FOOT].y() * -1, P[SMPL_LEFT_ANKLE].y() * -1);
}

TEST(Kinematics, LocalRotationMovesOnlyDescendants) {
  Motion m(1, 20.0);
  m.set_rotation(0, 0, y_up_to_z_up());
  const auto before = forward_kinematics(m);
  m.set_axis_angle(0, SMPL_RIGHT_SHOULDER, Vec3(0, 0, 1.2));
  const auto after = forward_kinematics(m);
  for (int j = 0; j < 22; ++j) {
    const bool moved = (after[j] - before[j]).norm() > 1e-6;
    const bool descendant = j == SMPL_RIGHT_ELBOW || j == SMPL_RIGHT_WRIST;
    EXPECT_EQ(moved, descendant) << j;
  }
  // Bone lengths are preserved.
  EXPECT_NEAR((after[SMPL_RIGHT_WRIST] - after[SMPL_RIGHT_ELBOW]).norm(),
              smpl_rest_offsets()[SMPL_RIGHT_WRIST].norm(), 1e-12);
}
