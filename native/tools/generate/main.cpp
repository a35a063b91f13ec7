// sinc-generate: text -> motion(s) with a trained model, written as AMASS-style .npz.
//   sinc-generate [--model M] "walk in a circle" "wave with the right hand" [--seconds 5]
//                 [--samples 3] [--seed 0] [--mean] [--method sinc|compose|single] [--allow-unknown]
//                 --out out.npz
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
#include "../tool_args.h"

namespace {
void usage() {
  std::fprintf(stderr,
               "usage: sinc-generate [--model M] ACTION [ACTION ...] [--seconds S] [--samples N]\n"
               "         [--seed S] [--mean] [--method sinc|compose|single] [--allow-unknown] --out out.npz\n"
               "  max %.0f s, max %d samples; default model: <models dir>/default/model.sinc\n",
               sinc::kMaxGenerateSeconds, sinc::kMaxGenerateSamples);
}
}  // namespace

int main(int argc, char** argv) {
  sinc::set_compute_threads(1);
  sinc::log_set_callback([](sinc::LogLevel level, const std::string& msg) {
    if (level >= sinc::SINC_LOG_WARN) std::fprintf(stderr, "%s\n", msg.c_str());
  });
  try {
    sinc::GenerateParams p = sinc::generate_params_default();
    std::string model_path = sinc::models_dir() + "/default/model.sinc", out;
    for (sinc_tools::Args args(argc, argv); args.next();) {
      const std::string a = args.flag();
      if (a == "--model") model_path = args.value();
      else if (a == "--seconds") p.seconds = args.number();
      else if (a == "--samples") p.samples = static_cast<int>(args.number());
      else if (a == "--seed") p.seed = static_cast<uint64_t>(args.number());
      else if (a == "--mean") p.mean = true;
      else if (a == "--method") p.method = sinc::generate_method_from_name(args.value());
      else if (a == "--out") out = args.value();
      else if (a == "--allow-unknown") p.allow_unknown = true;
      else if (a == "-h" || a == "--help") { usage(); return 0; }
      else if (a.size() > 1 && a[0] == '-' && a[1] == '-') { usage(); throw sinc::Error("unknown option '" + a + "'"); }
      else p.actions.push_back(a);
    }
    if (out.empty()) { usage(); throw sinc::Error("--out is required"); }
    if (p.actions.empty()) { usage(); throw sinc::Error("no action text given"); }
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
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sinc-generate: error: %s\n", e.what());
    return 1;
  }
}
