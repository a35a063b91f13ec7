// Motion encoder: Linear(135 -> d), two learned distribution tokens, sinusoidal positional
// encoding over the whole sequence, transformer encoder with padding mask.
#include "model_impl.h"

namespace sinc {
namespace detail {

MotionEncoderImpl::MotionEncoderImpl(const ModelConfig& c) : dropout(c.dropout) {
  embedding = register_module("embedding", torch::nn::Linear(kFeatureDim, c.latent_dim));
  mu_token = register_parameter("mu_token", torch::randn({c.latent_dim}));
  logvar_token = register_parameter("logvar_token", torch::randn({c.latent_dim}));
  layers = register_module("layers", torch::nn::ModuleList());
  for (int i = 0; i < c.motion_layers; ++i)
    layers->push_back(EncoderLayer(c.latent_dim, c.num_heads, c.ff_size, c.dropout));
}

Distribution MotionEncoderImpl::forward(const torch::Tensor& features, const torch::Tensor& valid) {
  return encode_distribution(embedding(features), valid, mu_token, logvar_token, layers, true, dropout,
                             is_training());
}

}  // namespace detail
}  // namespace sinc
