// sinc-train: trains the SINC VAE on a dataset built by `sinc-data build`.
//   sinc-train --config default|reference|FILE --data DATASET --out DIR [--p-synthetic 0.5]
//              [--random-compose] [--single-only] [--exclude-pairs FILE] [--epochs N]
//              [--max-minutes M] [--batch-size B] [--crop-from-start] [--init-from M.sinc] [--resume]
//              [--seed S] [--device cpu|cuda]
//              [--text-recon full|encoder|off|latent] [--motion-latent sample|mean]   (what reaches the decoder)
//              [--contents LABEL,...]   (train on these content labels only; normaliser over all)
//              [--focus LABEL[:K],... --focus-repeat K] [--content-floor N]   (oversample these labels K times per epoch)
//              [--augment-locomotion]   (+ walks backwards / in a circle made from the walks)
//              [--loop-gaits SECONDS]   (+ short runs extended to SECONDS by their own gait cycle)
//              [--straight-jogs]        (+ HDM05's circling jogs straightened, content "jog")
//              [--health-every N]   (gait figures of probe walks/prompts in train.jsonl)
//   sinc-train --plot-only --out DIR
// Progress on stderr; DIR gets model.sinc, model-best.sinc, train.jsonl, config.txt,
// loss-curve.png and resume.* files.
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
#include "../tool_args.h"

namespace {

void usage() {
  std::fprintf(stderr,
               "usage: sinc-train --config default|reference|FILE --data DATASET --out DIR\n"
               "         [--p-synthetic P] [--random-compose] [--single-only] [--exclude-pairs FILE]\n"
               "         [--epochs N] [--max-minutes M] [--batch-size B] [--max-crop-seconds S] [--crop-from-start]\n"
               "         [--init-from MODEL.sinc] [--root-velocity world|heading] [--text-recon full|encoder|off|latent] [--motion-latent sample|mean]\n"
               "         [--contents LABEL,... [--normaliser-on-contents]] [--focus LABEL[:K],... --focus-repeat K] [--content-floor N] [--health-every N] [--geometric-weight W [--geometric-position-weight P] [--geometric-foot-weight F] [--geometric-height-weight H] [--geometric-root-acceleration-weight A] [--geometric-root-path-weight R]]\n"
               "         [--augment-locomotion] [--loop-gaits SECONDS] [--straight-jogs]\n"
               "         [--learning-rate LR] [--checkpoint-minutes M] [--resume] [--seed S] [--device cpu|cuda]\n"
               "       sinc-train --plot-only --out DIR   (redraw DIR/loss-curve.png)\n");
}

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
  try {
    sinc::TrainParams params = sinc::train_params_default();
    std::string config_name = "default", data_path, root_velocity;
    bool plot_only = false;  // redraw DIR/loss-curve.png from DIR/train.jsonl (e.g. mid-run)
    for (sinc_tools::Args args(argc, argv); args.next();) {
      const std::string a = args.flag();
      if (a == "--config") config_name = args.value();
      else if (a == "--data") data_path = args.value();
      else if (a == "--out") params.out_dir = args.value();
      else if (a == "--p-synthetic") params.p_synthetic = args.number();
      else if (a == "--random-compose") params.random_compose = true;
      else if (a == "--single-only") params.single_only = true;
      else if (a == "--exclude-pairs") params.exclude_pairs = sinc::content_pairs_read(args.value());
      else if (a == "--epochs") params.epochs = static_cast<int>(args.number());
      else if (a == "--max-minutes") params.max_minutes = args.number();
      else if (a == "--batch-size") params.batch_size = static_cast<int>(args.number());
      else if (a == "--max-crop-seconds") params.max_crop_seconds = args.number();
      else if (a == "--crop-from-start") params.crop_from_start = true;
      else if (a == "--text-recon") params.text_recon = args.value();
      else if (a == "--motion-latent") params.motion_latent = args.value();
      else if (a == "--contents") params.train_contents = sinc_tools::split_commas(args.value());
      else if (a == "--normaliser-on-contents") params.normalizer_on_contents = true;
      else if (a == "--focus") params.focus_contents = sinc_tools::split_commas(args.value());
      else if (a == "--focus-repeat") params.focus_repeat = static_cast<int>(args.number());
      else if (a == "--content-floor") params.content_floor = static_cast<int>(args.number());
      else if (a == "--geometric-weight") params.geometric_weight = args.number();
      else if (a == "--geometric-position-weight") params.geometric_position_weight = args.number();
      else if (a == "--geometric-foot-weight") params.geometric_foot_weight = args.number();
      else if (a == "--geometric-height-weight") params.geometric_height_weight = args.number();
      else if (a == "--geometric-root-acceleration-weight") params.geometric_root_acceleration_weight = args.number();
      else if (a == "--geometric-root-path-weight") params.geometric_root_path_weight = args.number();
      else if (a == "--augment-locomotion") params.augment_locomotion = true;
      else if (a == "--loop-gaits") params.loop_gaits_seconds = args.number();
      else if (a == "--straight-jogs") params.straight_jogs = true;
      else if (a == "--health-every") params.health_every_steps = static_cast<int>(args.number());
      else if (a == "--init-from") params.init_from = args.value();
      else if (a == "--root-velocity") root_velocity = args.value();
      else if (a == "--learning-rate") params.learning_rate = args.number();
      else if (a == "--checkpoint-minutes") params.checkpoint_minutes = args.number();
      else if (a == "--resume") params.resume = true;
      else if (a == "--plot-only") plot_only = true;
      else if (a == "--seed") params.seed = static_cast<uint64_t>(args.number());
      else if (a == "--device") params.device = args.value();
      else if (a == "-h" || a == "--help") { usage(); return 0; }
      else { usage(); throw sinc::Error("unknown argument '" + a + "'"); }
    }
    if (data_path.empty()) {
      const char* cache = std::getenv("SINC_DATA_CACHE");
      data_path = std::string(cache && *cache ? cache : "build/data-cache") + "/dataset-20fps.bin";
    }
    if (params.out_dir.empty()) { usage(); throw sinc::Error("--out is required"); }
    if (plot_only) {
      sinc_tools::write_loss_curve(params.out_dir + "/train.jsonl", params.out_dir + "/loss-curve.png");
      std::fprintf(stderr, "wrote %s/loss-curve.png\n", params.out_dir.c_str());
      return 0;
    }
    if (!(params.p_synthetic >= 0 && params.p_synthetic <= 1)) throw sinc::Error("--p-synthetic must be in [0, 1]");

    sinc::ModelConfig config = sinc::model_config_by_name(config_name);
    if (!root_velocity.empty()) config.root_velocity = sinc::root_velocity_frame_from_name(root_velocity, "--root-velocity");
    sinc::Dataset data = sinc::dataset_load(data_path);
    auto vectors = sinc::WordVectors::load(sinc::WordVectors::default_path());
    std::fprintf(stderr, "data %s: %zu clips at %.1f fps; word vectors: %d words\n", data_path.c_str(),
                 data.clips.size(), data.fps, vectors->size());
    std::filesystem::create_directories(params.out_dir);

    auto callback = [&](const sinc::TrainProgress& p) {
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
    std::fprintf(stderr, "\nsaved %s/model.sinc (%lld parameters)\n", params.out_dir.c_str(),
                 static_cast<long long>(model.parameter_count()));
    sinc_tools::write_loss_curve(params.out_dir + "/train.jsonl", params.out_dir + "/loss-curve.png");
    std::fprintf(stderr, "wrote %s/loss-curve.png\n", params.out_dir.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\nsinc-train: error: %s\n", e.what());
    return 1;
  }
}
