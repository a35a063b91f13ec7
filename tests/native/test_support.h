// Helpers shared by the native tests: errors that name their problem, random poses, a per-process scratch folder and fixture files in it, the
// shipped word-vector store, and the rows of the labeler's evaluation sets.
#pragma once
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sinc/error.h"
#include "sinc/motion.h"
#include "sinc/word_vectors.h"

namespace sinc_test {

// f() throws sinc::Error whose message contains every piece.
template <class F>
void expect_error_with(F f, std::initializer_list<std::string> pieces) {
  try {
    f();
    ADD_FAILURE() << "no sinc::Error thrown";
  } catch (const sinc::Error& e) {
    const std::string what = e.what();
    for (const std::string& p : pieces) EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
  }
}

// Every joint at a random axis-angle (normal, `sigma` rad per component), a random root
// translation about 0.9 m up, 20 fps.
inline sinc::Motion random_pose_motion(int frames, int joints, uint64_t seed, double sigma = 0.6) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, sigma);
  sinc::Motion m(frames, 20.0, joints);
  for (int t = 0; t < frames; ++t) {
    for (int j = 0; j < joints; ++j) m.set_axis_angle(t, j, sinc::Vec3(n(rng), n(rng), n(rng)));
    m.set_translation(t, sinc::Vec3(n(rng), n(rng), 0.9 + 0.1 * n(rng)));
  }
  return m;
}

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

// models/word-vectors-100d.bin, loaded once; null when the checkout has none.
inline std::shared_ptr<const sinc::WordVectors> shipped_word_vectors() {
  static const std::shared_ptr<const sinc::WordVectors> v = []() -> std::shared_ptr<const sinc::WordVectors> {
    const std::string path = std::string(SINC_SOURCE_DIR) + "/models/word-vectors-100d.bin";
    if (!std::ifstream(path)) return nullptr;
    return sinc::WordVectors::load(path);
  }();
  return v;
}

// The tab-separated cells of each data row of tests/data/<name> (comments and the header row
// skipped): phrase, six parts (y / n / s), split[, source]. Empty when the file is missing.
inline std::vector<std::vector<std::string>> labeler_eval_rows(const std::string& name) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(std::string(SINC_SOURCE_DIR) + "/tests/data/" + name);
  bool header = false;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) { header = true; continue; }
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, '\t');) f.push_back(c);
    rows.push_back(f);
  }
  return rows;
}

}  // namespace sinc_test
