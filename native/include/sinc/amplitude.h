// Amplitude-scaled training clips: the same action done bigger or smaller.
//
// HDM05's throws, reaches, bows and floor deposits come from three train actors. The
// autoencoder keeps their signature on train clips but loses amplitude on the two test actors'
// (throws 2 of 5, reaching up 9 of 13 on the default 2026-12-21h), and playing the test clips
// faster or slower did not help: tempo is not the style axis it misses. Each body group's
// motion scaled away from its starting pose gives views with a wider or narrower swing than any
// train actor made, so reconstruction cannot lean on the three actors' own amplitudes.
//
// Each joint's local rotation R_t becomes R_0 exp(s log(R_0^T R_t)), R_0 its rotation in the
// first frame and s its group's scale: s = 1 keeps the motion, s = 2 doubles each joint's swing
// away from where it started. The start is the reference, not the mean pose: HDM05's and
// Bandai's takes start standing, and scaling about the mean would push that standing pose the
// other way (knees past straight). The root's orientation and horizontal path are kept; its height moves
// so that the lowest joint of each frame stays where it was (the standing foot stays on the
// floor, a lying body stays down).
#pragma once
#include <array>

#include "sinc/motion.h"

namespace sinc {

// Body groups that scale together: legs (hips, knees, ankles, feet), trunk (spine, neck, head),
// left arm, right arm (collar to wrist).
enum class AmplitudeGroup { Legs = 0, Trunk, LeftArm, RightArm };
constexpr int kNumAmplitudeGroups = 4;
using AmplitudeScales = std::array<double, kNumAmplitudeGroups>;

// Which group SMPL joint j (1..21) belongs to; joint 0 (the root) has none (-1).
int amplitude_group(int joint);

// `m` with each group's swing from its first frame scaled by its factor (each in (0, 4]; sinc::Error otherwise).
// 22 or 24 joints (the hands follow their wrists unscaled); a motion of one frame is returned
// as it is.
Motion amplitude_scaled(const Motion& m, const AmplitudeScales& scales);

}  // namespace sinc
