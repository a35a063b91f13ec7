// BVH reader and the retargeting that follows it (any skeleton -> SMPL-22).
#include "fuzz_input.h"
#include "sinc/load.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = sinc_fuzz::input_file(data, size, ".bvh");
  sinc_fuzz::expect_clean([&] { sinc::load_bvh_smpl(path, 20.0); });
  return 0;
}
