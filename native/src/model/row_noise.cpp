// Per-row training noise (row_noise.h).
#include "row_noise.h"

namespace sinc {
namespace detail {

namespace {
thread_local std::vector<at::Generator>* active_rows = nullptr;

// One draw per row from that row's generator, stacked: [rows, x.sizes()[1:]].
template <typename Draw>
torch::Tensor per_row(const torch::Tensor& x, Draw draw) {
  auto& rows = *active_rows;
  TORCH_CHECK(x.dim() >= 1 && x.size(0) == static_cast<int64_t>(rows.size()),
              "row noise: a tensor of ", x.size(0), " rows under a scope of ", rows.size());
  const auto shape = x.sizes().slice(1);
  std::vector<torch::Tensor> drawn;
  drawn.reserve(rows.size());
  for (auto& gen : rows) drawn.push_back(draw(shape, gen));
  return torch::stack(drawn).to(x.device());
}
}  // namespace

RowNoiseScope::RowNoiseScope(const std::vector<uint64_t>& row_seeds) : previous_(active_rows) {
  rows_.reserve(row_seeds.size());
  for (uint64_t s : row_seeds) rows_.push_back(at::detail::createCPUGenerator(s));
  active_rows = &rows_;
}

RowNoiseScope::~RowNoiseScope() { active_rows = previous_; }

torch::Tensor noise_dropout(const torch::Tensor& x, double p, bool training) {
  if (!active_rows || !training || p <= 0) return torch::dropout(x, p, training);
  auto keep = per_row(x, [&](c10::IntArrayRef shape, at::Generator& gen) {
    return torch::rand(shape, gen, torch::kFloat32) >= p;
  });
  return x * keep.to(x.dtype()) * (1.0 / (1.0 - p));
}

torch::Tensor noise_normal_like(const torch::Tensor& x) {
  if (!active_rows) return torch::randn_like(x);
  return per_row(x, [&](c10::IntArrayRef shape, at::Generator& gen) {
    return torch::randn(shape, gen, torch::kFloat32);
  }).to(x.dtype());
}

}  // namespace detail
}  // namespace sinc
