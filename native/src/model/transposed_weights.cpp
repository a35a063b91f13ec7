// Inference copies of weights as [in, out] for products over a few rows (see model_impl.h).
#include "model_impl.h"

namespace sinc {
namespace detail {

const TransposedWeights kNoTransposedWeights;

namespace {
void refresh_one(const torch::Tensor& weight, TransposedWeights& t) {
  auto& copy = t[weight.unsafeGetTensorImpl()];
  if (copy.version == static_cast<int64_t>(weight._version()) && copy.weight_t.defined()) return;
  copy.weight_t = weight.detach().t().contiguous();
  copy.version = static_cast<int64_t>(weight._version());
}
}  // namespace

void refresh_transposed(const torch::nn::Module& module, TransposedWeights& t) {
  if (torch::GradMode::is_enabled()) return;  // a copy would cut the weight's gradient
  for (const auto& m : module.modules()) {
    if (const auto* l = m->as<torch::nn::LinearImpl>()) refresh_one(l->weight, t);
    if (const auto* a = m->as<AttentionImpl>()) refresh_one(a->in_proj_weight, t);
  }
}

torch::Tensor linear_t(const torch::Tensor& x, const torch::Tensor& weight, const torch::Tensor& bias,
                       const TransposedWeights& t) {
  if (!t.empty() && !torch::GradMode::is_enabled()) {
    const auto it = t.find(weight.unsafeGetTensorImpl());
    if (it != t.end() && it->second.version == static_cast<int64_t>(weight._version())) {
      if (x.dim() == 2) return torch::addmm(bias, x, it->second.weight_t);
      auto sizes = x.sizes().vec();
      sizes.back() = it->second.weight_t.size(1);
      return torch::addmm(bias, x.reshape({-1, x.size(-1)}), it->second.weight_t).view(sizes);
    }
  }
  return torch::linear(x, weight, bias);
}

torch::Tensor linear_with(const torch::nn::Linear& l, const torch::Tensor& x, const TransposedWeights& t) {
  return linear_t(x, l->weight, l->bias, t);
}

}  // namespace detail
}  // namespace sinc
