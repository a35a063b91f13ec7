// Training health probe: fixed training walks/runs and prompts whose gait figures are logged
// during training (TrainParams::health_every_steps).
#pragma once
#include <string>
#include <vector>

#include "model_impl.h"
#include "sinc/dataset.h"
#include "sinc/resample.h"

namespace sinc {
namespace detail {

struct HealthProbe {
  std::vector<Motion> clips;         // at the model's fps, long enough for several crop offsets
  int crop_frames = 60;
  std::vector<std::string> prompts;  // decoded from a seeded text sample and from the text mean
};
// Up to two "walk" and two "run" clips of `clips` (the training split) and four prompts.
HealthProbe health_probe_make(const std::vector<const Clip*>& clips, double fps);
// One JSON line (no newline). Leaves the model in training mode.
std::string health_json(Model& model, const HealthProbe& probe, int64_t step);

}  // namespace detail
}  // namespace sinc
