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
#include "process_group.h"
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
// that share one crop length; each batch draws from its own stream, so ranks of a data-parallel
// job encode a share of the batches each and sum the pool (every other row zero) into one.
Pool make_pool(Model::Impl& impl, const detail::SampleMaker& maker, const std::vector<int>& order, int passes,
               uint64_t seed, const detail::ProcessGroup* group = nullptr) {
  torch::NoGradGuard no_grad;
  impl.vae->eval();
  std::mt19937_64 shuffle_rng(seed);
  std::vector<int> all;
  for (int p = 0; p < passes; ++p) all.insert(all.end(), order.begin(), order.end());
  std::shuffle(all.begin(), all.end(), shuffle_rng);
  Pool pool;
  const int64_t N = static_cast<int64_t>(all.size()), d = impl.config.latent_dim;
  if (N == 0) return pool;
  pool.z = torch::zeros({N, d});
  pool.text = torch::zeros({N, 2 * d});
  pool.length = torch::zeros({N, 1});
  const int rank = group ? group->rank() : 0, world = group ? group->world_size() : 1;
  for (int64_t begin = 0, b = 0; begin < N; begin += kEncodeBatch, ++b) {
    if (b % world != rank) continue;
    std::mt19937_64 rng(seed ^ (0x9E3779B97F4A7C15ull * static_cast<uint64_t>(b + 1)));
    const int crop = maker.draw_crop_frames(rng);
    const int64_t count = std::min<int64_t>(kEncodeBatch, N - begin);
    std::vector<detail::Sample> samples;
    for (int64_t i = begin; i < begin + count; ++i) samples.push_back(maker.make(all[i], rng, impl.normalizer, crop));
    auto batch = detail::collate(samples, *impl.vectors, impl.device);
    pool.z.narrow(0, begin, count).copy_(impl.vae->motion_encoder->forward(batch.features, batch.valid).mu);
    auto dist = impl.vae->text_encoder->forward(batch.words, batch.word_valid);
    pool.text.narrow(0, begin, count).copy_(torch::cat({dist.mu, dist.logvar}, 1));
    for (int64_t i = 0; i < count; ++i)
      pool.length[begin + i][0] = detail::prior_length_feature(samples[i].frames, impl.config.fps, 1).item<float>();
  }
  if (group) {
    group->sum_in_place(pool.z);
    group->sum_in_place(pool.text);
    group->sum_in_place(pool.length);
  }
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
  check(p.delay_start_seconds >= 0 && p.delay_start_seconds <= 10, "train_latent_prior: delay_start_seconds must be in [0, 10]");
  check(p.hold_end_seconds >= 0 && p.hold_end_seconds <= 10, "train_latent_prior: hold_end_seconds must be in [0, 10]");
  parallel_params_validate(p.parallel);
}
}  // namespace

void train_latent_prior(Model& model, const Dataset& data, const PriorTrainParams& p,
                        const std::function<bool(int64_t, double)>& progress) {
  validate_params(p);
  std::unique_ptr<detail::ProcessGroup> group;  // data-parallel ranks (sinc/parallel.h)
  if (p.parallel.world_size > 1) group = std::make_unique<detail::ProcessGroup>(p.parallel, "train_latent_prior");
  const int world = p.parallel.world_size, rank = p.parallel.rank;
  const bool writer = rank == 0;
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
  settings.exclude_pairs = detail::with_mirrored_pairs(p.exclude_pairs, p.mirror);
  settings.root_velocity = config.root_velocity;  // the VAE's own feature frame
  detail::set_pose_holds(settings, p);
  Labeler labeler(impl.vectors);
  auto train_clips = data.split("train");
  const auto val_clips = data.split("val");
  check(!train_clips.empty(), "train_latent_prior: dataset has no 'train' clips");
  std::vector<Clip> augmented;
  train_clips = detail::with_locomotion_augmentations(train_clips, p.augment_locomotion, p.loop_gaits_seconds,
                                                          p.straight_jogs, p.seed, augmented);
  std::vector<Clip> mirrored;
  train_clips = detail::with_mirrored(train_clips, p.mirror, mirrored);
  detail::SampleMaker train_set(train_clips, settings, labeler);
  const std::vector<int> order = detail::focus_epoch_order(
      train_clips, detail::with_mirrored_focus(p.focus_contents, p.mirror), p.focus_repeat, p.content_floor);
  const auto t0 = Clock::now();
  auto elapsed = [&]() { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  // The run's flags: logged by rank 0, and what every rank of a parallel job must share.
  const nlohmann::ordered_json flags = {
      {"hidden", p.hidden}, {"blocks", p.blocks}, {"sample_steps", p.sample_steps}, {"guidance", p.guidance},
      {"passes", p.passes}, {"steps", p.steps}, {"batch_size", p.batch_size}, {"learning_rate", p.learning_rate},
      {"p_unconditional", p.p_unconditional}, {"max_minutes", p.max_minutes}, {"min_crop_seconds", p.min_crop_seconds},
      {"max_crop_seconds", p.max_crop_seconds}, {"crop_from_start", p.crop_from_start}, {"p_synthetic", p.p_synthetic},
      {"random_compose", p.random_compose}, {"focus_contents", p.focus_contents}, {"focus_repeat", p.focus_repeat},
      {"content_floor", p.content_floor}, {"augment_locomotion", p.augment_locomotion}, {"mirror", p.mirror},
      {"loop_gaits_seconds", p.loop_gaits_seconds}, {"straight_jogs", p.straight_jogs},
      {"delay_start_seconds", p.delay_start_seconds}, {"delay_start_contents", p.delay_start_contents},
      {"hold_end_seconds", p.hold_end_seconds}, {"hold_end_contents", p.hold_end_contents}, {"world_size", world},
      {"seed", p.seed}};
  if (group) {
    group->check_same("prior training flags", detail::text_hash(flags.dump()));
    group->check_same("VAEs (model files)", detail::weights_fingerprint(impl.vae->parameters()) ^
                                                  detail::text_hash(model_config_to_text(impl.config)));
    group->check_same("datasets (train clips)", detail::clips_fingerprint(train_clips));
  }
  const Pool pool = make_pool(impl, train_set, order, p.passes, p.seed, group.get());
  Pool val_pool;
  if (!val_clips.empty() && writer) {  // validation figures are logged by rank 0
    detail::SampleMaker val_set(val_clips, settings, labeler);
    std::vector<int> val_order(val_set.size());
    for (int i = 0; i < val_set.size(); ++i) val_order[i] = i;
    val_pool = make_pool(impl, val_set, val_order, kValPasses, p.seed + 1);
  }
  log_message(SINC_LOG_INFO, "train_latent_prior: pool of " + std::to_string(pool.size()) + " latents (" +
                                 std::to_string(val_pool.size()) + " val) in " + std::to_string(elapsed()) + " s");

  detail::LatentPrior prior{nullptr};
  {
    std::lock_guard<std::mutex> lock(detail::global_generator_mutex());
    torch::manual_seed(p.seed);
    prior = detail::LatentPrior(config);
  }
  {
    torch::NoGradGuard no_grad;
    prior->z_mean.copy_(pool.z.mean(0));
    prior->z_std.copy_(pool.z.std(0).clamp_min(1e-3));
  }
  std::vector<torch::Tensor> trained;
  for (auto& t : prior->parameters())
    if (t.requires_grad()) trained.push_back(t);
  if (group) group->broadcast_from_rank0(trained);  // every rank starts from rank 0's initialisation
  torch::optim::AdamW optimizer(trained, torch::optim::AdamWOptions(p.learning_rate).weight_decay(0.0));
  std::ofstream log;
  if (writer && !p.log_path.empty()) {
    log.open(p.log_path, std::ios::trunc);
    if (!log) throw Error(p.log_path + ": cannot write prior training log");
    nlohmann::ordered_json line = {{"type", "prior_config"}};
    line.update(flags);
    line["pool"] = pool.size();
    line["val_pool"] = val_pool.size();
    line["pool_s"] = elapsed();
    log << line.dump() << "\n";
  }
  at::Generator gen = at::detail::createCPUGenerator(p.seed + 2);
  prior->train();
  const int64_t n = pool.size();
  // A step's draws (its clips, their noise) are the global batch's, the same on every rank;
  // rank r takes its even share of the rows (batch_size per rank).
  const int64_t global_batch = std::min<int64_t>(static_cast<int64_t>(p.batch_size) * world, n);
  check(global_batch >= world, "train_latent_prior: a pool of " + std::to_string(n) + " latents is smaller than the " +
                                   std::to_string(world) + " ranks");
  const int64_t lo = global_batch * rank / world, count = global_batch * (rank + 1) / world - lo;
  double running = 0;
  int64_t step = 0;
  bool stop_asked = false;
  for (; step < p.steps; ++step) {
    const bool out_of_time = p.max_minutes > 0 && elapsed() >= p.max_minutes * 60;
    if (!group && out_of_time) break;
    const double lr = 0.5 * p.learning_rate * (1 + std::cos(M_PI * step / p.steps));
    for (auto& group_options : optimizer.param_groups())
      static_cast<torch::optim::AdamWOptions&>(group_options.options()).lr(lr);
    auto idx = torch::randint(0, n, {global_batch}, gen, torch::kLong).narrow(0, lo, count);
    const auto noise = prior->draw_noise(global_batch, p.p_unconditional, gen).rows(lo, count);
    auto loss = prior->loss(pool.z.index_select(0, idx), pool.text.index_select(0, idx),
                            pool.length.index_select(0, idx), noise, group.get());
    optimizer.zero_grad();
    loss.backward();
    double step_loss = loss.item<double>();
    bool stop = false;
    if (group) {
      auto extra = torch::tensor({step_loss, stop_asked || out_of_time ? 1.0 : 0.0}, torch::kFloat32);
      group->average_gradients(trained, extra);
      step_loss = extra[0].item<double>();
      stop = extra[1].item<double>() > 0;
    }
    check(std::isfinite(step_loss), "train_latent_prior: loss is not finite at step " + std::to_string(step));
    if (stop) break;
    optimizer.step();
    running = step ? 0.98 * running + 0.02 * step_loss : step_loss;
    const bool report = (step + 1) % 500 == 0 || step + 1 == p.steps;
    if (report && log.is_open()) {
      nlohmann::ordered_json line = {{"type", "prior_step"}, {"step", step + 1}, {"elapsed_s", elapsed()},
                                     {"loss", running}};
      if (val_pool.size()) line["val"] = pool_loss(*prior, val_pool, 0.0, p.seed + 3);
      log << line.dump() << "\n" << std::flush;
    }
    if (progress && !progress(step + 1, running)) {
      if (!group) { ++step; break; }
      stop_asked = true;
    }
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
