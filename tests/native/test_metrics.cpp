// Metric maths on synthetic motions with answers known in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "sinc/error.h"
#include "sinc/kinematics.h"
#include "sinc/metrics.h"
#include "sinc/parts.h"
#include "sinc/rotations.h"
#include "sinc/skeleton.h"

namespace sinc {
namespace {

constexpr double kFps = 20.0;

Mat3 rot_z(double a) {
  Mat3 R;
  R << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return R;
}

// A standing SMPL body (facing world -Y) whose limbs swing and whose pelvis follows a curve.
Motion swinging_motion(int frames, double speed = 0.8) {
  Motion m(frames, kFps);
  for (int t = 0; t < frames; ++t) {
    const double s = t / kFps;
    m.set_rotation(t, 0, rot_z(0.3 * std::sin(s)) * y_up_to_z_up());
    for (int j = 1; j < kNumBodyJoints; ++j) {
      const double a = 0.4 * std::sin(2.0 * s + 0.37 * j);
      m.set_axis_angle(t, j, Vec3(a, 0.5 * a * ((j % 3) - 1), 0.2 * std::cos(1.3 * s + j)));
    }
    m.set_translation(t, Vec3(0.2 * std::sin(s), -speed * s, 0.95 + 0.03 * std::sin(4 * s)));
  }
  return m;
}

// Same body, same poses, rigidly moved in the world: rotated about Z, shifted, raised.
Motion rigidly_moved(const Motion& in, double yaw, const Vec3& shift) {
  Motion m = in;
  const Mat3 R = rot_z(yaw);
  for (int t = 0; t < m.frames(); ++t) {
    m.set_rotation(t, 0, R * in.rotation(t, 0));
    m.set_translation(t, R * in.translation(t) + shift);
  }
  return m;
}

JointTrack flat_track(int frames, int joints = kNumBodyJoints) {
  JointTrack t;
  t.fps = kFps;
  t.frames = frames;
  t.joints = joints;
  t.xyz.assign(static_cast<size_t>(frames) * joints, Vec3(0, 0, 1.0));
  return t;
}

void expect_all_zero(const PositionalErrors& e, double tol) {
  EXPECT_NEAR(e.ape_root, 0, tol);
  EXPECT_NEAR(e.ape_traj, 0, tol);
  EXPECT_NEAR(e.ape_local, 0, tol);
  EXPECT_NEAR(e.ape_global, 0, tol);
  EXPECT_NEAR(e.ave_root, 0, tol);
  EXPECT_NEAR(e.ave_traj, 0, tol);
  EXPECT_NEAR(e.ave_local, 0, tol);
  EXPECT_NEAR(e.ave_global, 0, tol);
}

TEST(Metrics, IdenticalMotionsHaveZeroError) {
  const JointTrack a = joint_track_from_motion(swinging_motion(60));
  const PositionalErrors e = positional_errors(a, a);
  expect_all_zero(e, 1e-12);
  EXPECT_EQ(e.frames, 60);
}

TEST(Metrics, AlignmentRemovesARigidOffset) {
  const Motion ref = swinging_motion(80);
  const Motion moved = rigidly_moved(ref, 2.1, Vec3(3.0, -7.5, 0.4));
  const JointTrack a = joint_track_from_motion(moved), b = joint_track_from_motion(ref);
  // Unaligned the two are metres apart ...
  EXPECT_GT((a.at(10, 0) - b.at(10, 0)).norm(), 1.0);
  // ... aligned they are the same motion.
  expect_all_zero(positional_errors(a, b), 1e-9);
}

TEST(Metrics, AlignedTrackStartsAtOriginFacingPlusYOnTheFloor) {
  const JointTrack t = joint_track_align(joint_track_from_motion(rigidly_moved(swinging_motion(40), -0.7, Vec3(1, 2, 3))));
  EXPECT_NEAR(t.at(0, SMPL_PELVIS).x(), 0, 1e-12);
  EXPECT_NEAR(t.at(0, SMPL_PELVIS).y(), 0, 1e-12);
  EXPECT_NEAR(joint_track_floor(t), 0, 1e-12);
  EXPECT_NEAR(joint_track_heading(t, 0), M_PI / 2, 1e-9);
}

TEST(Metrics, RestPoseFacesMinusY) {
  Motion m(1, kFps);
  m.set_rotation(0, 0, y_up_to_z_up());
  // Not exactly: SMPL's rest hips and shoulders are slightly asymmetric (about 1 degree).
  EXPECT_NEAR(joint_track_heading(joint_track_from_motion(m), 0), -M_PI / 2, 0.03);
}

TEST(Metrics, TrajectoryDriftGivesTheClosedFormErrors) {
  // Same poses; the generated pelvis walks forward at v while the reference stands still.
  // (AVE compares per-axis variances, so the walk follows the body's exact heading, which
  // alignment turns onto +Y.)
  const int T = 41;
  const double v = 1.5;  // m/s
  Motion ref(T, kFps), gen(T, kFps);
  ref.set_rotation(0, 0, y_up_to_z_up());
  const double h = joint_track_heading(joint_track_from_motion(ref.slice(0, 1)), 0);
  for (int t = 0; t < T; ++t) {
    ref.set_rotation(t, 0, y_up_to_z_up());
    gen.set_rotation(t, 0, y_up_to_z_up());
    ref.set_translation(t, Vec3(0, 0, 0.9));
    gen.set_translation(t, Vec3(std::cos(h), std::sin(h), 0) * (v * t / kFps) + Vec3(0, 0, 0.9));
  }
  const PositionalErrors e = positional_errors(joint_track_from_motion(gen), joint_track_from_motion(ref));
  const double step = v / kFps;
  const double ape = step * (T - 1) / 2.0;          // mean of step * t over t = 0..T-1
  const double ave = step * step * T * (T + 1) / 12.0;  // variance of step * t, divisor T - 1
  EXPECT_NEAR(e.ape_root, ape, 1e-9);
  EXPECT_NEAR(e.ape_traj, ape, 1e-9);
  EXPECT_NEAR(e.ape_global, ape, 1e-9);
  EXPECT_NEAR(e.ape_local, 0, 1e-9);
  EXPECT_NEAR(e.ave_root, ave, 1e-9);
  EXPECT_NEAR(e.ave_traj, ave, 1e-9);
  EXPECT_NEAR(e.ave_global, ave, 1e-9);
  EXPECT_NEAR(e.ave_local, 0, 1e-9);
}

TEST(Metrics, ComparesOnTheCommonLength) {
  const Motion ref = swinging_motion(30);
  Motion gen = swinging_motion(50);
  // Frames after the reference's end are garbage; they must not count.
  for (int t = 30; t < 50; ++t) gen.set_translation(t, Vec3(40, 40, 5));
  const PositionalErrors e = positional_errors(joint_track_from_motion(gen), joint_track_from_motion(ref));
  EXPECT_EQ(e.frames, 30);
  expect_all_zero(e, 1e-12);
}

TEST(Metrics, LocalErrorSeesALimbButNotTheTrajectory) {
  const Motion ref = swinging_motion(40);
  Motion gen = ref;
  for (int t = 0; t < 40; ++t) gen.set_axis_angle(t, SMPL_RIGHT_SHOULDER, Vec3(0, 0, 1.2));  // arm raised
  const PositionalErrors e = positional_errors(joint_track_from_motion(gen), joint_track_from_motion(ref));
  EXPECT_GT(e.ape_local, 0.01);
  EXPECT_GT(e.ape_global, 0.01);
  EXPECT_NEAR(e.ape_root, 0, 1e-9);
  EXPECT_NEAR(e.ape_traj, 0, 1e-9);
}

TEST(Metrics, PartErrorSeesOnlyTheSelectedJoints) {
  const Motion ref = swinging_motion(40);
  Motion gen = ref;
  for (int t = 0; t < 40; ++t) gen.set_axis_angle(t, SMPL_RIGHT_SHOULDER, Vec3(0, 0, 1.2));  // arm raised
  const JointTrack g = joint_track_from_motion(gen), r = joint_track_from_motion(ref);
  const PositionalErrors right = positional_errors(g, r, part_joints(PART_RIGHT_ARM));
  const PositionalErrors left = positional_errors(g, r, part_joints(PART_LEFT_ARM));
  const PositionalErrors none = positional_errors(g, r);
  // the raised arm's joints moved: their error is larger than the all-joint local mean
  EXPECT_GT(right.ape_part, right.ape_local);
  EXPECT_NEAR(left.ape_part, 0, 1e-9);
  EXPECT_NEAR(left.ave_part, 0, 1e-9);
  EXPECT_EQ(right.part_frames, 40);
  EXPECT_EQ(none.part_frames, 0);
  EXPECT_EQ(none.part_sequences, 0);
  EXPECT_THROW(positional_errors(g, r, {0}), Error);  // the pelvis is not a local joint
  // set mean: only sequences with parts count
  const PositionalErrors m = positional_errors_mean({right, none, left});
  EXPECT_NEAR(m.ape_part, right.ape_part / 2, 1e-12);
  EXPECT_EQ(m.part_sequences, 2);
}

TEST(Metrics, SetMeanWeightsApeByFramesAndAveBySequences) {
  PositionalErrors a, b;
  a.ape_root = 1; a.ave_root = 1; a.frames = 10; a.sequences = 1;
  b.ape_root = 4; b.ave_root = 4; b.frames = 30; b.sequences = 1;
  const PositionalErrors m = positional_errors_mean({a, b});
  EXPECT_NEAR(m.ape_root, (10 * 1 + 30 * 4) / 40.0, 1e-12);
  EXPECT_NEAR(m.ave_root, 2.5, 1e-12);
  EXPECT_EQ(m.frames, 40);
  EXPECT_EQ(m.sequences, 2);
  EXPECT_EQ(positional_errors_mean({}).sequences, 0);
}

TEST(Metrics, BadInputIsAClearError) {
  JointTrack a = joint_track_from_motion(swinging_motion(20));
  JointTrack b = a;
  b.fps = 30;
  EXPECT_THROW(positional_errors(a, b), Error);
  EXPECT_THROW(positional_errors(joint_track_head(a, 1), a), Error);
  JointTrack nan = a;
  nan.at(3, 5).x() = std::nan("");
  EXPECT_THROW(positional_errors(nan, a), Error);
  JointTrack short_xyz = a;
  short_xyz.xyz.pop_back();
  EXPECT_THROW(animator_metrics(short_xyz), Error);
  try {
    animator_metrics(nan);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("frame 3, joint 5"), std::string::npos) << e.what();
  }
}

TEST(Metrics, JitterOfAlternatingNoiseIsEightTimesTheAmplitude) {
  JointTrack t = flat_track(30);
  const double eps = 0.002;
  for (int f = 0; f < t.frames; ++f)
    for (int j = 0; j < t.joints; ++j) t.at(f, j).x() += (f % 2 ? -eps : eps);
  const AnimatorMetrics a = animator_metrics(t);
  EXPECT_NEAR(a.jitter, 8 * eps * kFps * kFps * kFps, 1e-6);
  EXPECT_EQ(a.jerk_samples, 27L * kNumBodyJoints);
}

TEST(Metrics, JitterOfACubicIsItsJerk) {
  JointTrack t = flat_track(25);
  const double c = 0.7;  // x = c s^3 -> jerk 6c, exactly for the third difference
  for (int f = 0; f < t.frames; ++f)
    for (int j = 0; j < t.joints; ++j) t.at(f, j).y() = c * std::pow(f / kFps, 3);
  EXPECT_NEAR(animator_metrics(t).jitter, 6 * c, 1e-6);
  EXPECT_NEAR(animator_metrics(flat_track(25)).jitter, 0, 1e-12);
  EXPECT_EQ(animator_metrics(flat_track(3)).jerk_samples, 0);
}

// Feet on the ground (ankles 8 cm, toe bases 3 cm up), moving horizontally at `speed`.
JointTrack feet_track(int frames, double speed, double lift = 0.0) {
  JointTrack t = flat_track(frames);
  for (int f = 0; f < frames; ++f)
    for (int j : {SMPL_LEFT_ANKLE, SMPL_RIGHT_ANKLE, SMPL_LEFT_FOOT, SMPL_RIGHT_FOOT}) {
      const bool ankle = j == SMPL_LEFT_ANKLE || j == SMPL_RIGHT_ANKLE;
      t.at(f, j) = Vec3(speed * f / kFps, j % 2 ? 0.1 : -0.1, (ankle ? 0.08 : 0.03) + lift);
    }
  return t;
}

TEST(Metrics, PlantedFeetDoNotSkate) {
  const AnimatorMetrics a = animator_metrics(feet_track(20, 0.0));
  EXPECT_NEAR(a.foot_contact_ratio, 1.0, 1e-12);
  EXPECT_NEAR(a.foot_skate_speed, 0.0, 1e-12);
  EXPECT_NEAR(a.foot_skate_ratio, 0.0, 1e-12);
  EXPECT_NEAR(a.penetration_max, 0.0, 1e-12);
}

TEST(Metrics, SlidingFootIsDetected) {
  const AnimatorMetrics a = animator_metrics(feet_track(20, 0.5));
  EXPECT_EQ(a.contact_samples, 19L * 4);
  EXPECT_NEAR(a.foot_skate_speed, 0.5, 1e-9);
  EXPECT_NEAR(a.foot_skate_ratio, 1.0, 1e-12);
}

TEST(Metrics, FeetInTheAirAreNotContacts) {
  const AnimatorMetrics a = animator_metrics(feet_track(20, 0.5, 0.3));
  EXPECT_EQ(a.contact_samples, 0);
  EXPECT_NEAR(a.foot_skate_speed, 0.0, 1e-12);
  // A fast vertical foot near the floor (stamping) is no contact either.
  JointTrack stamp = feet_track(20, 0.0);
  for (int f = 0; f < 20; ++f) stamp.at(f, SMPL_LEFT_FOOT).z() = f % 2 ? 0.0 : 0.05;  // 1 m/s up and down
  EXPECT_EQ(animator_metrics(stamp).contact_samples, 19L * 3);
}

TEST(Metrics, GroundPenetration) {
  JointTrack t = feet_track(10, 0.0);
  for (int f = 0; f < 5; ++f) t.at(f, SMPL_RIGHT_FOOT).z() = -0.03;
  t.at(2, SMPL_RIGHT_FOOT).z() = -0.05;
  const AnimatorMetrics a = animator_metrics(t);
  EXPECT_NEAR(a.penetration_max, 0.05, 1e-12);
  EXPECT_NEAR(a.penetration_mean, (4 * 0.03 + 0.05) / 40.0, 1e-12);
  EXPECT_NEAR(a.penetration_ratio, 0.5, 1e-12);
}

TEST(Metrics, AnimatorSetMeanIsSampleWeighted) {
  const AnimatorMetrics slow = animator_metrics(feet_track(11, 0.2));   // 10 steps x 4 contacts
  const AnimatorMetrics fast = animator_metrics(feet_track(31, 0.6));   // 30 steps x 4 contacts
  const AnimatorMetrics m = animator_metrics_mean({slow, fast});
  EXPECT_NEAR(m.foot_skate_speed, (40 * 0.2 + 120 * 0.6) / 160.0, 1e-9);
  EXPECT_EQ(m.frames, 42);
}

TEST(Metrics, TemosScoreRange) {
  const float a[3] = {1, 2, 3}, b[3] = {-1, -2, -3}, c[3] = {3, 0, -1};
  EXPECT_NEAR(temos_score(a, a, 3), 1.0, 1e-12);
  EXPECT_NEAR(temos_score(a, b, 3), 0.0, 1e-12);
  EXPECT_NEAR(temos_score(a, c, 3), 0.5, 1e-12);  // orthogonal
}

TEST(Metrics, RetrievalRanks) {
  // Positive is candidate 0. Ranks: 1, 3, 2 (a tie counts against), 5.
  const std::vector<std::vector<double>> s = {
      {0.9, 0.1, 0.2, 0.3, 0.0}, {0.5, 0.6, 0.7, 0.1, 0.2}, {0.5, 0.5, 0.1, 0.2, 0.3}, {0.1, 0.2, 0.3, 0.4, 0.5}};
  const RetrievalScores r = retrieval_scores(s);
  EXPECT_EQ(r.queries, 4);
  EXPECT_EQ(r.candidates, 5);
  EXPECT_NEAR(r.r1, 0.25, 1e-12);
  EXPECT_NEAR(r.r2, 0.5, 1e-12);
  EXPECT_NEAR(r.r3, 0.75, 1e-12);
  EXPECT_NEAR(r.r5, 1.0, 1e-12);
  EXPECT_NEAR(r.median_rank, 2.5, 1e-12);
  EXPECT_THROW(retrieval_scores({{0.1, 0.2}, {0.3}}), Error);
}

}  // namespace
}  // namespace sinc
