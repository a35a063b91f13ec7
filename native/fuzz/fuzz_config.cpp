// Model config text ("key value" lines), as --config FILE and checkpoint headers read it.
#include "fuzz_input.h"
#include "sinc/model.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  sinc_fuzz::expect_clean([&] { (void)sinc::model_config_from_text(text, "fuzz config"); });
  return 0;
}
