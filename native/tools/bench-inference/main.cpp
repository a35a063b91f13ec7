// sinc-bench-inference: latency of text -> motion (5 s) for 1 and 8 samples on one thread,
// reference decoding against the exact speed-ups (single-key cross-attention + cached first
// self-attention block), in the same run.
//   sinc-bench-inference [--model M] [--config default|reference] [--repeats N] [--seconds S]
// Without a model file, a randomly initialised model of the config is timed (same cost).
#include <ATen/Parallel.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "sinc/error.h"
#include "sinc/model.h"
#include "sinc/threads.h"
#include "sinc/paths.h"
#include "../tool_cli.h"

int main(int argc, char** argv) {
  sinc::set_compute_threads(1);
  std::string model_path = sinc::models_dir() + "/default/model.sinc", config_name;
  int repeats = 20;
  double seconds = 5.0;
  CLI::App app{"Latency of text -> motion for 1 and 8 samples on one thread, reference decoding against the "
               "exact speed-ups, in the same run. Without a model file, a random model of the config is timed.",
               "sinc-bench-inference"};
  app.add_option("--model", model_path, "M.sinc")->capture_default_str();
  app.add_option("--config", config_name, "default|reference: time a random-weight model of this config");
  app.add_option("--repeats", repeats, "N (median reported)")->check(CLI::Range(1, 100000))->capture_default_str();
  app.add_option("--seconds", seconds, "S of motion")->check(CLI::Range(0.1, 60.0))->capture_default_str();
  if (const int code = sinc_tools::parse(app, argc, argv); code >= 0) return code;
  return sinc_tools::run("sinc-bench-inference", [&]() {
    std::unique_ptr<sinc::Model> model;
    if (config_name.empty() && sinc::file_exists(model_path)) {
      model = std::make_unique<sinc::Model>(sinc::Model::load(model_path));
      std::printf("model %s\n", model_path.c_str());
    } else {
      auto cfg = config_name == "reference" ? sinc::model_config_reference() : sinc::model_config_default();
      model = std::make_unique<sinc::Model>(cfg, sinc::WordVectors::load(sinc::WordVectors::default_path()));
      sinc::Normalizer n;
      n.mean.assign(sinc::kFeatureDim, 0.f);
      n.std.assign(sinc::kFeatureDim, 1.f);
      model->set_normalizer(n);
      std::printf("random-weight model, config %s\n", cfg.name.c_str());
    }
    const auto& c = model->config();
    std::printf("d %d, ff %d, layers %d/%d/%d, %lld parameters, %.0f fps, %.1f s, 1 thread, %d repeats (median)\n",
                c.latent_dim, c.ff_size, c.text_layers, c.motion_layers, c.decoder_layers,
                static_cast<long long>(model->parameter_count()), c.fps, seconds, repeats);
    std::printf("%-8s %-13s %14s %14s %9s\n", "samples", "", "reference", "fast", "speed-up");
    for (int samples : {1, 8}) {
      // Reference and fast runs alternate, so load from other processes hits both alike.
      sinc::GenerateParams p[2];
      std::vector<double> ms[2];
      for (int fast = 0; fast < 2; ++fast) {
        p[fast] = sinc::generate_params_default();
        p[fast].actions = {"walk in a circle", "wave with the right hand"};
        p[fast].seconds = seconds;
        p[fast].samples = samples;
        p[fast].fast = fast == 1;
        model->generate(p[fast]);  // warm-up (fills the first-block cache for the fast path)
      }
      for (int r = 0; r < repeats; ++r)
        for (int fast = 0; fast < 2; ++fast) {
          auto t0 = std::chrono::steady_clock::now();
          model->generate(p[fast]);
          ms[fast].push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        }
      double med[2], best[2];
      for (int k = 0; k < 2; ++k) {
        std::sort(ms[k].begin(), ms[k].end());
        med[k] = ms[k][ms[k].size() / 2];
        best[k] = ms[k][0];
      }
      std::printf("%-8d %-13s %8.2f ms med %8.2f ms med %8.2fx\n", samples, "text->motion", med[0], med[1], med[0] / med[1]);
      std::printf("%-8s %-13s %8.2f ms min %8.2f ms min %8.2fx\n", "", "", best[0], best[1], best[0] / best[1]);
      // The decoder alone (z -> motion), where the speed-ups apply.
      std::vector<float> z(static_cast<size_t>(samples) * c.latent_dim, 0.1f);
      const int frames = static_cast<int>(seconds * c.fps + 0.5);
      for (int k = 0; k < 2; ++k) ms[k].clear();
      for (int r = 0; r < repeats; ++r)
        for (int fast = 0; fast < 2; ++fast) {
          auto t0 = std::chrono::steady_clock::now();
          model->decode(z, frames, fast == 1);
          ms[fast].push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        }
      for (int k = 0; k < 2; ++k) {
        std::sort(ms[k].begin(), ms[k].end());
        med[k] = ms[k][ms[k].size() / 2];
        best[k] = ms[k][0];
      }
      std::printf("%-8s %-13s %8.2f ms med %8.2f ms med %8.2fx\n", "", "decode only", med[0], med[1], med[0] / med[1]);
      std::printf("%-8s %-13s %8.2f ms min %8.2f ms min %8.2fx\n", "", "", best[0], best[1], best[0] / best[1]);
    }
    return 0;
  });
}
