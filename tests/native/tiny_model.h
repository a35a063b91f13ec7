// The tiny model the native model tests train: a 21-word vector store, synthetic clips (one
// joint group oscillating, optionally walking), a small config and quick training parameters.
#pragma once
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "sinc/dataset.h"
#include "sinc/model.h"
#include "sinc/skeleton.h"
#include "sinc/word_vectors.h"

namespace sinc_test_tiny {

inline std::shared_ptr<const sinc::WordVectors> tiny_vectors() {
  static auto v = [] {
    std::vector<std::string> words = {"walk", "forward", "wave", "with", "the", "right", "hand", "raise",
                                      "left", "arm", "kick", "leg", "and", "at", "same", "time", "while",
                                      "waving", "walking", "a", "person"};
    std::mt19937_64 rng(7);
    std::normal_distribution<float> n(0.f, 0.5f);
    std::vector<float> vec(words.size() * sinc::WordVectors::kDim);
    for (auto& x : vec) x = n(rng);
    return std::make_shared<const sinc::WordVectors>(words, vec);
  }();
  return v;
}

// A clip: one joint group oscillating, optional forward walk of the root.
inline sinc::Clip synthetic_clip(const std::string& id, const std::string& text, int joint, double freq,
                                 bool walk, const std::string& split = "train") {
  sinc::Clip c;
  c.id = id;
  c.dataset = "synthetic";
  c.split = split;
  c.content = id;
  c.texts = {text};
  const int T = 40;
  c.motion = sinc::Motion(T, 20.0);
  for (int t = 0; t < T; ++t) {
    const double ph = 2 * M_PI * freq * t / 20.0;
    c.motion.set_rotation(t, 0, sinc::y_up_to_z_up());
    c.motion.set_axis_angle(t, joint, sinc::Vec3(0.8 * std::sin(ph), 0.2, 0.4 * std::cos(ph)));
    if (walk) {
      c.motion.set_axis_angle(t, 1, sinc::Vec3(0.5 * std::sin(ph), 0, 0));
      c.motion.set_axis_angle(t, 2, sinc::Vec3(-0.5 * std::sin(ph), 0, 0));
    }
    c.motion.set_translation(t, sinc::Vec3(walk ? 0.05 * t : 0.0, 0.0, 0.9 + 0.02 * std::sin(ph)));
  }
  return c;
}

inline sinc::Dataset tiny_dataset() {
  sinc::Dataset d;
  d.fps = 20.0;
  d.clips.push_back(synthetic_clip("walk", "walk forward", 4, 1.0, true));
  d.clips.push_back(synthetic_clip("wave-right", "wave with the right hand", 17, 2.0, false));
  d.clips.push_back(synthetic_clip("raise-left", "raise the left arm", 16, 0.5, false));
  d.clips.push_back(synthetic_clip("kick", "kick with the right leg", 5, 1.5, false));
  d.clips.push_back(synthetic_clip("wave-right-val", "wave with the right hand", 17, 2.0, false, "val"));
  return d;
}

inline sinc::ModelConfig tiny_config() {
  sinc::ModelConfig c = sinc::model_config_default();
  c.name = "tiny";
  c.latent_dim = 64;
  c.ff_size = 128;
  c.text_layers = c.motion_layers = c.decoder_layers = 2;
  c.max_frames = 100;
  return c;
}

inline sinc::TrainParams quick_train_params(const std::string& out_dir, int epochs) {
  sinc::TrainParams tp = sinc::train_params_default();
  tp.batch_size = 2;
  tp.log_every_steps = 0;
  tp.epochs = epochs;
  tp.out_dir = out_dir;
  return tp;
}

}  // namespace sinc_test_tiny
