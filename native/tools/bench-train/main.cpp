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
#include "../tool_cli.h"

int main(int argc, char** argv) {
  sinc::set_compute_threads(1);
  std::string config_name = "default";
  int frames = 100, batch = 32, steps = 5, words = 8;
  sinc::TrainParams objective = sinc::train_params_default();
  CLI::App app{"Training throughput (clips/s) of a config: forward + backward + AdamW step of the full SINC "
               "loss on random batches, one thread.", "sinc-bench-train"};
  app.add_option("--config", config_name, "default|reference|FILE")->capture_default_str();
  app.add_option("--frames", frames, "frames per clip")->check(CLI::Range(1, 10000))->capture_default_str();
  app.add_option("--batch", batch, "clips per batch")->check(CLI::Range(1, 4096))->capture_default_str();
  app.add_option("--steps", steps, "timed steps")->check(CLI::Range(1, 100000))->capture_default_str();
  app.add_option("--text-recon", objective.text_recon, "full|encoder|off|latent")->capture_default_str();
  app.add_option("--motion-latent", objective.motion_latent, "sample|mean")->capture_default_str();
  app.add_option("--geometric-weight", objective.geometric_weight, "W")->capture_default_str();
  if (const int code = sinc_tools::parse(app, argc, argv); code >= 0) return code;
  return sinc_tools::run("sinc-bench-train", [&]() {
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
  });
}
