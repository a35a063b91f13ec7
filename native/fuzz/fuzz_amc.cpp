// ASF skeleton + AMC motion (HDM05 -> SMPL-22). Input: ASF bytes, a 0 byte, AMC bytes.
#include <cstring>

#include "fuzz_input.h"
#include "sinc/load.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const uint8_t* split = static_cast<const uint8_t*>(std::memchr(data, 0, size));
  const size_t asf_size = split ? static_cast<size_t>(split - data) : size;
  const std::string asf = sinc_fuzz::input_file(data, asf_size, ".asf");
  const size_t rest = split ? size - asf_size - 1 : 0;
  const std::string amc = sinc_fuzz::input_file(split ? split + 1 : data, rest, ".amc");
  sinc_fuzz::expect_clean([&] { sinc::load_amc_smpl(asf, amc, 20.0); });
  return 0;
}
