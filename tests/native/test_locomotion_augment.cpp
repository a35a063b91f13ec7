// Walks backwards and in a circle made from a real forward walk (sinc/locomotion_augment.h):
// the made motions do what their texts say, and the feet stay as planted as in the source.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "sinc/gait.h"
#include "sinc/load.h"
#include "sinc/locomotion_augment.h"
#include "sinc/metrics.h"

namespace sinc {
namespace {

Motion real_walk() {
  const char* env = std::getenv("SINC_DATA_CACHE");
  const std::string cache = env && *env ? env : std::string(SINC_SOURCE_DIR) + "/build/data-cache";
  const std::string path = cache + "/bandai-namco-2/Bandai-Namco-Research-Motiondataset-2/data/dataset-2_walk_normal_001.bvh";
  if (!std::ifstream(path)) return Motion();
  return load_bvh_smpl(path, 20.0);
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

}  // namespace
}  // namespace sinc
