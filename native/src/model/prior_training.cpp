// Training of the latent diffusion prior (latent_prior.cpp) over a trained VAE, which stays
// frozen: a pool of (motion latent, text Gaussian, length) triples made the way the VAE's
// training makes its samples, then AdamW on the denoising loss with a cosine learning rate.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "sinc/error.h"
#include "sinc/log.h"
#include "training_data.h"

namespace sinc {

namespace {
using Clock = std::chrono::steady_clock;
constexpr int kEncodeBatch = 64;
constexpr int kValPasses = 2;

struct Pool {
  torch::Tensor z, text, length;  // [N,d], [N,2d], [N,1]
  int64_t size() const { return z.defined() ? z.size(0) : 0; }
};

// `passes` samples per clip of `maker` (indices repeated as `order` says), encoded in batches
// that share one crop length.
Pool make_pool(Model::Impl& impl, const detail::SampleMaker& maker, const std::vector<int>& order, int passes,
               uint64_t seed) {
  torch::NoGradGuard no_grad;
  impl.vae->eval();
  std::mt19937_64 rng(seed);
  std::vector<torch::Tensor> zs, texts, lengths;
  std::vector<int> all;
  for (int p = 0; p < passes; ++p) all.insert(all.end(), order.begin(), order.end());
  std::shuffle(all.begin(), all.end(), rng);
  for (size_t begin = 0; begin < all.size(); begin += kEncodeBatch) {
    const int crop = maker.draw_crop_frames(rng);
    std::vector<detail::Sample> samples;
    for (size_t i = begin; i < std::min(all.size(), begin + kEncodeBatch); ++i)
      samples.push_back(maker.make(all[i], rng, impl.normalizer, crop));
    auto batch = detail::collate(samples, *impl.vectors, impl.device);
    zs.push_back(impl.vae->motion_encoder->forward(batch.features, batch.valid).mu);
    auto dist = impl.vae->text_encoder->forward(batch.words, batch.word_valid);
    texts.push_back(torch::cat({dist.mu, dist.logvar}, 1));
    std::vector<float> len;
    for (const auto& s : samples)
      len.push_back(detail::prior_length_feature(s.frames, impl.config.fps, 1).item<float>());
    lengths.push_back(torch::tensor(len).unsqueeze(1));
  }
  Pool pool;
  if (zs.empty()) return pool;
  pool.z = torch::cat(zs, 0);
  pool.text = torch::cat(texts, 0);
  pool.length = torch::cat(lengths, 0);
  return pool;
}

double pool_loss(detail::LatentPriorImpl& prior, const Pool& pool, double p_unconditional, uint64_t seed) {
  torch::NoGradGuard no_grad;
  prior.eval();
  at::Generator gen = at::detail::createCPUGenerator(seed);
  double sum = 0;
  const int64_t n = pool.size();
  for (int64_t b = 0; b < n; b += 1024) {
    const int64_t len = std::min<int64_t>(1024, n - b);
    sum += prior.loss(pool.z.narrow(0, b, len), pool.text.narrow(0, b, len), pool.length.narrow(0, b, len),
                      p_unconditional, gen).item<double>() * len;
  }
  prior.train();
  return n ? sum / n : 0.0;
}

void validate_params(const PriorTrainParams& p) {
  check(p.hidden >= 8 && p.hidden <= 8192, "train_latent_prior: hidden must be in [8, 8192]");
  check(p.blocks >= 1 && p.blocks <= 32, "train_latent_prior: blocks must be in [1, 32]");
  check(p.passes >= 1 && p.passes <= 1000, "train_latent_prior: passes must be in [1, 1000]");
  check(p.steps >= 1, "train_latent_prior: steps must be >= 1");
  check(p.batch_size >= 1 && p.batch_size <= 65536, "train_latent_prior: batch_size must be in [1, 65536]");
  check(p.learning_rate > 0, "train_latent_prior: learning_rate must be > 0");
  check(p.p_unconditional >= 0 && p.p_unconditional < 1, "train_latent_prior: p_unconditional must be in [0, 1)");
  check(p.min_crop_seconds > 0 && p.max_crop_seconds >= p.min_crop_seconds,
        "train_latent_prior: need 0 < min_crop_seconds <= max_crop_seconds");
  check(p.focus_repeat >= 1 && p.focus_repeat <= 100, "train_latent_prior: focus_repeat must be in [1, 100]");
  check(p.content_floor >= 0 && p.content_floor <= 100000, "train_latent_prior: content_floor must be in [0, 100000]");
  check(p.loop_gaits_seconds >= 0 && p.loop_gaits_seconds <= 60, "train_latent_prior: loop_gaits_seconds must be in [0, 60]");
}
}  // namespace

void train_latent_prior(Model& model, const Dataset& data, const PriorTrainParams& p,
                        const std::function<bool(int64_t, double)>& progress) {
  validate_params(p);
  auto& impl = model.impl();
  check(impl.normalizer.valid(), "train_latent_prior: model has no normalisation statistics");
  ModelConfig config = impl.config;
  config.prior_hidden = p.hidden;
  config.prior_blocks = p.blocks;
  config.prior_sample_steps = p.sample_steps;
  config.prior_guidance = p.guidance;
  (void)model_config_from_text(model_config_to_text(config), "train_latent_prior");  // validates

  detail::SampleSettings settings;
  settings.fps = config.fps;
  settings.min_crop_frames = std::max(2, static_cast<int>(std::lround(p.min_crop_seconds * config.fps)));
  settings.max_crop_frames = std::min(config.max_frames, static_cast<int>(std::lround(p.max_crop_seconds * config.fps)));
  settings.p_synthetic = p.p_synthetic;
  settings.random_compose = p.random_compose;
  settings.crop_from_start = p.crop_from_start;
  settings.exclude_pairs = p.exclude_pairs;
  settings.root_velocity = config.root_velocity;  // the VAE's own feature frame
  Labeler labeler(impl.vectors);
  auto train_clips = data.split("train");
  const auto val_clips = data.split("val");
  check(!train_clips.empty(), "train_latent_prior: dataset has no 'train' clips");
  std::vector<Clip> augmented;
  train_clips = detail::with_locomotion_augmentations(train_clips, p.augment_locomotion, p.loop_gaits_seconds,
                                                          p.straight_jogs, p.seed, augmented);
  detail::SampleMaker train_set(train_clips, settings, labeler);
  const std::vector<int> order = detail::focus_epoch_order(train_clips, p.focus_contents, p.focus_repeat, p.content_floor);
  const auto t0 = Clock::now();
  auto elapsed = [&]() { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  const Pool pool = make_pool(impl, train_set, order, p.passes, p.seed);
  Pool val_pool;
  if (!val_clips.empty()) {
    detail::SampleMaker val_set(val_clips, settings, labeler);
    std::vector<int> val_order(val_set.size());
    for (int i = 0; i < val_set.size(); ++i) val_order[i] = i;
    val_pool = make_pool(impl, val_set, val_order, kValPasses, p.seed + 1);
  }
  log_message(SINC_LOG_INFO, "train_latent_prior: pool of " + std::to_string(pool.size()) + " latents (" +
                                 std::to_string(val_pool.size()) + " val) in " + std::to_string(elapsed()) + " s");

  torch::manual_seed(p.seed);
  detail::LatentPrior prior(config);
  {
    torch::NoGradGuard no_grad;
    prior->z_mean.copy_(pool.z.mean(0));
    prior->z_std.copy_(pool.z.std(0).clamp_min(1e-3));
  }
  std::vector<torch::Tensor> trained;
  for (auto& t : prior->parameters())
    if (t.requires_grad()) trained.push_back(t);
  torch::optim::AdamW optimizer(trained, torch::optim::AdamWOptions(p.learning_rate).weight_decay(0.0));
  std::ofstream log;
  if (!p.log_path.empty()) {
    log.open(p.log_path, std::ios::trunc);
    if (!log) throw Error(p.log_path + ": cannot write prior training log");
    log << nlohmann::ordered_json{{"type", "prior_config"}, {"hidden", p.hidden}, {"blocks", p.blocks},
                                  {"passes", p.passes}, {"pool", pool.size()}, {"val_pool", val_pool.size()},
                                  {"steps", p.steps}, {"batch_size", p.batch_size}, {"learning_rate", p.learning_rate},
                                  {"p_unconditional", p.p_unconditional}, {"p_synthetic", p.p_synthetic},
                                  {"random_compose", p.random_compose}, {"straight_jogs", p.straight_jogs},
                                  {"crop_from_start", p.crop_from_start}, {"focus_contents", p.focus_contents},
                                  {"content_floor", p.content_floor}, {"seed", p.seed}, {"pool_s", elapsed()}}
               .dump()
        << "\n";
  }
  at::Generator gen = at::detail::createCPUGenerator(p.seed + 2);
  prior->train();
  const int64_t n = pool.size();
  double running = 0;
  int64_t step = 0;
  for (; step < p.steps; ++step) {
    if (p.max_minutes > 0 && elapsed() >= p.max_minutes * 60) break;
    const double lr = 0.5 * p.learning_rate * (1 + std::cos(M_PI * step / p.steps));
    for (auto& group : optimizer.param_groups())
      static_cast<torch::optim::AdamWOptions&>(group.options()).lr(lr);
    auto idx = torch::randint(0, n, {std::min<int64_t>(p.batch_size, n)}, gen, torch::kLong);
    auto loss = prior->loss(pool.z.index_select(0, idx), pool.text.index_select(0, idx),
                            pool.length.index_select(0, idx), p.p_unconditional, gen);
    check(std::isfinite(loss.item<double>()), "train_latent_prior: loss is not finite at step " + std::to_string(step));
    optimizer.zero_grad();
    loss.backward();
    optimizer.step();
    running = step ? 0.98 * running + 0.02 * loss.item<double>() : loss.item<double>();
    const bool report = (step + 1) % 500 == 0 || step + 1 == p.steps;
    if (report && log.is_open()) {
      nlohmann::ordered_json line = {{"type", "prior_step"}, {"step", step + 1}, {"elapsed_s", elapsed()},
                                     {"loss", running}};
      if (val_pool.size()) line["val"] = pool_loss(*prior, val_pool, 0.0, p.seed + 3);
      log << line.dump() << "\n" << std::flush;
    }
    if (progress && !progress(step + 1, running)) { ++step; break; }
  }
  prior->eval();
  {
    std::lock_guard<std::mutex> lock(impl.mutex);
    config.sample_temperature = 1.0;  // the prior starts from standard-normal noise
    impl.config = config;
    impl.prior = prior;
  }
  if (log.is_open())
    log << nlohmann::ordered_json{{"type", "prior_end"}, {"steps", step}, {"elapsed_s", elapsed()},
                                  {"val", val_pool.size() ? pool_loss(*prior, val_pool, 0.0, p.seed + 3) : 0.0}}
               .dump()
        << "\n";
}

}  // namespace sinc
