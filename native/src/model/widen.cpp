// Widening a trained VAE's feed-forward blocks without changing what it computes (Net2Net's
// function-preserving growth, in its simplest form): each layer's linear1 keeps its rows and
// gains new ones at a fresh initialisation, linear2 keeps its columns and gains zero ones, so the
// new hidden units add nothing until training moves them. Capacity can then be measured from a
// trained model instead of from scratch (the default took about 10 hours on one core).
#include "model_impl.h"
#include "sinc/error.h"

namespace sinc {

namespace {
bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}
}  // namespace

Model widen_feedforward(const Model& source, int ff_size, uint64_t seed) {
  const Model::Impl& src = source.impl();
  const int old_ff = src.config.ff_size;
  check(ff_size >= old_ff, "widen_feedforward: ff_size " + std::to_string(ff_size) + " is narrower than the model's " +
                               std::to_string(old_ff));
  ModelConfig config = src.config;
  config.ff_size = ff_size;
  config.prior_hidden = 0;  // a latent prior fits the VAE it was trained on: retrain it after
  Model wide(config, src.vectors, seed);
  Model::Impl& dst = wide.impl();
  dst.normalizer = src.normalizer;
  dst.vectors_checksum = src.vectors_checksum;
  dst.vectors_name = src.vectors_name;
  torch::NoGradGuard no_grad;
  auto from = src.vae->named_parameters();
  for (auto& p : dst.vae->named_parameters()) {
    const torch::Tensor* old = from.find(p.key());
    check(old != nullptr, "widen_feedforward: the model has no parameter '" + p.key() + "'");
    torch::Tensor& t = p.value();
    if (old->sizes() == t.sizes()) {
      t.copy_(*old);
    } else if (ends_with(p.key(), "linear1.weight") || ends_with(p.key(), "linear1.bias")) {
      t.narrow(0, 0, old_ff).copy_(*old);  // new rows keep their fresh initialisation
    } else if (ends_with(p.key(), "linear2.weight")) {
      t.zero_();
      t.narrow(1, 0, old_ff).copy_(*old);  // new columns zero: the new units add nothing yet
    } else {
      throw Error("widen_feedforward: parameter '" + p.key() + "' changes shape and is not a feed-forward weight");
    }
  }
  return wide;
}

}  // namespace sinc
