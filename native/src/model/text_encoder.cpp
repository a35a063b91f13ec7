// Text encoder: frozen word vectors -> Linear(100 -> d) -> two learned distribution tokens
// -> transformer encoder with padding mask; outputs 0 and 1 are mu and logvar.
#include "model_impl.h"

namespace sinc {
namespace detail {

TextEncoderImpl::TextEncoderImpl(const ModelConfig& c)
    : positional_encoding(c.text_positional_encoding), dropout(c.dropout) {
  projection = register_module("projection", torch::nn::Linear(WordVectors::kDim, c.latent_dim));
  mu_token = register_parameter("mu_token", torch::randn({c.latent_dim}));
  logvar_token = register_parameter("logvar_token", torch::randn({c.latent_dim}));
  // Stands in for a text without any known word (after projection).
  unk_token = register_parameter("unk_token", torch::randn({c.latent_dim}));
  layers = register_module("layers", torch::nn::ModuleList());
  for (int i = 0; i < c.text_layers; ++i)
    layers->push_back(EncoderLayer(c.latent_dim, c.num_heads, c.ff_size, c.dropout));
}

Distribution TextEncoderImpl::forward(const torch::Tensor& words, const torch::Tensor& valid_in) {
  const int64_t d = mu_token.size(0);
  refresh_transposed(*this, transposed);  // inference only (no-op with grad mode on)
  auto x = linear_with(projection, words, transposed);  // [B,L,d]
  // Texts with no known word: slot 0 becomes <unk> and counts as valid.
  auto empty = valid_in.any(1).logical_not();  // [B]
  auto valid = valid_in.clone();
  if (empty.any().item<bool>()) {
    auto first = torch::zeros_like(valid);
    first.select(1, 0).fill_(true);
    auto unk_slot = first.logical_and(empty.unsqueeze(1));  // [B,L]
    x = torch::where(unk_slot.unsqueeze(-1), unk_token.view({1, 1, d}).expand_as(x), x);
    valid = valid.logical_or(unk_slot);
  }
  return encode_distribution(x, valid, mu_token, logvar_token, layers, positional_encoding, dropout,
                             is_training(), transposed);
}

}  // namespace detail
}  // namespace sinc
