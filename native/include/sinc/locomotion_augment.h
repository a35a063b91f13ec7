// Locomotion the data lacks, made from the walks it has (issue "Motion that steps"):
//  - a walk played backwards is a walk backwards (same facing, feet stepping back): the data has
//    15 training walk-back takes against 209 walks, and a model trained on them walked forwards;
//  - a walk bent onto a circle: the whole body turns at a constant yaw rate about the stance
//    ankle (so the planted foot stays planted), as no walk in the data turns in a circle.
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

// For every clip whose content is "walk": one walk backwards (content "walk-back") and one walk
// in a circle (content "walk-circle", 60-90 degrees per second, left or right at random), with
// texts of those actions. Deterministic in `seed`. The clips keep id (+ "#back" / "#circle"),
// dataset, split, style and parts.
std::vector<Clip> locomotion_augmentations(const std::vector<const Clip*>& clips, uint64_t seed);

}  // namespace sinc
