// Shared by the fuzz targets: the input as a file (the readers take paths), and the rule
// every target checks: bad input may only raise sinc::Error, with a non-empty message.
// Anything else (a crash, a sanitizer report, another exception type, an empty message)
// is a finding.
#pragma once
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "sinc/error.h"

namespace sinc_fuzz {

// Writes the bytes to a per-process file in /dev/shm (RAM) and returns its path.
inline std::string input_file(const uint8_t* data, size_t size, const std::string& ext) {
  const std::string path = "/dev/shm/sinc-fuzz-" + std::to_string(getpid()) + ext;
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path;
}

// Runs the reader; a sinc::Error is the accepted outcome for bad input.
template <typename F>
void expect_clean(F&& read) {
  try {
    read();
  } catch (const sinc::Error& e) {
    if (std::string(e.what()).empty()) {
      std::fprintf(stderr, "finding: sinc::Error with an empty message\n");
      std::abort();
    }
  }
}

}  // namespace sinc_fuzz
