// Left-right mirrored clips: the motion, the sentences, the content labels and the parts.
#include <gtest/gtest.h>

#include <cmath>

#include "sinc/error.h"
#include "sinc/kinematics.h"
#include "sinc/mirror.h"
#include "sinc/rotations.h"
#include "sinc/skeleton.h"
#include "test_support.h"

namespace sinc {
namespace {

// Random poses with the body turning about Z (the root: SMPL's Y-up rest in the Z-up world).
Motion random_motion(int frames, int joints, uint64_t seed) {
  Motion m = sinc_test::random_pose_motion(frames, joints, seed, 0.4);
  for (int t = 0; t < frames; ++t) m.set_rotation(t, 0, axis_rotation('z', 0.3 * t) * y_up_to_z_up() * m.rotation(t, 0));
  return m;
}

TEST(Mirror, TheJointsAreReflectedAcrossXWithLeftAndRightSwapped) {
  const Motion m = random_motion(12, 22, 1);
  const auto before = forward_kinematics(m), after = forward_kinematics(mirrored(m));
  const int other[22] = {0, 2, 1, 3, 5, 4, 6, 8, 7, 9, 11, 10, 12, 14, 13, 15, 17, 16, 19, 18, 21, 20};
  double worst = 0;
  for (int t = 0; t < 12; ++t)
    for (int j = 0; j < 22; ++j) {
      Vec3 p = before[t * 22 + j];
      p.x() = -p.x();
      worst = std::max(worst, (after[t * 22 + other[j]] - p).norm());
    }
  // SMPL's rest skeleton is symmetric only to 6-18 mm (its spine sits ~9 mm off x = 0), and
  // random poses carry that to the limb ends; a wrong sign or an unswapped joint errs by decimetres.
  EXPECT_LT(worst, 0.04);
}

TEST(Mirror, MirroringTwiceGivesTheMotionBack) {
  for (int joints : {22, 24}) {
    const Motion m = random_motion(5, joints, 2);
    const Motion back = mirrored(mirrored(m));
    for (size_t k = 0; k < m.poses.size(); ++k) EXPECT_DOUBLE_EQ(back.poses[k], m.poses[k]);
    for (size_t k = 0; k < m.trans.size(); ++k) EXPECT_DOUBLE_EQ(back.trans[k], m.trans[k]);
  }
  EXPECT_THROW(mirrored(Motion(3, 20.0, 52)), Error);
}

TEST(Mirror, SentencesSwapLeftAndRightAsWholeWords) {
  EXPECT_EQ(mirrored_text("Wave with the left hand, then step right."), "Wave with the right hand, then step left.");
  EXPECT_EQ(mirrored_text("Left foot first; walk leftwards"), "Right foot first; walk rightwards");
  EXPECT_EQ(mirrored_text("RIGHT turn, Left"), "LEFT turn, Right");  // the case is kept
  EXPECT_EQ(mirrored_text("bright lights, leftover copyright"), "bright lights, leftover copyright");
  EXPECT_EQ(mirrored_text(""), "");
}

TEST(Mirror, ContentLabelsOfTheDataMirror) {
  const std::pair<const char*, const char*> cases[] = {
      {"wave-left-hand", "wave-right-hand"}, {"raise-up-right-hand", "raise-up-left-hand"},
      {"walk-turn-left", "walk-turn-right"}, {"walk-left", "walk-right"},
      {"kickLFront1Reps", "kickRFront1Reps"}, {"depositFloorR", "depositFloorL"}, {"grabHighR", "grabHighL"},
      {"grabLowR", "grabLowL"}, {"elbowToKnee1RepsLelbowStart", "elbowToKnee1RepsRelbowStart"},
      {"jogLeftCircle4StepsRstart", "jogRightCircle4StepsLstart"}, {"sneak2StepsLStart", "sneak2StepsRStart"},
      // no side: their own mirror
      {"rotateArmsBothBackward1Reps", "rotateArmsBothBackward1Reps"}, {"hopBothLegs1hops", "hopBothLegs1hops"},
      {"lieDownFloor", "lieDownFloor"}, {"throwBasketball", "throwBasketball"}, {"walk", "walk"},
      {"raise-up-both-hands", "raise-up-both-hands"}, {"bright-light", "bright-light"}};
  for (const auto& [label, expected] : cases) {
    EXPECT_EQ(mirrored_content(label), expected) << label;
    EXPECT_EQ(mirrored_content(expected), label) << expected;
  }
}

TEST(Mirror, ClipsCarryMirroredTextsContentAndParts) {
  Clip c;
  c.id = "hdm05/x";
  c.split = "train";
  c.content = "kickLFront1Reps";
  c.texts = {"kick forward with the left leg"};
  c.parts.set(PART_LEFT_LEG);
  c.parts.set(PART_TORSO);
  c.motion = random_motion(4, 22, 3);
  const auto out = mirrored_clips({&c});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].id, "hdm05/x#mirror");
  EXPECT_EQ(out[0].split, "train");
  EXPECT_EQ(out[0].content, "kickRFront1Reps");
  EXPECT_EQ(out[0].texts[0], "kick forward with the right leg");
  EXPECT_TRUE(out[0].parts.has(PART_RIGHT_LEG) && out[0].parts.has(PART_TORSO));
  EXPECT_FALSE(out[0].parts.has(PART_LEFT_LEG));
  EXPECT_DOUBLE_EQ(out[0].motion.trans[0], -c.motion.trans[0]);
}

}  // namespace
}  // namespace sinc
