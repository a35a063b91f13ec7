// The text side: tokenizer, gerunds and action joining, the labeler's phrase rules (over an
// empty word-vector store, so no model files are needed).
#include <memory>
#include <string>
#include <vector>

#include "fuzz_input.h"
#include "sinc/labeler.h"
#include "sinc/text.h"
#include "sinc/word_vectors.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const sinc::Labeler labeler(std::make_shared<const sinc::WordVectors>(
      std::vector<std::string>{"walk"}, std::vector<float>(sinc::WordVectors::kDim, 0.1f)));
  const std::string text(reinterpret_cast<const char*>(data), size);
  sinc_fuzz::expect_clean([&] {
    (void)sinc::WordVectors::tokenize(text);
    (void)sinc::gerund_phrase(text);
    (void)sinc::join_actions({text, text}, sinc::TEXT_AT_THE_SAME_TIME);
    (void)labeler.parts(text);
  });
  return 0;
}
