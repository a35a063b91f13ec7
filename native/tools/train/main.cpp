// sinc-train: trains the SINC VAE on a dataset built by `sinc-data build` (options: --help).
//   sinc-train --data DATASET --out DIR [--resume] [--init-from M.sinc] [--focus LABEL[:K],...] ...
//   sinc-train --plot-only --out DIR
// Progress on stderr; DIR gets model.sinc, model-best.sinc, train.jsonl, config.txt,
// loss-curve.png and resume.* files. Data-parallel: N processes with --world-size N --rank R
// (or torchrun's environment; scripts/train-parallel.sh), rank 0 writing.
#include <ATen/Parallel.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "loss_plot.h"
#include "sinc/dataset.h"
#include "sinc/error.h"
#include "sinc/eval.h"
#include "sinc/log.h"
#include "sinc/model.h"
#include "sinc/threads.h"
#include "../tool_cli.h"

namespace {

std::string format_duration(double s) {
  if (s < 0) return "?";
  const int t = static_cast<int>(s);
  char buf[32];
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%dh%02dm", t / 3600, (t / 60) % 60);
  else std::snprintf(buf, sizeof buf, "%dm%02ds", t / 60, t % 60);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  sinc::set_compute_threads(1);  // DESIGN §4: one intra-op thread is fastest on this machine
  sinc::log_set_callback([](sinc::LogLevel level, const std::string& msg) {
    if (level >= sinc::SINC_LOG_INFO) std::fprintf(stderr, "%s\n", msg.c_str());
  });
  sinc::TrainParams params = sinc::train_params_default();
  std::string config_name = "default", data_path, root_velocity, exclude_pairs;
  bool plot_only = false;  // redraw DIR/loss-curve.png from DIR/train.jsonl (e.g. mid-run)
  CLI::App app{"Trains the SINC VAE on a dataset built by `sinc-data build`. DIR gets model.sinc, "
               "model-best.sinc, train.jsonl, config.txt, loss-curve.png and resume.* files.", "sinc-train"};
  app.add_option("--config", config_name, "default, reference or a config FILE")->capture_default_str();
  app.add_option("--data", data_path, "DATASET (default: $SINC_DATA_CACHE/dataset-20fps.bin)");
  app.add_option("--out", params.out_dir, "DIR")->required();
  app.add_flag("--single-only", params.single_only, "single actions only (no synthetic pairs)");
  app.add_option("--epochs", params.epochs, "N")->capture_default_str();
  app.add_option("--batch-size", params.batch_size, "B")->capture_default_str();
  app.add_flag("--crop-from-start", params.crop_from_start, "crops start at frame 0");
  sinc_tools::add_epoch_options(app, params, exclude_pairs);
  app.add_option("--init-from", params.init_from,
                 "MODEL.sinc to start from (one with a narrower ff_size or one memory token where --config asks for more is grown, computing about the same)");
  app.add_option("--root-velocity", root_velocity, "world|heading");
  app.add_option("--text-recon", params.text_recon, "full|encoder|off|latent (what reaches the decoder)")
      ->capture_default_str();
  app.add_option("--motion-latent", params.motion_latent, "sample|mean")->capture_default_str();
  sinc_tools::add_list(app, "--contents", params.train_contents, "LABEL,... train on these content labels only");
  sinc_tools::add_list(app, "--freeze", params.frozen, "PART,... leave these parts untrained: text_encoder, motion_encoder, decoder");
  app.add_flag("--normaliser-on-contents", params.normalizer_on_contents, "fit the normaliser on --contents only");
  app.add_option("--health-every", params.health_every_steps, "N: gait figures of probe motions in train.jsonl");
  app.add_option("--geometric-weight", params.geometric_weight, "W of the geometric loss");
  app.add_option("--geometric-position-weight", params.geometric_position_weight, "P");
  app.add_option("--geometric-foot-weight", params.geometric_foot_weight, "F");
  app.add_option("--geometric-height-weight", params.geometric_height_weight, "H");
  app.add_option("--geometric-root-acceleration-weight", params.geometric_root_acceleration_weight, "A");
  app.add_option("--geometric-root-path-weight", params.geometric_root_path_weight, "R");
  app.add_option("--geometric-root-heading-weight", params.geometric_root_heading_weight, "W (per radian)");
  app.add_option("--geometric-root-tilt-weight", params.geometric_root_tilt_weight,
                 "W (per radian of the pelvis' up axis off the real one)");
  app.add_option("--geometric-velocity-weight", params.geometric_velocity_weight, "V (per m/s; 0.1 so far)");
  app.add_option("--hard-clip-gamma", params.hard_clip_gamma,
                 "G: a clip weighs (its reconstruction error / the batch's)^G (0: all alike)");
  app.add_option("--hard-frame-gamma", params.hard_frame_gamma,
                 "G: a frame weighs (its error / its clip's)^G on top (0: all alike)");
  app.add_option("--time-warp", params.time_warp,
                 "R: each view of a clip plays at a speed in [1/R, R] (1: off)")->capture_default_str();
  sinc_tools::add_list(app, "--time-warp-contents", params.time_warp_contents, "LABEL[:R],... the clips --time-warp applies to (all); LABEL:R its own reach R");
  app.add_option("--amplitude", params.amplitude,
                 "A: each view's body groups swing by a factor in [1/A, A] away from their first pose (1: off)")
      ->capture_default_str();
  sinc_tools::add_list(app, "--amplitude-contents", params.amplitude_contents, "LABEL,... the clips --amplitude applies to (all)");
  app.add_option("--learning-rate", params.learning_rate, "LR")->capture_default_str();
  app.add_option("--checkpoint-minutes", params.checkpoint_minutes, "M between checkpoints")->capture_default_str();
  app.add_option("--log-every", params.log_every_steps, "N: a train.jsonl line every N steps")->capture_default_str();
  app.add_flag("--resume", params.resume, "continue DIR's run from its resume state");
  app.add_flag("--plot-only", plot_only, "redraw DIR/loss-curve.png from DIR/train.jsonl and stop");
  std::vector<std::string> compare;
  sinc_tools::add_list(app, "--compare", compare,
                       "DIR2,...: with --plot-only, DIR/loss-comparison.png of DIR's run beside these");
  app.add_option("--device", params.device, "cpu|cuda")->capture_default_str();
  if (const int code = sinc_tools::parse(app, argc, argv); code >= 0) return code;
  return sinc_tools::run("sinc-train", [&]() {
    if (!exclude_pairs.empty()) params.exclude_pairs = sinc::content_pairs_read(exclude_pairs);
    if (data_path.empty()) {
      const char* cache = std::getenv("SINC_DATA_CACHE");
      data_path = std::string(cache && *cache ? cache : "build/data-cache") + "/dataset-20fps.bin";
    }
    if (plot_only) {
      sinc_tools::write_loss_curve(params.out_dir + "/train.jsonl", params.out_dir + "/loss-curve.png");
      std::fprintf(stderr, "wrote %s/loss-curve.png\n", params.out_dir.c_str());
      if (!compare.empty()) {
        std::vector<std::pair<std::string, std::string>> runs;
        runs.emplace_back(std::filesystem::path(params.out_dir).filename().string(), params.out_dir + "/train.jsonl");
        for (const std::string& dir : compare)
          runs.emplace_back(std::filesystem::path(dir).filename().string(), dir + "/train.jsonl");
        sinc_tools::write_loss_comparison(runs, params.out_dir + "/loss-comparison.png");
        std::fprintf(stderr, "wrote %s/loss-comparison.png\n", params.out_dir.c_str());
      }
      return 0;
    }
    sinc::ModelConfig config = sinc::model_config_by_name(config_name);
    if (!root_velocity.empty()) config.root_velocity = sinc::root_velocity_frame_from_name(root_velocity, "--root-velocity");
    sinc::Dataset data = sinc::dataset_load(data_path);
    auto vectors = sinc::WordVectors::load(sinc::WordVectors::default_path());
    std::fprintf(stderr, "data %s: %zu clips at %.1f fps; word vectors: %d words\n", data_path.c_str(),
                 data.clips.size(), data.fps, vectors->size());
    std::filesystem::create_directories(params.out_dir);

    const bool writer = params.parallel.rank == 0;  // the other ranks of a parallel job print nothing
    auto callback = [&](const sinc::TrainProgress& p) {
      if (!writer) return true;
      if (p.epoch_end) {
        std::fprintf(stderr, "\repoch %d done: train %.4f (recons text %.4f motion %.4f)  val %.4f (recons text %.4f)  %.1f clips/s  %s elapsed\n",
                     p.epoch + 1, p.loss.total, p.loss.recons_text, p.loss.recons_motion, p.val_loss.total,
                     p.val_loss.recons_text, p.clips_per_s, format_duration(p.elapsed_s).c_str());
        return true;
      }
      const int width = 30;
      const int filled = static_cast<int>(width * p.step / std::max<int64_t>(1, p.steps_per_epoch));
      std::string bar(filled, '#');
      bar.resize(width, '.');
      std::fprintf(stderr, "\repoch %d [%s] %lld/%lld loss %.4f  %.1f clips/s  ETA %s   ", p.epoch + 1,
                   bar.c_str(), static_cast<long long>(p.step), static_cast<long long>(p.steps_per_epoch),
                   p.loss.total, p.clips_per_s, format_duration(p.eta_s).c_str());
      return true;
    };
    sinc::Model model = sinc::train_model(data, config, params, vectors, callback);
    if (!writer) return 0;
    std::fprintf(stderr, "\nsaved %s/model.sinc (%lld parameters)\n", params.out_dir.c_str(),
                 static_cast<long long>(model.parameter_count()));
    sinc_tools::write_loss_curve(params.out_dir + "/train.jsonl", params.out_dir + "/loss-curve.png");
    std::fprintf(stderr, "wrote %s/loss-curve.png\n", params.out_dir.c_str());
    return 0;
  });
}
