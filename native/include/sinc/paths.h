// Where shipped artefacts live (default model, word-vector store).
#pragma once
#include <string>

namespace sinc {

// $SINC_MODELS_DIR if set, else the source tree's models/ folder (compile-time).
std::string models_dir();
bool file_exists(const std::string& path);

}  // namespace sinc
