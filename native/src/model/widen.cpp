// Growing a trained VAE without changing what it computes (Net2Net's function-preserving
// growth, in its simplest form). Widening the feed-forward blocks: each layer's linear1 keeps its rows and
// gains new ones at a fresh initialisation, linear2 keeps its columns and gains zero ones, so the
// new hidden units add nothing until training moves them. Capacity can then be measured from a
// trained model instead of from scratch (the default took about 10 hours on one core). More
// decoder memory tokens: each starts as z plus a small map of z (the decoder's initialisation).
#include "model_impl.h"
#include "sinc/error.h"
#include "sinc/strings.h"

namespace sinc {

Model grow_model(const Model& source, int ff_size, int memory_tokens, uint64_t seed) {
  const Model::Impl& src = source.impl();
  const int old_ff = src.config.ff_size, old_tokens = src.config.memory_tokens;
  check(ff_size >= old_ff, "grow_model: ff_size " + std::to_string(ff_size) + " is narrower than the model's " +
                               std::to_string(old_ff));
  check(memory_tokens == old_tokens || old_tokens == 1,
        "grow_model: memory tokens grow from a one-token model only (this one has " + std::to_string(old_tokens) + ")");
  ModelConfig config = src.config;
  config.ff_size = ff_size;
  config.memory_tokens = memory_tokens;
  config.prior_hidden = 0;  // a latent prior fits the VAE it was trained on: retrain it after
  Model grown(config, src.vectors, seed);
  Model::Impl& dst = grown.impl();
  dst.normalizer = src.normalizer;
  dst.vectors_checksum = src.vectors_checksum;
  dst.vectors_name = src.vectors_name;
  torch::NoGradGuard no_grad;
  auto from = src.vae->named_parameters();
  for (auto& p : dst.vae->named_parameters()) {
    const torch::Tensor* old = from.find(p.key());
    if (old == nullptr && p.key().find("memory_maps") != std::string::npos) continue;  // new: its small init
    check(old != nullptr, "grow_model: the model has no parameter '" + p.key() + "'");
    torch::Tensor& t = p.value();
    if (old->sizes() == t.sizes()) {
      t.copy_(*old);
    } else if (ends_with(p.key(), "linear1.weight") || ends_with(p.key(), "linear1.bias")) {
      t.narrow(0, 0, old_ff).copy_(*old);  // new rows keep their fresh initialisation
    } else if (ends_with(p.key(), "linear2.weight")) {
      t.zero_();
      t.narrow(1, 0, old_ff).copy_(*old);  // new columns zero: the new units add nothing yet
    } else {
      throw Error("grow_model: parameter '" + p.key() + "' changes shape and is not a feed-forward weight");
    }
  }
  return grown;
}

}  // namespace sinc
