// The latent prior's DDIM sampling on plain copies of its weights (see model_impl.h): BLAS
// products (OpenBLAS picks its AVX kernels at run time; Eigen's own products would be built
// for the portable baseline, SSE2, and were slower than LibTorch's), Eigen for the rest.
#include <Eigen/Core>
#include <cmath>

#include "model_impl.h"

extern "C" void sgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
                       const float* alpha, const float* a, const int* lda, const float* b, const int* ldb,
                       const float* beta, float* c, const int* ldc);

namespace sinc {
namespace detail {

namespace {
using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Columns = Eigen::MatrixXf;  // one column per row of the batch
constexpr float kLayerNormEps = 1e-5f;  // torch::nn::LayerNorm's default

struct Dense {
  RowMatrix weight;  // [out, in], as torch::nn::Linear keeps it
  Eigen::VectorXf bias;
};

Eigen::VectorXf vector_of(const torch::Tensor& t) {
  auto c = t.detach().to(torch::kCPU, torch::kFloat32).contiguous();
  return Eigen::Map<const Eigen::VectorXf>(c.data_ptr<float>(), c.numel());
}

Dense dense_of(const torch::nn::Linear& l) {
  auto w = l->weight.detach().to(torch::kCPU, torch::kFloat32).contiguous();
  Dense d;
  d.weight = Eigen::Map<const RowMatrix>(w.data_ptr<float>(), w.size(0), w.size(1));
  d.bias = vector_of(l->bias);
  return d;
}

// W x + b for every column of x. Row-major W [out, in] is column-major W^T with leading
// dimension `in`, so BLAS computes (W^T)^T x.
Columns apply(const Dense& d, const Columns& x) {
  const int out = static_cast<int>(d.weight.rows()), in = static_cast<int>(d.weight.cols());
  const int n = static_cast<int>(x.cols());
  Columns y = d.bias.replicate(1, n);
  const float one = 1.0f;
  sgemm_("T", "N", &out, &n, &in, &one, d.weight.data(), &in, x.data(), &in, &one, y.data(), &out);
  return y;
}

void silu(Columns& x) { x = x.array() / (1.0f + (-x.array()).exp()); }

Columns layer_norm(const Columns& x) {
  Columns y(x.rows(), x.cols());
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    const float mean = x.col(c).mean();
    const float var = (x.col(c).array() - mean).square().mean();  // biased, as LayerNorm
    y.col(c) = (x.col(c).array() - mean) / std::sqrt(var + kLayerNormEps);
  }
  return y;
}

Columns columns_of(const torch::Tensor& rows) {  // [B, n] tensor -> n x B
  auto c = rows.detach().to(torch::kCPU, torch::kFloat32).contiguous();
  return Eigen::Map<const RowMatrix>(c.data_ptr<float>(), c.size(0), c.size(1)).transpose();
}
}  // namespace

struct PriorSampler {
  struct Block {
    Dense modulation, fc1, fc2;
  };
  Dense input, time1, time2, condition, output;
  std::vector<Block> blocks;
  Eigen::VectorXf out_norm_weight, out_norm_bias, null_text, z_mean, z_std;
  RowMatrix time_table;     // [steps, 128]
  std::vector<double> ab;   // prior_alpha_bar(), once per sampler instead of once per call
  int64_t hidden = 0, dim = 0;
};

std::shared_ptr<const PriorSampler> make_prior_sampler(const LatentPriorImpl& p) {
  auto s = std::make_shared<PriorSampler>();
  s->input = dense_of(p.input);
  s->time1 = dense_of(p.time1);
  s->time2 = dense_of(p.time2);
  s->condition = dense_of(p.condition);
  s->output = dense_of(p.output);
  for (const auto& b : *p.blocks) {
    const auto* block = b->as<PriorBlockImpl>();
    s->blocks.push_back({dense_of(block->modulation), dense_of(block->fc1), dense_of(block->fc2)});
  }
  s->out_norm_weight = vector_of(p.out_norm->weight);
  s->out_norm_bias = vector_of(p.out_norm->bias);
  s->null_text = vector_of(p.null_text);
  s->z_mean = vector_of(p.z_mean);
  s->z_std = vector_of(p.z_std);
  auto table = p.time_table.to(torch::kFloat32).contiguous();
  s->time_table = Eigen::Map<const RowMatrix>(table.data_ptr<float>(), table.size(0), table.size(1));
  s->ab = prior_alpha_bar();
  s->hidden = p.input->weight.size(0);
  s->dim = p.dim;
  return s;
}

torch::Tensor prior_sample_fast(const PriorSampler& s, const torch::Tensor& noise, const torch::Tensor& text,
                                const torch::Tensor& length, int steps, double guidance) {
  const int64_t B = noise.size(0), h = s.hidden;
  // Conditional columns 0..B-1, unconditional B..2B-1 (as sample()'s rows).
  const Columns text_columns = columns_of(text), length_columns = columns_of(length);
  Columns condition_in(text_columns.rows() + 1, 2 * B);
  for (int64_t c = 0; c < B; ++c) {
    condition_in.col(c) << text_columns.col(c), length_columns(0, c);
    condition_in.col(B + c) << s.null_text, length_columns(0, c);
  }
  const Columns condition = apply(s.condition, condition_in);
  const std::vector<double>& ab = s.ab;
  Columns x = columns_of(noise), x0;
  for (const auto& [k, k_prev] : ddim_schedule(steps)) {
    Columns step = s.time_table.row(k).transpose();
    step = apply(s.time1, step);
    silu(step);
    step = apply(s.time2, step);
    Columns act = condition;
    act.colwise() += step.col(0);
    silu(act);
    const Columns in = apply(s.input, x);
    Columns hid(h, 2 * B);
    hid << in, in;
    for (const auto& block : s.blocks) {
      const Columns ss = apply(block.modulation, act);  // rows 0..h-1 scale, h..2h-1 shift
      Columns u = layer_norm(hid).array() * (1.0f + ss.topRows(h).array()) + ss.bottomRows(h).array();
      u = apply(block.fc1, u);
      silu(u);
      hid += apply(block.fc2, u);
    }
    Columns normed = layer_norm(hid);
    normed = (normed.array().colwise() * s.out_norm_weight.array()).colwise() + s.out_norm_bias.array();
    const Columns v2 = apply(s.output, normed);
    const Columns v = v2.rightCols(B) + static_cast<float>(guidance) * (v2.leftCols(B) - v2.rightCols(B));
    const float a = static_cast<float>(std::sqrt(ab[k])), b = static_cast<float>(std::sqrt(1 - ab[k]));
    x0 = (a * x - b * v).cwiseMax(-kPriorX0Clamp).cwiseMin(kPriorX0Clamp);
    if (k_prev < 0) break;
    const Columns eps = (x - a * x0) / b;
    x = static_cast<float>(std::sqrt(ab[k_prev])) * x0 + static_cast<float>(std::sqrt(1 - ab[k_prev])) * eps;
  }
  const Columns z = (x0.array().colwise() * s.z_std.array()).colwise() + s.z_mean.array();
  const RowMatrix rows = z.transpose();
  return torch::from_blob(const_cast<float*>(rows.data()), {B, s.dim}, torch::kFloat32).clone();
}

}  // namespace detail
}  // namespace sinc
