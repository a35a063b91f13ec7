#include "sinc/paths.h"

#include <cstdlib>
#include <sys/stat.h>

#ifndef SINC_DEFAULT_MODELS_DIR
#define SINC_DEFAULT_MODELS_DIR ""
#endif

namespace sinc {

std::string models_dir() {
  const char* env = std::getenv("SINC_MODELS_DIR");
  if (env && *env) return env;
  return SINC_DEFAULT_MODELS_DIR;
}

bool file_exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

}  // namespace sinc
