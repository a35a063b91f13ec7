// Model checkpoints ("SINCMODL" files), through Model::load as users call it. The input is
// the file without its last 16 bytes: the harness appends the FNV-1a checksum and end marker,
// so mutations reach the header and tensor parsing instead of stopping at the checksum.
#include <cstring>
#include <memory>
#include <vector>

#include "fuzz_input.h"
#include "sinc/model.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const auto vectors = std::make_shared<const sinc::WordVectors>(
      std::vector<std::string>{"walk"}, std::vector<float>(sinc::WordVectors::kDim, 0.1f));
  std::vector<uint8_t> file(data, data + size);
  uint64_t h = 1469598103934665603ull;  // as native/src/model/checkpoint.cpp
  for (uint8_t b : file) { h ^= b; h *= 1099511628211ull; }
  file.resize(size + 8);
  std::memcpy(file.data() + size, &h, 8);
  file.insert(file.end(), {'S', 'I', 'N', 'C', 'E', 'N', 'D', '.'});
  const std::string path = sinc_fuzz::input_file(file.data(), file.size(), ".sinc");
  sinc_fuzz::expect_clean([&] { sinc::Model::load(path, vectors); });
  return 0;
}
