// Helpers shared by the native tests: a per-process scratch folder and fixture files in it.
#pragma once
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace sinc_test {

// <tmp>/sinc_<prefix>_<pid>, created on first use.
inline std::filesystem::path scratch_dir(const std::string& prefix) {
  const auto d = std::filesystem::temp_directory_path() / ("sinc_" + prefix + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

// Writes text to scratch_dir(prefix)/name and returns the path.
inline std::string write_scratch_text(const std::string& prefix, const std::string& name, const std::string& text) {
  const auto p = scratch_dir(prefix) / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

}  // namespace sinc_test
