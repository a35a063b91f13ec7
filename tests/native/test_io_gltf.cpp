// glTF reader: node world positions of a hand-made animated file (LINEAR rotation slerped, STEP
// translation), clear errors on bad files; the Quaternius library retargeted to SMPL (sitting
// down ends seated, falling ends on the floor).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "sinc/dataset_labels.h"
#include "sinc/error.h"
#include "sinc/io_gltf.h"
#include "sinc/load.h"
#include "test_support.h"

using namespace sinc;
namespace fs = std::filesystem;

namespace {

// root (node 0) with a child 1 m up its Y (node 1); the root turns 0 -> 90 deg about Z over 1 s
// (LINEAR) and jumps 2 m along X at t = 1 (STEP).
std::string write_fixture() {
  const float times[2] = {0.0f, 1.0f};
  const float s = static_cast<float>(std::sqrt(0.5));
  const float rotations[8] = {0, 0, 0, 1, 0, 0, s, s};
  const float moves[6] = {0, 0, 0, 2, 0, 0};
  const fs::path dir = sinc_test::scratch_dir("gltf");
  {
    std::ofstream bin(dir / "anim.bin", std::ios::binary);
    bin.write(reinterpret_cast<const char*>(times), sizeof times);
    bin.write(reinterpret_cast<const char*>(rotations), sizeof rotations);
    bin.write(reinterpret_cast<const char*>(moves), sizeof moves);
  }
  const std::string gltf = R"({
  "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"name": "root", "children": [1]}, {"name": "tip", "translation": [0, 1, 0]}],
  "buffers": [{"uri": "anim.bin", "byteLength": 64}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 8}, {"buffer": 0, "byteOffset": 8, "byteLength": 32},
                  {"buffer": 0, "byteOffset": 40, "byteLength": 24}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0], "max": [1]},
                {"bufferView": 1, "componentType": 5126, "count": 2, "type": "VEC4"},
                {"bufferView": 2, "componentType": 5126, "count": 2, "type": "VEC3"}],
  "animations": [{"name": "turn", "samplers": [{"input": 0, "output": 1, "interpolation": "LINEAR"},
                                               {"input": 0, "output": 2, "interpolation": "STEP"}],
                  "channels": [{"sampler": 0, "target": {"node": 0, "path": "rotation"}},
                               {"sampler": 1, "target": {"node": 0, "path": "translation"}}]}]})";
  return sinc_test::write_scratch_text("gltf", "anim.gltf", gltf);
}

std::string cache() {
  const char* env = std::getenv("SINC_DATA_CACHE");
  return env && *env ? env : SINC_SOURCE_DIR "/build/data-cache";
}

}  // namespace

TEST(IoGltf, NodePositionsOfAHandMadeAnimation) {
  const std::string path = write_fixture();
  EXPECT_EQ(gltf_animation_names(path), std::vector<std::string>{"turn"});
  const SourceMotion sm = read_gltf_animation(path, "turn", 4.0);
  ASSERT_EQ(sm.frames, 5);  // 1 s at 4 fps, both ends
  const int tip = sm.skeleton.index("tip");
  ASSERT_EQ(sm.skeleton.parents[tip], sm.skeleton.index("root"));
  EXPECT_NEAR((sm.at(0, tip) - Vec3(0, 1, 0)).norm(), 0, 1e-6);
  const double h = std::sqrt(0.5);
  EXPECT_NEAR((sm.at(2, tip) - Vec3(-h, h, 0)).norm(), 0, 1e-6);  // slerped halfway: 45 deg
  EXPECT_NEAR((sm.at(4, tip) - Vec3(2 - 1, 0, 0)).norm(), 0, 1e-6);  // 90 deg, and the STEP move at t = 1
  EXPECT_NEAR(sm.at(3, 0).x(), 0.0, 1e-9);  // STEP holds until its key
}

TEST(IoGltf, BadFilesAreClearErrors) {
  const std::string path = write_fixture();
  try {
    read_gltf_animation(path, "jump");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no animation named 'jump'"), std::string::npos);
  }
  EXPECT_THROW(gltf_animation_names(sinc_test::write_scratch_text("gltf", "bad.gltf", "{\"asset\": ")), Error);
  EXPECT_THROW(gltf_animation_names("/nonexistent.gltf"), Error);
  // a buffer shorter than its views
  std::ofstream(sinc_test::scratch_dir("gltf") / "anim.bin", std::ios::binary | std::ios::trunc) << "short";
  EXPECT_THROW(read_gltf_animation(path, "turn"), Error);
}

TEST(IoGltfReal, QuaterniusRetargetsAndSittingEndsSeated) {
  fs::path file;
  const fs::path root = fs::path(cache()) / "quaternius-ual";
  if (fs::is_directory(root))
    for (const auto& e : fs::recursive_directory_iterator(root))
      if (e.path().extension() == ".gltf") file = e.path();
  if (file.empty()) GTEST_SKIP() << "quaternius-ual not unpacked in " << cache();
  int included = 0;
  for (const std::string& anim : gltf_animation_names(file.string())) {
    EXPECT_NO_THROW(quaternius_labels(anim)) << anim;
    if (!quaternius_included(anim)) continue;
    ++included;
    const Motion m = load_gltf_smpl(file.string(), anim, 20.0);
    EXPECT_GE(m.frames(), 2) << anim;
  }
  EXPECT_GE(included, 30);
  const Motion sit = load_gltf_smpl(file.string(), "Sitting_Enter", 20.0);
  EXPECT_GT(sit.translation(0).z() - sit.translation(sit.frames() - 1).z(), 0.25);  // the pelvis sinks onto a seat
  const Motion fall = load_gltf_smpl(file.string(), "Death01", 20.0);
  EXPECT_LT(fall.translation(fall.frames() - 1).z(), 0.3);  // ends on the floor
  EXPECT_GT(fall.translation(0).z(), 0.8);
}
