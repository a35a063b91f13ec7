// Compositor (SPEC §2): every joint from the right source (exact), translation from the leg
// owner, ordering and ties, trimming, fps, canonical frame; compatibility and the sampler;
// and a real Bandai-Namco walk + right-hand wave that must walk and wave.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>

#include "sinc/compose.h"
#include "sinc/error.h"
#include "sinc/features.h"
#include "sinc/kinematics.h"
#include "sinc/load.h"

using namespace sinc;

namespace {

// A motion with distinct random rotations on every joint and a wandering trajectory with an
// arbitrary heading, so that any joint taken from the wrong source is detected.
Motion random_motion(int frames, double fps, uint64_t seed, int joints = 22) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-0.8, 0.8), step(-0.03, 0.05);
  Motion m(frames, fps, joints);
  const double heading = angle(rng) * 3.0;
  Vec3 p(angle(rng), angle(rng), 0.9);
  for (int t = 0; t < frames; ++t) {
    for (int j = 0; j < joints; ++j) m.set_axis_angle(t, j, Vec3(angle(rng), angle(rng), angle(rng)));
    // Root: Y-up rest to Z-up world, a heading about Z, and a small wobble.
    const Mat3 root = axis_rotation('Z', heading) * axis_rotation('X', M_PI / 2) *
                      axis_angle_to_matrix(Vec3(angle(rng), angle(rng), angle(rng)) * 0.1);
    m.set_rotation(t, 0, root);
    p += Vec3(step(rng), step(rng), step(rng) * 0.1);
    m.set_translation(t, p);
  }
  return m;
}

PartSet parts(std::initializer_list<BodyPart> ps) {
  PartSet s;
  for (BodyPart p : ps) s.set(p);
  return s;
}

// Checks that every joint of `out` equals joint j of `sources[source[j]]` (already trimmed and
// canonicalised the way the compositor does), exactly for non-root joints.
void expect_joints_from(const ComposeResult& r, const Motion& base, const Motion& overlay,
                        const std::vector<int>& expected_source) {
  ASSERT_EQ(r.joint_source, expected_source);
  const Motion& out = r.motion;
  ASSERT_EQ(out.frames(), base.frames());
  for (int t = 0; t < out.frames(); ++t)
    for (int j = 1; j < out.num_joints; ++j) {
      const Motion& src = expected_source[j] ? overlay : base;
      for (int k = 0; k < 3; ++k)
        ASSERT_EQ(out.poses[(t * out.num_joints + j) * 3 + k], src.poses[(t * src.num_joints + j) * 3 + k])
            << "frame " << t << " joint " << j;
    }
}

std::vector<int> sources_for(PartSet overlay_parts, int joints = 22) {
  std::vector<int> s(joints, 0);
  for (int j = 0; j < joints; ++j) s[j] = overlay_parts.has(joint_part(j)) ? 1 : 0;
  return s;
}

void expect_same_root(const Motion& out, const Motion& owner) {
  ASSERT_EQ(out.frames(), owner.frames());
  for (int t = 0; t < out.frames(); ++t) {
    EXPECT_LT((out.translation(t) - owner.translation(t)).norm(), 1e-9) << "frame " << t;
    EXPECT_LT((out.rotation(t, 0) - owner.rotation(t, 0)).norm(), 1e-9) << "frame " << t;
  }
}

const PartSet kWalk = parts({PART_GLOBAL, PART_LEFT_LEG, PART_RIGHT_LEG});
const PartSet kWaveRight = parts({PART_RIGHT_ARM});

}  // namespace

TEST(Compose, ArmOverlayKeepsBaseLegsRootAndTranslation) {
  const Motion walk = random_motion(60, 30, 1), wave = random_motion(60, 30, 2);
  const ComposeResult r = compose_motions(walk, kWalk, wave, kWaveRight);
  EXPECT_FALSE(r.swapped);
  EXPECT_EQ(r.base_parts, kWalk);
  EXPECT_EQ(r.overlay_parts, kWaveRight);
  expect_joints_from(r, canonicalize(walk), canonicalize(wave), sources_for(kWaveRight));
  expect_same_root(r.motion, canonicalize(walk));  // translation from the leg owner (the base)
}

TEST(Compose, SwapsSoTheOverlayHasFewerParts) {
  const Motion walk = random_motion(60, 30, 1), wave = random_motion(60, 30, 2);
  const ComposeResult r = compose_motions(wave, kWaveRight, walk, kWalk);
  EXPECT_TRUE(r.swapped);
  EXPECT_EQ(r.base_parts, kWalk);
  const ComposeResult direct = compose_motions(walk, kWalk, wave, kWaveRight);
  EXPECT_EQ(r.motion.poses, direct.motion.poses);
  EXPECT_EQ(r.motion.trans, direct.motion.trans);
}

TEST(Compose, LegOverlayBringsBothLegsGlobalAndTranslation) {
  const PartSet upper = parts({PART_TORSO, PART_LEFT_ARM, PART_RIGHT_ARM});
  const PartSet kick = parts({PART_LEFT_LEG});
  const Motion a = random_motion(40, 30, 3), b = random_motion(40, 30, 4);
  const ComposeResult r = compose_motions(a, upper, b, kick);
  EXPECT_FALSE(r.swapped);
  // Overlay uses a leg: global + both legs from it, though it names only the left leg.
  expect_joints_from(r, canonicalize(a), canonicalize(b), sources_for(kWalk));
  expect_same_root(r.motion, canonicalize(b));
}

TEST(Compose, TieKeepsOrderAndOverlayWinsOnOverlap) {
  const PartSet arms = parts({PART_LEFT_ARM, PART_RIGHT_ARM});
  const PartSet legs = parts({PART_LEFT_LEG, PART_RIGHT_LEG});
  const Motion a = random_motion(30, 30, 5), b = random_motion(30, 30, 6);
  const ComposeResult tie = compose_motions(a, arms, b, legs);
  EXPECT_FALSE(tie.swapped) << "no swap on ties";
  expect_joints_from(tie, canonicalize(a), canonicalize(b), sources_for(kWalk));
  expect_same_root(tie.motion, canonicalize(b));

  // Overlapping sets (not compatible for training, but the compositor must still be exact).
  const PartSet big = parts({PART_GLOBAL, PART_TORSO, PART_LEFT_ARM, PART_LEFT_LEG, PART_RIGHT_LEG});
  const PartSet small = parts({PART_TORSO, PART_RIGHT_ARM});
  const ComposeResult over = compose_motions(a, big, b, small);
  expect_joints_from(over, canonicalize(a), canonicalize(b), sources_for(small));
  expect_same_root(over.motion, canonicalize(a));
}

TEST(Compose, TrimsToTheShorterLengthFromStartOrCentred) {
  const Motion a = random_motion(50, 30, 7), b = random_motion(80, 30, 8);
  const ComposeResult start = compose_motions(a, kWalk, b, kWaveRight, TRIM_FROM_START);
  EXPECT_EQ(start.motion.frames(), 50);
  expect_joints_from(start, canonicalize(a), canonicalize(b).slice(0, 50), sources_for(kWaveRight));

  const ComposeResult centred = compose_motions(a, kWalk, b, kWaveRight, TRIM_CENTERED);
  EXPECT_EQ(centred.motion.frames(), 50);
  expect_joints_from(centred, canonicalize(a), canonicalize(b).slice(15, 65), sources_for(kWaveRight));

  // Centred trim of the leg owner: its middle, re-canonicalised (starts at the origin).
  const ComposeResult legs_long = compose_motions(b, kWaveRight, a, kWalk, TRIM_CENTERED);
  EXPECT_TRUE(legs_long.swapped);
  const ComposeResult legs_long2 = compose_motions(a, kWaveRight, b, kWalk, TRIM_CENTERED);
  expect_same_root(legs_long2.motion, canonicalize(canonicalize(b).slice(15, 65)));
  EXPECT_EQ(legs_long.motion.frames(), 50);
}

TEST(Compose, ResultIsCanonicalAndStartsAtTheOrigin) {
  const Motion a = random_motion(45, 30, 9), b = random_motion(70, 30, 10);
  for (TrimMode mode : {TRIM_FROM_START, TRIM_CENTERED})
    for (const auto& [pa, pb] : std::vector<std::pair<PartSet, PartSet>>{
             {kWalk, kWaveRight}, {kWaveRight, kWalk}, {parts({PART_TORSO}), parts({PART_LEFT_LEG})}}) {
      const Motion out = compose_motions(a, pa, b, pb, mode).motion;
      EXPECT_NEAR(out.translation(0).x(), 0.0, 1e-12);
      EXPECT_NEAR(out.translation(0).y(), 0.0, 1e-12);
      const Motion again = canonicalize(out);
      for (int t = 0; t < out.frames(); ++t) {
        ASSERT_LT((again.translation(t) - out.translation(t)).norm(), 1e-9);
        ASSERT_LT((again.rotation(t, 0) - out.rotation(t, 0)).norm(), 1e-9);
      }
      // Height is kept: the pelvis does not sink or float.
      EXPECT_GT(out.translation(0).z(), 0.5);
    }
}

TEST(Compose, OverlayAtAnotherFrameRateIsResampledToTheBase) {
  const Motion a = random_motion(30, 30, 11), b = random_motion(120, 60, 12);
  const ComposeResult r = compose_motions(a, kWalk, b, kWaveRight);
  EXPECT_EQ(r.motion.fps, 30.0);
  EXPECT_EQ(r.motion.frames(), 30);  // b: 120 frames at 60 fps -> 60 frames at 30 fps
}

TEST(Compose, HandsFollowTheirWristAndMixedJointCountsGive22) {
  const Motion a = random_motion(20, 30, 13, 24), b = random_motion(20, 30, 14, 24);
  const ComposeResult r = compose_motions(a, kWalk, b, kWaveRight);
  ASSERT_EQ(r.motion.num_joints, 24);
  EXPECT_EQ(r.joint_source[23], 1) << "right_hand follows the right arm";
  EXPECT_EQ(r.joint_source[22], 0);
  expect_joints_from(r, canonicalize(a), canonicalize(b), sources_for(kWaveRight, 24));
  EXPECT_EQ(compose_motions(a, kWalk, random_motion(20, 30, 15), kWaveRight).motion.num_joints, 22);
}

TEST(Compose, BadInputFailsClearly) {
  const Motion good = random_motion(10, 30, 16);
  Motion empty(0, 30, 22);
  EXPECT_THROW(compose_motions(empty, kWalk, good, kWaveRight), Error);
  Motion nan = good;
  nan.poses[5] = std::nan("");
  try {
    compose_motions(good, kWalk, nan, kWaveRight);
    FAIL() << "NaN pose accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("motion B"), std::string::npos) << e.what();
  }
  Motion broken = good;
  broken.poses.pop_back();
  EXPECT_THROW(compose_motions(broken, kWalk, good, kWaveRight), Error);
}

TEST(Compose, WithPartsOfTakesExactlyTheNamedPartsFromTheDonor) {
  const Motion clip = random_motion(40, 30, 5), donor = random_motion(50, 30, 6);
  // Arms only: the root and path stay the clip's; every right-arm joint is the donor's.
  const Motion arm = with_parts_of(clip, donor, kWaveRight);
  ASSERT_EQ(arm.frames(), 40);
  const Motion c = canonicalize(clip), dn = canonicalize(donor);
  for (int t = 0; t < arm.frames(); ++t)
    for (int j = 0; j < 22; ++j) {
      const Motion& src = kWaveRight.has(joint_part(j)) ? dn : c;
      ASSERT_LT((arm.rotation(t, j) - src.rotation(t, j)).norm(), 1e-9) << "frame " << t << " joint " << j;
    }
  expect_same_root(arm, c);
  // Legs and global: root rotation and path come with them.
  const Motion legs = with_parts_of(clip, donor, kWalk);
  expect_same_root(legs, dn.slice(0, 40));
  // The donor at another rate is resampled to the clip's frames; mismatched skeletons fail.
  EXPECT_EQ(with_parts_of(clip, random_motion(100, 60, 7), kWalk).frames(), 40);
  EXPECT_THROW(with_parts_of(clip, random_motion(40, 30, 8, 24), kWalk), Error);
}

TEST(Compose, CompatibilityMeansDisjointAndNonEmpty) {
  EXPECT_TRUE(parts_compatible(kWalk, kWaveRight));
  EXPECT_FALSE(parts_compatible(kWalk, parts({PART_LEFT_LEG})));
  EXPECT_FALSE(parts_compatible(kWalk, PartSet{}));
  EXPECT_FALSE(parts_compatible(PartSet{}, PartSet{}));
}

TEST(Compose, SamplerDrawsCompatiblePartnersUniformlyAndDeterministically) {
  const PartSet wave_left = parts({PART_LEFT_ARM});
  const PartSet bow = parts({PART_TORSO});
  // 0 walk, 1 walk, 2 wave right, 3 wave left, 4 bow, 5 run (walk parts), 6 empty, 7 wave right
  const std::vector<PartSet> set = {kWalk, kWalk, kWaveRight, wave_left, bow, kWalk, PartSet{}, kWaveRight};
  std::mt19937_64 rng(42);
  std::map<int, int> counts;
  const int draws = 20000;
  for (int k = 0; k < draws; ++k) ++counts[sample_compatible_partner(set, 0, rng)];
  ASSERT_EQ(counts.size(), 4u) << "partners of a walk: the two right waves, the left wave, the bow";
  for (int j : {2, 3, 4, 7}) EXPECT_NEAR(counts[j], draws / 4, draws / 4 * 0.06) << "partner " << j;

  // Exclusion predicate (e.g. same content label) removes candidates; none left -> -1.
  auto no_right_wave = [&](int, int j) { return set[j] == kWaveRight; };
  for (int k = 0; k < 200; ++k) {
    const int j = sample_compatible_partner(set, 0, rng, no_right_wave);
    EXPECT_TRUE(j == 3 || j == 4) << j;
  }
  EXPECT_EQ(sample_compatible_partner(set, 6, rng), -1) << "empty parts have no partner";
  const std::vector<PartSet> only_walks = {kWalk, kWalk, kWalk};
  EXPECT_EQ(sample_compatible_partner(only_walks, 1, rng), -1);
  EXPECT_THROW(sample_compatible_partner(set, 8, rng), Error);

  std::mt19937_64 r1(7), r2(7);
  for (int k = 0; k < 50; ++k) EXPECT_EQ(sample_compatible_partner(set, 2, r1), sample_compatible_partner(set, 2, r2));
}

// Real clips: Bandai-Namco set 2 "walk" + "wave-right-hand" (the training pair of the paper's kind).
TEST(Compose, RealWalkPlusRightHandWaveWalksAndWaves) {
  const char* env = std::getenv("SINC_DATA_CACHE");
  const std::string cache = env && *env ? env : std::string(SINC_SOURCE_DIR) + "/build/data-cache";
  const std::string dir = cache + "/bandai-namco-2/Bandai-Namco-Research-Motiondataset-2/data/";
  const std::string walk_path = dir + "dataset-2_walk_normal_001.bvh";
  const std::string wave_path = dir + "dataset-2_wave-right-hand_normal_001.bvh";
  if (!std::ifstream(walk_path) || !std::ifstream(wave_path))
    GTEST_SKIP() << "Bandai-Namco set 2 not unpacked under " << cache;
  const Motion walk = load_bvh_smpl(walk_path, 20.0), wave = load_bvh_smpl(wave_path, 20.0);
  const ComposeResult r = compose_motions(walk, kWalk, wave, kWaveRight);
  const Motion& m = r.motion;
  const int frames = std::min(walk.frames(), wave.frames());
  ASSERT_EQ(m.frames(), frames);
  expect_joints_from(r, canonicalize(walk).slice(0, frames), canonicalize(wave).slice(0, frames),
                     sources_for(kWaveRight));

  const std::vector<Vec3> p = forward_kinematics(m, 22);
  const auto at = [&](int t, int j) { return p[static_cast<size_t>(t) * 22 + j]; };
  const Vec3 start = at(0, 0), end = at(m.frames() - 1, 0);
  EXPECT_GT(std::hypot(end.x() - start.x(), end.y() - start.y()), 1.5) << "the composite should walk";
  int right_up = 0, left_up = 0;
  for (int t = 0; t < m.frames(); ++t) {
    right_up += at(t, 21).z() > at(t, 17).z();  // right wrist above right shoulder
    left_up += at(t, 20).z() > at(t, 16).z();
  }
  EXPECT_GT(right_up, m.frames() / 2) << "the right hand waves above the shoulder most of the time";
  EXPECT_EQ(left_up, 0) << "the left arm keeps the walk's swing";
}
