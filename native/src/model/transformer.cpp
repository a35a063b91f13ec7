// Attention and post-LN transformer layers (GELU), written out so the decoder can apply the
// exact inference speed-ups of DESIGN §4 (single-key cross-attention, cached first block).
#include <cmath>

#include "model_impl.h"
#include "row_noise.h"

namespace sinc {
namespace detail {

AttentionImpl::AttentionImpl(int64_t dim_, int64_t heads_, double dropout_)
    : dim(dim_), heads(heads_), dropout(dropout_) {
  TORCH_CHECK(dim % heads == 0, "latent_dim must be divisible by num_heads");
  in_proj_weight = register_parameter("in_proj_weight", torch::empty({3 * dim, dim}));
  in_proj_bias = register_parameter("in_proj_bias", torch::zeros({3 * dim}));
  out_proj = register_module("out_proj", torch::nn::Linear(dim, dim));
  torch::nn::init::xavier_uniform_(in_proj_weight);  // as nn.MultiheadAttention
  torch::nn::init::zeros_(out_proj->bias);
}

torch::Tensor AttentionImpl::forward(const torch::Tensor& query, const torch::Tensor& memory,
                                     const torch::Tensor& key_valid, const TransposedWeights& t) {
  const int64_t B = query.size(0), Tq = query.size(1), Tk = memory.size(1), hd = dim / heads;
  auto w = in_proj_weight.chunk(3, 0);
  auto b = in_proj_bias.chunk(3, 0);
  torch::Tensor q, k, v;
  if (query.is_same(memory)) {
    auto qkv = linear_t(query, in_proj_weight, in_proj_bias, t).chunk(3, -1);
    q = qkv[0]; k = qkv[1]; v = qkv[2];
  } else {
    q = torch::linear(query, w[0], b[0]);
    k = torch::linear(memory, w[1], b[1]);
    v = torch::linear(memory, w[2], b[2]);
  }
  q = q.view({B, Tq, heads, hd}).transpose(1, 2);
  k = k.view({B, Tk, heads, hd}).transpose(1, 2);
  v = v.view({B, Tk, heads, hd}).transpose(1, 2);
  auto scores = torch::matmul(q, k.transpose(-2, -1)) / std::sqrt(static_cast<double>(hd));
  if (key_valid.defined())
    scores = scores.masked_fill(key_valid.logical_not().view({B, 1, 1, Tk}),
                                -std::numeric_limits<float>::infinity());
  auto attn = torch::softmax(scores, -1);
  attn = noise_dropout(attn, dropout, is_training());
  auto out = torch::matmul(attn, v).transpose(1, 2).reshape({B, Tq, dim});
  return linear_with(out_proj, out, t);
}

torch::Tensor AttentionImpl::single_key(const torch::Tensor& memory, int64_t frames) {
  auto w = in_proj_weight.chunk(3, 0);
  auto b = in_proj_bias.chunk(3, 0);
  auto v = torch::linear(memory, w[2], b[2]);  // [B,d]
  if (!is_training() || dropout <= 0) return out_proj(v).unsqueeze(1);  // [B,1,d], broadcasts
  // Training: attention dropout on the single weight 1 drops whole heads per query frame, as
  // the full computation does.
  const int64_t B = memory.size(0), hd = dim / heads;
  auto keep = noise_dropout(torch::ones({B, frames, heads, 1}, memory.options()), dropout, true);
  auto per_frame = (v.view({B, 1, heads, hd}) * keep).view({B, frames, dim});
  return out_proj(per_frame);
}

EncoderLayerImpl::EncoderLayerImpl(int64_t dim, int64_t heads, int64_t ff, double dropout_)
    : dropout(dropout_) {
  self_attn = register_module("self_attn", Attention(dim, heads, dropout));
  linear1 = register_module("linear1", torch::nn::Linear(dim, ff));
  linear2 = register_module("linear2", torch::nn::Linear(ff, dim));
  norm1 = register_module("norm1", torch::nn::LayerNorm(torch::nn::LayerNormOptions({dim})));
  norm2 = register_module("norm2", torch::nn::LayerNorm(torch::nn::LayerNormOptions({dim})));
}

torch::Tensor EncoderLayerImpl::forward(torch::Tensor x, const torch::Tensor& valid, const TransposedWeights& t) {
  const bool train = is_training();
  x = norm1(x + noise_dropout(self_attn->forward(x, x, valid, t), dropout, train));
  auto h = linear_with(linear2, noise_dropout(torch::gelu(linear_with(linear1, x, t)), dropout, train), t);
  return norm2(x + noise_dropout(h, dropout, train));
}

Distribution encode_distribution(torch::Tensor x, const torch::Tensor& valid, const torch::Tensor& mu_token,
                                 const torch::Tensor& logvar_token, torch::nn::ModuleList& layers,
                                 bool positional, double dropout, bool training, const TransposedWeights& t) {
  const int64_t B = x.size(0), d = mu_token.size(0);
  auto tokens = torch::stack({mu_token, logvar_token}).unsqueeze(0).expand({B, 2, d});
  x = torch::cat({tokens, x}, 1);
  if (positional) {
    x = x + sinusoidal_encoding(x.size(1), d).to(x.device()).unsqueeze(0);
    x = noise_dropout(x, dropout, training);
  }
  auto full_valid = torch::cat({torch::ones({B, 2}, valid.options()), valid}, 1);
  for (auto& layer : *layers) x = layer->as<EncoderLayer>()->forward(x, full_valid, t);
  return {x.select(1, 0), x.select(1, 1)};
}

DecoderLayerImpl::DecoderLayerImpl(int64_t dim, int64_t heads, int64_t ff, double dropout_)
    : dropout(dropout_) {
  self_attn = register_module("self_attn", Attention(dim, heads, dropout));
  cross_attn = register_module("cross_attn", Attention(dim, heads, dropout));
  linear1 = register_module("linear1", torch::nn::Linear(dim, ff));
  linear2 = register_module("linear2", torch::nn::Linear(ff, dim));
  norm1 = register_module("norm1", torch::nn::LayerNorm(torch::nn::LayerNormOptions({dim})));
  norm2 = register_module("norm2", torch::nn::LayerNorm(torch::nn::LayerNormOptions({dim})));
  norm3 = register_module("norm3", torch::nn::LayerNorm(torch::nn::LayerNormOptions({dim})));
}

torch::Tensor DecoderLayerImpl::self_block(const torch::Tensor& x, const torch::Tensor& valid) {
  return norm1(x + noise_dropout(self_attn(x, x, valid), dropout, is_training()));
}

torch::Tensor DecoderLayerImpl::rest(torch::Tensor x, const torch::Tensor& memory, bool fast) {
  const bool train = is_training();
  torch::Tensor cross;
  if (fast && memory.size(1) == 1)
    cross = cross_attn->single_key(memory.squeeze(1), x.size(1));
  else
    cross = cross_attn(x, memory, torch::Tensor());
  x = norm2(x + noise_dropout(cross, dropout, train));
  auto h = linear2(noise_dropout(torch::gelu(linear1(x)), dropout, train));
  return norm3(x + noise_dropout(h, dropout, train));
}

torch::Tensor DecoderLayerImpl::forward(torch::Tensor x, const torch::Tensor& valid,
                                        const torch::Tensor& memory, bool fast) {
  return rest(self_block(x, valid), memory, fast);
}

}  // namespace detail
}  // namespace sinc
