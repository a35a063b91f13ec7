// Sinusoidal positional encoding, as TEMOS's PositionalEncoding (sin on even, cos on odd dims).
#include <cmath>

#include "model_impl.h"

namespace sinc {
namespace detail {

torch::Tensor sinusoidal_encoding(int64_t length, int64_t dim) {
  auto position = torch::arange(length, torch::kFloat32).unsqueeze(1);
  auto div_term = torch::exp(torch::arange(0, dim, 2, torch::kFloat32) * (-std::log(10000.0) / dim));
  auto pe = torch::zeros({length, dim});
  pe.index_put_({torch::indexing::Slice(), torch::indexing::Slice(0, torch::indexing::None, 2)},
                torch::sin(position * div_term));
  pe.index_put_({torch::indexing::Slice(), torch::indexing::Slice(1, torch::indexing::None, 2)},
                torch::cos(position * div_term).narrow(1, 0, dim / 2));
  return pe;
}

}  // namespace detail
}  // namespace sinc
