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
  const int64_t B = features.size(0), d = mu_token.size(0);
  auto x = embedding(features);
  auto tokens = torch::stack({mu_token, logvar_token}).unsqueeze(0).expand({B, 2, d});
  x = torch::cat({tokens, x}, 1);
  x = x + sinusoidal_encoding(x.size(1), d).to(x.device()).unsqueeze(0);
  x = torch::dropout(x, dropout, is_training());
  auto full_valid = torch::cat({torch::ones({B, 2}, valid.options()), valid}, 1);
  for (auto& layer : *layers) x = layer->as<EncoderLayer>()->forward(x, full_valid);
  return {x.select(1, 0), x.select(1, 1)};
}

}  // namespace detail
}  // namespace sinc
