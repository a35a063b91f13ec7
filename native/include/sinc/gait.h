// Gait figures of a motion: do the legs step, or does the body glide?
//
//   sinc::GaitFigures g = sinc::gait_figures(sinc::joint_track_from_motion(m));
//
// All on world joint positions (Z up, metres), no LibTorch:
//  - stance slip: per frame, the horizontal speed of the lower ankle divided by the pelvis'
//    horizontal speed, over frames where the pelvis moves faster than `moving_speed`; the
//    median. A planted foot gives ~0, a gliding body 1. NaN when the pelvis never moves.
//  - cadence: switches of which ankle is lower (a switch needs the other ankle lower by
//    `cadence_hysteresis`), per second. A real walk makes ~1.8, a run ~2.5, a glide 0.
//  - thigh swing: per leg, the standard deviation over time of the thigh's sagittal angle
//    (hip -> knee, in the frame's own facing frame: forward vs down), mean of both legs, degrees.
//  - travel along facing: pelvis displacement (first -> last frame) projected on the frame-0
//    facing, metres (negative = backwards); turn: the summed, unwrapped heading change, degrees.
#pragma once
#include "sinc/metrics.h"

namespace sinc {

struct GaitParams {
  double moving_speed = 0.3;        // m/s: pelvis speed above which a frame counts for stance slip
  double cadence_hysteresis = 0.02; // m
};

struct GaitFigures {
  double stance_slip = 0;       // median ratio, NaN when no frame is "moving"
  double cadence = 0;           // ankle-order switches per second
  double thigh_swing_deg = 0;   // std of the sagittal thigh angle, mean of both legs
  double travel_along_facing_m = 0;
  double turn_deg = 0;          // signed: + = counter-clockwise seen from above
  double pelvis_speed = 0;      // mean horizontal pelvis speed, m/s
  int moving_frames = 0;        // frames used by stance_slip
  double seconds = 0;
};

// Needs at least 2 frames of 22 finite joints (throws sinc::Error naming the problem).
GaitFigures gait_figures(const JointTrack& t, const GaitParams& p = GaitParams());

}  // namespace sinc
