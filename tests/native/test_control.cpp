// Root warping onto paths and waypoints (sinc/control.h): a straight synthetic walk laid onto a
// circle, a corner and waypoints stays on them, keeps its pose and ends where the path ends;
// bad paths and waypoints are clear errors.
#include <gtest/gtest.h>

#include <cmath>

#include "sinc/control.h"
#include "sinc/error.h"
#include "sinc/kinematics.h"
#include "sinc/rotations.h"
#include "sinc/skeleton.h"
#include "test_support.h"

using namespace sinc;

namespace {

// 4 s at 20 fps along +x at 1 m/s with a 2 cm sideways sway at 1 Hz; limbs still.
Motion straight_walk() {
  Motion m(81, 20.0);
  for (int t = 0; t < m.frames(); ++t) m.set_translation(t, Vec3(t / 20.0, 0.02 * std::sin(2 * M_PI * t / 20.0), 0.9));
  return m;
}

std::vector<Vec2> circle(double r, int n = 65) {
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / (n - 1);
    p.emplace_back(r * std::sin(a), r - r * std::cos(a));
  }
  return p;
}

double yaw(const Motion& m, int t) {
  const Mat3 R = m.rotation(t, 0);
  return std::atan2(R(1, 0), R(0, 0));
}

}  // namespace

TEST(Control, AWalkLaidOntoACircleStaysOnIt) {
  const Motion walk = straight_walk();
  PathFollowInfo info;
  const Motion out = follow_path(walk, circle(1.0), &info);
  EXPECT_NEAR(info.path_m, 2 * M_PI, 0.01);
  EXPECT_NEAR(info.track_m, 4.0, 0.05);
  const PathFit fit = path_fit(out, circle(1.0));
  EXPECT_LT(fit.mean_m, 0.03);
  EXPECT_LT(fit.max_m, 0.06);
  EXPECT_LT(fit.end_m, 1e-6);
  // The body turns with the circle: a full turn over the clip (less the path direction's 0.5 m
  // averaging at the two ends, about 14 degrees each on a 1 m circle), the height and pose kept.
  double turned = 0;
  for (int t = 1; t < out.frames(); ++t) turned += std::remainder(yaw(out, t) - yaw(out, t - 1), 2 * M_PI);
  EXPECT_NEAR(turned, 2 * M_PI, 0.6);
  EXPECT_DOUBLE_EQ(out.translation(40).z(), walk.translation(40).z());
  for (int j = 1; j < 22; ++j) EXPECT_TRUE(out.rotation(40, j).isApprox(walk.rotation(40, j)));
}

TEST(Control, ACornerAndWaypoints) {
  const Motion walk = straight_walk();
  const std::vector<Vec2> corner = {{0, 0}, {2, 0}, {2, 2}};
  const PathFit fit = path_fit(follow_path(walk, corner), corner);
  EXPECT_LT(fit.mean_m, 0.05);
  EXPECT_LT(fit.max_m, 0.15);
  const std::vector<Waypoint> w = {{0.0, {0, 0}}, {2.0, {1, 1}}, {4.0, {3, 1}}};
  const Motion through = follow_waypoints(walk, w);
  for (const Waypoint& p : w) {
    const Vec3 at = through.translation(static_cast<int>(std::lround(p.time * walk.fps)));
    EXPECT_LT((Vec2(at.x(), at.y()) - p.position).norm(), 0.1) << p.time;
  }
  // One waypoint moves the motion there without turning it.
  const Motion moved = follow_waypoints(walk, {{1.0, {5, 5}}});
  EXPECT_NEAR(moved.translation(20).x(), 5.0, 1e-9);
  EXPECT_NEAR(yaw(moved, 20), yaw(walk, 20), 1e-12);
}

TEST(Control, AMotionThatStaysIsCarriedAlong) {
  Motion still(41, 20.0);
  for (int t = 0; t < still.frames(); ++t) still.set_translation(t, Vec3(0, 0, 0.9));
  PathFollowInfo info;
  const Motion out = follow_path(still, {{0, 0}, {2, 0}}, &info);
  EXPECT_TRUE(std::isinf(info.speed_ratio));
  EXPECT_NEAR(out.translation(20).x(), 1.0, 1e-6);  // constant speed
}

TEST(Control, BadPathsAndWaypointsAreClearErrors) {
  const Motion walk = straight_walk();
  sinc_test::expect_error_with([&] { follow_path(walk, {{0, 0}}); }, {"path", "at least 2 points"});
  sinc_test::expect_error_with([&] { follow_path(walk, {{0, 0}, {NAN, 1}}); }, {"point 1", "finite"});
  sinc_test::expect_error_with([&] { follow_path(walk, {{0, 0}, {0, 0}, {1, 0}}); }, {"point 1 repeats point 0"});
  sinc_test::expect_error_with([&] { follow_path(walk, {{0, 0}, {0.001, 0}}); }, {"shorter than 1 cm"});
  sinc_test::expect_error_with([&] { follow_waypoints(walk, {}); }, {"at least one"});
  sinc_test::expect_error_with([&] { follow_waypoints(walk, {{9.0, {0, 0}}}); }, {"waypoint 0", "outside the clip"});
  sinc_test::expect_error_with([&] { follow_waypoints(walk, {{1.0, {0, 0}}, {1.0, {1, 0}}}); }, {"waypoint 1", "not after"});
  sinc_test::expect_error_with([&] { follow_path(Motion(1, 20.0), {{0, 0}, {1, 0}}); }, {"at least 2 frames"});
}

TEST(Control, AHandHeldAtAPointOverARange) {
  Motion still(81, 20.0);
  for (int t = 0; t < still.frames(); ++t) still.set_translation(t, Vec3(0, 0, 0.9));
  const auto rest = forward_kinematics(still, 22);
  const Vec3 shoulder = rest[40 * 22 + 17];
  const Vec3 goal = shoulder + Vec3(0.0, -0.4, 0.2);  // in front of and above the right shoulder
  std::vector<double> miss;
  const Motion out = hold_targets(still, {{21, 1.0, 3.0, goal}}, &miss);
  ASSERT_EQ(miss.size(), 1u);
  EXPECT_LT(miss[0], 1e-6);
  const auto held = forward_kinematics(out, 22);
  for (int t = 20; t <= 60; ++t) EXPECT_LT((held[t * 22 + 21] - goal).norm(), 0.03) << t;
  EXPECT_LT((held[5 * 22 + 21] - rest[5 * 22 + 21]).norm(), 1e-9);  // before the blend-in: untouched
  for (int j : {1, 2, 4, 5, 7, 8, 16, 18, 20}) EXPECT_LT((held[40 * 22 + j] - rest[40 * 22 + j]).norm(), 1e-9) << j;
  // Out of reach: approached as far as the arm goes, the miss says by how much.
  hold_targets(still, {{21, 1.0, 2.0, shoulder + Vec3(0, -2.0, 0)}}, &miss);
  EXPECT_NEAR(miss[0], 2.0 - ((rest[22 + 19] - rest[22 + 17]).norm() + (rest[22 + 21] - rest[22 + 19]).norm()), 0.02);
  sinc_test::expect_error_with([&] { hold_targets(still, {{4, 1.0, 2.0, goal}}); }, {"target 0", "joint 4 cannot be held"});
  sinc_test::expect_error_with([&] { hold_targets(still, {{21, 2.0, 1.0, goal}}); }, {"ends before it starts"});
  sinc_test::expect_error_with([&] { hold_targets(still, {{21, 1.0, 9.0, goal}}); }, {"outside the clip"});
}

TEST(Control, AKeyPoseIsTakenAtItsTimeAndLeftSmoothly) {
  // The key: a squat-like pose of another motion (knees and hips bent, arms forward), turned 90°.
  Motion other(1, 20.0);
  other.set_rotation(0, 0, axis_rotation('Z', M_PI / 2) * other.rotation(0, 0));
  other.set_rotation(0, SMPL_LEFT_HIP, axis_rotation('X', -1.2));
  other.set_rotation(0, SMPL_RIGHT_HIP, axis_rotation('X', -1.2));
  other.set_rotation(0, SMPL_LEFT_KNEE, axis_rotation('X', 1.5));
  other.set_rotation(0, SMPL_RIGHT_KNEE, axis_rotation('X', 1.5));
  other.set_rotation(0, SMPL_RIGHT_SHOULDER, axis_rotation('Y', 1.2));
  const auto key_joints = forward_kinematics(other, 22);
  Motion walk(81, 20.0);
  for (int t = 0; t < walk.frames(); ++t) walk.set_translation(t, Vec3(t / 20.0, 0, 0.9));
  std::vector<double> error;
  const Motion out = hold_key_poses(walk, {{2.0, key_joints, false}}, 0.5, &error);
  EXPECT_LT(error[0], 0.03);
  const auto got = forward_kinematics(out, 22);
  for (int j = 0; j < 22; ++j)
    EXPECT_LT(((got[40 * 22 + j] - got[40 * 22]) - (key_joints[j] - key_joints[0])).norm(), 0.03) << j;
  EXPECT_NEAR(got[40 * 22].x(), 2.0, 1e-9);            // not "world": the place is the motion's
  EXPECT_TRUE(out.rotation(20, 5).isApprox(walk.rotation(20, 5)));  // 1 s away: untouched
  // With "world" the pelvis goes to the key's too.
  const Motion placed = hold_key_poses(walk, {{2.0, key_joints, true}});
  EXPECT_LT((placed.translation(40) - key_joints[0]).norm(), 1e-9);
  std::vector<Vec3> short_key(key_joints.begin(), key_joints.begin() + 21);
  sinc_test::expect_error_with([&] { hold_key_poses(walk, {{2.0, short_key, false}}); }, {"key 0", "21 joints, needs 22"});
  sinc_test::expect_error_with([&] { hold_key_poses(walk, {{9.0, key_joints, false}}); }, {"outside the clip"});
}
