// Retargeting to SMPL-22: exactness on a source that IS the SMPL skeleton, joint-map
// detection and its errors, and quality bounds on real Bandai-Namco, CMU and HDM05 clips.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

#include "sinc/error.h"
#include "sinc/io_amc.h"
#include "sinc/io_bvh.h"
#include "sinc/kinematics.h"
#include "sinc/load.h"
#include "sinc/retarget.h"
#include "sinc/skeleton.h"

namespace fs = std::filesystem;
using namespace sinc;

namespace {

std::string data_cache() {
  const char* env = std::getenv("SINC_DATA_CACHE");
  return env && *env ? env : SINC_SOURCE_DIR "/build/data-cache";
}

// A map from SMPL joints to source joints of the same names.
JointMap identity_map() {
  JointMap map;
  map.name = "smpl-identity";
  for (int j = 0; j < kNumBodyJoints; ++j) map.joints[j] = {smpl_joint_names()[j], "", 0.0};
  return map;
}

// A plausible random pose sequence: moderate joint rotations, a walking root.
Motion random_body_motion(int frames, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Motion m(frames, 30.0, kNumBodyJoints);
  for (int t = 0; t < frames; ++t) {
    m.set_rotation(t, 0, axis_rotation('Z', 0.3 * u(rng)) * y_up_to_z_up());
    for (int j = 1; j < kNumBodyJoints; ++j) m.set_axis_angle(t, j, Vec3(u(rng), u(rng), u(rng)) * 0.6);
    // Knees and elbows bent well away from straight so the hinges are defined.
    m.set_rotation(t, SMPL_LEFT_KNEE, axis_rotation('X', 0.8 + 0.3 * u(rng)));
    m.set_rotation(t, SMPL_RIGHT_KNEE, axis_rotation('X', 0.8 + 0.3 * u(rng)));
    m.set_rotation(t, SMPL_LEFT_ELBOW, axis_rotation('Y', -1.0 + 0.3 * u(rng)));
    m.set_rotation(t, SMPL_RIGHT_ELBOW, axis_rotation('Y', 1.0 + 0.3 * u(rng)));
    m.set_translation(t, Vec3(0.05 * t, 0.3 * u(rng), 0.9));
  }
  return m;
}

// The SMPL motion's joints as a source motion (Y up, as files are).
SourceMotion as_source(const Motion& m) {
  SourceMotion sm;
  sm.path = "synthetic";
  sm.fps = m.fps;
  sm.frames = m.frames();
  for (int j = 0; j < kNumBodyJoints; ++j) {
    sm.skeleton.names.push_back(smpl_joint_names()[j]);
    sm.skeleton.parents.push_back(smpl_parents()[j]);
  }
  const Mat3 Ct = y_up_to_z_up().transpose();
  for (const Vec3& p : forward_kinematics(m, kNumBodyJoints)) sm.positions.push_back(Ct * p);
  return sm;
}

void check_real_clip(const SourceMotion& sm, const std::string& expected_map, bool standing) {
  SCOPED_TRACE(sm.path);
  const JointMap& map = detect_joint_map(sm.skeleton);
  EXPECT_EQ(map.name, expected_map);
  const RetargetResult r = retarget_to_smpl(sm, map);
  const RetargetQuality q = retarget_quality(r);
  EXPECT_LT(q.mean_angle_deg, 3.0);
  // Single-child bones are matched exactly; the multi-child joints carry all the error.
  for (int j : {SMPL_LEFT_KNEE, SMPL_LEFT_ANKLE, SMPL_SPINE2, SMPL_HEAD, SMPL_RIGHT_ELBOW, SMPL_LEFT_WRIST})
    EXPECT_LT(q.bone_mean_deg[j], 1e-6) << smpl_joint_names()[j];
  EXPECT_NEAR(q.min_foot_height, 0.0, 1e-9);  // by construction: the clip's lowest foot on the floor
  if (standing) EXPECT_LT(q.mean_lowest_foot, 0.03);  // and standing feet stay there
  // Human size after scaling: pelvis about a metre up in the first frame.
  EXPECT_GT(r.motion.translation(0).z(), 0.75);
  EXPECT_LT(r.motion.translation(0).z(), 1.15);
  // The head is above the pelvis in upright clips' first frame.
  const std::vector<Vec3> P = forward_kinematics(r.motion, kNumBodyJoints);
  EXPECT_GT(P[SMPL_HEAD].z(), P[SMPL_PELVIS].z() + 0.4);
  // Left and right are not swapped: the feet point along left x up (SMPL: X x Y = Z).
  int handed = 0;
  for (int t = 0; t < r.motion.frames(); ++t) {
    const Vec3* x = &P[static_cast<size_t>(t) * kNumBodyJoints];
    const Vec3 forward = (x[SMPL_LEFT_FOOT] - x[SMPL_LEFT_ANKLE]) + (x[SMPL_RIGHT_FOOT] - x[SMPL_RIGHT_ANKLE]);
    if ((x[SMPL_LEFT_HIP] - x[SMPL_RIGHT_HIP]).cross(Vec3::UnitZ()).dot(forward) > 0) ++handed;
  }
  EXPECT_GT(handed, 0.85 * r.motion.frames());  // a swap gives ~0%; kicks turn feet briefly
}

}  // namespace

TEST(Retarget, SmplSourceIsReproducedExactly) {
  const Motion m = random_body_motion(40, 11);
  const SourceMotion sm = as_source(m);
  const RetargetResult r = retarget_to_smpl(sm, identity_map());
  EXPECT_NEAR(r.scale, 1.0, 1e-9);
  const RetargetQuality q = retarget_quality(r);
  EXPECT_LT(q.mean_angle_deg, 1e-6);
  EXPECT_LT(q.max_angle_deg, 1e-5);
  EXPECT_LT(q.mean_position_error, 1e-9);
  // Same joints up to the floor lift.
  const std::vector<Vec3> A = forward_kinematics(m), B = forward_kinematics(r.motion);
  for (size_t i = 0; i < A.size(); ++i) EXPECT_LT((B[i] - A[i] - Vec3(0, 0, r.floor_shift)).norm(), 1e-9);
  // Where the twist is observable (bent knees and elbows) the rotations come back too.
  const auto GA = global_rotations(m, -1), GB = global_rotations(r.motion, -1);
  for (int t = 0; t < m.frames(); ++t)
    for (int j : {SMPL_LEFT_KNEE, SMPL_RIGHT_KNEE, SMPL_LEFT_SHOULDER, SMPL_RIGHT_ELBOW, SMPL_PELVIS, SMPL_SPINE3})
      EXPECT_LT(rotation_angle_between(GA[t * kNumBodyJoints + j], GB[t * kNumBodyJoints + j]), 0.35)
          << "frame " << t << " joint " << smpl_joint_names()[j];
}

TEST(Retarget, ScaleAndFloor) {
  Motion m = random_body_motion(20, 5);
  SourceMotion sm = as_source(m);
  for (Vec3& p : sm.positions) p = 2.0 * p + Vec3(0, 0.7, 0);  // a giant on a raised floor
  const RetargetResult r = retarget_to_smpl(sm, identity_map());
  EXPECT_NEAR(r.scale, 0.5, 1e-9);
  const RetargetQuality q = retarget_quality(r);
  EXPECT_NEAR(q.min_foot_height, 0.0, 1e-9);
  EXPECT_LT(q.mean_angle_deg, 1e-6);
}

TEST(Retarget, DetectsTablesAndNamesMissingJoints) {
  SourceSkeleton bandai;
  for (const char* n : {"joint_Root", "Hips", "Spine", "Chest", "Neck", "Head", "Shoulder_L", "UpperArm_L",
                        "LowerArm_L", "Hand_L", "Shoulder_R", "UpperArm_R", "LowerArm_R", "Hand_R", "UpperLeg_L",
                        "LowerLeg_L", "Foot_L", "Toes_L", "UpperLeg_R", "LowerLeg_R", "Foot_R", "Toes_R"}) {
    bandai.names.push_back(n);
    bandai.parents.push_back(-1);  // detection looks at names only
  }
  EXPECT_EQ(detect_joint_map(bandai).name, "bandai-namco");
  SourceSkeleton broken = bandai;
  broken.names.erase(broken.names.begin() + 16);  // Foot_L
  broken.names.erase(broken.names.begin() + 4);   // Neck
  broken.parents.resize(broken.names.size());
  try {
    detect_joint_map(broken);
    FAIL() << "no error for a skeleton without Neck and Foot_L";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bandai-namco"), std::string::npos) << msg;
    EXPECT_NE(msg.find("Neck"), std::string::npos) << msg;
    EXPECT_NE(msg.find("Foot_L"), std::string::npos) << msg;
  }
  SourceSkeleton unknown;
  unknown.names = {"a", "b"};
  unknown.parents = {-1, 0};
  EXPECT_THROW(detect_joint_map(unknown), Error);
}

TEST(Retarget, DegenerateSourceIsAnError) {
  const Motion m = random_body_motion(3, 2);
  SourceMotion sm = as_source(m);
  for (Vec3& p : sm.positions) p = Vec3(1, 2, 3);  // every joint in one point
  EXPECT_THROW(retarget_to_smpl(sm, identity_map()), Error);
  SourceMotion empty = as_source(m);
  empty.frames = 0;
  empty.positions.clear();
  EXPECT_THROW(retarget_to_smpl(empty, identity_map()), Error);
}

TEST(RetargetRealData, BandaiNamco) {
  const std::string d2 = data_cache() + "/bandai-namco-2/Bandai-Namco-Research-Motiondataset-2/data/";
  const std::string d1 = data_cache() + "/bandai-namco-1/Bandai-Namco-Research-Motiondataset-1/data/";
  if (!fs::exists(d2) || !fs::exists(d1)) GTEST_SKIP() << "Bandai-Namco data not unpacked under " << data_cache();
  check_real_clip(read_bvh(d2 + "dataset-2_raise-up-both-hands_active_001.bvh"), "bandai-namco", true);
  check_real_clip(read_bvh(d2 + "dataset-2_raise-up-left-hand_active_002.bvh"), "bandai-namco", true);
  check_real_clip(read_bvh(d2 + "dataset-2_walk_normal_001.bvh"), "bandai-namco", false);
  check_real_clip(read_bvh(d1 + "dataset-1_walk_normal_001.bvh"), "bandai-namco", false);
  check_real_clip(read_bvh(d1 + "dataset-1_kick_normal_001.bvh"), "bandai-namco", false);
  // The one-call loader gives the same motion, resampled on request.
  const Motion m = load_bvh_smpl(d2 + "dataset-2_walk_normal_001.bvh", 20.0);
  EXPECT_DOUBLE_EQ(m.fps, 20.0);
  EXPECT_EQ(m.num_joints, kNumBodyJoints);
  // Bandai's walk moves forward: the pelvis travels over a metre.
  EXPECT_GT((m.translation(m.frames() - 1) - m.translation(0)).head<2>().norm(), 1.0);
}

TEST(RetargetRealData, CmuCcBase) {
  const std::string d = data_cache() + "/cmu-subset/cmu/subjects/";
  if (!fs::exists(d)) GTEST_SKIP() << "CMU data not unpacked under " << data_cache();
  check_real_clip(read_bvh(d + "002/002_01.bvh"), "cmu-cc-base", false);
  check_real_clip(read_bvh(d + "006/006_10.bvh"), "cmu-cc-base", false);
  // 007_03 opens with the rig's T-pose at the origin, then jumps to the take: dropped.
  const SourceMotion sm = read_bvh(d + "007/007_03.bvh");
  const RetargetResult r = retarget_to_smpl(sm, detect_joint_map(sm.skeleton));
  EXPECT_EQ(r.first_frame, 1);
  EXPECT_EQ(r.motion.frames(), sm.frames - 1);
  check_real_clip(sm, "cmu-cc-base", false);
  // Clips without it keep every frame.
  const SourceMotion plain = read_bvh(d + "002/002_01.bvh");
  EXPECT_EQ(retarget_to_smpl(plain, detect_joint_map(plain.skeleton)).first_frame, 0);
}

TEST(RetargetRealData, Hdm05Asf) {
  const std::string d = data_cache() + "/hdm05-subset/hdm05/";
  if (!fs::exists(d)) GTEST_SKIP() << "HDM05 data not unpacked under " << data_cache();
  const std::string grab = d + "test/3/HDM_mm_grabHighR_018_120.amc";
  const std::string squat = d + "train/10/HDM_bd_squat1Reps_001_120.amc";
  for (const std::string& amc : {grab, squat}) {
    if (!fs::exists(amc)) GTEST_SKIP() << amc << " missing";
    check_real_clip(read_asf_amc(find_asf_for_amc(amc), amc), "hdm05-asf", false);
  }
  EXPECT_EQ(find_asf_for_amc(grab), d + "test/3/HDM_mm.asf");
  // Dispatch by extension finds the actor's skeleton beside the AMC.
  const Motion m = load_motion_file(grab);
  EXPECT_EQ(m.num_joints, kNumBodyJoints);
  EXPECT_DOUBLE_EQ(m.fps, 120.0);
}

TEST(LoadMotionFile, RejectsUnknownExtensionsAndMissingFiles) {
  EXPECT_THROW(load_motion_file("clip.fbx"), Error);
  EXPECT_THROW(load_motion_file("/nonexistent/clip.bvh"), Error);
  try {
    load_motion_file("clip.txt");
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("clip.txt"), std::string::npos);
  }
}
