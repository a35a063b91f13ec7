// Training losses of the SINC code (SPEC §4): reconstruction from the text and the motion
// branch, four KL terms and the latent agreement term.
#include "model_impl.h"

namespace sinc {
namespace detail {

namespace {
constexpr double kWeightRecons = 1.0;
constexpr double kWeightKl = 3.2e-4;
constexpr double kWeightLatent = 1e-5;

// Smooth-L1 (beta 1) averaged over valid frames only (padding does not dilute the loss).
torch::Tensor masked_smooth_l1(const torch::Tensor& pred, const torch::Tensor& target,
                               const torch::Tensor& valid) {
  auto per = torch::smooth_l1_loss(pred, target, at::Reduction::None, 1.0);  // [B,T,F]
  auto w = valid.unsqueeze(-1).to(per.dtype());
  return (per * w).sum() / (w.sum() * per.size(-1)).clamp_min(1.0);
}

torch::Tensor reparameterise(const Distribution& d, c10::optional<at::Generator> gen) {
  auto std = torch::exp(d.logvar * 0.5);
  auto eps = gen.has_value() ? torch::randn(d.mu.sizes(), *gen, d.mu.options())
                             : torch::randn_like(d.mu);
  return d.mu + std * eps;
}
}  // namespace

torch::Tensor kl_normal(const Distribution& q, const Distribution& p) {
  // KL(N(mq, sq) || N(mp, sp)) = log(sp/sq) + (sq^2 + (mq-mp)^2) / (2 sp^2) - 1/2
  auto var_q = torch::exp(q.logvar), var_p = torch::exp(p.logvar);
  return 0.5 * (p.logvar - q.logvar) + (var_q + (q.mu - p.mu).pow(2)) / (2.0 * var_p) - 0.5;
}

torch::Tensor kl_standard(const Distribution& q) {
  return 0.5 * (torch::exp(q.logvar) + q.mu.pow(2) - 1.0 - q.logvar);
}

LossOutput compute_loss(VaeImpl& vae, const Batch& batch, c10::optional<at::Generator> gen) {
  auto text = vae.text_encoder->forward(batch.words, batch.word_valid);
  auto motion = vae.motion_encoder->forward(batch.features, batch.valid);
  auto z_text = reparameterise(text, gen);
  auto z_motion = reparameterise(motion, gen);
  auto out_text = vae.decoder->forward(z_text, batch.valid, true);
  auto out_motion = vae.decoder->forward(z_motion, batch.valid, true);

  auto rec_t = masked_smooth_l1(out_text, batch.features, batch.valid);
  auto rec_m = masked_smooth_l1(out_motion, batch.features, batch.valid);
  auto kl_t = kl_standard(text).mean();
  auto kl_m = kl_standard(motion).mean();
  auto kl_tm = kl_normal(text, motion).mean();
  auto kl_mt = kl_normal(motion, text).mean();
  auto lat = torch::smooth_l1_loss(z_text, z_motion, at::Reduction::Mean, 1.0);

  LossOutput out;
  out.total = kWeightRecons * (rec_t + rec_m) + kWeightKl * (kl_t + kl_m + kl_tm + kl_mt) +
              kWeightLatent * lat;
  auto v = [](const torch::Tensor& t) { return t.detach().item<double>(); };
  out.terms.total = v(out.total);
  out.terms.recons_text = v(rec_t);
  out.terms.recons_motion = v(rec_m);
  out.terms.kl_text = v(kl_t);
  out.terms.kl_motion = v(kl_m);
  out.terms.kl_text_motion = v(kl_tm);
  out.terms.kl_motion_text = v(kl_mt);
  out.terms.latent = v(lat);
  return out;
}

}  // namespace detail
}  // namespace sinc
