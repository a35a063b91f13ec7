#include "sinc/threads.h"

#include <ATen/Parallel.h>
#include <dlfcn.h>

#include "sinc/error.h"

namespace sinc {

void set_compute_threads(int n) {
  check(n >= 1 && n <= 256, "threads: must be in [1, 256], got " + std::to_string(n));
  at::set_num_threads(n);
  // Looked up at run time: the symbol exists only when the BLAS in the process is OpenBLAS.
  using SetThreads = void (*)(int);
  if (auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) set(n);
}

}  // namespace sinc
