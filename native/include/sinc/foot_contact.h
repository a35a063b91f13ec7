// Foot contacts and foot lock.
//
//   auto labels = sinc::foot_contact_labels(sinc::joint_track_from_motion(real));  // training targets
//   sinc::Motion planted = sinc::foot_lock(generated, contact_probabilities);     // clean-up
//
// Contacts are per frame for four joints, in this order: left ankle, right ankle, left foot,
// right foot (SMPL 7, 8, 10, 11). A joint is in contact while it is low (below its contact
// height) and slow (horizontal speed below contact_speed); values are frames * 4, row-major.
//
// Foot lock (after Kovar, Schreiner and Gleicher 2002, "Footskate cleanup"): each run of
// ankle-contact frames pins that ankle at one place (the run's mean ground position and mean
// height); the hip and knee are re-solved by two-bone IK in the plane of the original knee, the
// ankle keeps its world orientation, and the pin is blended in and out over `blend_frames`
// frames each side (smoothstep) so there is no pop. The pelvis and upper body are untouched:
// a model that glides keeps gliding in the pelvis, and a run whose ankle strays far from its
// pin is pinned less or not at all (FootLockParams::max_offset), so foot lock cannot hide legs
// that do not step.
#pragma once
#include <vector>

#include "sinc/metrics.h"
#include "sinc/motion.h"

namespace sinc {

constexpr int kNumContacts = 4;
constexpr int kContactJoints[kNumContacts] = {7, 8, 10, 11};  // L/R ankle, L/R foot

struct ContactParams {
  double ankle_height = 0.12;   // m above z = 0 (a standing real ankle sits at 0.08-0.11 m)
  double foot_height = 0.06;    // m (the SMPL foot joint is at the toe base)
  double contact_speed = 0.25;  // m/s horizontal
};

// 0/1 labels, frames * 4 (speed by central differences; the ends use one-sided ones).
std::vector<float> foot_contact_labels(const JointTrack& t, const ContactParams& p = ContactParams());

// `predicted` (a model's contact probabilities, frames * 4) when given, else the motion's own
// labels (foot_contact_labels): what foot lock runs on for models with and without contact outputs.
std::vector<float> contacts_or_labels(const Motion& m, const std::vector<float>& predicted);

struct FootLockParams {
  double threshold = 0.5;  // contact probability above which an ankle is pinned
  int min_frames = 2;      // shorter contact runs are left alone
  int blend_frames = 4;    // frames of blending in and out around each run
  // A contact run whose ankle strays farther than this from the pin is pinned less (not at all
  // at 2x), one strength per run: a body that glides away from its planted foot lets the foot
  // slide instead of stretching the leg and snapping it back at release (measured: 7.8 m/s
  // foot pops at 0.15 s releases).
  double max_offset = 0.15;  // m
  // Soft IK: the last this fraction of thigh + shin is reached exponentially (never quite
  // straight), on every frame, so nearly straight free legs bend by a few mm too; 0 = a hard
  // clamp and unpinned frames untouched. 0.04: knee acceleration p99 -15 to -35 % for a stance
  // slip +0.01-0.05 (measured, docs/GAIT.md section 8).
  double soft_reach = 0.04;
  // A contact run's first and last frames where the ankle moves faster than this over the
  // ground (m/s: mid-swing) are not pinned. Walking stance ankles of generated motion move
  // 0.2-0.5 m/s, swinging ones 2-4.
  double max_pin_speed = 1.5;
  // A pinned ankle is held no higher than the floor (the lower ankle's 10th percentile over the
  // motion) plus this, m.
  double floor_tolerance = 0.02;
};

// contacts: frames * 4 probabilities in [0, 1] (only the two ankle columns are used). Returns a
// copy of `m` with the hip, knee and ankle local rotations of each pinned leg re-solved. Throws
// sinc::Error when sizes disagree or a value is not finite.
Motion foot_lock(const Motion& m, const std::vector<float>& contacts, const FootLockParams& p = FootLockParams());

}  // namespace sinc
