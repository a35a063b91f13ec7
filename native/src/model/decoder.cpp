// Motion decoder: one query per frame = sinusoidal positional encoding, memory = z (one
// token, as TEMOS/SINC) or K tokens made from z, transformer decoder, Linear(d -> 135 +
// contact outputs), padded frames set to 0.
#include "model_impl.h"
#include "row_noise.h"

namespace sinc {
namespace detail {

MotionDecoderImpl::MotionDecoderImpl(const ModelConfig& c) : dim(c.latent_dim), dropout(c.dropout) {
  layers = register_module("layers", torch::nn::ModuleList());
  for (int i = 0; i < c.decoder_layers; ++i)
    layers->push_back(DecoderLayer(c.latent_dim, c.num_heads, c.ff_size, c.dropout));
  final_layer = register_module("final_layer", torch::nn::Linear(c.latent_dim, kFeatureDim + c.contact_outputs));
  memory_tokens = c.memory_tokens;
  if (memory_tokens > 1) {
    // Small maps: every token starts near z, so the decoder starts near the one-token one (and a
    // grown checkpoint near its source); their differences let each frame's query tell them apart.
    memory_maps = register_module("memory_maps", torch::nn::Linear(c.latent_dim, memory_tokens * c.latent_dim));
    torch::NoGradGuard no_grad;
    torch::nn::init::normal_(memory_maps->weight, 0.0, 2.0 / c.latent_dim);
    torch::nn::init::zeros_(memory_maps->bias);
  }
}

torch::Tensor MotionDecoderImpl::memory_of(const torch::Tensor& z) {
  auto one = z.unsqueeze(1);
  if (memory_tokens == 1) return one;
  return one + memory_maps(z).view({z.size(0), memory_tokens, dim});
}

torch::Tensor MotionDecoderImpl::forward(const torch::Tensor& z, const torch::Tensor& valid, bool fast) {
  const int64_t B = z.size(0), T = valid.size(1);
  auto queries = sinusoidal_encoding(T, dim).to(z.device()).unsqueeze(0).expand({B, T, dim});
  auto x = noise_dropout(queries, dropout, is_training());
  auto memory = memory_of(z);
  for (auto& layer : *layers) x = layer->as<DecoderLayer>()->forward(x, valid, memory, fast);
  auto out = final_layer(x);
  return out * valid.unsqueeze(-1).to(out.dtype());
}

torch::Tensor MotionDecoderImpl::forward_cached(const torch::Tensor& z, int64_t frames) {
  TORCH_CHECK(!is_training(), "forward_cached needs eval mode");
  const int64_t B = z.size(0);
  auto memory = memory_of(z);
  torch::Tensor first;
  {
    std::lock_guard<std::mutex> lock(cache_mutex);
    auto it = first_block_cache.find(frames);
    if (it == first_block_cache.end() || it->second.device() != z.device()) {
      auto pe = sinusoidal_encoding(frames, dim).to(z.device()).unsqueeze(0);
      auto block = (*layers)[0]->as<DecoderLayer>()->self_block(pe, torch::Tensor());
      it = first_block_cache.insert_or_assign(frames, block.squeeze(0)).first;
    }
    first = it->second;
  }
  auto x = (*layers)[0]->as<DecoderLayer>()->rest(first.unsqueeze(0).expand({B, frames, dim}), memory, true);
  for (size_t i = 1; i < layers->size(); ++i)
    x = (*layers)[i]->as<DecoderLayer>()->forward(x, torch::Tensor(), memory, true);
  return final_layer(x);
}

void MotionDecoderImpl::clear_cache() {
  std::lock_guard<std::mutex> lock(cache_mutex);
  first_block_cache.clear();
}

}  // namespace detail
}  // namespace sinc
