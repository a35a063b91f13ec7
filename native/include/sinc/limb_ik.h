// Two-bone limb IK on world joint positions (foot lock's legs, control's hand and foot targets).
#pragma once
#include "sinc/motion.h"

namespace sinc {

// A target beyond the limb's full reach gives way: it moves back toward the limb's own end
// joint, along the segment between them, until it is `reach` from the root joint (or to the end
// itself when that is already farther). Pulling it toward the root instead straightens the limb
// while held and snaps it bent at release.
Vec3 within_reach(const Vec3& root, const Vec3& end, const Vec3& target, double reach);

// The middle joint (knee, elbow) for the end at `target` with the root fixed: in the plane of
// root, target and the original middle joint (the pole), at the two segments' lengths (reach
// clamped; `target` is moved onto what is reached). Soft IK: the last `soft` fraction of the
// reach is approached exponentially (identity below it), so a target the limb can barely reach
// bends it smoothly instead of locking it straight.
Vec3 solve_middle(const Vec3& root, const Vec3& middle, const Vec3& end, Vec3& target, double soft);

// Frame t of `out` with the chain root -> middle -> end (SMPL joints, end a child of middle, a
// child of root) re-solved so `end` reaches `target` (world); pos and rot are the motion's world
// joint positions and rotations (forward_kinematics, global_rotations, 22 joints). The end joint
// keeps its world orientation. Returns the position reached.
Vec3 reach_with_limb(Motion& out, int t, const std::vector<Vec3>& pos, const std::vector<Mat3>& rot, int root,
                     int middle, int end, const Vec3& target, double soft);

}  // namespace sinc
