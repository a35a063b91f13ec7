// Delayed-start clips: the first pose held before the motion plays.
#include <gtest/gtest.h>

#include "sinc/delayed_start.h"
#include "sinc/error.h"
#include "test_support.h"

namespace sinc {
namespace {

TEST(DelayedStart, TheFirstFrameIsHeldAndTheMotionFollowsUnchanged) {
  const Motion m = sinc_test::random_pose_motion(7, 22, 5);
  const Motion late = delayed_start(m, 4);
  ASSERT_EQ(late.frames(), 11);
  EXPECT_EQ(late.fps, m.fps);
  for (int t = 0; t < 4; ++t) {
    EXPECT_EQ(late.axis_angle(t, 13), m.axis_angle(0, 13));
    EXPECT_EQ(late.translation(t), m.translation(0));
  }
  EXPECT_EQ(late.slice(4, 11).poses, m.poses);
  EXPECT_EQ(late.slice(4, 11).trans, m.trans);
  EXPECT_EQ(delayed_start(m, 0).poses, m.poses);
}

TEST(DelayedStart, BadDelaysAndEmptyMotionsAreRefused) {
  const Motion m = sinc_test::random_pose_motion(3, 24, 6);
  EXPECT_THROW(delayed_start(m, -1), Error);
  EXPECT_THROW(delayed_start(Motion(0, 20.0), 3), Error);
  EXPECT_EQ(delayed_start(m, 2).num_joints, 24);
}

TEST(HeldEnd, TheMotionPlaysUnchangedAndItsLastFrameIsHeld) {
  const Motion m = sinc_test::random_pose_motion(7, 22, 8);
  const Motion held = held_end(m, 5);
  ASSERT_EQ(held.frames(), 12);
  EXPECT_EQ(held.fps, m.fps);
  EXPECT_EQ(held.slice(0, 7).poses, m.poses);
  EXPECT_EQ(held.slice(0, 7).trans, m.trans);
  for (int t = 7; t < 12; ++t) {
    EXPECT_EQ(held.axis_angle(t, 13), m.axis_angle(6, 13));
    EXPECT_EQ(held.translation(t), m.translation(6));
  }
  EXPECT_EQ(held_end(m, 0).poses, m.poses);
  EXPECT_THROW(held_end(m, -1), Error);
  EXPECT_THROW(held_end(Motion(0, 20.0), 3), Error);
  EXPECT_EQ(held_end(sinc_test::random_pose_motion(3, 24, 9), 2).num_joints, 24);
}

}  // namespace
}  // namespace sinc
