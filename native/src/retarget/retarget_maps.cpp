// The joint-map tables: for every SMPL-22 joint, the point on a source skeleton it sits on.
// Pure data; retarget.cpp holds the one algorithm that uses them. Interpolated points
// ({a, b, t} = a + t * (b - a)) place SMPL joints the source rig lacks or places
// differently; each such choice is explained beside it.
#include "sinc/retarget.h"

namespace sinc {
namespace {

// Table rows: a joint, a point between two joints, or a point rigid with three joints
// (a + t (b - a) + u (c - a)); tilt_deg as in retarget.h.
JointTarget joint(const char* a, double tilt_deg = 0.0) { return {a, "", 0.0, tilt_deg, "", 0.0}; }
JointTarget between(const char* a, const char* b, double t, double tilt_deg = 0.0) {
  return {a, b, t, tilt_deg, "", 0.0};
}
JointTarget rigid(const char* a, const char* b, double t, const char* c, double u) { return {a, b, t, 0.0, c, u}; }

JointMap bandai_namco() {
  JointMap m;
  m.name = "bandai-namco";
  m.joints = {{
      // SMPL's pelvis joint sits ~8 cm above the hip joints, Bandai's Hips ~2 cm: move it
      // up the Hips -> Spine bone so the pelvis -> hip directions agree.
      between("Hips", "Spine", 0.5),                        // pelvis
      joint("UpperLeg_L"),                                  // left_hip
      joint("UpperLeg_R"),                                  // right_hip
      // SMPL's spine1 sits behind its pelvis joint (17 deg back of vertical), Bandai's Spine
      // straight above Hips. Tilting it back 10 deg keeps standing clips natural (pelvis
      // pitch -5 deg, spine1 local 3 deg on 20 standing takes) and lowers the pelvis bone
      // errors (spine1 16 -> 10 deg, hips 10 -> 6 deg). -25 would fit the bones best (3 deg)
      // but pitches the pelvis back 11 deg.
      joint("Spine", -10.0),                                // spine1
      joint("LowerLeg_L"),                                  // left_knee
      joint("LowerLeg_R"),                                  // right_knee
      joint("Chest"),                                       // spine2
      joint("Foot_L"),                                      // left_ankle
      joint("Foot_R"),                                      // right_ankle
      between("Chest", "Neck", 1.0 / 3.0),                  // spine3: a third of the way up the chest
      joint("Toes_L"),                                      // left_foot
      joint("Toes_R"),                                      // right_foot
      joint("Neck"),                                        // neck
      joint("Shoulder_L"),                                  // left_collar
      joint("Shoulder_R"),                                  // right_collar
      // Bandai's Head sits straight above its Neck (mean forward bend 0.8 deg over 7k
      // frames); SMPL's head joint sits 38.5 deg forward of the neck line: tilt the difference.
      joint("Head", 37.7),                                  // head
      joint("UpperArm_L"),                                  // left_shoulder
      joint("UpperArm_R"),                                  // right_shoulder
      joint("LowerArm_L"),                                  // left_elbow
      joint("LowerArm_R"),                                  // right_elbow
      joint("Hand_L"),                                      // left_wrist
      joint("Hand_R"),                                      // right_wrist
  }};
  return m;
}

// CMU takes converted to Reallusion's Character Creator rig (twist, finger and face bones
// are ignored: they are not in the table).
JointMap cmu_cc_base() {
  JointMap m;
  m.name = "cmu-cc-base";
  m.drop_leading_tpose = true;
  m.joints = {{
      // CC_Base_Hip sits level with the thighs and they are wider apart than SMPL's hips:
      // SMPL's pelvis joint goes where the pelvis -> hip directions agree, near Spine01.
      between("CC_Base_Waist", "CC_Base_Spine01", 0.9),     // pelvis
      joint("CC_Base_L_Thigh"),                             // left_hip
      joint("CC_Base_R_Thigh"),                             // right_hip
      between("CC_Base_Spine01", "CC_Base_Spine02", 0.6),   // spine1 (SMPL spacing on the CC spine)
      joint("CC_Base_L_Calf"),                              // left_knee
      joint("CC_Base_R_Calf"),                              // right_knee
      between("CC_Base_Spine02", "CC_Base_NeckTwist01", 0.2),// spine2
      joint("CC_Base_L_Foot"),                              // left_ankle
      joint("CC_Base_R_Foot"),                              // right_ankle
      between("CC_Base_Spine02", "CC_Base_NeckTwist01", 0.45),// spine3: where the collar directions agree
      joint("CC_Base_L_ToeBase"),                           // left_foot
      joint("CC_Base_R_ToeBase"),                           // right_foot
      joint("CC_Base_NeckTwist01"),                         // neck
      joint("CC_Base_L_Clavicle"),                          // left_collar
      joint("CC_Base_R_Clavicle"),                          // right_collar
      // Mean forward neck -> head bend 21.8 deg over 8.5k frames against SMPL's 38.5.
      joint("CC_Base_Head", 16.7),                          // head
      joint("CC_Base_L_Upperarm"),                          // left_shoulder
      joint("CC_Base_R_Upperarm"),                          // right_shoulder
      joint("CC_Base_L_Forearm"),                           // left_elbow
      joint("CC_Base_R_Forearm"),                           // right_elbow
      joint("CC_Base_L_Hand"),                              // left_wrist
      joint("CC_Base_R_Hand"),                              // right_wrist
  }};
  return m;
}

// HDM05 (and CMU) Acclaim skeletons as io_amc.h exposes them: "root" is the pelvis centre,
// every other joint is the END of the named ASF bone (lfemur -> knee, ltibia -> ankle ...).
JointMap hdm05_asf() {
  JointMap m;
  m.name = "hdm05-asf";
  m.joints = {{
      joint("root"),                                        // pelvis
      joint("lhipjoint"),                                   // left_hip
      joint("rhipjoint"),                                   // right_hip
      // The lowerback bone bends at the root, SMPL's pelvis -> spine1 is rigid: put spine1 on
      // a point rigid with the root and hips, 1.17 x (root - mid-hips) above the root (SMPL's
      // 12.4 cm; that line leans back 18 deg, like SMPL's 17).
      rigid("root", "lhipjoint", -0.585, "rhipjoint", -0.585),// spine1
      joint("lfemur"),                                      // left_knee
      joint("rfemur"),                                      // right_knee
      joint("upperback"),                                   // spine2
      joint("ltibia"),                                      // left_ankle
      joint("rtibia"),                                      // right_ankle
      between("upperback", "thorax", 0.3),                  // spine3 (where the collar directions agree)
      joint("lfoot"),                                       // left_foot (ball of the foot)
      joint("rfoot"),                                       // right_foot
      between("lowerneck", "upperneck", 0.3),               // neck
      between("thorax", "lclavicle", 0.33),                 // left_collar: a third along the clavicle
      between("thorax", "rclavicle", 0.33),                 // right_collar
      // Mean forward neck -> head bend -4.0 deg over 7k frames against SMPL's 38.5.
      between("upperneck", "head", 0.5, 42.5),              // head (mid skull)
      joint("lclavicle"),                                   // left_shoulder (clavicle end)
      joint("rclavicle"),                                   // right_shoulder
      joint("lhumerus"),                                    // left_elbow
      joint("rhumerus"),                                    // right_elbow
      joint("lradius"),                                     // left_wrist
      joint("rradius"),                                     // right_wrist
  }};
  return m;
}

// CMU-style BVH names (cmu-extra: Hips, LeftUpLeg, Spine, Spine1, Neck1, ...). Hips sits
// 10 cm above the thighs, Spine 11.6 cm above Hips, Spine1 12 cm above that; the shoulders
// start at Spine1 (LeftShoulder coincides with it).
JointMap cmu_bvh() {
  JointMap m;
  m.name = "cmu-bvh";
  m.joints = {{
      joint("Hips"),                                        // pelvis
      joint("LeftUpLeg"),                                   // left_hip
      joint("RightUpLeg"),                                  // right_hip
      joint("Spine", -10.0),                                // spine1 (tilted back as Bandai's Spine)
      joint("LeftLeg"),                                     // left_knee
      joint("RightLeg"),                                    // right_knee
      between("Spine", "Spine1", 0.8),                      // spine2
      joint("LeftFoot"),                                    // left_ankle
      joint("RightFoot"),                                   // right_ankle
      between("Spine1", "Neck1", 0.3),                      // spine3
      joint("LeftToeBase"),                                 // left_foot
      joint("RightToeBase"),                                // right_foot
      joint("Neck1"),                                       // neck
      between("LeftShoulder", "LeftArm", 0.4),              // left_collar
      between("RightShoulder", "RightArm", 0.4),            // right_collar
      joint("Head", 37.7),                                  // head: straight above Neck1, as Bandai's
      joint("LeftArm"),                                     // left_shoulder
      joint("RightArm"),                                    // right_shoulder
      joint("LeftForeArm"),                                 // left_elbow
      joint("RightForeArm"),                                // right_elbow
      joint("LeftHand"),                                    // left_wrist
      joint("RightHand"),                                   // right_wrist
  }};
  return m;
}

// ReActIdle's Rigify-like BVH (pelvis, spine, spine.001, neck, face, shoulder/upper_arm/forearm,
// thigh/shin/foot): wrists, toes and head top exist only as End Sites ("forearm.L/end").
// "spine" coincides with the root at the thighs' height; spine.001 is 23 cm up, neck 46 cm.
JointMap reactidle_bvh() {
  JointMap m;
  m.name = "reactidle";
  m.joints = {{
      between("pelvis", "spine.001", 0.35),                 // pelvis: SMPL's sits ~8 cm above the hips
      joint("thigh.L"),                                     // left_hip
      joint("thigh.R"),                                     // right_hip
      between("pelvis", "spine.001", 0.75, -10.0),          // spine1
      joint("shin.L"),                                      // left_knee
      joint("shin.R"),                                      // right_knee
      between("spine.001", "neck", 0.2),                    // spine2
      joint("foot.L"),                                      // left_ankle
      joint("foot.R"),                                      // right_ankle
      between("spine.001", "neck", 0.45),                   // spine3
      joint("foot.L/end"),                                  // left_foot
      joint("foot.R/end"),                                  // right_foot
      joint("neck"),                                        // neck
      between("shoulder.L", "upper_arm.L", 0.4),            // left_collar (shoulder.L sits at the neck)
      between("shoulder.R", "upper_arm.R", 0.4),            // right_collar
      joint("face", 37.7),                                  // head: straight above the neck, as Bandai's
      joint("upper_arm.L"),                                 // left_shoulder
      joint("upper_arm.R"),                                 // right_shoulder
      joint("forearm.L"),                                   // left_elbow
      joint("forearm.R"),                                   // right_elbow
      joint("forearm.L/end"),                               // left_wrist
      joint("forearm.R/end"),                               // right_wrist
  }};
  return m;
}

// DeepMimic's humanoid3d (sinc/io_deepmimic.h): root at the hips' height, chest 24 cm above it,
// neck 46 cm, shoulders level with the neck; the reader adds ankle toes and a head point.
JointMap deepmimic_humanoid() {
  JointMap m;
  m.name = "deepmimic";
  m.joints = {{
      between("root", "chest", 0.35),                       // pelvis: SMPL's sits ~8 cm above the hips
      joint("left_hip"),                                    // left_hip
      joint("right_hip"),                                   // right_hip
      between("root", "chest", 0.89, -10.0),                // spine1
      joint("left_knee"),                                   // left_knee
      joint("right_knee"),                                  // right_knee
      between("chest", "neck", 0.3),                        // spine2
      joint("left_ankle"),                                  // left_ankle
      joint("right_ankle"),                                 // right_ankle
      between("chest", "neck", 0.55),                       // spine3
      joint("left_ankle/toe"),                              // left_foot
      joint("right_ankle/toe"),                             // right_foot
      joint("neck"),                                        // neck
      between("neck", "left_shoulder", 0.4),                // left_collar
      between("neck", "right_shoulder", 0.4),               // right_collar
      joint("neck/head", 37.7),                             // head: straight above the neck, as Bandai's
      joint("left_shoulder"),                               // left_shoulder
      joint("right_shoulder"),                              // right_shoulder
      joint("left_elbow"),                                  // left_elbow
      joint("right_elbow"),                                 // right_elbow
      joint("left_wrist"),                                  // left_wrist
      joint("right_wrist"),                                 // right_wrist
  }};
  return m;
}

// Rigify's deform skeleton (DEF-hips, DEF-spine.001-.003, DEF-neck, DEF-head, ...; Quaternius'
// library). DEF-hips sits 2 cm below the thighs, spine.001 14 cm above it; heights from the
// library's Idle_Loop (metres, Y up).
JointMap rigify_deform() {
  JointMap m;
  m.name = "rigify-deform";
  m.joints = {{
      between("DEF-hips", "DEF-spine.001", 0.7),            // pelvis: ~8 cm above the thighs
      joint("DEF-thigh.L"),                                 // left_hip
      joint("DEF-thigh.R"),                                 // right_hip
      between("DEF-spine.001", "DEF-spine.002", 0.75, -10.0),  // spine1
      joint("DEF-shin.L"),                                  // left_knee
      joint("DEF-shin.R"),                                  // right_knee
      between("DEF-spine.002", "DEF-spine.003", 0.77),      // spine2
      joint("DEF-foot.L"),                                  // left_ankle
      joint("DEF-foot.R"),                                  // right_ankle
      between("DEF-spine.003", "DEF-neck", 0.13),           // spine3
      joint("DEF-toe.L"),                                   // left_foot
      joint("DEF-toe.R"),                                   // right_foot
      joint("DEF-neck"),                                    // neck
      between("DEF-shoulder.L", "DEF-upper_arm.L", 0.4),    // left_collar (DEF-shoulder starts at the sternum)
      between("DEF-shoulder.R", "DEF-upper_arm.R", 0.4),    // right_collar
      joint("DEF-head", 37.7),                              // head: straight above the neck, as Bandai's
      joint("DEF-upper_arm.L"),                             // left_shoulder
      joint("DEF-upper_arm.R"),                             // right_shoulder
      joint("DEF-forearm.L"),                               // left_elbow
      joint("DEF-forearm.R"),                               // right_elbow
      joint("DEF-hand.L"),                                  // left_wrist
      joint("DEF-hand.R"),                                  // right_wrist
  }};
  return m;
}

}  // namespace

const std::vector<JointMap>& builtin_joint_maps() {
  static const std::vector<JointMap> maps = {bandai_namco(), cmu_cc_base(), hdm05_asf(), cmu_bvh(), reactidle_bvh(),
                                             deepmimic_humanoid(), rigify_deform()};
  return maps;
}

}  // namespace sinc
