// Locomotion the data lacks, made from the walks it has:
//  - a walk played backwards is a walk backwards (same facing, feet stepping back): the data has
//    15 training walk-back takes against 209 walks, and a model trained on them walked forwards;
//  - a walk bent onto a circle: the whole body turns at a constant yaw rate about the stance
//    ankle (so the planted foot stays planted), as no walk in the data turns in a circle;
//  - a short run or walk made longer by repeating its own best-matching gait cycle: 90 % of the
//    runs are under 5 s (median 3.2 s), and a model asked for 5 s of running ran for 3 and then
//    glided; the walks described in sentences ("A person is walking straight forward.") are 3 s;
//  - a circling jog straightened: the data's only jogs are HDM05's 2 s jogs in a left circle, and
//    "jog forward" slid (slip 0.61 against 0.21-0.24 for those real jogs).
#pragma once
#include <cstdint>
#include <vector>

#include "sinc/dataset.h"

namespace sinc {

// A motion played backwards in time.
Motion time_reversed(const Motion& m);
// The motion turned progressively about Z at `degrees_per_second` (positive = to the left,
// counter-clockwise seen from above), each frame's increment pivoting on the lower ankle.
Motion bent_onto_circle(const Motion& m, double degrees_per_second);

// The motion turned back, frame by frame, by its own heading smoothed over about one stride, so a
// gait in a circle walks or jogs straight all along (not only from first to last frame) and
// keeps the pelvis' sway of each step; the stance ankle stays the pivot (bent_onto_circle).
Motion straightened(const Motion& m);
// For every clip of HDM05's circling jog (content "jogLeftCircle4StepsRstart"): the jog
// straightened, content "jog", id + "#straight", texts "jog", "jog straight ahead", "jog in a
// straight line" (not "jog forward": that wording stays one the data never uses).
std::vector<Clip> straightened_jogs(const std::vector<const Clip*>& clips);

// For every clip whose content is "walk": one walk backwards (content "walk-back") and one walk
// in a circle (content "walk-circle", 60-90 degrees per second, left or right at random), with
// texts of those actions. Deterministic in `seed`. The clips keep id (+ "#back" / "#circle"),
// dataset, split, style and parts.
std::vector<Clip> locomotion_augmentations(const std::vector<const Clip*>& clips, uint64_t seed);

// Where a motion's gait repeats: frames a < b whose poses (joints relative to the pelvis in the
// body's heading frame, and their velocities) match best, b - a >= min_cycle_seconds. error: the
// RMS joint mismatch between frames a and b (m), the seam's size when a..b-1 is repeated.
constexpr double kMinGaitCycleSeconds = 0.6;  // one stride of a slow walk
struct GaitCycle {
  int a = 0, b = 0;
  double error = 0;
};
// Throws sinc::Error when the motion is shorter than two cycles of min_cycle_seconds.
GaitCycle best_gait_cycle(const Motion& m, double min_cycle_seconds = kMinGaitCycleSeconds);
// The motion with its frames a..b-1 repeated after frame b-1 until it is at least `seconds` long,
// then its frames b.. (so it ends as it ended). Each repetition is moved rigidly (yaw about Z and
// a ground-plane shift) so that its first frame stands where frame b stood: the path and the
// heading carry on (a circle keeps circling). A motion already that long is returned unchanged.
Motion looped_gait(const Motion& m, const GaitCycle& cycle, double seconds);

// Contents whose clips looped_gaits() extends: steady gaits (runs, dashes, HDM05's circling jog
// and its straightened copy "jog", walks forwards and sideways, and sneaking: HDM05's sneaks are
// two steps, 1.8-2.6 s, and 5 s of "sneak forward" took them and stopped, 0.1-0.2 m/s).
bool is_loopable_gait(const std::string& content);
// For every clip of a loopable gait shorter than `seconds` whose best cycle's seam is under
// max_seam_m: the clip extended by looped_gait (id + "#loop", same texts, content and split).
std::vector<Clip> looped_gaits(const std::vector<const Clip*>& clips, double seconds, double max_seam_m = 0.06);

}  // namespace sinc
