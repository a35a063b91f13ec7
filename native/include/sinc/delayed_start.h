// Delayed-start and held-end training clips: the same action begun later, or followed by its
// last pose held.
//
// HDM05's train throws and bows mostly happen in their first two seconds; the autoencoder keeps
// them there but loses the ones that come late (on the default 2026-12-21h, train throws peaking
// by frame 48 come back at 2.2-4.5 m/s, the two peaking at frames 63-65 at 0.9-1.0, and test
// throws peaking at frames 55 and 89 at 0.9-1.1). A view that holds the clip's first pose for a
// while before it starts shows the action at a time the data rarely had.
//
// The held end is for actions that end in a pose and whose clips are short: Quaternius' only
// "sit down" lasts 1.3 s, so nothing showed the model (or the prior, which is conditioned on the
// length asked for) what 5 s of "sit down" is; sitting down and staying seated is.
#pragma once
#include "sinc/motion.h"

namespace sinc {

// `m` with its first frame (pose and root) repeated `frames` times before it (frames >= 0;
// sinc::Error otherwise, or for an empty motion).
Motion delayed_start(const Motion& m, int frames);

// `m` with its last frame (pose and root) repeated `frames` times after it (same errors).
Motion held_end(const Motion& m, int frames);

}  // namespace sinc
