// Gait figures, foot-contact labels and foot lock on synthetic walks whose answers are known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sinc/error.h"
#include "sinc/foot_contact.h"
#include "sinc/gait.h"
#include "sinc/kinematics.h"
#include "sinc/rotations.h"
#include "sinc/skeleton.h"

namespace sinc {
namespace {

constexpr double kFps = 20.0;

// A body facing world -Y whose pelvis travels along its facing at `speed`; each thigh swings
// about the hip's X axis by `swing` radians at `hz` (the legs in anti-phase), knees straight.
Motion stepping(int frames, double speed, double swing, double hz = 0.9) {
  Motion m(frames, kFps);
  for (int t = 0; t < frames; ++t) {
    const double s = t / kFps, a = swing * std::sin(2 * M_PI * hz * s);
    m.set_rotation(t, 0, y_up_to_z_up());
    m.set_axis_angle(t, SMPL_LEFT_HIP, Vec3(a, 0, 0));
    m.set_axis_angle(t, SMPL_RIGHT_HIP, Vec3(-a, 0, 0));
    m.set_translation(t, Vec3(0, -speed * s, 0.92));
  }
  return m;
}

TEST(Gait, GlidingBodySlipsAtPelvisSpeedWithoutSteps) {
  const GaitFigures g = gait_figures(joint_track_from_motion(stepping(100, 1.2, 0.0)));
  EXPECT_NEAR(g.stance_slip, 1.0, 1e-6);
  EXPECT_EQ(g.cadence, 0.0);
  EXPECT_NEAR(g.thigh_swing_deg, 0.0, 1e-6);
  // Along the facing: forwards (the rest pose faces -Y to within ~1 degree: hips and shoulders).
  EXPECT_NEAR(g.travel_along_facing_m, 1.2 * 99 / kFps, 0.01);
  EXPECT_NEAR(g.turn_deg, 0.0, 1e-9);
  EXPECT_NEAR(g.pelvis_speed, 1.2, 1e-6);
}

TEST(Gait, SwingingLegsGiveSwingAndCadence) {
  const double swing = 0.35;  // 20 degrees of amplitude: std = amplitude / sqrt(2)
  const GaitFigures g = gait_figures(joint_track_from_motion(stepping(200, 1.2, swing)));
  EXPECT_NEAR(g.thigh_swing_deg, swing / std::sqrt(2.0) * 180 / M_PI, 0.5);
  // The lower ankle changes twice per cycle: 2 * 0.9 Hz.
  EXPECT_NEAR(g.cadence, 1.8, 0.15);
}

TEST(Gait, BackwardsAndTurningAreSigned) {
  Motion m = stepping(80, -1.0, 0.0);  // pelvis moves against its facing
  EXPECT_LT(gait_figures(joint_track_from_motion(m)).travel_along_facing_m, -3.5);
  for (int t = 0; t < m.frames(); ++t) m.set_rotation(t, 0, axis_rotation('Z', 0.02 * t) * y_up_to_z_up());
  EXPECT_NEAR(gait_figures(joint_track_from_motion(m)).turn_deg, 0.02 * 79 * 180 / M_PI, 1e-6);
}

TEST(Gait, StandingStillHasNoSlip) {
  const GaitFigures g = gait_figures(joint_track_from_motion(stepping(40, 0.0, 0.0)));
  EXPECT_TRUE(std::isnan(g.stance_slip));
  EXPECT_EQ(g.moving_frames, 0);
  EXPECT_THROW(gait_figures(joint_track_from_motion(stepping(1, 0.0, 0.0))), Error);
}

TEST(FootContact, LabelsNeedLowAndSlowFeet) {
  // Feet start at the floor: lower the body so the ankles are under the contact height.
  Motion standing = stepping(30, 0.0, 0.0);
  const auto pos = forward_kinematics(standing);
  const double ankle_z = pos[SMPL_LEFT_ANKLE].z();
  for (int t = 0; t < standing.frames(); ++t) standing.set_translation(t, standing.translation(t) - Vec3(0, 0, ankle_z - 0.08));
  auto labels = foot_contact_labels(joint_track_from_motion(standing));
  ASSERT_EQ(labels.size(), 30u * kNumContacts);
  EXPECT_EQ(labels[0], 1.f);  // left ankle low and still
  EXPECT_EQ(labels[1], 1.f);
  Motion gliding = standing;
  for (int t = 0; t < gliding.frames(); ++t) gliding.set_translation(t, gliding.translation(t) + Vec3(0, -0.05 * t, 0));
  labels = foot_contact_labels(joint_track_from_motion(gliding));  // 1 m/s: too fast for contact
  for (float v : labels) EXPECT_EQ(v, 0.f);
}

TEST(FootLock, PinsTheAnkleAndKeepsTheFootOrientation) {
  const int T = 40;
  Motion m = stepping(T, 0.6, 0.0);  // glides 1.2 m: the pinned ankle needs the knee to bend/stretch
  for (int t = 0; t < T; ++t)  // reach to spare
    for (int knee : {SMPL_LEFT_KNEE, SMPL_RIGHT_KNEE}) m.set_axis_angle(t, knee, Vec3(0.3, 0, 0));
  std::vector<float> contacts(T * kNumContacts, 0.f);
  for (int t = 10; t < 14; ++t) contacts[t * kNumContacts + 0] = 1.f;  // left ankle, 4 frames
  FootLockParams p;
  p.soft_reach = 0;  // a hard reach: the pin is met exactly and unpinned frames are untouched
  const Motion locked = foot_lock(m, contacts, p);
  const auto before = forward_kinematics(m), after = forward_kinematics(locked);
  const auto rot_before = global_rotations(m, -1), rot_after = global_rotations(locked, -1);
  auto at = [](const std::vector<Vec3>& v, int t, int j) { return v[t * 22 + j]; };
  // Inside the run the ankle stays at one place (the run's mean; both knees bend alike, so it
  // is at the floor's height: floating pins are tested below).
  Vec3 mean = Vec3::Zero();
  for (int t = 10; t < 14; ++t) mean += at(before, t, SMPL_LEFT_ANKLE) / 4.0;
  for (int t = 10; t < 14; ++t) {
    EXPECT_LT((at(after, t, SMPL_LEFT_ANKLE) - mean).norm(), 1e-6) << "frame " << t;
    EXPECT_LT(rotation_angle_between(rot_after[t * 22 + SMPL_LEFT_ANKLE], rot_before[t * 22 + SMPL_LEFT_ANKLE]), 1e-9);
    EXPECT_LT((at(after, t, SMPL_LEFT_HIP) - at(before, t, SMPL_LEFT_HIP)).norm(), 1e-12);  // pelvis untouched
  }
  // Far from the run (past the blend window) nothing changes; the right leg never does.
  for (int t : {0, 5, 18, 39})
    EXPECT_LT((at(after, t, SMPL_LEFT_ANKLE) - at(before, t, SMPL_LEFT_ANKLE)).norm(), 1e-12) << "frame " << t;
  for (int t = 0; t < T; ++t)
    EXPECT_LT((at(after, t, SMPL_RIGHT_ANKLE) - at(before, t, SMPL_RIGHT_ANKLE)).norm(), 1e-12);
  // Blending: the frame just before the run moves part of the way, not all of it.
  const double moved = (at(after, 9, SMPL_LEFT_ANKLE) - at(before, 9, SMPL_LEFT_ANKLE)).norm();
  const double full = (mean - at(before, 9, SMPL_LEFT_ANKLE)).norm();
  EXPECT_GT(moved, 0.2 * full);
  EXPECT_LT(moved, 0.99 * full);
  // Bone lengths are kept.
  for (int t = 0; t < T; ++t)
    EXPECT_NEAR((at(after, t, SMPL_LEFT_ANKLE) - at(after, t, SMPL_LEFT_KNEE)).norm(),
                (at(before, t, SMPL_LEFT_ANKLE) - at(before, t, SMPL_LEFT_KNEE)).norm(), 1e-9);
}

TEST(FootLock, SoftReachKeepsTheKneeOffStraightAndTheLegContinuous) {
  // Straight legs gliding 0.6 m/s with a 10-frame pin that ends beyond the leg's reach.
  const int T = 30;
  Motion m = stepping(T, 0.6, 0.0);
  std::vector<float> contacts(T * kNumContacts, 0.f);
  for (int t = 8; t < 18; ++t) contacts[t * kNumContacts + 0] = 1.f;
  FootLockParams hard, soft;
  hard.soft_reach = 0;
  ASSERT_GT(soft.soft_reach, 0);
  const Motion h = foot_lock(m, contacts, hard), s = foot_lock(m, contacts, soft);
  const auto ph = forward_kinematics(h), ps = forward_kinematics(s);
  auto leg_extension = [](const std::vector<Vec3>& p, int t) {  // hip-ankle distance / (thigh + shin)
    const Vec3 hip = p[t * 22 + SMPL_LEFT_HIP], knee = p[t * 22 + SMPL_LEFT_KNEE], ankle = p[t * 22 + SMPL_LEFT_ANKLE];
    return (ankle - hip).norm() / ((knee - hip).norm() + (ankle - knee).norm());
  };
  double hard_max = 0, soft_max = 0;
  for (int t = 0; t < T; ++t) {
    hard_max = std::max(hard_max, leg_extension(ph, t));
    soft_max = std::max(soft_max, leg_extension(ps, t));
  }
  EXPECT_GT(hard_max, 0.999);  // the hard clamp locks the knee straight
  EXPECT_LT(soft_max, 1.0 - 0.25 * soft.soft_reach);  // the soft one never does
  // Every frame is solved, pinned or not: a straight leg standing still is bent once, at the
  // start, and never jumps where a pin begins (softening pinned frames only would move the
  // knee ~8 cm there).
  const Motion still = stepping(T, 0.0, 0.0), still_locked = foot_lock(still, contacts, soft);
  const auto pst = forward_kinematics(still_locked);
  for (int t = 1; t < T; ++t)
    EXPECT_LT((pst[t * 22 + SMPL_LEFT_KNEE] - pst[(t - 1) * 22 + SMPL_LEFT_KNEE]).norm(), 1e-3) << "frame " << t;
  // In the middle of the run the soft leg still holds the foot near its pin (within 2 cm).
  const auto before = forward_kinematics(m);
  Vec3 mean = Vec3::Zero();
  for (int t = 8; t < 18; ++t) mean += before[t * 22 + SMPL_LEFT_ANKLE] / 10.0;
  for (int t = 11; t < 15; ++t) EXPECT_LT((ps[t * 22 + SMPL_LEFT_ANKLE] - mean).norm(), 0.02) << "frame " << t;
  FootLockParams bad;
  bad.soft_reach = 0.7;
  EXPECT_THROW(foot_lock(m, contacts, bad), Error);
}

TEST(FootLock, RunsAShortStepApartHandOverWithoutAJump) {
  // Two left-ankle contact runs 4 frames apart (not merged: more than 2) on a body gliding
  // 0.6 m/s: their pins are 0.3 m apart and their blend windows overlap. The ankle must go from
  // one pin to the other over those frames, not jump in one (taking the stronger pin did:
  // generated walks popped at 121-143 m/s^2 there, measured).
  const int T = 32;
  Motion m = stepping(T, 0.6, 0.0);
  for (int t = 0; t < T; ++t)
    for (int knee : {SMPL_LEFT_KNEE, SMPL_RIGHT_KNEE}) m.set_axis_angle(t, knee, Vec3(0.3, 0, 0));
  std::vector<float> contacts(T * kNumContacts, 0.f);
  for (int t = 8; t < 14; ++t) contacts[t * kNumContacts + 0] = 1.f;
  for (int t = 18; t < 24; ++t) contacts[t * kNumContacts + 0] = 1.f;
  FootLockParams p;
  p.soft_reach = 0;
  const auto after = forward_kinematics(foot_lock(m, contacts, p));
  double step = 0, accel = 0;
  for (int t = 1; t + 1 < T; ++t) {
    const Vec3 a = after[(t - 1) * 22 + SMPL_LEFT_ANKLE], b = after[t * 22 + SMPL_LEFT_ANKLE],
               c = after[(t + 1) * 22 + SMPL_LEFT_ANKLE];
    step = std::max(step, (c - b).norm());
    accel = std::max(accel, (c - 2 * b + a).norm() * kFps * kFps);
  }
  EXPECT_LT(step, 0.12) << "m in one frame";
  EXPECT_LT(accel, 40.0) << "m/s^2";
  // Both runs are still held at their own pins.
  EXPECT_LT((after[10 * 22 + SMPL_LEFT_ANKLE] - after[12 * 22 + SMPL_LEFT_ANKLE]).norm(), 1e-6);
  EXPECT_LT((after[20 * 22 + SMPL_LEFT_ANKLE] - after[22 * 22 + SMPL_LEFT_ANKLE]).norm(), 1e-6);
}

TEST(FootLock, AFloatingContactIsPinnedToTheFloor) {
  // Standing with slightly bent knees; from frame 10 hips and knees flex (knee twice the hip, so
  // the ankle stays under the hip) while the pelvis stays: both feet rise off the floor, as
  // generated squats lift their feet while the pelvis drops; the contacts stay on.
  const int T = 30;
  Motion m = stepping(T, 0.0, 0.0);
  for (int t = 0; t < T; ++t) {
    const double s = std::clamp((t - 10) / 5.0, 0.0, 1.0);
    for (int knee : {SMPL_LEFT_KNEE, SMPL_RIGHT_KNEE}) m.set_axis_angle(t, knee, Vec3(0.3 + 1.2 * s, 0, 0));
    for (int hip : {SMPL_LEFT_HIP, SMPL_RIGHT_HIP}) m.set_axis_angle(t, hip, Vec3(-0.15 - 0.6 * s, 0, 0));
  }
  const auto before = forward_kinematics(m);
  ASSERT_GT(before[25 * 22 + SMPL_LEFT_ANKLE].z(), before[0 * 22 + SMPL_LEFT_ANKLE].z() + 0.1) << "the feet float";
  const Vec3 drift = before[25 * 22 + SMPL_LEFT_ANKLE] - before[0 * 22 + SMPL_LEFT_ANKLE];
  ASSERT_LT(std::hypot(drift.x(), drift.y()), 0.05) << "and rise straight up";
  std::vector<float> contacts(T * kNumContacts, 1.f);
  const FootLockParams p;
  const auto after = forward_kinematics(foot_lock(m, contacts, p));
  for (int t = 0; t < T; ++t)
    for (int ankle : {SMPL_LEFT_ANKLE, SMPL_RIGHT_ANKLE})
      EXPECT_NEAR(after[t * 22 + ankle].z(), before[0 * 22 + ankle].z(), p.floor_tolerance + 0.01) << "frame " << t;
}

TEST(FootLock, AFarPinFadesOutInsteadOfStretchingTheLeg) {
  const int T = 30;
  Motion m = stepping(T, 3.0, 0.0);  // 3 m/s glide: a 20-frame pin is far out of reach
  std::vector<float> contacts(T * kNumContacts, 0.f);
  for (int t = 5; t < 25; ++t) contacts[t * kNumContacts + 1] = 1.f;
  const Motion locked = foot_lock(m, contacts);
  locked.validate("locked");
  const auto after = forward_kinematics(locked);
  for (int t = 0; t < T; ++t) EXPECT_TRUE(after[t * 22 + SMPL_RIGHT_ANKLE].allFinite());
  // The stretched leg still glides: the slip is not hidden.
  EXPECT_GT(gait_figures(joint_track_from_motion(locked)).stance_slip, 0.5);
}

TEST(FootLock, RejectsBadContacts) {
  Motion m = stepping(10, 1.0, 0.0);
  EXPECT_THROW(foot_lock(m, std::vector<float>(7, 0.f)), Error);
  std::vector<float> c(10 * kNumContacts, 0.f);
  c[3] = NAN;
  EXPECT_THROW(foot_lock(m, c), Error);
}

}  // namespace
}  // namespace sinc
