// sinc-crop-probe: can the default architecture learn a real clip's gait, and does the crop
// rule decide it? Trains the default config on a few whole clips of one dataset (all put in
// the train split; the walks are also the validation split) with crops anchored at frame 0
// or at random offsets, for a fixed number of epochs; then `scripts/leg-motion.py --model OUT/model.sinc`
// measures the legs of the reconstructions. The experiment of models/default/README.md.
//
//   sinc-crop-probe --data DATASET --out DIR --crop start|random [--epochs 1000] [--seed 0]
//                   [--dataset bandai1] [--style normal|any]
//                   [--contents walk,run,walk-back,wave-right-hand,raise-up-both-hands]
#include <ATen/Parallel.h>

#include <cstdio>
#include <set>

#include "sinc/dataset.h"
#include "sinc/error.h"
#include "sinc/model.h"
#include "sinc/threads.h"
#include "../tool_cli.h"

int main(int argc, char** argv) {
  sinc::set_compute_threads(1);
  std::string data_path, out, crop, dataset = "bandai1", style = "normal";
  std::string contents = "walk,run,walk-back,wave-right-hand,raise-up-both-hands";
  int epochs = 1000;
  uint64_t seed = 0;
  CLI::App app{"Can the default architecture learn a real clip's gait, and does the crop rule decide it?",
               "sinc-crop-probe"};
  app.add_option("--data", data_path, "DATASET")->required();
  app.add_option("--out", out, "DIR")->required();
  app.add_option("--crop", crop, "start|random")->required()->check(CLI::IsMember({"start", "random"}));
  app.add_option("--epochs", epochs, "N")->check(CLI::Range(1, 100000))->capture_default_str();
  app.add_option("--seed", seed, "S")->capture_default_str();
  app.add_option("--dataset", dataset, "dataset of the clips")->capture_default_str();
  app.add_option("--style", style, "normal|any")->capture_default_str();
  app.add_option("--contents", contents, "LABEL,...")->capture_default_str();
  if (const int code = sinc_tools::parse(app, argc, argv); code >= 0) return code;
  return sinc_tools::run("sinc-crop-probe", [&]() {
    const std::vector<std::string> list = sinc_tools::split_commas(contents);
    const std::set<std::string> wanted(list.begin(), list.end());

    const sinc::Dataset all = sinc::dataset_load(data_path);
    sinc::Dataset probe;
    probe.fps = all.fps;
    for (const auto& c : all.clips) {
      if (c.dataset != dataset || (style != "any" && c.style != style) || !wanted.count(c.content)) continue;
      sinc::Clip k = c;
      k.split = "train";
      probe.clips.push_back(k);
      if (k.content == "walk") {  // validation = the walks themselves (a memorisation probe)
        k.split = "val";
        probe.clips.push_back(k);
      }
    }
    sinc::check(!probe.clips.empty(), "no clip of dataset '" + dataset + "', style '" + style +
                                          "' with one of the contents '" + contents + "'");
    for (const auto& c : probe.clips)
      std::printf("%-5s %-45s %4d frames\n", c.split.c_str(), c.id.c_str(), c.motion.frames());

    sinc::TrainParams tp = sinc::train_params_default();
    tp.out_dir = out;
    tp.single_only = true;
    tp.batch_size = 8;
    tp.epochs = epochs;
    tp.max_minutes = 0;  // an epoch budget: the same steps whatever the machine's load
    tp.seed = seed;
    tp.crop_from_start = crop == "start";
    tp.min_crop_seconds = 2.0;
    tp.max_crop_seconds = 5.0;
    tp.checkpoint_minutes = 1e6;  // the final save only
    auto vectors = sinc::WordVectors::load(sinc::WordVectors::default_path());
    sinc::train_model(probe, sinc::model_config_default(), tp, vectors, [](const sinc::TrainProgress& p) {
      if (p.epoch_end && p.epoch % 100 == 0)
        std::printf("epoch %4d  recons motion %.4f text %.4f  val %.4f\n", p.epoch, p.loss.recons_motion,
                    p.loss.recons_text, p.val_loss.recons_text);
      std::fflush(stdout);
      return true;
    });
    std::printf("wrote %s/model.sinc\n", out.c_str());
    return 0;
  });
}
