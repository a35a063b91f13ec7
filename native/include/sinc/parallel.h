// Data-parallel training (sinc-train, sinc-train-prior) over torch.distributed's c10d process
// groups (Gloo on CPU): which rank this process is and where the ranks meet. The tools read
// torchrun's environment (RANK, WORLD_SIZE, LOCAL_RANK, MASTER_ADDR, MASTER_PORT) into it, so
// cluster launchers (torchrun, srun) start them unchanged.
//
// Every rank trains on its shard of each global batch (batch_size clips per rank, as in PyTorch's
// DistributedDataParallel); gradients are averaged before every optimiser step, so N ranks
// follow the trajectory of one process with batch N x batch_size. Rank 0 writes checkpoints
// and logs.
#pragma once
#include <string>

namespace sinc {

struct ParallelParams {
  int world_size = 1;                     // ranks in the job (1: one process, no process group)
  int rank = 0;                           // this process, in [0, world_size)
  int local_rank = 0;                     // this process on its machine (the CUDA device it uses)
  std::string master_addr = "127.0.0.1";  // rank 0's host: the rendezvous store
  int master_port = 29500;
  // A rendezvous or a collective (one all-reduce of a step) waiting longer than this fails with an
  // error naming it; a rank that dies is noticed at once (its connections close).
  double timeout_s = 120;
};

// Throws sinc::Error naming the field (e.g. RANK >= WORLD_SIZE, a port outside 1-65535).
void parallel_params_validate(const ParallelParams& p);

}  // namespace sinc
