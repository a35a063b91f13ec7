// Training loop: AdamW over the VAE, real clips + synthetic pairs, validation per epoch,
// JSONL log, periodic checkpoints, resume, wall-clock budget.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>

#include <nlohmann/json.hpp>

#include "sinc/error.h"
#include "sinc/file_write.h"
#include "sinc/log.h"
#include "sinc/resample.h"
#include "process_group.h"
#include "row_noise.h"
#include "training_data.h"
#include "training_health.h"

namespace sinc {

namespace {
using Clock = std::chrono::steady_clock;

uint64_t mix(uint64_t a, uint64_t b) {  // splitmix64 of a combined key: independent streams
  uint64_t z = a * 0x9E3779B97F4A7C15ull + b + 0x632BE59BD9B4E5ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

nlohmann::ordered_json terms_json(const LossTerms& t) {
  return {{"total", t.total}, {"recons_text", t.recons_text}, {"recons_motion", t.recons_motion},
          {"kl_text", t.kl_text}, {"kl_motion", t.kl_motion}, {"kl_text_motion", t.kl_text_motion},
          {"kl_motion_text", t.kl_motion_text}, {"latent", t.latent}, {"contacts", t.contacts},
          {"geometric", t.geometric}, {"text_latent", t.text_latent}};
}

void accumulate(LossTerms& sum, const LossTerms& t, double w) {
  sum.total += w * t.total; sum.recons_text += w * t.recons_text; sum.recons_motion += w * t.recons_motion;
  sum.kl_text += w * t.kl_text; sum.kl_motion += w * t.kl_motion; sum.kl_text_motion += w * t.kl_text_motion;
  sum.kl_motion_text += w * t.kl_motion_text; sum.latent += w * t.latent; sum.contacts += w * t.contacts;
  sum.geometric += w * t.geometric;
  sum.text_latent += w * t.text_latent;
}

LossTerms scaled(LossTerms t, double f) {
  LossTerms z;
  accumulate(z, t, f);
  return z;
}

struct ResumeState {
  int epoch = 0;
  int64_t step_in_epoch = 0, global_step = 0;
  double elapsed_s = 0, best_val = 1e30;
  int64_t batch_clips = 0;  // clips of one step over all ranks (0: written before it was kept)
};

void write_state(const std::string& path, const ResumeState& s) {
  std::ostringstream f;
  f.precision(17);
  f << "epoch " << s.epoch << "\nstep_in_epoch " << s.step_in_epoch << "\nglobal_step " << s.global_step
    << "\nelapsed_s " << s.elapsed_s << "\nbest_val " << s.best_val << "\nbatch_clips " << s.batch_clips << "\n";
  write_file_atomically(path, f.str());
}

ResumeState read_state(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw Error(path + ": cannot open resume state");
  ResumeState s;
  std::string key;
  while (f >> key) {
    if (key == "epoch") f >> s.epoch;
    else if (key == "step_in_epoch") f >> s.step_in_epoch;
    else if (key == "global_step") f >> s.global_step;
    else if (key == "elapsed_s") f >> s.elapsed_s;
    else if (key == "best_val") f >> s.best_val;
    else if (key == "batch_clips") f >> s.batch_clips;
    else throw Error(path + ": unknown key '" + key + "'");
  }
  return s;
}

LossTerms validate(detail::VaeImpl& vae, const detail::SampleMaker& val, const Normalizer& norm,
                   const WordVectors& vectors, int batch_size, int max_clips, uint64_t seed,
                   torch::Device device, const detail::LossSettings& settings) {
  torch::NoGradGuard no_grad;
  vae.eval();
  LossTerms sum;
  const int n = std::min(val.size(), max_clips);
  at::Generator gen = at::detail::createCPUGenerator(mix(seed, 0x7A1u));
  std::mt19937_64 rng(mix(seed, 0x7A2u));  // same samples every epoch
  int done = 0;
  for (int start = 0; start < n; start += batch_size) {
    std::vector<detail::Sample> samples;
    const int crop = val.draw_crop_frames(rng);
    for (int i = start; i < std::min(n, start + batch_size); ++i) samples.push_back(val.make(i, rng, norm, crop));
    auto batch = detail::collate(samples, vectors, device);
    c10::optional<at::Generator> g;
    if (device.is_cpu()) g = gen;
    auto out = detail::compute_loss(vae, batch, g, settings);
    accumulate(sum, out.terms, static_cast<double>(samples.size()));
    done += static_cast<int>(samples.size());
  }
  vae.train();
  return scaled(sum, done ? 1.0 / done : 0.0);
}
// The batch padded (zeros, not valid) to `frames` frames and `words` words. Data-parallel ranks
// pad their shards to the global batch's longest: each clip's noise is drawn over the padded
// shape (row_noise.h), so only then does it match what one process with the whole batch draws.
detail::Batch padded_to(detail::Batch b, int64_t frames, int64_t words) {
  auto pad = [](const torch::Tensor& t, int64_t length) {
    if (t.size(1) >= length) return t;
    std::vector<int64_t> shape = t.sizes().vec();
    shape[1] = length - t.size(1);
    return torch::cat({t, torch::zeros(shape, t.options())}, 1);
  };
  b.features = pad(b.features, frames);
  b.valid = pad(b.valid, frames);
  b.contacts = pad(b.contacts, frames);
  b.words = pad(b.words, words);
  b.word_valid = pad(b.word_valid, words);
  return b;
}

bool contains(const std::vector<std::string>& list, const std::string& x) {
  return std::find(list.begin(), list.end(), x) != list.end();
}

// Normaliser statistics over whole clips at the model's frame rate.
Normalizer fit_normalizer(const std::vector<const Clip*>& clips, double fps, RootVelocityFrame frame) {
  std::vector<std::vector<float>> features;
  for (const Clip* c : clips)
    features.push_back(motion_to_features(at_fps(c->motion, fps), frame));
  return Normalizer::fit(features);
}
}  // namespace

Model train_model(const Dataset& data, const ModelConfig& config, const TrainParams& params,
                  std::shared_ptr<const WordVectors> vectors, const TrainCallback& callback) {
  check(!params.out_dir.empty(), "train: out_dir is required");
  train_params_validate(params);
  // Data-parallel ranks meet first, so a wrong address fails before minutes of data preparation.
  std::unique_ptr<detail::ProcessGroup> group;
  if (params.parallel.world_size > 1) group = std::make_unique<detail::ProcessGroup>(params.parallel, "train");
  const int world = params.parallel.world_size, rank = params.parallel.rank;
  const bool writer = rank == 0;  // checkpoints, logs, validation, health
  const detail::LossSettings base_loss_settings = detail::loss_settings_from(params);
  torch::Device device(torch::kCPU);
  if (params.device == "cuda") {
    check(torch::cuda::is_available(), "train: --device cuda requested but this LibTorch has no usable CUDA");
    device = torch::Device(torch::kCUDA, static_cast<c10::DeviceIndex>(params.parallel.local_rank));  // a rank's own GPU
  }
  std::filesystem::create_directories(params.out_dir);
  const std::string model_path = params.out_dir + "/model.sinc";
  const std::string best_path = params.out_dir + "/model-best.sinc";
  const std::string state_path = params.out_dir + "/resume.state";
  const std::string optim_path = params.out_dir + "/resume.optim";
  const std::string rng_path = params.out_dir + "/resume.rng";

  detail::SampleSettings settings;
  settings.fps = config.fps;
  settings.min_crop_frames = std::max(2, static_cast<int>(std::lround(params.min_crop_seconds * config.fps)));
  settings.max_crop_frames = std::min(config.max_frames,
                                      static_cast<int>(std::lround(params.max_crop_seconds * config.fps)));
  settings.p_synthetic = params.single_only ? 0.0 : params.p_synthetic;
  settings.random_compose = params.random_compose;
  settings.crop_from_start = params.crop_from_start;
  settings.exclude_pairs = detail::with_mirrored_pairs(params.exclude_pairs, params.mirror);
  Labeler labeler(vectors);
  const auto all_train_clips = data.split("train");
  auto train_clips = all_train_clips;
  auto val_clips = data.split("val");
  check(!train_clips.empty(), "train: dataset has no 'train' clips");
  if (!params.train_contents.empty()) {
    auto other = [&](const Clip* c) { return !contains(params.train_contents, c->content); };
    train_clips.erase(std::remove_if(train_clips.begin(), train_clips.end(), other), train_clips.end());
    val_clips.erase(std::remove_if(val_clips.begin(), val_clips.end(), other), val_clips.end());
    check(!train_clips.empty(), "train: no 'train' clip has one of the --contents labels " +
                                    nlohmann::ordered_json(params.train_contents).dump());
  }
  std::vector<Clip> augmented;
  train_clips = detail::with_locomotion_augmentations(train_clips, params.augment_locomotion,
                                                          params.loop_gaits_seconds, params.straight_jogs, params.seed,
                                                          augmented);
  std::vector<Clip> mirrored;
  train_clips = detail::with_mirrored(train_clips, params.mirror, mirrored);
  const auto& normaliser_clips = params.normalizer_on_contents ? train_clips : all_train_clips;
  const bool resuming = params.resume && std::filesystem::exists(model_path) &&
                        std::filesystem::exists(state_path) && std::filesystem::exists(optim_path);
  ResumeState state;
  const bool initialising = !resuming && !params.init_from.empty();
  Model model = resuming       ? Model::load(model_path, vectors)
                : initialising ? Model::load(params.init_from, vectors)
                               : Model(config, vectors, params.seed);
  if (model.has_latent_prior()) {  // a prior fits the VAE it was trained on, not the one trained now
    log_message(SINC_LOG_INFO, "train: the latent prior of the starting model is dropped (retrain it with sinc-train-prior)");
    model.drop_latent_prior();
  }
  if (initialising && (config.ff_size > model.config().ff_size || config.memory_tokens != model.config().memory_tokens)) {
    // A wider feed-forward or more decoder memory tokens than the checkpoint's: grown from it,
    // computing (nearly) the same function (grow_model); the config check below compares the rest.
    log_message(SINC_LOG_INFO, "train: --init-from " + params.init_from + ": grown from ff " +
                                   std::to_string(model.config().ff_size) + ", " +
                                   std::to_string(model.config().memory_tokens) + " memory token(s) to ff " +
                                   std::to_string(config.ff_size) + ", " + std::to_string(config.memory_tokens));
    model = grow_model(model, config.ff_size, config.memory_tokens, params.seed);
  }
  if (initialising) {
    // The text-side positional encoding has no weights (and the name is a label), so one
    // checkpoint seeds either setting (the ablation rows share a text-free first stage).
    ModelConfig seeded = model.config();
    seeded.name = config.name;
    seeded.text_positional_encoding = config.text_positional_encoding;
    seeded.root_velocity = config.root_velocity;  // a new frame refits its two channels below
    if (model_config_to_text(seeded) != model_config_to_text(config))
      throw Error("train: --init-from " + params.init_from + " has config '" + model.config().name +
                  "', which differs from the config asked for ('" + config.name + "')");
    const bool new_frame = model.config().root_velocity != seeded.root_velocity;
    model.impl().config = seeded;
    model.impl().vae->text_encoder->positional_encoding = seeded.text_positional_encoding;
    if (new_frame) {
      // Only the root velocity's two channels change meaning: the rest keep their statistics.
      Normalizer norm = model.impl().normalizer;
      const Normalizer fitted = fit_normalizer(normaliser_clips, seeded.fps, seeded.root_velocity);
      for (int k : {1, 2}) {
        norm.mean[k] = fitted.mean[k];
        norm.std[k] = fitted.std[k];
      }
      model.set_normalizer(norm);
      log_message(SINC_LOG_INFO, "train: root velocity features changed frame; their normaliser channels refitted");
    }
  }
  // A new model fits the normaliser; a resumed or initialised one keeps the statistics its
  // weights were trained with.
  if (!resuming && !initialising)
    model.set_normalizer(fit_normalizer(normaliser_clips, config.fps, config.root_velocity));
  // Features in the frame of the model trained (a resumed model's own, whatever --config says).
  settings.root_velocity = model.config().root_velocity;
  detail::SampleSettings train_settings = settings;  // validation clips play at their own speed
  train_settings.time_warp = params.time_warp;
  train_settings.time_warp_contents = detail::with_mirrored_focus(params.time_warp_contents, params.mirror);
  train_settings.amplitude = params.amplitude;
  train_settings.amplitude_contents = detail::with_mirrored_focus(params.amplitude_contents, params.mirror);
  detail::set_pose_holds(train_settings, params);
  detail::SampleMaker train_set(train_clips, train_settings, labeler);
  std::unique_ptr<detail::SampleMaker> val_set;
  if (!val_clips.empty()) val_set = std::make_unique<detail::SampleMaker>(val_clips, settings, labeler);
  log_message(SINC_LOG_INFO, "train: " + std::to_string(train_set.size()) + " train clips (" +
                                 std::to_string(train_set.clips_with_partners()) + " with compatible partners), " +
                                 std::to_string(val_clips.size()) + " val clips");

  auto& impl = model.impl();
  impl.vae->to(device);
  impl.device = device;
  impl.vae->decoder->clear_cache();
  for (const auto& part : params.frozen) {  // no gradient, so AdamW leaves them (and their decay) alone
    torch::nn::Module& module = part == "decoder"          ? static_cast<torch::nn::Module&>(*impl.vae->decoder)
                                : part == "motion_encoder" ? static_cast<torch::nn::Module&>(*impl.vae->motion_encoder)
                                                           : static_cast<torch::nn::Module&>(*impl.vae->text_encoder);
    for (auto& p : module.parameters()) p.set_requires_grad(false);
  }
  torch::optim::AdamW optimizer(impl.vae->parameters(),
                                torch::optim::AdamWOptions(params.learning_rate).weight_decay(params.weight_decay));
  torch::manual_seed(mix(params.seed, 0xD0u));
  if (resuming) {
    state = read_state(state_path);
    torch::load(optimizer, optim_path);
    // The saved state carries the learning rate it ran with; the one asked for now wins (the
    // same value keeps the resume exact; another one continues with a new rate, e.g. decay).
    for (auto& group : optimizer.param_groups())
      static_cast<torch::optim::AdamWOptions&>(group.options()).lr(params.learning_rate);
    if (std::filesystem::exists(rng_path)) {
      torch::Tensor rng_state;
      torch::load(rng_state, rng_path);
      at::Generator gen = at::detail::getDefaultCPUGenerator();
      std::lock_guard<std::mutex> lock(gen.mutex());
      gen.set_state(rng_state);
    }
    log_message(SINC_LOG_INFO, "train: resumed at epoch " + std::to_string(state.epoch) + " step " +
                                   std::to_string(state.global_step) + ", learning rate " +
                                   std::to_string(params.learning_rate));
  }
  const Normalizer& norm = impl.normalizer;
  const detail::Geometry geometry = detail::geometry_make(norm, config.fps, device, model.config().root_velocity);
  detail::LossSettings loss_settings = base_loss_settings;
  loss_settings.geometry = &geometry;
  detail::LossSettings validation_settings = loss_settings;  // validation weighs every clip alike
  validation_settings.hard_clip_gamma = 0;
  validation_settings.hard_frame_gamma = 0;
  loss_settings.reduce = group.get();  // means over the global batch (validation runs on rank 0 alone)

  std::ofstream log;
  if (writer) {
    log.open(params.out_dir + "/train.jsonl", resuming ? std::ios::app : std::ios::trunc);
    if (!log) throw Error(params.out_dir + "/train.jsonl: cannot write training log");
  }
  auto write_log = [&](const nlohmann::ordered_json& line) {
    if (writer) log << line.dump() << "\n" << std::flush;
  };
  if (resuming)
    write_log({{"type", "resume"}, {"step", state.global_step}, {"learning_rate", params.learning_rate}});
  // Also on resume: a continued run may change its flags (focus, losses, augmentation), and the
  // log must say which a stretch of steps was trained with.
  const nlohmann::ordered_json config_line = {
      {"type", "config"}, {"parameters", model.parameter_count()}, {"train_clips", train_set.size()},
      {"val_clips", val_clips.size()}, {"p_synthetic", settings.p_synthetic}, {"random_compose", params.random_compose},
      {"crop_from_start", params.crop_from_start}, {"init_from", initialising ? params.init_from : ""},
      {"text_recon", params.text_recon}, {"motion_latent", params.motion_latent}, {"contents", params.train_contents},
      {"frozen", params.frozen},
      {"focus_contents", params.focus_contents}, {"focus_repeat", params.focus_repeat},
      {"content_floor", params.content_floor}, {"geometric_weight", params.geometric_weight},
      {"geometric_position_weight", params.geometric_position_weight},
      {"geometric_foot_weight", params.geometric_foot_weight},
      {"geometric_height_weight", params.geometric_height_weight},
      {"geometric_root_acceleration_weight", params.geometric_root_acceleration_weight},
      {"geometric_root_path_weight", params.geometric_root_path_weight},
      {"geometric_root_heading_weight", params.geometric_root_heading_weight},
      {"geometric_root_tilt_weight", params.geometric_root_tilt_weight},
      {"geometric_velocity_weight", params.geometric_velocity_weight}, {"hard_clip_gamma", params.hard_clip_gamma},
      {"augment_locomotion", params.augment_locomotion}, {"mirror", params.mirror},
      {"time_warp", params.time_warp}, {"time_warp_contents", params.time_warp_contents},
      {"amplitude", params.amplitude}, {"amplitude_contents", params.amplitude_contents},
      {"delay_start_seconds", params.delay_start_seconds}, {"delay_start_contents", params.delay_start_contents},
      {"hold_end_seconds", params.hold_end_seconds}, {"hold_end_contents", params.hold_end_contents},
      {"loop_gaits_seconds", params.loop_gaits_seconds},
      {"straight_jogs", params.straight_jogs}, {"normalizer_on_contents", params.normalizer_on_contents},
      {"hard_frame_gamma", params.hard_frame_gamma}, {"batch_size", params.batch_size},
      {"world_size", world}, {"seed", params.seed}};
  write_log(config_line);
  if (group) {
    // What every rank must share: a rank started with other flags, data or weights would train
    // another model and average its gradients into this one.
    nlohmann::ordered_json flags = config_line;
    flags["init_from"] = initialising;  // a path may differ between machines: the weights are compared below
    flags["schedule"] = {params.learning_rate, params.weight_decay, params.epochs, params.min_crop_seconds,
                         params.max_crop_seconds, params.max_val_clips, params.single_only};
    group->check_same("training flags", detail::text_hash(flags.dump()));
    group->check_same("model configs", detail::text_hash(model_config_to_text(model.config())));
    group->check_same("datasets (train clips)", detail::clips_fingerprint(train_clips));
    if (resuming || initialising) {  // weights from files: every rank must have read the same ones
      group->check_same("starting weights or resume states (step " + std::to_string(state.global_step) + " here)",
                        detail::weights_fingerprint(impl.vae->parameters()) ^ static_cast<uint64_t>(state.global_step));
    } else {
      group->broadcast_from_rank0(impl.vae->parameters());  // a fresh model: rank 0's initialisation
    }
  }

  auto save_all = [&]() {
    if (!writer) return;
    impl.vae->eval();
    model.save(model_path);
    // The config of the model this run trains (a resumed or initialised model's own, e.g. its
    // root-velocity frame), not the one the command line named.
    std::ofstream(params.out_dir + "/config.txt") << model_config_to_text(model.config());
    replace_file_with(optim_path, [&](const std::string& tmp) { torch::save(optimizer, tmp); });
    replace_file_with(rng_path, [&](const std::string& tmp) {
      torch::save(at::detail::getDefaultCPUGenerator().get_state(), tmp);
    });
    write_state(state_path, state);
    impl.vae->train();
  };

  const std::vector<int> epoch_clips_base =
      detail::focus_epoch_order(train_clips, detail::with_mirrored_focus(params.focus_contents, params.mirror),
                                params.focus_repeat, params.content_floor);
  const int n = static_cast<int>(epoch_clips_base.size());
  // One step takes batch_size clips per rank (a global batch of world x batch_size). An epoch's
  // last batch with fewer clips than ranks would leave a rank without any: it is skipped.
  const int64_t global_batch = static_cast<int64_t>(params.batch_size) * world;
  int64_t steps_per_epoch = (n + global_batch - 1) / global_batch;
  if (n - (steps_per_epoch - 1) * global_batch < world) --steps_per_epoch;
  check(steps_per_epoch > 0, "train: " + std::to_string(n) + " clips per epoch are fewer than the " +
                                 std::to_string(world) + " ranks");
  if (resuming && state.batch_clips > 0 && state.batch_clips != global_batch) {
    // Another rank count or batch: continue the epoch after the clips already trained on.
    const int64_t clips_done = state.step_in_epoch * state.batch_clips;
    state.step_in_epoch = std::min(steps_per_epoch, clips_done / global_batch);
    log_message(SINC_LOG_INFO, "train: the resume state was written with " + std::to_string(state.batch_clips) +
                                   " clips per step, this run takes " + std::to_string(global_batch) +
                                   ": the epoch continues at step " + std::to_string(state.step_in_epoch));
  }
  state.batch_clips = global_batch;
  const detail::HealthProbe probe = detail::health_probe_make(train_clips, config.fps);
  const auto t0 = Clock::now();
  const double elapsed_before = state.elapsed_s;
  auto session_s = [&]() { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  auto out_of_time = [&]() { return params.max_minutes > 0 && session_s() >= params.max_minutes * 60.0; };
  double last_checkpoint = 0;
  int64_t clips_this_session = 0;
  bool stop = false;
  // Ranks stop together: a rank's wish to stop (its clock, its callback) is summed with the
  // gradients of the next step, and every rank stops after the step where the sum is positive.
  bool stop_asked = false;
  std::vector<torch::Tensor> trained_parameters;
  for (const auto& p : impl.vae->parameters())
    if (p.requires_grad()) trained_parameters.push_back(p);
  impl.vae->train();

  for (; state.epoch < params.epochs && !stop; ++state.epoch) {
    std::vector<int> order = epoch_clips_base;
    std::mt19937_64 order_rng(mix(params.seed, 0xE0000000ull + state.epoch));
    std::shuffle(order.begin(), order.end(), order_rng);
    LossTerms epoch_sum;
    int64_t epoch_clips = 0;
    for (; state.step_in_epoch < steps_per_epoch; ++state.step_in_epoch, ++state.global_step) {
      if (!group && out_of_time()) { stop = true; break; }
      // The step's draws are the same on every rank: its crop length, and each clip's own stream
      // (its place in the global batch), which also seeds its dropout and posterior noise.
      const uint64_t step_key = mix(params.seed, static_cast<uint64_t>(state.global_step));
      std::mt19937_64 step_rng(step_key);
      const int crop = train_set.draw_crop_frames(step_rng);  // one length per batch: little padding
      const int64_t begin = state.step_in_epoch * global_batch;
      const int64_t clips = std::min<int64_t>(n - begin, global_batch);
      const int64_t lo = begin + clips * rank / world, hi = begin + clips * (rank + 1) / world;  // this rank's shard
      std::vector<detail::Sample> samples;
      std::vector<uint64_t> noise_seeds;
      for (int64_t i = lo; i < hi; ++i) {
        const uint64_t clip_key = mix(step_key, static_cast<uint64_t>(i - begin));
        std::mt19937_64 rng(clip_key);
        samples.push_back(train_set.make(order[i], rng, norm, crop));
        noise_seeds.push_back(mix(clip_key, 0x4015Eull));
      }
      auto batch = detail::collate(samples, *vectors, device);
      if (group) {
        auto longest = torch::tensor({batch.valid.size(1), batch.word_valid.size(1)}, torch::kLong);
        group->max_in_place(longest);
        batch = padded_to(std::move(batch), longest[0].item<int64_t>(), longest[1].item<int64_t>());
      }
      optimizer.zero_grad();
      detail::LossOutput out;
      {
        detail::RowNoiseScope noise(noise_seeds);
        out = detail::compute_loss(*impl.vae, batch, c10::nullopt, loss_settings);
      }
      out.total.backward();
      if (group) {
        const LossTerms& t = out.terms;
        auto extra = torch::tensor({t.total, t.recons_text, t.recons_motion, t.kl_text, t.kl_motion, t.kl_text_motion,
                                    t.kl_motion_text, t.latent, t.contacts, t.geometric, t.text_latent,
                                    stop_asked || out_of_time() ? 1.0 : 0.0}, torch::kFloat32);
        group->average_gradients(trained_parameters, extra);  // the terms become the global batch's
        auto e = extra.accessor<float, 1>();
        out.terms = {e[0], e[1], e[2], e[3], e[4], e[5], e[6], e[7], e[8], e[9], e[10]};
        if (e[11] > 0) stop = true;
      }
      if (!std::isfinite(out.terms.total))
        throw Error("train: loss is not finite at step " + std::to_string(state.global_step));
      optimizer.step();
      accumulate(epoch_sum, out.terms, static_cast<double>(clips));
      epoch_clips += clips;
      clips_this_session += clips;
      state.elapsed_s = elapsed_before + session_s();

      TrainProgress pr;
      pr.epoch = state.epoch; pr.epochs = params.epochs;
      pr.step = state.step_in_epoch + 1; pr.steps_per_epoch = steps_per_epoch;
      pr.elapsed_s = state.elapsed_s;
      pr.clips_per_s = clips_this_session / std::max(1e-9, session_s());  // the whole job's
      const double remaining_steps = static_cast<double>(params.epochs - state.epoch) * steps_per_epoch - pr.step;
      const double per_step = session_s() / std::max<int64_t>(1, clips_this_session) * global_batch;
      pr.eta_s = remaining_steps * per_step;
      if (params.max_minutes > 0) pr.eta_s = std::min(pr.eta_s, params.max_minutes * 60.0 - session_s());
      pr.loss = scaled(epoch_sum, 1.0 / epoch_clips);
      if (callback && !callback(pr)) (group ? stop_asked : stop) = true;
      if (params.log_every_steps > 0 && state.global_step % params.log_every_steps == 0)
        write_log({{"type", "step"}, {"epoch", state.epoch}, {"step", state.global_step},
                   {"elapsed_s", state.elapsed_s}, {"clips_per_s", pr.clips_per_s}, {"loss", terms_json(out.terms)}});
      if (writer && params.health_every_steps > 0 && (state.global_step + 1) % params.health_every_steps == 0)
        log << detail::health_json(model, probe, state.global_step + 1) << "\n" << std::flush;
      if (params.checkpoint_minutes > 0 && session_s() - last_checkpoint >= params.checkpoint_minutes * 60.0) {
        ++state.step_in_epoch; ++state.global_step;  // the saved state is "after this step"
        save_all();
        --state.step_in_epoch; --state.global_step;
        last_checkpoint = session_s();
      }
      if (stop) { ++state.step_in_epoch; ++state.global_step; break; }
    }
    if (state.step_in_epoch < steps_per_epoch) break;  // stopped inside the epoch
    // Epoch finished: validation, log, checkpoint.
    TrainProgress pr;
    pr.epoch = state.epoch; pr.epochs = params.epochs; pr.step = steps_per_epoch;
    pr.steps_per_epoch = steps_per_epoch; pr.elapsed_s = state.elapsed_s; pr.epoch_end = true;
    pr.clips_per_s = clips_this_session / std::max(1e-9, session_s());
    pr.loss = scaled(epoch_sum, epoch_clips ? 1.0 / epoch_clips : 0.0);
    if (val_set && writer) pr.val_loss = validate(*impl.vae, *val_set, norm, *vectors, params.batch_size,
                                                  params.max_val_clips, params.seed, device, validation_settings);
    nlohmann::ordered_json epoch_line = {{"type", "epoch"}, {"epoch", state.epoch}, {"step", state.global_step},
                                 {"elapsed_s", state.elapsed_s}, {"clips_per_s", pr.clips_per_s},
                                 {"train", terms_json(pr.loss)}};
    if (val_set) epoch_line["val"] = terms_json(pr.val_loss);
    write_log(epoch_line);
    state.step_in_epoch = 0;
    const int finished = state.epoch;
    ++state.epoch;  // the saved state starts the next epoch
    if (writer && val_set && pr.val_loss.total < state.best_val) {
      state.best_val = pr.val_loss.total;
      if (params.save_best) {
        impl.vae->eval();
        model.save(best_path);
        impl.vae->train();
      }
    }
    if (params.checkpoint_minutes <= 0 || session_s() - last_checkpoint >= params.checkpoint_minutes * 60.0) {
      save_all();
      last_checkpoint = session_s();
    }
    state.epoch = finished;
    if (callback && !callback(pr)) (group ? stop_asked : stop) = true;
  }
  state.elapsed_s = elapsed_before + session_s();
  save_all();
  impl.vae->eval();
  impl.vae->to(torch::kCPU);
  impl.device = torch::kCPU;
  return model;
}

}  // namespace sinc
