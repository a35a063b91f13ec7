// Compute threads of the model code: LibTorch's intra-op pool and the BLAS library under it.
// OpenBLAS (Debian's LibTorch uses it) keeps a thread pool of its own that at::set_num_threads
// does not touch; on a CPU that is busy with anything else (Blender, a training) its spinning
// threads made one 5 s sample 10x slower (docs/RESULTS.md, inference latency).
#pragma once

namespace sinc {

// Sets both pools to n threads (n >= 1); a BLAS without a thread control is left alone.
void set_compute_threads(int n);

}  // namespace sinc
