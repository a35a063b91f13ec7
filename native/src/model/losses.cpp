// Training losses of the SINC code (DESIGN §4): reconstruction from the text and the motion
// branch, four KL terms and the latent agreement term.
#include "model_impl.h"
#include "row_noise.h"

namespace sinc {
namespace detail {

namespace {
constexpr double kWeightRecons = 1.0;
constexpr double kWeightKl = 3.2e-4;
constexpr double kWeightLatent = 1e-5;
constexpr double kWeightContacts = 1.0;  // not in the reference: foot-contact outputs (ours)
constexpr double kWeightTextLatent = 1.0;
constexpr double kMotionLatentSpread = 0.1;  // the fixed width given to a motion mean in "latent" mode

// Mean of per [B,T,F] over valid frames only (padding does not dilute the loss); with weights
// [B,T] (or [B,1]), each frame counts weights[b,t] times (the divisor stays the valid count).
torch::Tensor masked_mean(const torch::Tensor& per, const torch::Tensor& valid, const BatchReduce* reduce,
                          const torch::Tensor& weights = torch::Tensor()) {
  auto w = valid.unsqueeze(-1).to(per.dtype());
  auto weighted = weights.defined() ? per * w * weights.unsqueeze(-1) : per * w;
  return weighted.sum() / batch_denominator(w.sum() * per.size(-1), reduce);
}

// Smooth-L1 (beta 1) of the feature channels, per element [B,T,135]; the decoder's contact
// logits (channels past 135) are scored by BCE.
torch::Tensor feature_smooth_l1(const torch::Tensor& pred, const torch::Tensor& target) {
  return torch::smooth_l1_loss(pred.narrow(-1, 0, kFeatureDim), target, at::Reduction::None, 1.0);
}

// Each frame's weight [B,T] from the per-element errors [B,T,F] (no gradient), for
// TrainParams::hard_clip_gamma and hard_frame_gamma: its clip's (mean error over valid frames /
// the global batch's)^clip_gamma times (the frame's error / its clip's)^frame_gamma, each
// factor clamped to [kMinHardWeight, kMaxHardWeight], then scaled so the weights of the
// batch's valid frames sum to their count (the loss keeps its size; only its share moves).
constexpr double kMinHardWeight = 0.1, kMaxHardWeight = 10.0;
torch::Tensor hard_example_weights(const torch::Tensor& per_element, const torch::Tensor& valid, double clip_gamma,
                                   double frame_gamma, const BatchReduce* reduce) {
  torch::NoGradGuard no_grad;
  auto frames = valid.to(per_element.dtype());                      // [B,T]
  auto frame_error = per_element.mean(-1) * frames;                 // [B,T]
  auto counts = frames.sum(1, true).clamp_min(1.0);                 // [B,1]
  auto error = frame_error.sum(1, true) / counts;                   // [B,1]
  auto weights = torch::ones_like(frames);
  if (clip_gamma > 0) {
    auto mean_error = batch_total((error * counts).sum(), reduce) / batch_total(counts.sum(), reduce);
    weights = weights * torch::pow(error / mean_error.clamp_min(1e-8), clip_gamma).clamp(kMinHardWeight, kMaxHardWeight);
  }
  if (frame_gamma > 0)
    weights = weights *
              torch::pow(frame_error / error.clamp_min(1e-8), frame_gamma).clamp(kMinHardWeight, kMaxHardWeight);
  return weights * batch_total(frames.sum(), reduce) / batch_total((weights * frames).sum(), reduce).clamp_min(1e-8);
}

torch::Tensor masked_contact_bce(const torch::Tensor& pred, const torch::Tensor& labels, const torch::Tensor& valid,
                                 const BatchReduce* reduce) {
  if (pred.size(-1) <= kFeatureDim) return torch::zeros({}, pred.options());
  auto logits = pred.narrow(-1, kFeatureDim, pred.size(-1) - kFeatureDim);
  return masked_mean(torch::binary_cross_entropy_with_logits(logits, labels, {}, {}, at::Reduction::None), valid,
                     reduce);
}

torch::Tensor reparameterise(const Distribution& d, c10::optional<at::Generator> gen) {
  auto std = torch::exp(d.logvar * 0.5);
  // Without a generator: the global one, or each clip's own inside a RowNoiseScope (training).
  auto eps = gen.has_value() ? torch::randn(d.mu.sizes(), *gen, d.mu.options()) : noise_normal_like(d.mu);
  return d.mu + std * eps;
}
}  // namespace

torch::Tensor batch_total(const torch::Tensor& local, const BatchReduce* reduce) {
  return reduce ? reduce->sum(local.detach()) : local.detach();
}

torch::Tensor batch_denominator(const torch::Tensor& local_count, const BatchReduce* reduce) {
  if (!reduce) return local_count.clamp_min(1.0);
  return batch_total(local_count, reduce).clamp_min(1.0) / static_cast<double>(reduce->world_size());
}

torch::Tensor batch_mean(const torch::Tensor& x, const BatchReduce* reduce) {
  if (!reduce) return x.mean();
  return x.sum() / batch_denominator(torch::full({}, static_cast<double>(x.numel()), x.options()), reduce);
}

torch::Tensor kl_normal(const Distribution& q, const Distribution& p) {
  // KL(N(mq, sq) || N(mp, sp)) = log(sp/sq) + (sq^2 + (mq-mp)^2) / (2 sp^2) - 1/2
  auto var_q = torch::exp(q.logvar), var_p = torch::exp(p.logvar);
  return 0.5 * (p.logvar - q.logvar) + (var_q + (q.mu - p.mu).pow(2)) / (2.0 * var_p) - 0.5;
}

torch::Tensor kl_standard(const Distribution& q) {
  return 0.5 * (torch::exp(q.logvar) + q.mu.pow(2) - 1.0 - q.logvar);
}

LossSettings loss_settings_from(const TrainParams& p) {
  LossSettings s;
  s.text_recon = p.text_recon == "encoder" ? TextRecon::EncoderOnly
                 : p.text_recon == "off"     ? TextRecon::Off
                 : p.text_recon == "latent"  ? TextRecon::Latent
                                             : TextRecon::Full;
  s.motion_mean = p.motion_latent == "mean";
  s.geometric_weight = p.geometric_weight;
  s.geometric_terms = {p.geometric_position_weight, p.geometric_foot_weight, p.geometric_height_weight,
                       p.geometric_root_acceleration_weight, p.geometric_root_path_weight,
                       p.geometric_root_heading_weight, p.geometric_velocity_weight, p.geometric_root_tilt_weight};
  s.hard_clip_gamma = p.hard_clip_gamma;
  s.hard_frame_gamma = p.hard_frame_gamma;
  return s;
}

namespace {
// The decoder run with its parameters outside the graph: the gradient reaches z (the text
// encoder) but not the decoder's weights.
torch::Tensor decode_frozen(MotionDecoderImpl& decoder, const torch::Tensor& z, const torch::Tensor& valid) {
  std::vector<torch::Tensor> params = decoder.parameters();
  std::vector<bool> trained;  // a decoder frozen for the whole run (TrainParams::frozen) stays so
  for (auto& p : params) {
    trained.push_back(p.requires_grad());
    p.set_requires_grad(false);
  }
  auto out = decoder.forward(z, valid, true);
  for (size_t i = 0; i < params.size(); ++i) params[i].set_requires_grad(trained[i]);
  return out;
}
}  // namespace

LossOutput compute_loss(VaeImpl& vae, const Batch& batch, c10::optional<at::Generator> gen,
                        const LossSettings& settings) {
  const bool with_text = settings.text_recon != TextRecon::Off && settings.text_recon != TextRecon::Latent;
  const BatchReduce* reduce = settings.reduce;
  Distribution text;
  torch::Tensor z_text;
  if (with_text) {  // drawn before the motion's noise, as the reference orders them
    text = vae.text_encoder->forward(batch.words, batch.word_valid);
    z_text = reparameterise(text, gen);
  }
  auto motion = vae.motion_encoder->forward(batch.features, batch.valid);
  auto z_motion = settings.motion_mean ? motion.mu : reparameterise(motion, gen);
  auto zero = torch::zeros({}, motion.mu.options());
  torch::Tensor rec_t = zero, kl_t = zero, kl_tm = zero, kl_mt = zero, lat = zero, contacts = zero, geometric = zero;
  const bool with_geometry = settings.geometric_weight > 0;
  TORCH_CHECK(!with_geometry || settings.geometry, "geometric loss without geometry");
  if (with_text) {
    auto out_text = settings.text_recon == TextRecon::Full ? vae.decoder->forward(z_text, batch.valid, true)
                                                           : decode_frozen(*vae.decoder, z_text, batch.valid);
    rec_t = masked_mean(feature_smooth_l1(out_text, batch.features), batch.valid, reduce);
    contacts = masked_contact_bce(out_text, batch.contacts, batch.valid, reduce);
    if (with_geometry) geometric = geometric_loss(out_text, batch.features, batch.contacts, batch.valid, *settings.geometry,
                                                settings.geometric_terms, {}, reduce);
    kl_t = batch_mean(kl_standard(text), reduce);
    kl_tm = batch_mean(kl_normal(text, motion), reduce);
    kl_mt = batch_mean(kl_normal(motion, text), reduce);
    lat = batch_mean(torch::smooth_l1_loss(z_text, z_motion, at::Reduction::None, 1.0), reduce);
  }
  torch::Tensor text_latent = zero;
  if (settings.text_recon == TextRecon::Latent) {
    auto fitted = vae.text_encoder->forward(batch.words, batch.word_valid);
    Distribution target{motion.mu.detach(),
                        torch::full_like(motion.mu, 2.0 * std::log(kMotionLatentSpread))};
    text_latent = batch_mean(kl_normal(target, fitted), reduce);
  }
  auto out_motion = vae.decoder->forward(z_motion, batch.valid, true);
  const auto per_element = feature_smooth_l1(out_motion, batch.features);
  torch::Tensor frame_weights;  // undefined: every frame weighs alike
  if (settings.hard_clip_gamma > 0 || settings.hard_frame_gamma > 0)
    frame_weights = hard_example_weights(per_element.detach(), batch.valid, settings.hard_clip_gamma,
                                         settings.hard_frame_gamma, reduce);
  auto rec_m = masked_mean(per_element, batch.valid, reduce, frame_weights);
  auto kl_m = batch_mean(kl_standard(motion), reduce);
  contacts = contacts + masked_contact_bce(out_motion, batch.contacts, batch.valid, reduce);
  if (with_geometry)
    geometric = geometric + geometric_loss(out_motion, batch.features, batch.contacts, batch.valid, *settings.geometry,
                                          settings.geometric_terms, frame_weights, reduce);

  LossOutput out;
  out.total = kWeightRecons * (rec_t + rec_m) + kWeightKl * (kl_t + kl_m + kl_tm + kl_mt) +
              kWeightLatent * lat + kWeightContacts * contacts + settings.geometric_weight * geometric +
              kWeightTextLatent * text_latent;
  auto v = [](const torch::Tensor& t) { return t.detach().item<double>(); };
  out.terms.total = v(out.total);
  out.terms.recons_text = v(rec_t);
  out.terms.recons_motion = v(rec_m);
  out.terms.kl_text = v(kl_t);
  out.terms.kl_motion = v(kl_m);
  out.terms.kl_text_motion = v(kl_tm);
  out.terms.kl_motion_text = v(kl_mt);
  out.terms.latent = v(lat);
  out.terms.contacts = v(contacts);
  out.terms.geometric = v(geometric);
  out.terms.text_latent = v(text_latent);
  return out;
}

}  // namespace detail
}  // namespace sinc
