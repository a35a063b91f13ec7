// npz (zip of .npy arrays, stored or deflated) -> Motion.
#include "fuzz_input.h"
#include "sinc/io_npz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = sinc_fuzz::input_file(data, size, ".npz");
  sinc_fuzz::expect_clean([&] { sinc::load_npz(path); });
  return 0;
}
