// Retargeting SMPL motion onto other armatures (sinc/rig_retarget.h): an SMPL-named rig gives
// back the SMPL armature channels; rest-pose differences (A-pose, rolls, Y up, centimetres,
// facing +Y, longer legs) leave bone directions and feet right; naming schemes are detected;
// real skeletons (CMU CC_Base, HDM05 ASF) from ../shared/data.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>

#include "sinc/armature.h"
#include "sinc/error.h"
#include "sinc/io_amc.h"
#include "sinc/io_bvh.h"
#include "sinc/kinematics.h"
#include "sinc/load.h"
#include "sinc/rig_retarget.h"

namespace sinc {
namespace {

std::string cache_dir() {
  const char* env = std::getenv("SINC_DATA_CACHE");
  return env && *env ? env : std::string(SINC_SOURCE_DIR) + "/build/data-cache";
}

Motion real_walk() {
  const std::string path =
      cache_dir() + "/bandai-namco-2/Bandai-Namco-Research-Motiondataset-2/data/dataset-2_walk_normal_001.bvh";
  if (!std::ifstream(path)) return Motion();
  return load_bvh_smpl(path, 20.0);
}

// A rig with SMPL's rest joints, as the add-on's SMPL armature (every bone frame y_up_to_z_up).
Rig smpl_rig(const std::vector<std::string>& names) {
  Rig rig;
  const auto rest = smpl_rest_positions();
  for (int j = 0; j < kNumBodyJoints; ++j) {
    RigBone b;
    b.name = names[j];
    b.parent = smpl_parents()[j];
    b.head = y_up_to_z_up() * rest[j];
    b.tail = b.head + Vec3(0, 0, 0.1);
    b.rest = y_up_to_z_up();
    rig.bones.push_back(b);
  }
  return rig;
}

std::vector<std::string> smpl_names() {
  std::vector<std::string> n;
  for (int j = 0; j < kNumBodyJoints; ++j) n.push_back(smpl_joint_names()[j]);
  return n;
}

const std::vector<std::string> kMixamo = {
    "mixamorig:Hips", "mixamorig:LeftUpLeg", "mixamorig:RightUpLeg", "mixamorig:Spine", "mixamorig:LeftLeg",
    "mixamorig:RightLeg", "mixamorig:Spine1", "mixamorig:LeftFoot", "mixamorig:RightFoot", "mixamorig:Spine2",
    "mixamorig:LeftToeBase", "mixamorig:RightToeBase", "mixamorig:Neck", "mixamorig:LeftShoulder",
    "mixamorig:RightShoulder", "mixamorig:Head", "mixamorig:LeftArm", "mixamorig:RightArm", "mixamorig:LeftForeArm",
    "mixamorig:RightForeArm", "mixamorig:LeftHand", "mixamorig:RightHand"};

TEST(RigRetarget, SmplNamedRigGivesTheArmatureChannels) {
  const Motion walk = real_walk();
  if (walk.frames() == 0) GTEST_SKIP() << "Bandai-Namco set 2 not unpacked";
  const Rig rig = smpl_rig(smpl_names());
  const RigMap map = detect_rig_map(rig);
  EXPECT_EQ(map.name, "smpl");
  const RigMotion r = retarget_to_rig(walk, rig, map);
  EXPECT_NEAR(r.scale, 1.0, 1e-9);
  EXPECT_NEAR(r.facing_deg, 0.0, 1e-9);
  const ArmatureChannels c = armature_channels(walk);
  for (int t = 0; t < walk.frames(); t += 7)
    for (int b = 0; b < kNumBodyJoints; ++b) {
      const double* q = &r.quaternions[(static_cast<size_t>(t) * kNumBodyJoints + b) * 4];
      const float* e = &c.quaternions[(static_cast<size_t>(t) * c.bones + b) * 4];
      const double dot = q[0] * e[0] + q[1] * e[1] + q[2] * e[2] + q[3] * e[3];
      EXPECT_NEAR(std::abs(dot), 1.0, 1e-5) << "frame " << t << " bone " << b;
    }
  const RigRetargetQuality quality = rig_retarget_quality(walk, rig, map, r);
  EXPECT_EQ(quality.bones_compared, 16);
  EXPECT_LT(quality.max_angle_deg, 1e-3);
}

// SMPL's proportions in another rest pose and convention: arms lowered 40 degrees (A-pose),
// a random roll on every bone, Y-up centimetres, facing +Y, legs `leg` times longer.
Rig other_rig(const std::vector<std::string>& names, double leg = 1.0) {
  const auto rest = smpl_rest_positions();  // Y up, facing +Z
  std::vector<Vec3> p(kNumBodyJoints);
  for (int j = 0; j < kNumBodyJoints; ++j) p[j] = rest[j];
  const int legs[] = {SMPL_LEFT_KNEE, SMPL_RIGHT_KNEE, SMPL_LEFT_ANKLE, SMPL_RIGHT_ANKLE, SMPL_LEFT_FOOT, SMPL_RIGHT_FOOT};
  for (int j : legs) {  // each leg joint moves away from its hip by `leg`
    const bool left = j == SMPL_LEFT_KNEE || j == SMPL_LEFT_ANKLE || j == SMPL_LEFT_FOOT;
    const Vec3 h = rest[left ? SMPL_LEFT_HIP : SMPL_RIGHT_HIP];
    p[j] = h + leg * (rest[j] - h);
  }
  for (int side = 0; side < 2; ++side) {  // A-pose: the arm turns down about the shoulder
    const int shoulder = side ? SMPL_RIGHT_SHOULDER : SMPL_LEFT_SHOULDER;
    const Mat3 down = axis_rotation('Z', side ? 0.7 : -0.7);
    for (int j : {shoulder + 2, shoulder + 4}) p[j] = rest[shoulder] + down * (rest[j] - rest[shoulder]);
  }
  const Mat3 turn = axis_rotation('Y', M_PI);  // facing -Z in Y-up = +Y in the Z-up world
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> roll(-M_PI, M_PI);
  Rig rig;
  for (int j = 0; j < kNumBodyJoints; ++j) {
    RigBone b;
    b.name = names[j];
    b.parent = smpl_parents()[j];
    b.head = 100.0 * (turn * p[j]);
    int child = -1;
    for (int c = j + 1; c < kNumBodyJoints && child < 0; ++c)
      if (smpl_parents()[c] == j) child = c;
    b.tail = child >= 0 ? Vec3(100.0 * (turn * p[child])) : Vec3(b.head + Vec3(0, 5, 0));
    b.rest = rotation_between(Vec3::UnitY(), b.tail - b.head) * axis_rotation('Y', roll(rng));
    rig.bones.push_back(b);
  }
  rig.to_world = y_up_to_z_up() * 0.01;
  return rig;
}

TEST(RigRetarget, RestPoseRollsUnitsUpAxisAndFacingAreAbsorbed) {
  const Motion walk = real_walk();
  if (walk.frames() == 0) GTEST_SKIP() << "Bandai-Namco set 2 not unpacked";
  const Rig rig = other_rig(kMixamo);
  const RigMap map = detect_rig_map(rig);
  EXPECT_EQ(map.name, "mixamo");
  const RigMotion r = retarget_to_rig(walk, rig, map);
  EXPECT_NEAR(std::abs(r.facing_deg), 180.0, 0.5);
  EXPECT_NEAR(r.scale, 1.0, 1e-6);
  const RigRetargetQuality q = rig_retarget_quality(walk, rig, map, r);
  EXPECT_LT(q.mean_angle_deg, 0.1);
  EXPECT_LT(q.max_angle_deg, 0.5);
  EXPECT_NEAR(q.mean_lowest_foot, q.smpl_mean_lowest_foot, 0.01);
  // It walks where it faces: the SMPL walk goes along -Y (its facing), the rig along +Y.
  const RigPose pose = rig_pose(rig, r);
  const Vec3 travel = pose.heads[static_cast<size_t>(walk.frames() - 1) * kNumBodyJoints] - pose.heads[0];
  const auto smpl = forward_kinematics(walk, kNumBodyJoints);
  const Vec3 smpl_travel = smpl[static_cast<size_t>(walk.frames() - 1) * kNumBodyJoints] - smpl[0];
  EXPECT_NEAR(travel.y(), -smpl_travel.y(), 0.02);
  EXPECT_NEAR(travel.x(), -smpl_travel.x(), 0.02);
}

TEST(RigRetarget, LongerLegsScaleTheRootAndKeepTheFeetDown) {
  const Motion walk = real_walk();
  if (walk.frames() == 0) GTEST_SKIP() << "Bandai-Namco set 2 not unpacked";
  const Rig rig = other_rig(smpl_names(), 1.3);
  const RigMap map = detect_rig_map(rig);
  const RigMotion r = retarget_to_rig(walk, rig, map);
  EXPECT_NEAR(r.scale, 1.3, 0.01);
  const RigRetargetQuality q = rig_retarget_quality(walk, rig, map, r);
  // The leg fit turns the legs a little (the hips keep SMPL's width, the reach is scaled 1.3);
  // without it every bone points exactly where SMPL's does.
  EXPECT_LT(q.mean_angle_deg, 1.0);
  RigRetargetOptions directions_only;
  directions_only.leg_ik = false;
  const RigMotion pure = retarget_to_rig(walk, rig, map, directions_only);
  EXPECT_LT(rig_retarget_quality(walk, rig, map, pure).mean_angle_deg, 0.1);
  // Feet on the rig's floor as the SMPL feet are on theirs (scaled): within 2 cm on average,
  // and never more than 5 cm below it.
  EXPECT_NEAR(q.mean_lowest_foot, q.smpl_mean_lowest_foot, 0.02);
  EXPECT_GT(q.min_foot_height, -0.05);
}

TEST(RigRetarget, NamingSchemesAreDetectedAndGapsNamed) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> schemes = {
      {"mixamo", kMixamo},
      {"unreal", {"pelvis", "thigh_l", "thigh_r", "spine_01", "calf_l", "calf_r", "spine_02", "foot_l", "foot_r",
                  "spine_03", "ball_l", "ball_r", "neck_01", "clavicle_l", "clavicle_r", "head", "upperarm_l",
                  "upperarm_r", "lowerarm_l", "lowerarm_r", "hand_l", "hand_r"}},
      {"rigify-deform", {"DEF-spine", "DEF-thigh.L", "DEF-thigh.R", "DEF-spine.001", "DEF-shin.L", "DEF-shin.R",
                         "DEF-spine.002", "DEF-foot.L", "DEF-foot.R", "DEF-spine.003", "DEF-toe.L", "DEF-toe.R",
                         "DEF-spine.004", "DEF-shoulder.L", "DEF-shoulder.R", "DEF-spine.006", "DEF-upper_arm.L",
                         "DEF-upper_arm.R", "DEF-forearm.L", "DEF-forearm.R", "DEF-hand.L", "DEF-hand.R"}},
      {"rigify-game", {"DEF-hips", "DEF-thigh.L", "DEF-thigh.R", "DEF-spine.001", "DEF-shin.L", "DEF-shin.R",
                       "DEF-spine.002", "DEF-foot.L", "DEF-foot.R", "DEF-spine.003", "DEF-toe.L", "DEF-toe.R",
                       "DEF-neck", "DEF-shoulder.L", "DEF-shoulder.R", "DEF-head", "DEF-upper_arm.L",
                       "DEF-upper_arm.R", "DEF-forearm.L", "DEF-forearm.R", "DEF-hand.L", "DEF-hand.R"}},
  };
  for (const auto& [name, bones] : schemes) EXPECT_EQ(detect_rig_map(other_rig(bones)).name, name);
  // Case and namespace do not matter.
  std::vector<std::string> odd = kMixamo;
  for (auto& b : odd) b = "Character1:" + b.substr(b.find(':') + 1);
  odd[0] = "character1:hips";
  EXPECT_EQ(detect_rig_map(other_rig(odd)).name, "mixamo");
  // A rig lacking a forearm: the error names the map and the joint; an override fills it.
  std::vector<std::string> broken = kMixamo;
  broken[SMPL_LEFT_ELBOW] = "mixamorig:L_Elbow_custom";
  const Rig rig = other_rig(broken);
  try {
    detect_rig_map(rig);
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("mixamo"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("left_elbow"), std::string::npos) << e.what();
  }
  const RigMap fixed = detect_rig_map(rig, {{"left_elbow", "mixamorig:L_Elbow_custom"}});
  EXPECT_EQ(fixed.bones[SMPL_LEFT_ELBOW], "mixamorig:L_Elbow_custom");
  EXPECT_THROW(detect_rig_map(rig, {{"left_elbowz", "x"}}), Error);
  EXPECT_THROW(detect_rig_map(rig, {{"left_elbow", "no such bone"}}), Error);
  EXPECT_THROW(detect_rig_map(Rig()), Error);
}

TEST(RigRetarget, BadRigsAreClearErrors) {
  const Motion real = real_walk();
  const Motion walk = real.frames() ? real.slice(0, 10) : Motion(10, 20.0);
  Rig rig = smpl_rig(smpl_names());
  const RigMap map = detect_rig_map(rig);
  Rig coincident = rig;
  coincident.bones[SMPL_LEFT_KNEE].head = coincident.bones[SMPL_LEFT_HIP].head;
  EXPECT_THROW(retarget_to_rig(walk, coincident, map), Error);
  Rig disordered = rig;
  disordered.bones[1].parent = 5;
  EXPECT_THROW(retarget_to_rig(walk, disordered, map), Error);
  Rig mirrored = rig;
  mirrored.to_world = -Mat3::Identity();
  EXPECT_THROW(retarget_to_rig(walk, mirrored, map), Error);
  EXPECT_THROW(retarget_to_rig(Motion(0, 20.0), rig, map), Error);
}

// Real skeletons of ../shared/data as target rigs, in the rest pose their files give.
void expect_real_rig(const Rig& rig, const std::string& map_name, const Motion& walk) {
  const RigMap map = detect_rig_map(rig);
  EXPECT_EQ(map.name, map_name);
  const RigMotion r = retarget_to_rig(walk, rig, map);
  const RigRetargetQuality q = rig_retarget_quality(walk, rig, map, r);
  // Limbs point where SMPL's do (up to the leg fit); the torso keeps the skeleton's own
  // carriage, so its angles are the two skeletons' anatomy (a few degrees per spine joint).
  EXPECT_LT(q.limb_mean_angle_deg, 3.0) << map_name;
  EXPECT_LT(q.mean_angle_deg, 8.0) << map_name;
  EXPECT_GT(q.bones_compared, 12) << map_name;
  EXPECT_NEAR(q.mean_lowest_foot, q.smpl_mean_lowest_foot, 0.05) << map_name;
}

TEST(RigRetarget, RealCcBaseAndHdm05Skeletons) {
  const Motion walk = real_walk();
  const std::string cmu = cache_dir() + "/cmu-subset/cmu/subjects/007/007_03.bvh";
  const std::string asf = cache_dir() + "/hdm05-subset/hdm05/test/3/HDM_mm.asf";
  if (walk.frames() == 0 || !std::ifstream(cmu) || !std::ifstream(asf)) GTEST_SKIP() << "data not unpacked";
  expect_real_rig(rig_from_source_skeleton(read_bvh(cmu), 0), "cc-base", walk);  // its first frame: the T-pose
  expect_real_rig(rig_from_source_skeleton(asf_rest_pose(read_asf(asf)), 0), "hdm05-asf", walk);
}

}  // namespace
}  // namespace sinc
