// Retargeting our SMPL motion onto any humanoid armature (Mixamo, Rigify, Unreal Mannequin,
// Character Creator, HDM05/Acclaim, SMPL/SMPL-X names): the importers' retargeting the other
// way round, by bone directions.
//
//   Rig rig = ...;                                   // bones at rest (a Blender armature)
//   const RigMap map = detect_rig_map(rig);          // which naming fits (error: bones it lacks)
//   RigMotion r = retarget_to_rig(motion, rig, map); // pose channels for every bone
//   RigRetargetQuality q = rig_retarget_quality(motion, rig, map, r);
//
// Method. Everything is solved in the world (Z up, metres; rig_to_world takes armature space
// there, e.g. Blender's object matrix of a Y-up FBX rig). Each mapped bone b (SMPL joint j):
//  - F: the yaw between the rig's rest facing (from its hip line) and SMPL's; the SMPL motion
//    is turned by F, so a rig facing +Y walks where it faces.
//  - A_b: for limbs (collars, arms, legs, feet) the rest-pose correction taking b's rest
//    direction (its head to the head of the bone mapped to j's child) onto SMPL's rest bone
//    direction: T-pose vs A-pose, bone rolls and rest twists are absorbed here. For the torso
//    (pelvis, spine, neck, head) the identity: both rest poses stand upright, so the torso turns
//    by SMPL's rotations from rest and keeps the rig's own carriage (where a skeleton puts its
//    neck and head joints is anatomy: matching SMPL's directions bent a Rigify neck 19 degrees).
//  - world frame W_b(t) = F D_j(t) F^T A_b R_b, with D_j(t) = SMPL global rotation of j at t
//    times its rest inverse and R_b the bone's rest frame; so b points where SMPL's bone points.
//  - unmapped bones (twist, finger, extra spine bones) follow their parent rigidly.
//  - pose rotation (Blender's matrix_basis) = R_b^T R_p W_p^T W_b (p: the parent).
//  - the pelvis bone's head is placed so that the rig's hip centre c follows SMPL's: its rest
//    value + scale F (c_smpl(t) - c_rest), scale = rig leg length / SMPL leg length (hip -> knee
//    -> ankle), c_rest = SMPL's standing hip centre; so the feet of a rig with other proportions,
//    or with its pelvis bone's head elsewhere than SMPL's pelvis joint, stay on its floor.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "sinc/motion.h"
#include "sinc/skeleton.h"
#include "sinc/source_motion.h"

namespace sinc {

struct RigBone {
  std::string name;
  int parent = -1;      // index into Rig::bones (parents come first), -1 for a root
  Vec3 head;            // rest head, armature space
  Vec3 tail;            // rest tail, armature space
  Mat3 rest;            // rest orientation of the bone frame, armature space (Blender:
                        // bone.matrix_local.to_3x3(); columns = the bone's axes, Y along it)
};

struct Rig {
  std::vector<RigBone> bones;
  Mat3 to_world = Mat3::Identity();  // armature space -> Z-up world: rotation * uniform scale
  int index(const std::string& name) const;  // -1 if absent
};

// A mocap skeleton (BVH, ASF) as an armature, in the pose of `frame`: one bone per joint,
// named after it, head at the joint, tail at its first child (leaves: 5 cm on along the
// parent's direction), rest frame Y along the bone; to_world = y_up_to_z_up() (files are Y up).
Rig rig_from_source_skeleton(const SourceMotion& sm, int frame = 0);
// (rig_from_skeleton_file, the same for a file, is io's: sinc/load.h.)

// Which rig bone stands for each SMPL-22 joint (empty: none; the bone follows its parent).
struct RigMap {
  std::string name;                                  // e.g. "mixamo"
  std::array<std::string, kNumBodyJoints> bones;
};

// The built-in naming schemes: Mixamo (any "prefix:" namespace), Rigify deform bones (DEF-),
// Rigify ORG- and metarig names, Unreal Mannequin (UE4/UE5), Character Creator CC_Base, the
// HDM05/Acclaim ASF skeleton, Bandai-Namco's BVH skeleton, SMPL/SMPL-X joint names.
const std::vector<RigMap>& builtin_rig_maps();
// SMPL joints every map must cover (pelvis, hips, knees, ankles, a spine joint, head,
// shoulders, elbows, wrists); the others are optional.
bool rig_joint_required(int smpl_joint);
// SMPL joint names (smpl_joint_names()) whose bone the rig lacks for this map: required ones
// first, then optional ones; a missing optional joint only leaves its bone unanimated.
std::vector<std::string> rig_map_missing(const RigMap& map, const Rig& rig, bool required_only = true);
// The built-in map covering the rig's required joints, the one naming most bones when several
// do; rig bone names are matched exactly, then ignoring a "namespace:" prefix and case.
// `overrides` (SMPL joint name -> bone name, e.g. picked by the user) replace or fill entries.
// Throws sinc::Error naming the closest map and the SMPL joints it could not find a bone for.
RigMap detect_rig_map(const Rig& rig,
                      const std::vector<std::pair<std::string, std::string>>& overrides = {});

struct RigMotion {
  int frames = 0;
  double fps = 20.0;
  int root_bone = -1;                 // the bone mapped to the pelvis (it carries the location)
  std::vector<double> quaternions;    // frames * bones * 4 (w, x, y, z): pose rotation of each
                                      //   bone in its rest frame; identity for unmapped bones;
                                      //   sign-continuous over time
  std::vector<double> root_location;  // frames * 3: the root bone's pose location (its rest
                                      //   frame, armature units)
  double scale = 1.0;                 // rig leg length / SMPL leg length
  double facing_deg = 0.0;            // F: the rig's rest facing relative to SMPL's
};

struct RigRetargetOptions {
  // Re-aim each thigh and shin so the rig's ankle sits where SMPL's is relative to its hip
  // (scaled by the leg ratio): with other thigh / shin proportions than SMPL's, pure bone
  // directions move a planted foot as the knee bends (measured on the mannequin: stance slip
  // +0.06 in circles, docs/RETARGET.md). Costs the thigh and shin a few degrees of direction.
  bool leg_ik = true;
};

// Throws sinc::Error for a rig with no bones, parents out of order, bones of zero length in the
// map, or a map naming bones the rig lacks.
RigMotion retarget_to_rig(const Motion& motion, const Rig& rig, const RigMap& map,
                          const RigRetargetOptions& options = RigRetargetOptions());

// Rig forward kinematics of pose channels: world heads (frames * bones) and frames.
struct RigPose {
  std::vector<Vec3> heads;
  std::vector<Mat3> frames;
};
RigPose rig_pose(const Rig& rig, const RigMotion& channels);
// The rest pose in the same terms (one frame): world heads and orthonormal rest frames.
RigPose rig_rest_pose(const Rig& rig);

struct RigRetargetQuality {
  int bones_compared = 0;           // mapped bones with a mapped direction child
  double mean_angle_deg = 0;        // SMPL bone direction (turned by F) vs the rig bone's
  double max_angle_deg = 0;
  double limb_mean_angle_deg = 0;   // the same over the arms and legs only: the torso (pelvis to
  double limb_max_angle_deg = 0;    //   head) keeps the rig's own rest carriage, not SMPL's joint
                                    //   directions, so its angles are the skeletons' anatomy
  double min_foot_height = 0;       // lowest foot-joint head over the motion, above the rig's
  double mean_lowest_foot = 0;      //   rest floor (its lowest foot head at rest), metres
  double smpl_mean_lowest_foot = 0; // the same for the SMPL motion (its floor z = 0), scaled
};
RigRetargetQuality rig_retarget_quality(const Motion& motion, const Rig& rig, const RigMap& map,
                                        const RigMotion& channels);

}  // namespace sinc
