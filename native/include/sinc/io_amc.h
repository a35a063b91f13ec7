// Acclaim ASF/AMC reader (HDM05, CMU): skeleton + per-frame bone rotations -> world joint
// positions (sinc::SourceMotion, metres, Y up, as the files).
//
// Usage:
//   SourceMotion m = read_asf_amc("HDM_bd.asf", "HDM_bd_squat1Reps_001_120.amc");  // 120 fps
//   Vec3 left_knee = m.at(t, m.skeleton.index("lfemur"));
//
// Joints of the result: joint 0 is "root" (the ASF root = pelvis centre, it carries the
// AMC translation); joint 1 + i is the END of ASF bone i (bonedata order), named as the
// bone. An Acclaim bone starts where its parent ends, so each joint is the point where the
// named bone ends. For the HDM05/CMU skeleton that gives:
//   lhipjoint -> left hip joint centre     lfemur  -> left knee     ltibia -> left ankle
//   lfoot     -> ball of the left foot     ltoes   -> left toe tip
//   lowerback -> lower spine   upperback -> mid spine   thorax -> base of the neck (chest top)
//   lowerneck -> mid neck      upperneck -> skull base  head   -> top of the head
//   lclavicle -> left shoulder joint   lhumerus -> left elbow   lradius -> left wrist
//   lwrist    -> left hand base        lhand    -> left knuckles   lfingers -> finger tips
//   lthumb    -> left thumb tip        (r* = the same on the right)
// Parents follow :hierarchy (root's children have parent 0). Anatomical left is +X when the
// actor faces +Z in the rest pose (HDM05), as in SMPL. The root sits ~0.1 m above the hip
// joints, like SMPL's pelvis. A natural SMPL-22 correspondence: pelvis <- root,
// hip <- lhipjoint, knee <- lfemur, ankle <- ltibia, foot <- lfoot, spine1 <- lowerback,
// spine2 <- upperback, spine3 <- ~60% of the way from upperback to thorax, neck <- lowerneck,
// head <- between upperneck and head (head is the skull top), collar <- between thorax and
// lclavicle, shoulder <- lclavicle, elbow <- lhumerus, wrist <- lradius (r* likewise).
// (Heights measured on HDM_bd match SMPL's rest offsets within ~3 cm with that choice.)
//
// Units: ASF lengths and AMC translations are inches times the `:units length` factor
// (CMU/HDM05 write 0.45), so metres = value / length * 0.0254. Angles follow `:units angle`
// (deg or rad); an AMC `:DEGREES` / `:RADIANS` line overrides it for the AMC values.
//
// Kinematics (Acclaim convention, column vectors): C = rotation from the bone's `axis`
// angles applied in the axis-order string read left to right (XYZ: Rz*Ry*Rx);
// M = the AMC dof rotations applied in the order the dofs are declared (rx ry rz: Rz*Ry*Rx);
// world rotation W = W_parent * C * M * C^-1; bone end = bone start + W * direction * length.
// The root uses its `orientation`/`axis` as C and its `order` for the AMC values.
// Non-root tx/ty/tz dofs translate the bone end in the bone's axis frame; an `l` dof adds
// to the bone length.
//
// Errors: missing sections, unknown bones, too few/many values, bad numbers, empty or
// truncated files throw sinc::Error naming the file and line.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "sinc/rotations.h"
#include "sinc/source_motion.h"

namespace sinc {

enum AsfDof { ASF_DOF_RX, ASF_DOF_RY, ASF_DOF_RZ, ASF_DOF_TX, ASF_DOF_TY, ASF_DOF_TZ, ASF_DOF_L };

struct AsfBone {
  int id = 0;
  std::string name;
  Vec3 direction = Vec3::Zero();   // unit vector, rest pose, world (file) axes
  double length = 0.0;             // file units (see metres_per_unit)
  Vec3 axis = Vec3::Zero();        // x, y, z angles of the local frame, radians
  std::string axis_order = "XYZ";  // order the axis angles are applied in
  std::vector<AsfDof> dofs;        // in AMC value order
  std::vector<std::pair<double, double>> limits;  // one per dof (file angle units / lengths)
  int parent = -1;                 // bone index, -1 = attached to the root
};

struct AsfSkeleton {
  std::string path;
  double mass = 1.0;
  double length_scale = 1.0;       // `:units length`
  bool degrees = true;             // `:units angle`
  std::vector<AsfDof> root_order;  // AMC root values, e.g. TX TY TZ RX RY RZ
  std::string root_axis_order = "XYZ";
  Vec3 root_position = Vec3::Zero();     // file units
  Vec3 root_orientation = Vec3::Zero();  // radians
  std::vector<AsfBone> bones;            // bonedata order; parents come before children in `order`
  std::vector<int> order;                // bone indices, parents first

  double metres_per_unit() const { return 0.0254 / length_scale; }
  int bone_index(const std::string& name) const;  // -1 if absent
};

AsfSkeleton read_asf(const std::string& asf_path);
// AMC frames of `skeleton` -> world joint positions (layout above). fps: AMC has no rate.
SourceMotion read_amc(const AsfSkeleton& skeleton, const std::string& amc_path, double fps = 120.0);
SourceMotion read_asf_amc(const std::string& asf_path, const std::string& amc_path, double fps = 120.0);
// The skeleton's rest pose (all dofs zero, root at its ASF position) as a one-frame motion.
SourceMotion asf_rest_pose(const AsfSkeleton& skeleton, double fps = 120.0);

}  // namespace sinc
