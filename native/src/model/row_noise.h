// Training noise drawn clip by clip. Each row of a batch has its own generator, seeded from the
// step and the clip's place in the whole (global) batch, so a clip's dropout masks and posterior
// sample do not depend on which clips share its batch: data-parallel ranks, each with a shard,
// draw exactly what one process with the whole batch draws (TrainParams::parallel).
// While a RowNoiseScope is active on this thread, noise_dropout and noise_normal_like draw row by
// row; outside one (generation, validation, the prior) they are torch::dropout and randn.
#pragma once
#include <torch/torch.h>

#include <cstdint>
#include <vector>

namespace sinc {
namespace detail {

class RowNoiseScope {
 public:
  explicit RowNoiseScope(const std::vector<uint64_t>& row_seeds);  // one seed per batch row
  ~RowNoiseScope();
  RowNoiseScope(const RowNoiseScope&) = delete;
  RowNoiseScope& operator=(const RowNoiseScope&) = delete;

 private:
  std::vector<at::Generator> rows_;
  std::vector<at::Generator>* previous_;
};

// torch::dropout(x, p, training); x's first dimension must be the scope's rows when one is active.
torch::Tensor noise_dropout(const torch::Tensor& x, double p, bool training);
// Standard-normal noise shaped like x (randn_like outside a scope).
torch::Tensor noise_normal_like(const torch::Tensor& x);

}  // namespace detail
}  // namespace sinc
