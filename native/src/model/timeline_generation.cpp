#include <algorithm>

#include "sinc/error.h"
#include "sinc/foot_contact.h"
#include "sinc/labeler.h"
#include "sinc/model_timeline.h"

namespace sinc {

std::vector<TimelineResult> generate_timeline(const Model& model, const std::vector<TimelineEntry>& entries,
                                              const TimelineGenerateParams& params) {
  check(params.samples >= 1 && params.samples <= kMaxGenerateSamples,
        "timeline: samples must be in [1, " + std::to_string(kMaxGenerateSamples) + "]");
  if (!params.allow_unknown)
    for (const auto& e : entries) model.check_text_known(e.text);
  TimelineParams tp = params.timeline;
  tp.fps = model.config().fps;
  // A window never exceeds what the model can decode.
  tp.window_seconds = std::min(tp.window_seconds, model.config().max_frames / tp.fps);
  const Labeler& labeler = default_labeler();
  auto parts_of = [&](const std::string& text) { return labeler.parts(text); };
  std::vector<TimelineResult> out;
  for (int s = 0; s < params.samples; ++s) {
    tp.seed = params.timeline.seed + static_cast<uint64_t>(s);
    auto generate = [&](const std::string& text, int frames, uint64_t seed) {
      std::vector<std::vector<float>> contacts;
      GeneratedMotion g;
      g.motion = model.generate_frames(text, frames, 1, seed, params.mean, true, &contacts, params.temperature)[0];
      if (!contacts.empty()) g.contacts = std::move(contacts[0]);
      return g;
    };
    TimelineResult r = compose_timeline(entries, tp, generate, parts_of);
    if (params.foot_lock) r.motion = foot_lock(r.motion, contacts_or_labels(r.motion, r.contacts));
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace sinc
