// sinc-bench-train: training throughput (clips/s) of a config: forward + backward + AdamW step
// of the full SINC loss on random batches, one thread.
//   sinc-bench-train [--config default|reference|FILE] [--frames 100] [--batch 32] [--steps 5]
//                    [--text-recon full|encoder|off|latent] [--motion-latent sample|mean] [--geometric-weight W]
#include <ATen/Parallel.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "../../src/model/model_impl.h"  // private: times the raw training step
#include "sinc/error.h"
#include "sinc/foot_contact.h"
#include "sinc/model.h"
#include "sinc/threads.h"

int main(int argc, char** argv) {
  sinc::set_compute_threads(1);
  try {
    std::string config_name = "default";
    int frames = 100, batch = 32, steps = 5, words = 8;
    sinc::TrainParams objective = sinc::train_params_default();
    for (int i = 1; i + 1 < argc; i += 2) {
      std::string a = argv[i];
      if (a == "--config") config_name = argv[i + 1];
      else if (a == "--frames") frames = std::atoi(argv[i + 1]);
      else if (a == "--batch") batch = std::atoi(argv[i + 1]);
      else if (a == "--steps") steps = std::atoi(argv[i + 1]);
      else if (a == "--text-recon") objective.text_recon = argv[i + 1];
      else if (a == "--motion-latent") objective.motion_latent = argv[i + 1];
      else if (a == "--geometric-weight") objective.geometric_weight = std::atof(argv[i + 1]);
      else throw sinc::Error("unknown argument '" + a + "'");
    }
    sinc::train_params_validate(objective);
    sinc::ModelConfig c = sinc::model_config_by_name(config_name);
    torch::manual_seed(0);
    sinc::detail::Vae vae(c);
    vae->train();
    torch::optim::AdamW opt(vae->parameters(), torch::optim::AdamWOptions(3e-4));
    sinc::detail::Batch b;
    b.features = torch::randn({batch, frames, sinc::kFeatureDim});
    b.valid = torch::ones({batch, frames}, torch::kBool);
    b.words = torch::randn({batch, words, sinc::WordVectors::kDim});
    b.word_valid = torch::ones({batch, words}, torch::kBool);
    b.contacts = torch::zeros({batch, frames, sinc::kNumContacts});
    sinc::Normalizer unit;
    unit.mean.assign(sinc::kFeatureDim, 0.f);
    unit.std.assign(sinc::kFeatureDim, 1.f);
    const auto geometry = sinc::detail::geometry_make(unit, c.fps, torch::kCPU);
    auto settings = sinc::detail::loss_settings_from(objective);
    settings.geometry = &geometry;
    int64_t params = 0;
    for (auto& p : vae->parameters()) params += p.numel();
    double total = 0;
    for (int s = 0; s <= steps; ++s) {
      auto t0 = std::chrono::steady_clock::now();
      opt.zero_grad();
      auto out = sinc::detail::compute_loss(*vae, b, c10::nullopt, settings);
      out.total.backward();
      opt.step();
      double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (s > 0) total += dt;  // step 0 is warm-up
    }
    std::printf("config %s: d %d ff %d layers %d/%d/%d, %lld params, batch %d x %d frames, text-recon %s, "
                "motion-latent %s, geometric %g: %.3f s/step, %.1f clips/s\n",
                c.name.c_str(), c.latent_dim, c.ff_size, c.text_layers, c.motion_layers, c.decoder_layers,
                static_cast<long long>(params), batch, frames, objective.text_recon.c_str(),
                objective.motion_latent.c_str(), objective.geometric_weight, total / steps, batch * steps / total);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sinc-bench-train: error: %s\n", e.what());
    return 1;
  }
}
