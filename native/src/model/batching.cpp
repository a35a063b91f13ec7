// Sample making (crops, synthetic pairs, texts) and collation into padded tensors.
#include <algorithm>
#include <cmath>
#include <set>

#include "sinc/amplitude.h"
#include "sinc/compose.h"
#include "sinc/delayed_start.h"
#include "sinc/error.h"
#include "sinc/foot_contact.h"
#include "sinc/resample.h"
#include "sinc/text.h"
#include "training_data.h"

namespace sinc {
namespace detail {

std::vector<std::vector<float>> text_word_vectors(const WordVectors& v, const std::string& text) {
  std::vector<std::vector<float>> out;
  for (const auto& w : WordVectors::tokenize(text)) {
    int i = v.index(w);
    if (i < 0) continue;  // out of vocabulary: skipped (an all-unknown text becomes <unk>)
    out.emplace_back(v.vector(i), v.vector(i) + WordVectors::kDim);
  }
  return out;
}

namespace {
void fill_words(Batch& b, const std::vector<std::string>& texts, const WordVectors& v, torch::Device device) {
  std::vector<std::vector<std::vector<float>>> words;
  size_t longest = 1;
  for (const auto& t : texts) {
    words.push_back(text_word_vectors(v, t));
    longest = std::max(longest, words.back().size());
  }
  const int64_t B = static_cast<int64_t>(texts.size()), L = static_cast<int64_t>(longest);
  auto w = torch::zeros({B, L, WordVectors::kDim});
  auto valid = torch::zeros({B, L}, torch::kBool);
  auto wa = w.accessor<float, 3>();
  auto va = valid.accessor<bool, 2>();
  for (int64_t i = 0; i < B; ++i)
    for (size_t j = 0; j < words[i].size(); ++j) {
      for (int k = 0; k < WordVectors::kDim; ++k) wa[i][j][k] = words[i][j][k];
      va[i][j] = true;
    }
  b.words = w.to(device);
  b.word_valid = valid.to(device);
}
}  // namespace

Batch collate_texts(const std::vector<std::string>& texts, const WordVectors& v, torch::Device device) {
  Batch b;
  fill_words(b, texts, v, device);
  return b;
}

Batch collate(const std::vector<Sample>& samples, const WordVectors& v, torch::Device device) {
  check(!samples.empty(), "collate: empty batch");
  Batch b;
  int longest = 1;
  std::vector<std::string> texts;
  for (const auto& s : samples) {
    longest = std::max(longest, s.frames);
    texts.push_back(s.text);
  }
  const int64_t B = static_cast<int64_t>(samples.size());
  auto f = torch::zeros({B, longest, kFeatureDim});
  auto valid = torch::zeros({B, longest}, torch::kBool);
  auto contacts = torch::zeros({B, longest, kNumContacts});
  for (int64_t i = 0; i < B; ++i) {
    const auto& s = samples[i];
    std::memcpy(f[i].data_ptr<float>(), s.features.data(), s.features.size() * sizeof(float));
    if (!s.contacts.empty())
      std::memcpy(contacts[i].data_ptr<float>(), s.contacts.data(), s.contacts.size() * sizeof(float));
    valid[i].narrow(0, 0, s.frames).fill_(true);
  }
  b.features = f.to(device);
  b.contacts = contacts.to(device);
  b.valid = valid.to(device);
  fill_words(b, texts, v, device);
  return b;
}

SampleMaker::SampleMaker(const std::vector<const Clip*>& clips, const SampleSettings& settings,
                         const Labeler& labeler)
    : clips_(clips), settings_(settings) {
  check(!clips.empty(), "training: no clips in the split");
  std::set<std::pair<std::string, std::string>> excluded;
  for (const auto& [a, b] : settings.exclude_pairs) {
    excluded.insert({a, b});
    excluded.insert({b, a});
  }
  for (const Clip* c : clips_) {
    check(!c->texts.empty(), "training: clip " + c->id + " has no text");
    motions_.push_back(at_fps(c->motion, settings.fps));
    parts_.push_back(labeler.parts(c->texts[0]));
    auto listed = [&](const std::vector<std::string>& contents) {
      return contents.empty() || std::find(contents.begin(), contents.end(), c->content) != contents.end();
    };
    warp_.push_back(time_warp_reach(settings.time_warp_contents, c->content, settings.time_warp));
    amplified_.push_back(settings.amplitude > 1.0 && listed(settings.amplitude_contents));
    delayed_.push_back(settings.delay_start_seconds > 0.0 && listed(settings.delay_start_contents));
    held_.push_back(settings.hold_end_seconds > 0.0 && listed(settings.hold_end_contents));
  }
  const int n = size();
  partners_.resize(n);
  for (int i = 0; i < n; ++i) {
    if (settings.random_compose) continue;  // partners drawn freely at sample time
    for (int j = 0; j < n; ++j) {
      if (i == j || !parts_compatible(parts_[i], parts_[j])) continue;
      if (clips_[i]->content == clips_[j]->content) continue;
      if (excluded.count({clips_[i]->content, clips_[j]->content})) continue;
      partners_[i].push_back(j);
    }
  }
  if (settings.random_compose) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (i != j && clips_[i]->content != clips_[j]->content &&
            !excluded.count({clips_[i]->content, clips_[j]->content}))
          partners_[i].push_back(j);
  }
}

int SampleMaker::clips_with_partners() const {
  int k = 0;
  for (const auto& p : partners_) k += p.empty() ? 0 : 1;
  return k;
}

int SampleMaker::draw_crop_frames(std::mt19937_64& rng) const {
  return std::uniform_int_distribution<int>(settings_.min_crop_frames, settings_.max_crop_frames)(rng);
}

Motion SampleMaker::random_speed(int index, std::mt19937_64& rng) const {
  const double reach = std::log(warp_[index]);
  const double speed = std::exp(std::uniform_real_distribution<double>(-reach, reach)(rng));
  Motion faster = motions_[index];
  faster.fps *= speed;  // the same frames over 1 / speed of the time, back at the training rate
  return at_fps(faster, settings_.fps);
}

Motion SampleMaker::random_amplitude(const Motion& m, std::mt19937_64& rng) const {
  const double reach = std::log(settings_.amplitude);
  std::uniform_real_distribution<double> log_scale(-reach, reach);
  AmplitudeScales scales;
  for (double& s : scales) s = std::exp(log_scale(rng));
  return amplitude_scaled(m, scales);
}

Motion SampleMaker::random_crop(int index, std::mt19937_64& rng, int crop_frames) const {
  // Unwarped clips draw nothing here, so their samples (and a run without the warp) stay as before.
  Motion warped;
  const Motion* view = warp_[index] > 1.0 ? &(warped = random_speed(index, rng)) : &motions_[index];
  // A delayed start and a held end fill only the slack of a crop longer than the clip, so they
  // never cut the action off more than the crop already does; the end takes what the start left.
  // Clips with neither draw nothing here (as above).
  auto draw_hold = [&](double seconds) {
    const int most = std::min(crop_frames - view->frames(), static_cast<int>(std::lround(seconds * settings_.fps)));
    return std::uniform_int_distribution<int>(0, most)(rng);
  };
  Motion delayed, held;
  if (delayed_[index] && crop_frames > view->frames()) {
    const int hold = draw_hold(settings_.delay_start_seconds);
    if (hold > 0) view = &(delayed = delayed_start(*view, hold));
  }
  if (held_[index] && crop_frames > view->frames()) {
    const int hold = draw_hold(settings_.hold_end_seconds);
    if (hold > 0) view = &(held = held_end(*view, hold));
  }
  const Motion& m = *view;
  const int frames = m.frames();
  int len;
  if (crop_frames > 0) {
    len = std::min(frames, crop_frames);
  } else {
    const int lo = std::min(frames, settings_.min_crop_frames);
    const int hi = std::min(frames, settings_.max_crop_frames);
    len = std::uniform_int_distribution<int>(lo, hi)(rng);
  }
  const int start = settings_.crop_from_start ? 0 : std::uniform_int_distribution<int>(0, frames - len)(rng);
  // Scaled from the crop's first pose; clips without it draw nothing more (as above).
  if (amplified_[index]) return random_amplitude(m.slice(start, start + len), rng);
  return m.slice(start, start + len);
}

namespace {
// Random disjoint non-empty part sets (the "random composition" ablation).
std::pair<PartSet, PartSet> random_disjoint_parts(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> who(0, 2);
  for (;;) {
    PartSet a, b;
    for (int p = 0; p < kNumParts; ++p) {
      int w = who(rng);  // 0 neither, 1 A, 2 B
      if (w == 1) a.set(static_cast<BodyPart>(p));
      if (w == 2) b.set(static_cast<BodyPart>(p));
    }
    if (!a.empty() && !b.empty()) return {a, b};
  }
}
}  // namespace

Sample SampleMaker::make(int index, std::mt19937_64& rng, const Normalizer& norm, int crop_frames) const {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto pick_text = [&](int i) {
    const auto& t = clips_[i]->texts;
    return t[std::uniform_int_distribution<size_t>(0, t.size() - 1)(rng)];
  };
  Sample s;
  Motion motion = random_crop(index, rng, crop_frames);
  s.text = pick_text(index);
  const bool pair = unit(rng) < settings_.p_synthetic && !partners_[index].empty();
  if (pair) {
    const auto& cand = partners_[index];
    const int j = cand[std::uniform_int_distribution<size_t>(0, cand.size() - 1)(rng)];
    PartSet pa = parts_[index], pb = parts_[j];
    if (settings_.random_compose) std::tie(pa, pb) = random_disjoint_parts(rng);
    Motion other = random_crop(j, rng, crop_frames);
    motion = compose_motions(motion, pa, other, pb, TRIM_FROM_START).motion;
    s.text = join_actions_random({s.text, pick_text(j)}, rng);
    s.synthetic = true;
  }
  s.frames = motion.frames();
  s.features = motion_to_features(motion, settings_.root_velocity);
  s.contacts = foot_contact_labels(joint_track_from_motion(motion));
  if (norm.valid()) norm.apply(s.features.data(), s.frames);
  return s;
}

}  // namespace detail
}  // namespace sinc
