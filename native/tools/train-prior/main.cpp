// sinc-train-prior: trains the latent diffusion prior of a trained model (its VAE frozen) and
// writes the model with the prior (model/latent_prior.cpp).
//   sinc-train-prior --model IN.sinc --data DATASET --out OUT.sinc [--log FILE.jsonl]
//                    [--hidden 512] [--blocks 3] [--passes 8] [--steps 20000] [--batch-size 256]
//                    [--learning-rate 1e-3] [--p-unconditional 0.1] [--sample-steps 16] [--guidance 2]
//                    [--max-crop-seconds 5] [--random-crops] [--p-synthetic 0.5]
//                    [--exclude-pairs FILE] [--focus LABEL[:K],... --focus-repeat K] [--content-floor N]
//                    [--augment-locomotion] [--loop-gaits SECONDS] [--straight-jogs] [--max-minutes M] [--seed S]
#include <ATen/Parallel.h>

#include <cstdio>

#include "sinc/dataset.h"
#include "sinc/error.h"
#include "sinc/eval.h"
#include "sinc/log.h"
#include "sinc/model.h"
#include "sinc/threads.h"
#include "../tool_args.h"

int main(int argc, char** argv) {
  sinc::set_compute_threads(1);  // DESIGN §4: one intra-op thread is fastest on this machine
  sinc::log_set_callback([](sinc::LogLevel level, const std::string& msg) {
    if (level >= sinc::SINC_LOG_INFO) std::fprintf(stderr, "%s\n", msg.c_str());
  });
  try {
    sinc::PriorTrainParams p;
    std::string model_path, data_path, out_path;
    for (sinc_tools::Args args(argc, argv); args.next();) {
      const std::string a = args.flag();
      if (a == "--model") model_path = args.value();
      else if (a == "--data") data_path = args.value();
      else if (a == "--out") out_path = args.value();
      else if (a == "--log") p.log_path = args.value();
      else if (a == "--hidden") p.hidden = static_cast<int>(args.number());
      else if (a == "--blocks") p.blocks = static_cast<int>(args.number());
      else if (a == "--passes") p.passes = static_cast<int>(args.number());
      else if (a == "--steps") p.steps = static_cast<int>(args.number());
      else if (a == "--batch-size") p.batch_size = static_cast<int>(args.number());
      else if (a == "--learning-rate") p.learning_rate = args.number();
      else if (a == "--p-unconditional") p.p_unconditional = args.number();
      else if (a == "--sample-steps") p.sample_steps = static_cast<int>(args.number());
      else if (a == "--guidance") p.guidance = args.number();
      else if (a == "--max-crop-seconds") p.max_crop_seconds = args.number();
      else if (a == "--random-crops") p.crop_from_start = false;
      else if (a == "--p-synthetic") p.p_synthetic = args.number();
      else if (a == "--random-compose") p.random_compose = true;
      else if (a == "--exclude-pairs") p.exclude_pairs = sinc::content_pairs_read(args.value());
      else if (a == "--focus") p.focus_contents = sinc_tools::split_commas(args.value());
      else if (a == "--focus-repeat") p.focus_repeat = static_cast<int>(args.number());
      else if (a == "--content-floor") p.content_floor = static_cast<int>(args.number());
      else if (a == "--augment-locomotion") p.augment_locomotion = true;
      else if (a == "--loop-gaits") p.loop_gaits_seconds = args.number();
      else if (a == "--straight-jogs") p.straight_jogs = true;
      else if (a == "--max-minutes") p.max_minutes = args.number();
      else if (a == "--seed") p.seed = static_cast<uint64_t>(args.number());
      else if (a == "-h" || a == "--help") {
        std::printf("usage: sinc-train-prior --model IN.sinc --data DATASET --out OUT.sinc [--log FILE.jsonl]\n"
                    "  [--hidden 512] [--blocks 3] [--passes 8] [--steps 20000] [--batch-size 256] [--learning-rate 1e-3]\n"
                    "  [--p-unconditional 0.1] [--sample-steps 16] [--guidance 2] [--max-crop-seconds 5] [--random-crops]\n"
                    "  [--p-synthetic 0.5] [--random-compose] [--exclude-pairs FILE] [--focus LABEL[:K],... --focus-repeat K] [--content-floor N]\n"
                    "  [--augment-locomotion] [--loop-gaits SECONDS] [--max-minutes M] [--seed S]\n");
        return 0;
      } else throw sinc::Error("unknown argument '" + a + "'");
    }
    if (model_path.empty() || data_path.empty() || out_path.empty())
      throw sinc::Error("--model, --data and --out are required");
    sinc::Model model = sinc::Model::load(model_path);
    const sinc::Dataset data = sinc::dataset_load(data_path);
    sinc::train_latent_prior(model, data, p, [](int64_t step, double loss) {
      if (step % 100 == 0) std::fprintf(stderr, "\rprior step %lld loss %.4f   ", static_cast<long long>(step), loss);
      return true;
    });
    std::fprintf(stderr, "\n");
    model.save(out_path);
    std::fprintf(stderr, "wrote %s (%lld parameters)\n", out_path.c_str(), static_cast<long long>(model.parameter_count()));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sinc-train-prior: error: %s\n", e.what());
    return 2;
  }
}
