// Latent diffusion prior (the idea of MLD, Chen et al. CVPR 2023):
// a small denoiser over the VAE's latent z, conditioned on the text encoder's Gaussian and the
// motion's length. The text's single Gaussian spans every gait phase and style of its clips,
// and its centre decodes to the phase average (straight legs); samples of this prior land on
// the latents of real motions instead. Cosine noise schedule, v-prediction (Salimans & Ho
// 2022: x0 stays well defined at the noisiest step, where epsilon-prediction divides by
// sqrt(alpha_bar) ~ 5e-5), DDIM sampling (deterministic given the initial noise) with
// classifier-free guidance.
#include <cmath>

#include "model_impl.h"
#include "sinc/error.h"

namespace sinc {
namespace detail {

namespace {
constexpr int64_t kTimeEncodingDim = 128;
constexpr double kCosineOffset = 0.008;   // Nichol & Dhariwal 2021
constexpr double kMaxBeta = 0.999;
}  // namespace

std::vector<double> prior_alpha_bar() {
  auto f = [](double t) {
    const double a = std::cos((t / kPriorDiffusionSteps + kCosineOffset) / (1 + kCosineOffset) * M_PI / 2);
    return a * a;
  };
  std::vector<double> out(kPriorDiffusionSteps);
  double prod = 1.0;
  for (int k = 0; k < kPriorDiffusionSteps; ++k) {
    const double beta = std::min(kMaxBeta, 1.0 - f(k + 1) / f(k));
    prod *= 1.0 - beta;
    out[k] = prod;
  }
  return out;
}

std::vector<std::pair<int, int>> ddim_schedule(int steps) {
  check(steps >= 1 && steps <= kPriorDiffusionSteps, "latent prior: sample steps out of range");
  auto step = [steps](int i) {
    return steps == 1 ? kPriorDiffusionSteps - 1
                      : static_cast<int>(std::lround((kPriorDiffusionSteps - 1) * (1.0 - double(i) / (steps - 1))));
  };
  std::vector<std::pair<int, int>> out;
  for (int i = 0; i < steps; ++i) out.emplace_back(step(i), i + 1 < steps ? step(i + 1) : -1);
  return out;
}

PriorBlockImpl::PriorBlockImpl(int64_t h) {
  norm = register_module("norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({h}).elementwise_affine(false)));
  modulation = register_module("modulation", torch::nn::Linear(h, 2 * h));
  fc1 = register_module("fc1", torch::nn::Linear(h, 2 * h));
  fc2 = register_module("fc2", torch::nn::Linear(2 * h, h));
}

torch::Tensor PriorBlockImpl::forward(const torch::Tensor& x, const torch::Tensor& act, const TransposedWeights& t) {
  auto ss = linear_with(modulation, act, t).chunk(2, 1);  // adaptive layer norm: scale, shift
  return x + linear_with(fc2, torch::silu(linear_with(fc1, norm(x) * (1 + ss[0]) + ss[1], t)), t);
}

LatentPriorImpl::LatentPriorImpl(const ModelConfig& c) : dim(c.latent_dim) {
  const int64_t h = c.prior_hidden, d = c.latent_dim;
  check(h > 0, "latent prior: prior_hidden must be > 0");
  time_table = sinusoidal_encoding(kPriorDiffusionSteps, kTimeEncodingDim);
  input = register_module("input", torch::nn::Linear(d, h));
  time1 = register_module("time1", torch::nn::Linear(kTimeEncodingDim, h));
  time2 = register_module("time2", torch::nn::Linear(h, h));
  condition = register_module("condition", torch::nn::Linear(2 * d + 1, h));
  blocks = register_module("blocks", torch::nn::ModuleList());
  for (int i = 0; i < c.prior_blocks; ++i) blocks->push_back(PriorBlock(h));
  out_norm = register_module("out_norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({h})));
  output = register_module("output", torch::nn::Linear(h, d));
  null_text = register_parameter("null_text", torch::zeros({2 * d}));
  // Statistics of the training latents (set by the prior's training, never by the optimiser).
  z_mean = register_parameter("z_mean", torch::zeros({d}), false);
  z_std = register_parameter("z_std", torch::ones({d}), false);
}

namespace {
// The pieces of the denoiser, shared by forward() (training) and sample() (which computes the
// condition once per call and the step embedding once per step).
torch::Tensor step_embedding(LatentPriorImpl& p, const torch::Tensor& table_rows, const TransposedWeights& w) {
  return linear_with(p.time2, torch::silu(linear_with(p.time1, table_rows, w)), w);
}
torch::Tensor condition_embedding(LatentPriorImpl& p, const torch::Tensor& text, const torch::Tensor& length,
                                  const TransposedWeights& w) {
  return linear_with(p.condition, torch::cat({text, length}, 1), w);
}
// v from the input layer's output and the embedding (step + condition) of each row.
torch::Tensor denoise(LatentPriorImpl& p, torch::Tensor hid, const torch::Tensor& embedding,
                      const TransposedWeights& w) {
  const auto act = torch::silu(embedding);
  for (const auto& block : *p.blocks) hid = block->as<PriorBlockImpl>()->forward(hid, act, w);
  return linear_with(p.output, p.out_norm(hid), w);
}
}  // namespace

torch::Tensor LatentPriorImpl::forward(const torch::Tensor& x, const torch::Tensor& t, const torch::Tensor& text,
                                       const torch::Tensor& length, const torch::Tensor& keep_text) {
  auto text_used = torch::where(keep_text.unsqueeze(1), text, null_text.unsqueeze(0).expand_as(text));
  const TransposedWeights& w = transposed;
  auto emb = step_embedding(*this, time_table.index_select(0, t), w) + condition_embedding(*this, text_used, length, w);
  return denoise(*this, linear_with(input, x, w), emb, w);
}

LatentPriorImpl::Noise LatentPriorImpl::draw_noise(int64_t B, double p_unconditional, at::Generator& gen) const {
  Noise n;
  n.t = torch::randint(0, kPriorDiffusionSteps, {B}, gen, torch::kLong);
  n.eps = torch::randn({B, dim}, gen);
  n.keep = torch::rand({B}, gen) >= p_unconditional;
  return n;
}

LatentPriorImpl::Noise LatentPriorImpl::Noise::rows(int64_t begin, int64_t count) const {
  return {t.narrow(0, begin, count), eps.narrow(0, begin, count), keep.narrow(0, begin, count)};
}

torch::Tensor LatentPriorImpl::loss(const torch::Tensor& z, const torch::Tensor& text, const torch::Tensor& length,
                                    const Noise& noise, const BatchReduce* reduce) {
  auto x0 = (z - z_mean) / z_std;
  static const torch::Tensor table = torch::tensor(prior_alpha_bar(), torch::kFloat64).to(torch::kFloat32);
  auto ab = table.index_select(0, noise.t).unsqueeze(1);
  auto xt = ab.sqrt() * x0 + (1 - ab).sqrt() * noise.eps;
  auto v = ab.sqrt() * noise.eps - (1 - ab).sqrt() * x0;
  return batch_mean((forward(xt, noise.t, text, length, noise.keep) - v).pow(2), reduce);
}

torch::Tensor LatentPriorImpl::sample(const torch::Tensor& noise, const torch::Tensor& text,
                                      const torch::Tensor& length, int steps, double guidance) {
  torch::NoGradGuard no_grad;
  refresh_transposed(*this, transposed);
  const std::vector<double> ab = prior_alpha_bar();
  const int64_t B = noise.size(0);
  // Conditional and unconditional rows in one batch (classifier-free guidance). What forward()
  // would recompute at every step is hoisted: the condition embedding (fixed for the call), the
  // step embedding (one row per step, shared by all rows) and the input layer (x is the same for
  // both halves).
  const TransposedWeights& w = transposed;
  auto text2 = torch::cat({text, null_text.unsqueeze(0).expand_as(text)}, 0);
  auto condition2 = condition_embedding(*this, text2, torch::cat({length, length}, 0), w);
  auto x = noise;
  torch::Tensor x0;
  for (const auto& [k, k_prev] : ddim_schedule(steps)) {
    auto v2 = denoise(*this, linear_with(input, x, w).repeat({2, 1}),
                      step_embedding(*this, time_table.narrow(0, k, 1), w) + condition2, w);
    auto v_cond = v2.narrow(0, 0, B), v_uncond = v2.narrow(0, B, B);
    auto v = v_uncond + guidance * (v_cond - v_uncond);
    const double a = std::sqrt(ab[k]), b = std::sqrt(1 - ab[k]);
    x0 = (a * x - b * v).clamp(-kPriorX0Clamp, kPriorX0Clamp);
    if (k_prev < 0) break;
    // DDIM (eta = 0): the noise direction implied by the clamped x0.
    auto eps = (x - a * x0) / b;
    x = std::sqrt(ab[k_prev]) * x0 + std::sqrt(1 - ab[k_prev]) * eps;
  }
  return x0 * z_std + z_mean;
}

torch::Tensor prior_length_feature(int frames, double fps, int64_t rows) {
  return torch::full({rows, 1}, static_cast<float>(frames / (fps * kPriorLengthSeconds)));
}

torch::Tensor LatentPriorImpl::sample_fast(const torch::Tensor& noise, const torch::Tensor& text,
                                           const torch::Tensor& length, int steps, double guidance) {
  int64_t version = 0;  // any in-place change of a parameter (training, loading) bumps its version
  for (const auto& p : parameters()) version += static_cast<int64_t>(p._version());
  if (!sampler || sampler_version != version) {
    torch::NoGradGuard no_grad;
    sampler = make_prior_sampler(*this);
    sampler_version = version;
  }
  return prior_sample_fast(*sampler, noise, text, length, steps, guidance).to(noise.device());
}

}  // namespace detail
}  // namespace sinc
