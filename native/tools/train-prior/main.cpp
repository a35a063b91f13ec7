// sinc-train-prior: trains the latent diffusion prior of a trained model (its VAE frozen) and
// writes the model with the prior (model/latent_prior.cpp).
//   sinc-train-prior --model IN.sinc --data DATASET --out OUT.sinc [--log FILE.jsonl]
//                    [--hidden 512] [--blocks 3] [--passes 8] [--steps 20000] ...   (options: --help)
#include <ATen/Parallel.h>

#include <cstdio>

#include "sinc/dataset.h"
#include "sinc/error.h"
#include "sinc/eval.h"
#include "sinc/log.h"
#include "sinc/model.h"
#include "sinc/threads.h"
#include "../tool_cli.h"

int main(int argc, char** argv) {
  sinc::set_compute_threads(1);  // DESIGN §4: one intra-op thread is fastest on this machine
  sinc::log_set_callback([](sinc::LogLevel level, const std::string& msg) {
    if (level >= sinc::SINC_LOG_INFO) std::fprintf(stderr, "%s\n", msg.c_str());
  });
  sinc::PriorTrainParams p;
  std::string model_path, data_path, out_path, exclude_pairs;
  bool random_crops = false;
  CLI::App app{"Trains the latent diffusion prior of a trained model (its VAE frozen) and writes the model "
               "with the prior.", "sinc-train-prior"};
  app.add_option("--model", model_path, "IN.sinc")->required();
  app.add_option("--data", data_path, "DATASET")->required();
  app.add_option("--out", out_path, "OUT.sinc")->required();
  app.add_option("--log", p.log_path, "FILE.jsonl");
  app.add_option("--hidden", p.hidden, "width")->capture_default_str();
  app.add_option("--blocks", p.blocks, "residual blocks")->capture_default_str();
  app.add_option("--passes", p.passes, "latent pool passes over the data")->capture_default_str();
  app.add_option("--steps", p.steps, "optimiser steps")->capture_default_str();
  app.add_option("--batch-size", p.batch_size, "B")->capture_default_str();
  app.add_option("--learning-rate", p.learning_rate, "LR")->capture_default_str();
  app.add_option("--p-unconditional", p.p_unconditional, "share of text-free steps")->capture_default_str();
  app.add_option("--sample-steps", p.sample_steps, "denoising steps when sampling")->capture_default_str();
  app.add_option("--guidance", p.guidance, "classifier-free guidance scale")->capture_default_str();
  app.add_flag("--random-crops", random_crops, "crops at random offsets (default: from the start)");
  sinc_tools::add_epoch_options(app, p, exclude_pairs);
  if (const int code = sinc_tools::parse(app, argc, argv); code >= 0) return code;
  return sinc_tools::run("sinc-train-prior", [&]() {
    if (random_crops) p.crop_from_start = false;
    if (!exclude_pairs.empty()) p.exclude_pairs = sinc::content_pairs_read(exclude_pairs);
    sinc::Model model = sinc::Model::load(model_path);
    const sinc::Dataset data = sinc::dataset_load(data_path);
    const bool writer = p.parallel.rank == 0;  // the other ranks of a parallel job print nothing
    sinc::train_latent_prior(model, data, p, [&](int64_t step, double loss) {
      if (writer && step % 100 == 0)
        std::fprintf(stderr, "\rprior step %lld loss %.4f   ", static_cast<long long>(step), loss);
      return true;
    });
    if (!writer) return 0;
    std::fprintf(stderr, "\n");
    model.save(out_path);
    std::fprintf(stderr, "wrote %s (%lld parameters)\n", out_path.c_str(), static_cast<long long>(model.parameter_count()));
    return 0;
  });
}
