// Retargeting a mocap skeleton (world joint positions, sinc::SourceMotion) to the SMPL-22
// body, by positions.
//
//   SourceMotion sm = read_bvh("take.bvh");
//   const JointMap& map = detect_joint_map(sm.skeleton);   // which table fits
//   RetargetResult r = retarget_to_smpl(sm, map);          // r.motion: SMPL-22, Z up
//   RetargetQuality q = retarget_quality(r);               // bone-direction error
//
// Method: every SMPL joint gets a point on the source skeleton (a JointMap table row: a
// joint, or a point between two joints). Those points are turned Z up ((x, y, z) ->
// (x, -z, y)) and SMPL global rotations are solved top-down so that every SMPL bone (its
// rest offset from skeleton.h) points along the matching source bone:
//  - joints with several children (pelvis: hips + spine1; spine3: neck + collars) take the
//    least-squares rotation over all child directions (Kabsch; two or three vectors);
//  - single-child joints match their bone exactly; the twist about the bone comes from a
//    secondary direction: the knee hinge (thigh x shin, blended with the foot direction
//    when the leg is straight) for hip, knee and ankle; the elbow hinge (upper arm x
//    forearm, blended with the no-twist swing from the parent when the arm is straight)
//    for shoulder and elbow; the body's left-right axis for spine1/spine2 (pelvis and
//    shoulder axes blended by height), the chest's forward axis for the collars, the
//    chest's left-right axis for the neck;
//  - leaves without a source direction (head, feet, wrists) keep their parent's rotation.
// Local rotations = parent_global^T * global. Translation = source pelvis point scaled by
// SMPL leg length / source leg length (thigh + shin, median over frames); then the whole
// clip is lifted so its lowest ankle/foot joint over ALL frames sits at z = 0 (robust for
// jumps and lying down; a clip never goes below the floor).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "sinc/motion.h"
#include "sinc/skeleton.h"
#include "sinc/source_motion.h"

namespace sinc {

// A point on the source skeleton: a + t * (b - a) + u * (c - a) (b, c optional: the joint
// itself, a point between two joints, or a point rigid with three joints, such as SMPL's
// spine1 above an Acclaim root whose lowerback bone bends). Then, when tilt_deg != 0, the
// point turns about the body's left-right axis around the point of its SMPL parent,
// positive = forward; the axis is the hip line for children of the pelvis, else the
// shoulder line. Tilt calibrates rigs whose bones lean differently from SMPL's at rest
// (a head point straight above the neck, where SMPL's head joint sits 38 degrees forward).
struct JointTarget {
  std::string a;
  std::string b;     // empty: unused
  double t = 0.0;
  double tilt_deg = 0.0;
  std::string c;     // empty: unused
  double u = 0.0;
};

// One source skeleton's correspondence to SMPL-22 (data: see retarget_maps.cpp).
struct JointMap {
  std::string name;                               // e.g. "bandai-namco"
  std::array<JointTarget, kNumBodyJoints> joints; // per SMPL body joint, SMPL order
  bool drop_leading_tpose = false;                // the rig's converted takes may start in a T-pose
};

// The built-in tables (Bandai-Namco, CMU CC_Base, HDM05 ASF, CMU-style BVH, ReActIdle, DeepMimic, Rigify DEF-).
const std::vector<JointMap>& builtin_joint_maps();
// Source joints the table needs that the skeleton lacks (empty: the table applies).
std::vector<std::string> joint_map_missing(const JointMap& map, const SourceSkeleton& skeleton);
// The first built-in table whose joints all exist. Throws sinc::Error naming the closest
// table and its missing joints when none fits.
const JointMap& detect_joint_map(const SourceSkeleton& skeleton);

struct RetargetParams {
  // Drop a leading T-pose frame (arms straight and horizontal) that jumps over 0.3 m to the
  // next frame (the rig pose left in front of the take by the conversion);
  // only for tables that set drop_leading_tpose (CMU CC_Base conversions).
  bool drop_leading_tpose = true;
};
RetargetParams retarget_default_params();

struct RetargetResult {
  Motion motion;                 // SMPL-22, fps of the source
  std::vector<Vec3> targets;     // frames * 22: the mapped source points, Z up, in the
                                 // motion's space (scaled, lifted), aligned with motion frames
  int first_frame = 0;           // source frames dropped at the start (T-pose)
  double scale = 1.0;            // SMPL leg length / source leg length
  double floor_shift = 0.0;      // metres added to z to put the lowest foot joint on z = 0
};

// Mapped source points (frames * 22, Z up, metres, unscaled). Throws if joints are missing.
std::vector<Vec3> map_source_points(const SourceMotion& sm, const JointMap& map);
// Retargets a whole clip. Throws sinc::Error (naming sm.path) when joints are missing,
// there are no frames, or the positions are degenerate (coincident joints).
RetargetResult retarget_to_smpl(const SourceMotion& sm, const JointMap& map,
                                const RetargetParams& params = retarget_default_params());

struct RetargetQuality {
  int frames = 0;
  double mean_angle_deg = 0;     // over all frames and the 21 bones (parent -> joint)
  double max_angle_deg = 0;
  std::array<double, kNumBodyJoints> bone_mean_deg{};  // per bone, indexed by its child joint
  double mean_position_error = 0;  // metres, FK joints vs scaled source points
  double min_foot_height = 0;      // lowest ankle/foot joint over the clip (z, metres)
  double mean_lowest_foot = 0;     // per-frame lowest ankle/foot joint height, averaged
};
// Compares the SMPL bones from forward_kinematics(result.motion) with result.targets.
RetargetQuality retarget_quality(const RetargetResult& result);

}  // namespace sinc
