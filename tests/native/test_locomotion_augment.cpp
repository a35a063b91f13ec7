// Walks backwards and in a circle made from a real forward walk, and runs made longer by their
// own gait cycle (sinc/locomotion_augment.h): the made motions do what their texts say, and the
// feet stay as planted as in the source.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "sinc/error.h"
#include "sinc/gait.h"
#include "sinc/load.h"
#include "sinc/locomotion_augment.h"
#include "sinc/metrics.h"

namespace sinc {
namespace {

Motion real_take(const std::string& name) {
  const char* env = std::getenv("SINC_DATA_CACHE");
  const std::string cache = env && *env ? env : std::string(SINC_SOURCE_DIR) + "/build/data-cache";
  const std::string path = cache + "/bandai-namco-2/Bandai-Namco-Research-Motiondataset-2/data/" + name + ".bvh";
  if (!std::ifstream(path)) return Motion();
  return load_bvh_smpl(path, 20.0);
}
Motion real_walk() { return real_take("dataset-2_walk_normal_001"); }

// Largest frame-to-frame move of any joint (m): a seam that pops shows here.
double largest_joint_step(const Motion& m) {
  const JointTrack t = joint_track_from_motion(m);
  double out = 0;
  for (int f = 1; f < t.frames; ++f)
    for (int j = 0; j < t.joints; ++j) out = std::max(out, (t.at(f, j) - t.at(f - 1, j)).norm());
  return out;
}

GaitFigures figures(const Motion& m) { return gait_figures(joint_track_from_motion(m)); }

// The naive bend: the body turned about its pelvis, the pelvis path's steps rotated.
Motion bent_about_pelvis(const Motion& m, double degrees_per_second) {
  Motion out = m;
  Vec3 p = m.translation(0);
  for (int t = 0; t < m.frames(); ++t) {
    const Mat3 R = axis_rotation('Z', degrees_per_second * M_PI / 180.0 * t / m.fps);
    if (t > 0) p += R * (m.translation(t) - m.translation(t - 1));
    out.set_rotation(t, 0, R * m.rotation(t, 0));
    out.set_translation(t, p);
  }
  return out;
}

TEST(LocomotionAugment, ReversedWalkWalksBackwardsWithTheSameGait) {
  const Motion walk = real_walk();
  if (walk.frames() == 0) GTEST_SKIP() << "Bandai-Namco set 2 not unpacked";
  const GaitFigures fwd = figures(walk), back = figures(time_reversed(walk));
  ASSERT_GT(fwd.travel_along_facing_m, 2.0);
  EXPECT_NEAR(back.travel_along_facing_m, -fwd.travel_along_facing_m, 0.25);
  EXPECT_NEAR(back.thigh_swing_deg, fwd.thigh_swing_deg, 0.5);
  EXPECT_NEAR(back.cadence, fwd.cadence, 0.2);
  EXPECT_NEAR(back.stance_slip, fwd.stance_slip, 0.02);
  const Motion twice = time_reversed(time_reversed(walk));
  EXPECT_EQ(twice.poses, walk.poses);
  EXPECT_EQ(twice.trans, walk.trans);
}

TEST(LocomotionAugment, BentWalkTurnsAtItsRateAndKeepsTheFeetPlanted) {
  const Motion walk = real_walk();
  if (walk.frames() == 0) GTEST_SKIP() << "Bandai-Namco set 2 not unpacked";
  const GaitFigures fwd = figures(walk);
  for (double rate : {60.0, -45.0}) {
    const Motion circle = bent_onto_circle(walk, rate);
    ASSERT_EQ(circle.frames(), walk.frames());
    const GaitFigures g = figures(circle);
    EXPECT_NEAR(g.turn_deg - fwd.turn_deg, rate * (walk.frames() - 1) / walk.fps, 3.0) << rate;
    EXPECT_NEAR(g.thigh_swing_deg, fwd.thigh_swing_deg, 1.0) << rate;
    // Pivoting on the stance ankle: planted feet stay planted (a turn about the pelvis would
    // slide them by the turn rate times their distance from it).
    EXPECT_LT(g.stance_slip, fwd.stance_slip + 0.05) << rate;
    // (measured on this take: source 0.039, bent 0.039, about the pelvis 0.10-0.13)
    EXPECT_GT(figures(bent_about_pelvis(walk, rate)).stance_slip, g.stance_slip + 0.04) << rate;
    // The pelvis keeps its speed and height.
    EXPECT_NEAR(g.pelvis_speed, fwd.pelvis_speed, 0.1 * fwd.pelvis_speed) << rate;
    for (int t = 0; t < walk.frames(); t += 10) EXPECT_NEAR(circle.translation(t).z(), walk.translation(t).z(), 1e-9);
  }
}

TEST(LocomotionAugment, StraightenedCircleGoesStraightWithTheSameGait) {
  const Motion walk = real_walk();
  if (walk.frames() == 0) GTEST_SKIP() << "Bandai-Namco set 2 not unpacked";
  const GaitFigures fwd = figures(walk);
  for (double rate : {45.0, -70.0}) {
    const Motion circle = bent_onto_circle(walk, rate);
    const GaitFigures c = figures(circle), s = figures(straightened(circle));
    ASSERT_GT(std::abs(c.turn_deg), 100.0) << rate;
    EXPECT_LT(std::abs(s.turn_deg), 1.0) << rate;  // its own mean rate removed, the walk's small drift too
    EXPECT_NEAR(s.thigh_swing_deg, fwd.thigh_swing_deg, 1.0) << rate;
    EXPECT_LT(s.stance_slip, fwd.stance_slip + 0.05) << rate;  // still pivoting on the stance ankle
    EXPECT_NEAR(s.pelvis_speed, fwd.pelvis_speed, 0.1 * fwd.pelvis_speed) << rate;
  }
  // Only the circling jog is straightened, into content "jog", without the test wording.
  Clip jog, run;
  jog.id = "j";
  jog.content = "jogLeftCircle4StepsRstart";
  jog.texts = {"jog in a left circle"};
  jog.motion = bent_onto_circle(walk, 45.0);
  run = jog;
  run.content = "run";
  const std::vector<Clip> made = straightened_jogs({&jog, &run});
  ASSERT_EQ(made.size(), 1u);
  EXPECT_EQ(made[0].content, "jog");
  EXPECT_EQ(made[0].id, "j#straight");
  EXPECT_EQ(std::count(made[0].texts.begin(), made[0].texts.end(), "jog forward"), 0);
  EXPECT_TRUE(is_loopable_gait("jog"));
  EXPECT_TRUE(is_loopable_gait("sneak2StepsLStart"));
  EXPECT_FALSE(is_loopable_gait("walk-turn-left"));
  EXPECT_EQ(straightened(Motion(1, 20.0)).frames(), 1);
}

TEST(LocomotionAugment, OnlyWalksAreAugmentedDeterministically) {
  Clip walk, wave;
  walk.id = "w";
  walk.content = "walk";
  walk.texts = {"walk forward"};
  walk.motion = Motion(30, 20.0);
  for (int t = 0; t < 30; ++t) walk.motion.set_translation(t, Vec3(0, -0.06 * t, 0.9));
  wave = walk;
  wave.id = "v";
  wave.content = "wave-right-hand";
  const std::vector<Clip> a = locomotion_augmentations({&walk, &wave}, 3), b = locomotion_augmentations({&walk, &wave}, 3);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].content, "walk-back");
  EXPECT_EQ(a[0].texts.front(), "walk backwards");
  EXPECT_EQ(a[1].content, "walk-circle");
  EXPECT_EQ(a[1].texts.front(), "walk in a circle");
  EXPECT_EQ(a[1].motion.trans, b[1].motion.trans);
  EXPECT_EQ(a[0].id, "w#back");
}

TEST(LocomotionAugment, LoopedRunRunsOnWithTheSameGaitAndNoPop) {
  const Motion run = real_take("dataset-2_run_normal_001");
  if (run.frames() == 0) GTEST_SKIP() << "Bandai-Namco set 2 not unpacked";
  ASSERT_LT(run.seconds(), 5.0);
  const GaitCycle cycle = best_gait_cycle(run);
  EXPECT_GE(cycle.b - cycle.a, 12);
  EXPECT_LT(cycle.error, 0.06);
  const Motion looped = looped_gait(run, cycle, 8.0);
  ASSERT_GE(looped.seconds(), 8.0);
  // It starts as the take does and ends as it ends.
  for (int t = 0; t < cycle.b; ++t) EXPECT_EQ(looped.translation(t), run.translation(t));
  for (int j = 1; j < run.num_joints; ++j)
    EXPECT_TRUE(looped.rotation(looped.frames() - 1, j).isApprox(run.rotation(run.frames() - 1, j), 1e-9));
  const GaitFigures src = figures(run), g = figures(looped);
  EXPECT_NEAR(g.thigh_swing_deg, src.thigh_swing_deg, 1.5);
  EXPECT_NEAR(g.cadence, src.cadence, 0.3);
  EXPECT_NEAR(g.stance_slip, src.stance_slip, 0.06);
  EXPECT_NEAR(g.pelvis_speed, src.pelvis_speed, 0.1 * src.pelvis_speed);
  // Going on along its path, seams no bigger than the take's own fastest joint move.
  EXPECT_GT(g.travel_along_facing_m, 1.5 * src.travel_along_facing_m);
  EXPECT_LT(largest_joint_step(looped), 1.1 * largest_joint_step(run));
}

TEST(LocomotionAugment, LoopedTurnKeepsTurning) {
  // A body stepping in place while turning at 90 degrees per second, one 0.8 s cycle.
  Motion turn(40, 20.0);
  for (int t = 0; t < 40; ++t) {
    const double phase = 2 * M_PI * t / 16.0;
    turn.set_rotation(t, 0, axis_rotation('z', M_PI / 2 * t / 20.0) * axis_rotation('x', M_PI / 2));
    turn.set_rotation(t, SMPL_LEFT_HIP, axis_rotation('x', 0.4 * std::sin(phase)));
    turn.set_rotation(t, SMPL_RIGHT_HIP, axis_rotation('x', -0.4 * std::sin(phase)));
    turn.set_translation(t, Vec3(0, 0, 0.9));
  }
  const GaitCycle cycle = best_gait_cycle(turn);
  EXPECT_EQ((cycle.b - cycle.a) % 16, 0);
  EXPECT_LT(cycle.error, 1e-6);
  const Motion looped = looped_gait(turn, cycle, 6.0);
  EXPECT_NEAR(figures(looped).turn_deg, 90.0 * (looped.frames() - 1) / 20.0, 1.0);
  EXPECT_EQ(looped_gait(turn, cycle, 1.0).frames(), 40);  // long enough already
  EXPECT_THROW(best_gait_cycle(turn.slice(0, 20)), Error);
  EXPECT_THROW(looped_gait(turn, GaitCycle{10, 50, 0}, 6.0), Error);
}

// The most any frame's heading strays from the first frame's (degrees).
double largest_heading_offset_deg(const Motion& m) {
  const JointTrack track = joint_track_from_motion(m);
  const double h0 = joint_track_heading(track, 0);
  double worst = 0;
  for (int t = 0; t < track.frames; ++t)
    worst = std::max(worst, std::abs(std::remainder(joint_track_heading(track, t) - h0, 2 * M_PI)));
  return worst * 180.0 / M_PI;
}

TEST(LocomotionAugment, AStraightenedJogFacesAheadAllAlongAndWhenLooped) {
  // A jog in place that goes straight for 1.2 s, then turns at 90 degrees per second (the data's
  // jogs in a circle start almost straight and turn hard at the end).
  Clip jog;
  jog.id = "j";
  jog.content = "jogLeftCircle4StepsRstart";
  jog.texts = {"jog in a circle to the left"};
  jog.motion = Motion(48, 20.0);
  for (int t = 0; t < 48; ++t) {
    const double phase = 2 * M_PI * t / 16.0, heading = t < 24 ? 0.0 : M_PI / 2 * (t - 24) / 20.0;
    jog.motion.set_rotation(t, 0, axis_rotation('z', heading) * axis_rotation('x', M_PI / 2));
    jog.motion.set_rotation(t, SMPL_LEFT_HIP, axis_rotation('x', 0.4 * std::sin(phase)));
    jog.motion.set_rotation(t, SMPL_RIGHT_HIP, axis_rotation('x', -0.4 * std::sin(phase)));
    jog.motion.set_translation(t, Vec3(0, 0, 0.9));
  }
  const std::vector<Clip> straight = straightened_jogs({&jog});
  ASSERT_EQ(straight.size(), 1u);
  EXPECT_NEAR(figures(straight[0].motion).turn_deg, 0.0, 1.0);
  // Every frame faces within 15 degrees of the first: the stride-long fit rounds the kink at 1.2 s
  // (12 degrees there).
  EXPECT_LT(largest_heading_offset_deg(straight[0].motion), 15.0);
  // A constant counter-turn at the clip's mean rate ends facing ahead too, but faces 30 degrees
  // off in between: a "straight" jog that curves.
  const double mean_rate = -figures(jog.motion).turn_deg / ((jog.motion.frames() - 1) / jog.motion.fps);
  EXPECT_GT(largest_heading_offset_deg(bent_onto_circle(jog.motion, mean_rate)), 25.0);
  const std::vector<Clip> looped = looped_gaits({&straight[0]}, 6.0);
  ASSERT_EQ(looped.size(), 1u);
  EXPECT_GE(looped[0].motion.seconds(), 6.0);
  EXPECT_NEAR(figures(looped[0].motion).turn_deg, 0.0, 5.0);
  EXPECT_LT(largest_heading_offset_deg(looped[0].motion), 15.0);
}

TEST(LocomotionAugment, OnlyShortGaitsAreLooped) {
  Clip run, wave, long_run;
  run.id = "r";
  run.content = "run";
  run.texts = {"run forward"};
  run.motion = Motion(40, 20.0);
  for (int t = 0; t < 40; ++t) {
    run.motion.set_rotation(t, 0, axis_rotation('x', M_PI / 2));
    run.motion.set_rotation(t, SMPL_LEFT_KNEE, axis_rotation('x', 0.5 + 0.5 * std::sin(2 * M_PI * t / 16.0)));
    run.motion.set_translation(t, Vec3(0, 0.15 * t, 0.9));
  }
  wave = run;
  wave.content = "wave-right-hand";
  long_run = run;
  long_run.motion = looped_gait(run.motion, best_gait_cycle(run.motion), 6.0);
  const std::vector<Clip> out = looped_gaits({&run, &wave, &long_run}, 5.0);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].id, "r#loop");
  EXPECT_EQ(out[0].content, "run");
  EXPECT_EQ(out[0].texts, run.texts);
  EXPECT_GE(out[0].motion.seconds(), 5.0);
}

}  // namespace
}  // namespace sinc
