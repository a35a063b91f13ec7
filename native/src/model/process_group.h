// A c10d process group (Gloo) over the ranks of a data-parallel job (sinc/parallel.h):
// rendezvous through a TCP store at master_addr:master_port (rank 0 serves it), all-reduces
// with a timeout, and errors that name what failed and which rank saw it. Every rank must make
// the same calls in the same order (the trainers do: the same code over the same flags, checked).
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "model_impl.h"
#include "sinc/parallel.h"

namespace sinc {
namespace detail {

class ProcessGroup final : public BatchReduce {
 public:
  // who: the caller, first word of its errors ("train", "train_latent_prior"). Throws
  // sinc::Error when the ranks do not meet within the timeout.
  ProcessGroup(const ParallelParams& params, std::string who);
  ~ProcessGroup() override;
  int rank() const { return params_.rank; }
  int world_size() const override { return params_.world_size; }

  torch::Tensor sum(const torch::Tensor& local) const override;  // over every rank (a copy)
  void sum_in_place(torch::Tensor& t) const;
  void max_in_place(torch::Tensor& t) const;  // elementwise maximum over every rank
  // Throws on every rank when the ranks disagree on `value` (a hash of what `what` names).
  void check_same(const std::string& what, uint64_t value) const;
  // Rank 0's values of `tensors` (e.g. freshly initialised weights) copied into every rank's.
  void broadcast_from_rank0(const std::vector<torch::Tensor>& tensors) const;
  // Averages the gradients of `params` over the ranks in one all-reduce, with `extra` (a 1-D
  // float tensor of per-rank values, e.g. loss terms; averaged too) appended.
  void average_gradients(const std::vector<torch::Tensor>& params, torch::Tensor& extra) const;

 private:
  struct Impl;
  ParallelParams params_;
  std::string who_;
  std::unique_ptr<Impl> impl_;
  [[noreturn]] void fail(const std::string& what, const std::exception& e) const;
};

// What ranks compare before they train: FNV-1a of a text (flags, configs), of clips' ids and
// lengths (their data), of tensors' sums (weights read from files).
uint64_t text_hash(const std::string& text);
uint64_t clips_fingerprint(const std::vector<const Clip*>& clips);
uint64_t weights_fingerprint(const std::vector<torch::Tensor>& tensors);

}  // namespace detail
}  // namespace sinc
