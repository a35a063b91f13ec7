// Timelines generated with the model: each entry's windows come from Model::generate_frames
// (the entry's text alone, seeded), composed by sinc/timeline.h, then foot-locked with the
// blended contact outputs.
#pragma once
#include <vector>

#include "sinc/model.h"
#include "sinc/timeline.h"

namespace sinc {

struct TimelineGenerateParams {
  TimelineParams timeline;  // fps is taken from the model
  int samples = 1;          // sample s uses timeline.seed + s
  bool mean = false;        // latent means instead of seeded samples
  bool foot_lock = true;
  bool allow_unknown = false;  // as GenerateParams::allow_unknown, per entry text
  double temperature = -1.0;   // as GenerateParams::temperature (< 0: the model's own)
};

// Parts of entries without an explicit set come from the default labeler.
std::vector<TimelineResult> generate_timeline(const Model& model, const std::vector<TimelineEntry>& entries,
                                              const TimelineGenerateParams& params);

}  // namespace sinc
