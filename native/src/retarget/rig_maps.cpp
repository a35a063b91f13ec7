// The rig naming schemes for retargeting onto user armatures (rig_retarget.h): which bone
// stands for each SMPL-22 joint. Pure data; rig_retarget.cpp holds the algorithm.
#include <initializer_list>

#include "sinc/rig_retarget.h"

namespace sinc {
namespace {

// Rows in SMPL-22 order: pelvis, left_hip, right_hip, spine1, left_knee, right_knee, spine2,
// left_ankle, right_ankle, spine3, left_foot, right_foot, neck, left_collar, right_collar, head,
// left_shoulder, right_shoulder, left_elbow, right_elbow, left_wrist, right_wrist.
RigMap make(const char* name, std::initializer_list<const char*> bones) {
  RigMap m;
  m.name = name;
  int j = 0;
  for (const char* b : bones) m.bones[j++] = b;
  return m;
}

// Rigify's bone names: deform bones carry "DEF-", the original (metarig) bones "ORG-" in a
// generated rig, none in the metarig. The spine chain: spine = pelvis (head at the hips),
// spine.004 the neck, spine.006 the head.
RigMap rigify(const char* name, const std::string& prefix) {
  const char* base[] = {"spine", "thigh.L", "thigh.R", "spine.001", "shin.L", "shin.R", "spine.002",
                        "foot.L", "foot.R", "spine.003", "toe.L", "toe.R", "spine.004", "shoulder.L",
                        "shoulder.R", "spine.006", "upper_arm.L", "upper_arm.R", "forearm.L", "forearm.R",
                        "hand.L", "hand.R"};
  RigMap m;
  m.name = name;
  for (int j = 0; j < kNumBodyJoints; ++j) m.bones[j] = prefix + base[j];
  return m;
}

RigMap smpl_names() {
  RigMap m;
  m.name = "smpl";
  for (int j = 0; j < kNumBodyJoints; ++j) m.bones[j] = smpl_joint_names()[j];
  return m;
}

}  // namespace

const std::vector<RigMap>& builtin_rig_maps() {
  static const std::vector<RigMap> maps = {
      // Mixamo ("mixamorig:" or "mixamorig1:" namespaces are ignored by the matcher).
      make("mixamo", {"Hips", "LeftUpLeg", "RightUpLeg", "Spine", "LeftLeg", "RightLeg", "Spine1", "LeftFoot",
                      "RightFoot", "Spine2", "LeftToeBase", "RightToeBase", "Neck", "LeftShoulder",
                      "RightShoulder", "Head", "LeftArm", "RightArm", "LeftForeArm", "RightForeArm", "LeftHand",
                      "RightHand"}),
      rigify("rigify-deform", "DEF-"),
      rigify("rigify-org", "ORG-"),
      rigify("rigify-metarig", ""),
      // Game rigs cut from Rigify's deform bones (Quaternius' Universal Animation Library and its
      // Mannequin, models/characters/): the spine chain renamed hips, spine.001-.003, neck, head.
      make("rigify-game", {"DEF-hips", "DEF-thigh.L", "DEF-thigh.R", "DEF-spine.001", "DEF-shin.L", "DEF-shin.R",
                           "DEF-spine.002", "DEF-foot.L", "DEF-foot.R", "DEF-spine.003", "DEF-toe.L", "DEF-toe.R",
                           "DEF-neck", "DEF-shoulder.L", "DEF-shoulder.R", "DEF-head", "DEF-upper_arm.L",
                           "DEF-upper_arm.R", "DEF-forearm.L", "DEF-forearm.R", "DEF-hand.L", "DEF-hand.R"}),
      // Unreal Mannequin (UE4 and UE5: UE5's spine_04/05 and neck_02 follow their parents).
      make("unreal", {"pelvis", "thigh_l", "thigh_r", "spine_01", "calf_l", "calf_r", "spine_02", "foot_l", "foot_r",
                      "spine_03", "ball_l", "ball_r", "neck_01", "clavicle_l", "clavicle_r", "head", "upperarm_l",
                      "upperarm_r", "lowerarm_l", "lowerarm_r", "hand_l", "hand_r"}),
      // Reallusion Character Creator (the CMU takes of ../shared/data): CC_Base_Hip carries the
      // pelvis (CC_Base_Pelvis is a child that only holds the thighs); twist bones follow.
      make("cc-base", {"CC_Base_Hip", "CC_Base_L_Thigh", "CC_Base_R_Thigh", "CC_Base_Waist", "CC_Base_L_Calf",
                       "CC_Base_R_Calf", "CC_Base_Spine01", "CC_Base_L_Foot", "CC_Base_R_Foot", "CC_Base_Spine02",
                       "CC_Base_L_ToeBase", "CC_Base_R_ToeBase", "CC_Base_NeckTwist01", "CC_Base_L_Clavicle",
                       "CC_Base_R_Clavicle", "CC_Base_Head", "CC_Base_L_Upperarm", "CC_Base_R_Upperarm",
                       "CC_Base_L_Forearm", "CC_Base_R_Forearm", "CC_Base_L_Hand", "CC_Base_R_Hand"}),
      // HDM05 / Acclaim ASF, with bones named as io_amc.h names joints (a bone's head is the END
      // of the ASF bone of that name: lfemur's head is the knee). No bone has its head at the
      // collar (the clavicle starts at the thorax's end), so collars stay with spine3.
      make("hdm05-asf", {"root", "lhipjoint", "rhipjoint", "lowerback", "lfemur", "rfemur", "upperback", "ltibia",
                         "rtibia", "thorax", "lfoot", "rfoot", "lowerneck", "", "", "upperneck", "lclavicle",
                         "rclavicle", "lhumerus", "rhumerus", "lradius", "rradius"}),
      // Bandai-Namco's BVH skeleton (the Chest carries spine2; nothing sits at SMPL's spine3).
      make("bandai-namco", {"Hips", "UpperLeg_L", "UpperLeg_R", "Spine", "LowerLeg_L", "LowerLeg_R", "Chest", "Foot_L",
                            "Foot_R", "", "Toes_L", "Toes_R", "Neck", "Shoulder_L", "Shoulder_R", "Head",
                            "UpperArm_L", "UpperArm_R", "LowerArm_L", "LowerArm_R", "Hand_L", "Hand_R"}),
      smpl_names(),
  };
  return maps;
}

}  // namespace sinc
