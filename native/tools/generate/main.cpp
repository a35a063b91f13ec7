// sinc-generate: text -> motion(s) with a trained model, written as AMASS-style .npz.
//   sinc-generate [--model M] "walk in a circle" "wave with the right hand" [--seconds 5]
//                 [--samples 3] [--seed 0] [--mean] [--method sinc|compose|single] [--allow-unknown]
//                 --out out.npz   (options: --help)
// One sample goes to exactly --out; several go to <stem>_<i>.npz (i from 0).
#include <ATen/Parallel.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "sinc/error.h"
#include "sinc/io_npz.h"
#include "sinc/log.h"
#include "sinc/model.h"
#include "sinc/threads.h"
#include "sinc/paths.h"
#include "../tool_cli.h"

int main(int argc, char** argv) {
  sinc::set_compute_threads(1);
  sinc::log_set_callback([](sinc::LogLevel level, const std::string& msg) {
    if (level >= sinc::SINC_LOG_WARN) std::fprintf(stderr, "%s\n", msg.c_str());
  });
  sinc::GenerateParams p = sinc::generate_params_default();
  std::string model_path = sinc::models_dir() + "/default/model.sinc", out, method;
  CLI::App app{"Text -> motion(s) with a trained model, written as AMASS-style .npz. One sample goes to "
               "exactly --out; several go to <stem>_<i>.npz (i from 0).", "sinc-generate"};
  app.add_option("actions", p.actions, "ACTION texts, done at the same time")->required();
  app.add_option("--model", model_path, "model file")->capture_default_str();
  app.add_option("--seconds", p.seconds, "S")->capture_default_str();
  app.add_option("--samples", p.samples, "N")->capture_default_str();
  app.add_option("--seed", p.seed, "S")->capture_default_str();
  app.add_flag("--mean", p.mean, "decode the latent mean (no sampling)");
  app.add_option("--method", method, "sinc|compose|single");
  app.add_flag("--allow-unknown", p.allow_unknown, "skip words outside the vocabulary instead of failing");
  app.add_option("--out", out, "out.npz")->required();
  if (const int code = sinc_tools::parse(app, argc, argv); code >= 0) return code;
  return sinc_tools::run("sinc-generate", [&]() {
    if (!method.empty()) p.method = sinc::generate_method_from_name(method);
    sinc::Model model = sinc::Model::load(model_path);
    auto motions = model.generate(p);
    for (const auto& action : p.actions) {
      std::string list;
      for (const auto& w : model.unknown_words(action)) list += (list.empty() ? "" : ", ") + w;
      if (!list.empty()) std::fprintf(stderr, "sinc-generate: warning: text '%s': unknown words skipped: %s\n",
                                      action.c_str(), list.c_str());
    }
    std::string stem = out, ext = ".npz";
    if (stem.size() > 4 && stem.compare(stem.size() - 4, 4, ".npz") == 0) stem.resize(stem.size() - 4);
    for (size_t i = 0; i < motions.size(); ++i) {
      std::string path = motions.size() == 1 ? out : stem + "_" + std::to_string(i) + ext;
      sinc::save_npz(motions[i], path);
      std::printf("%s\n", path.c_str());
    }
    return 0;
  });
}
