// The paper's velocity-magnitude baseline for body-part labels (SINC Table 1, first row):
// per-part mean joint speed of a motion, standardised over a set of motions, thresholded.
// It needs the motion (not the text), so it labels clips, not actions; docs/LABELER.md
// compares it with the text labeler on our real clips.
#pragma once
#include <array>
#include <vector>

#include "sinc/motion.h"
#include "sinc/parts.h"

namespace sinc {

using PartSpeeds = std::array<double, kNumParts>;

// Mean speed per part in m/s. Global: pelvis world speed plus 0.3 m x the angular speed of
// the global orientation (so turning in place counts). Other parts: the part's joints in the
// pelvis frame (joint minus pelvis, rotated by the inverse global orientation), so walking
// does not make the arms "move" by carrying them along. Needs >= 2 frames.
PartSpeeds part_speeds(const Motion& m);

// Per-part mean and standard deviation of the speeds over a set of motions.
struct PartSpeedStats {
  PartSpeeds mean{}, std{};
  static PartSpeedStats fit(const std::vector<PartSpeeds>& speeds);
};

// Involved when the standardised speed (s - mean) / std exceeds `threshold`.
PartSet velocity_parts(const PartSpeeds& speeds, const PartSpeedStats& stats, double threshold = 0.0);

}  // namespace sinc
