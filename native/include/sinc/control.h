// Spatial control of a motion (issue "Control"): a ground path walked from its first point to
// its last over the clip, ground waypoints at times, or hands and feet held at points (targets).
// This is the baseline the issue names:
// root warping. The motion's own pelvis track is laid along the path (its progress kept in
// proportion, its sway about its smoothed track kept), and the whole body turns about the
// pelvis by the difference between the path's direction and the track's; foot lock afterwards
// plants the feet the warp moved (the Python API does both, sinc.generate(..., path=...)).
//
//   Motion walked = follow_path(motion, {{0, 0}, {3, 0}, {3, 3}});
//   PathFit fit = path_fit(walked, {{0, 0}, {3, 0}, {3, 3}});   // fit.mean_m, fit.max_m, fit.end_m
//
// Positions in metres in the output's world (Z up), the path on the ground (x, y).
#pragma once
#include <vector>

#include <Eigen/Core>

#include "sinc/motion.h"

namespace sinc {

using Vec2 = Eigen::Vector2d;

struct Waypoint {
  double time = 0;  // seconds from the clip's first frame
  Vec2 position = Vec2::Zero();
};

struct PathFollowInfo {
  double path_m = 0;        // the path's length
  double track_m = 0;       // the motion's own pelvis ground track's length
  double speed_ratio = 1;   // path / track: how much faster (> 1) the body must travel
};

// Throws sinc::Error naming the problem: fewer than 2 points, a non-finite coordinate, a path
// shorter than 1 cm, two consecutive points in one place.
void validate_path(const std::vector<Vec2>& path);
// Waypoints: at least one, finite, times in [0, the clip's length] and increasing.
void validate_waypoints(const std::vector<Waypoint>& waypoints, double seconds);

// The motion re-laid along the path, from its first point (frame 0) to its last (the last
// frame). A motion that barely travels (a track under 5 cm) is carried along the path at a
// constant speed. info (optional) says how much the speed had to change.
Motion follow_path(const Motion& m, const std::vector<Vec2>& path, PathFollowInfo* info = nullptr);
// The motion through ground waypoints at their times (the pelvis exactly on each; between and
// around them moved as a path through them, progress by time).
Motion follow_waypoints(const Motion& m, const std::vector<Waypoint>& waypoints);

// A joint held at a world point over a time range: the wrists (SMPL 20, 21) through the arm, the
// ankles (7, 8) through the leg, two-bone IK (sinc/limb_ik.h), blended in and out over 0.25 s.
struct Target {
  int joint = 21;
  double start = 0, end = 0;  // seconds, start <= end
  Vec3 position = Vec3::Zero();
};

// Throws sinc::Error naming the target: a joint other than a wrist, an ankle or the head (held
// through the spine), times outside
// the clip or reversed, a non-finite point.
void validate_targets(const std::vector<Target>& targets, double seconds);
// The motion with each target held (in order; a later one on the same limb wins). miss
// (optional): per target, the largest distance left between the joint and its point over the
// range (a point beyond the limb's reach is approached as far as it goes).
Motion hold_targets(const Motion& m, const std::vector<Target>& targets, std::vector<double>* miss = nullptr);

// A pose the body must take at a time: 22 SMPL joint positions (world, Z up, metres). Unless
// `world`, only their offsets from the pelvis count (the pose and its facing, not the place or
// the height); with `world`, the pelvis goes where the key's is too.
struct KeyPose {
  double time = 0;
  std::vector<Vec3> joints;
  bool world = false;
};

// Throws sinc::Error naming the key: a joint count other than 22, a non-finite coordinate,
// a time outside the clip, coincident joints.
void validate_key_poses(const std::vector<KeyPose>& keys, double seconds);
// The motion with each key's pose taken at its time: the key's joint rotations (fitted to its
// positions as a mocap skeleton's are, sinc/retarget.h); each joint's offset from them at the
// key's frame is blended in over `blend_seconds` before and out after, so the motion keeps its
// own movement through the key and is itself away from it. error (optional): per key, the
// largest distance at its frame between a pelvis-relative joint and the key's.
Motion hold_key_poses(const Motion& m, const std::vector<KeyPose>& keys, double blend_seconds = 0.5,
                      std::vector<double>* error = nullptr);

struct PathFit {
  double mean_m = 0, max_m = 0;  // pelvis ground distance from the path (polyline), per frame
  double end_m = 0;              // last frame's pelvis from the path's last point
};
PathFit path_fit(const Motion& m, const std::vector<Vec2>& path);

}  // namespace sinc
