// Text -> motion: encode the text, take z (the mean, or a seeded sample), decode at the
// requested length, un-normalise, rebuild rotations. Methods: sinc, compose, single.
#include <cmath>
#include <cstring>
#include <random>

#include "model_impl.h"
#include "sinc/compose.h"
#include "sinc/error.h"
#include "sinc/foot_contact.h"
#include "sinc/labeler.h"
#include "sinc/model_timeline.h"
#include "sinc/text.h"

namespace sinc {

namespace {
// Decoder output [B,T,135 + C] -> motions; contact probabilities (frames * 4 each) when C > 0.
std::vector<Motion> features_to_motions(const torch::Tensor& out, const Normalizer& norm, double fps,
                                        RootVelocityFrame frame, std::vector<std::vector<float>>* contacts) {
  auto cpu = out.to(torch::kCPU).narrow(-1, 0, kFeatureDim).contiguous();
  const int64_t B = cpu.size(0), T = cpu.size(1);
  std::vector<Motion> motions;
  for (int64_t i = 0; i < B; ++i) {
    std::vector<float> f(cpu[i].data_ptr<float>(), cpu[i].data_ptr<float>() + T * kFeatureDim);
    norm.inverse(f.data(), static_cast<int>(T));
    motions.push_back(features_to_motion(f.data(), static_cast<int>(T), fps, frame));
  }
  if (contacts) {
    contacts->clear();
    if (out.size(-1) > kFeatureDim) {
      auto p = torch::sigmoid(out.to(torch::kCPU).narrow(-1, kFeatureDim, kNumContacts)).contiguous();
      for (int64_t i = 0; i < B; ++i)
        contacts->emplace_back(p[i].data_ptr<float>(), p[i].data_ptr<float>() + T * kNumContacts);
    }
  }
  return motions;
}

bool blank(const std::string& s) { return s.find_first_not_of(" \t\r\n") == std::string::npos; }
}  // namespace

std::vector<Motion> Model::decode(const std::vector<float>& z, int frames, bool fast,
                                  std::vector<std::vector<float>>* contacts) const {
  const int64_t d = impl_->config.latent_dim;
  check(!z.empty() && z.size() % d == 0, "decode: z must hold a multiple of latent_dim floats");
  check(frames >= 1 && frames <= impl_->config.max_frames,
        "decode: frames must be in [1, " + std::to_string(impl_->config.max_frames) + "]");
  check(impl_->normalizer.valid(), "decode: model has no normalisation statistics");
  std::lock_guard<std::mutex> lock(impl_->mutex);
  c10::InferenceMode inference;  // no autograd bookkeeping: less per-op overhead than NoGradGuard
  impl_->vae->eval();
  const int64_t B = static_cast<int64_t>(z.size()) / d;
  auto zt = torch::from_blob(const_cast<float*>(z.data()), {B, d}, torch::kFloat32).clone().to(impl_->device);
  torch::Tensor out;
  if (fast) {
    out = impl_->vae->decoder->forward_cached(zt, frames);
  } else {
    auto valid = torch::ones({B, frames}, torch::TensorOptions().dtype(torch::kBool).device(impl_->device));
    out = impl_->vae->decoder->forward(zt, valid, false);
  }
  return features_to_motions(out, impl_->normalizer, impl_->config.fps, impl_->config.root_velocity, contacts);
}

// Past the training crops one decode of the whole length stops stepping after about 5 s (the
// body glides on straight legs). A long clip is the same request as a timeline instead: one
// entry spanning the clip (sinc and single: the joined text owning every part; compose: one entry
// per action on its own track with its parts), generated in 5 s windows that overlap and
// cross-fade (sinc/timeline.h), sample s from seed + s.
namespace {
// The one text methods sinc and single give the model: the action, or the actions joined.
std::string joined_text(const GenerateParams& p) {
  if (p.actions.size() == 1) return p.actions[0];
  return join_actions(p.actions, p.method == GENERATE_SINGLE ? TEXT_WHILE : TEXT_AT_THE_SAME_TIME);
}

// The longest clip decoded at once: the windows of the timeline (the default model's crops).
const double kLongClipSeconds = TimelineParams().window_seconds;

std::vector<Motion> generate_long(const Model& model, const GenerateParams& p) {
  std::vector<TimelineEntry> entries;
  if (p.method == GENERATE_COMPOSE && p.actions.size() > 1) {
    for (size_t i = 0; i < p.actions.size(); ++i) {
      TimelineEntry e{p.actions[i], 0.0, p.seconds, static_cast<int>(i)};
      if (!p.parts.empty()) e.parts = p.parts[i];  // else the timeline asks the labeler
      entries.push_back(e);
    }
  } else {
    TimelineEntry e{joined_text(p), 0.0, p.seconds, 0};
    for (int k = 0; k < kNumParts; ++k) e.parts.set(static_cast<BodyPart>(k));
    entries.push_back(e);
  }
  TimelineGenerateParams tp;
  tp.timeline.seconds = p.seconds;
  tp.timeline.seed = p.seed;
  tp.timeline.window_seconds = kLongClipSeconds;
  tp.samples = p.samples;
  tp.mean = p.mean;
  tp.foot_lock = p.foot_lock;
  tp.allow_unknown = true;  // checked above, with the caller's choice
  tp.temperature = p.temperature;
  std::vector<Motion> out;
  for (auto& r : generate_timeline(model, entries, tp)) out.push_back(std::move(r.motion));
  return out;
}
}  // namespace

std::vector<Motion> Model::generate(const GenerateParams& p) const {
  check(!p.actions.empty(), "generate: no action text given");
  for (const auto& a : p.actions) check(!blank(a), "generate: empty action text");
  if (!p.allow_unknown)
    for (const auto& a : p.actions) check_text_known(a);
  check(std::isfinite(p.seconds) && p.seconds > 0 && p.seconds <= kMaxGenerateSeconds,
        "generate: seconds must be in (0, " + std::to_string(static_cast<int>(kMaxGenerateSeconds)) +
            "], got " + std::to_string(p.seconds));
  check(p.samples >= 1 && p.samples <= kMaxGenerateSamples,
        "generate: samples must be in [1, " + std::to_string(kMaxGenerateSamples) + "], got " +
            std::to_string(p.samples));
  const int frames = std::max(2, static_cast<int>(std::lround(p.seconds * impl_->config.fps)));
  check(frames <= impl_->config.max_frames, "generate: " + std::to_string(frames) +
                                                " frames exceed the model's max_frames");

  check(p.parts.empty() || p.parts.size() == p.actions.size(),
        "parts: give one part set per action (" + std::to_string(p.actions.size()) + "), got " +
            std::to_string(p.parts.size()));
  for (size_t i = 0; i < p.parts.size(); ++i)
    check(!p.parts[i].empty(), "parts: '" + p.actions[i] + "' has no body part selected");
  if (p.seconds > kLongClipSeconds + 1e-9) return generate_long(*this, p);
  if (p.method == GENERATE_COMPOSE && p.actions.size() > 1) {
    // Paper baseline: each action alone (own seed stream), then composed by its parts (the
    // caller's, else the labeler's).
    const Labeler& labeler = default_labeler();
    auto parts_of = [&](size_t i) { return p.parts.empty() ? labeler.parts(p.actions[i]) : p.parts[i]; };
    std::vector<std::vector<Motion>> per_action;
    for (size_t i = 0; i < p.actions.size(); ++i) {
      GenerateParams q = p;
      q.actions = {p.actions[i]};
      q.parts.clear();
      q.method = GENERATE_SINC;
      q.seed = p.seed + 1000003ull * i;
      per_action.push_back(generate(q));
    }
    std::vector<Motion> out;
    for (int s = 0; s < p.samples; ++s) {
      Motion acc = per_action[0][s];
      PartSet acc_parts = parts_of(0);
      for (size_t i = 1; i < p.actions.size(); ++i) {
        const PartSet parts = parts_of(i);
        acc = compose_motions(acc, acc_parts, per_action[i][s], parts, TRIM_FROM_START).motion;
        acc_parts.bits = static_cast<uint8_t>(acc_parts.bits | parts.bits);
      }
      out.push_back(std::move(acc));
    }
    return out;
  }

  const std::string text = joined_text(p);

  std::vector<std::vector<float>> contacts;
  std::vector<Motion> motions = generate_frames(text, frames, p.samples, p.seed, p.mean, p.fast, &contacts, p.temperature);
  if (p.foot_lock)
    for (size_t i = 0; i < motions.size(); ++i)
      motions[i] = foot_lock(motions[i], contacts_or_labels(motions[i], contacts.empty() ? std::vector<float>() : contacts[i]));
  return motions;
}


std::vector<Motion> Model::generate_frames(const std::string& text, int frames, int samples, uint64_t seed,
                                           bool mean, bool fast, std::vector<std::vector<float>>* contacts,
                                           double temperature) const {
  const std::vector<float> z = sample_latents(text, frames, mean ? 1 : samples, seed, mean, temperature);
  std::vector<Motion> motions = decode(z, frames, fast, contacts);
  if (mean && samples > 1) {  // one decode, copied (batched rows can differ in the last bit)
    motions.assign(samples, motions[0]);
    if (contacts && !contacts->empty()) contacts->assign(samples, (*contacts)[0]);
  }
  return motions;
}

std::vector<float> Model::sample_latents(const std::string& text, int frames, int samples, uint64_t seed, bool mean,
                                         double temperature) const {
  check(samples >= 1 && samples <= kMaxGenerateSamples, "generate: samples out of range");
  check(frames >= 1 && frames <= impl_->config.max_frames, "generate: frames out of range");
  if (temperature < 0) temperature = impl_->config.sample_temperature;
  check(std::isfinite(temperature) && temperature <= 10, "generate: temperature must be in [0, 10]");
  const int64_t d = impl_->config.latent_dim;
  // Noise from our own seeded generator: identical across runs, processes and devices.
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<float> noise(static_cast<size_t>(samples) * d);
  for (auto& e : noise) e = mean ? 0.0f : static_cast<float>(temperature * normal(rng));
  std::vector<float> z(noise.size());
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    c10::InferenceMode inference;
    impl_->vae->eval();
    auto batch = detail::collate_texts({text}, *impl_->vectors, impl_->device);
    auto dist = impl_->vae->text_encoder->forward(batch.words, batch.word_valid);
    auto eps = torch::from_blob(noise.data(), {samples, d}, torch::kFloat32).to(impl_->device);
    torch::Tensor zt;
    if (impl_->prior) {
      // Latent diffusion prior: the noise is its starting point; mean = from zero noise.
      impl_->prior->eval();
      auto cond = torch::cat({dist.mu, dist.logvar}, 1).expand({samples, 2 * d});
      zt = impl_->prior->sample_fast(eps, cond, detail::prior_length_feature(frames, impl_->config.fps, samples),
                                impl_->config.prior_sample_steps, impl_->config.prior_guidance);
    } else {
      zt = dist.mu + (0.5 * dist.logvar).exp() * eps;
    }
    zt = zt.to(torch::kCPU).contiguous();
    std::memcpy(z.data(), zt.data_ptr<float>(), z.size() * sizeof(float));
  }
  return z;
}

}  // namespace sinc
