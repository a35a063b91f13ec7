// DeepMimic reader: forward kinematics of a small hand-made character (root, a spherical and a
// revolute joint, an ankle), uniform resampling of frames with their own durations, clear errors
// on bad files; and every clip of the real archive retargeted to SMPL.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "sinc/dataset_labels.h"
#include "sinc/error.h"
#include "sinc/io_deepmimic.h"
#include "sinc/load.h"
#include "test_support.h"

using namespace sinc;
namespace fs = std::filesystem;

namespace {

const char* kCharacter = R"({"Skeleton": {"Joints": [
  {"ID": 0, "Name": "root", "Type": "none", "Parent": -1, "AttachX": 0, "AttachY": 0, "AttachZ": 0},
  {"ID": 1, "Name": "hip", "Type": "spherical", "Parent": 0, "AttachX": 0, "AttachY": 0, "AttachZ": 0.1},
  {"ID": 2, "Name": "knee", "Type": "revolute", "Parent": 1, "AttachX": 0, "AttachY": -0.4, "AttachZ": 0},
  {"ID": 3, "Name": "right_ankle", "Type": "spherical", "Parent": 2, "AttachX": 0, "AttachY": -0.4, "AttachZ": 0}]}})";

std::string character_file() { return sinc_test::write_scratch_text("deepmimic", "character.txt", kCharacter); }

// A frame: duration, root at (0, 1, 0) turned `yaw` about Y, hip identity, knee `bend`, ankle identity.
std::string frame(double duration, double yaw, double bend) {
  const double w = std::cos(yaw / 2), y = std::sin(yaw / 2);
  return "[" + std::to_string(duration) + ", 0, 1, 0, " + std::to_string(w) + ", 0, " + std::to_string(y) +
         ", 0, 1, 0, 0, 0, " + std::to_string(bend) + ", 1, 0, 0, 0]";
}

std::string cache() {
  const char* env = std::getenv("SINC_DATA_CACHE");
  return env && *env ? env : SINC_SOURCE_DIR "/build/data-cache";
}

}  // namespace

TEST(IoDeepMimic, ForwardKinematicsOfAHandMadeCharacter) {
  const DeepMimicCharacter c = read_deepmimic_character(character_file());
  ASSERT_EQ(c.names.size(), 4u);
  EXPECT_EQ(c.dofs_per_frame(), 7 + 4 + 1 + 4);
  const std::string clip = sinc_test::write_scratch_text(
      "deepmimic", "clip.txt", "{\"Loop\": \"none\", \"Frames\": [" + frame(0.5, 0, 0) + ", " + frame(0.5, 0, M_PI / 2) + "]}");
  const SourceMotion sm = read_deepmimic(clip, c, 10.0);
  EXPECT_EQ(sm.frames, 6);  // 0.5 s at 10 fps, both ends
  const int knee = sm.skeleton.index("knee"), ankle = sm.skeleton.index("right_ankle"),
            toe = sm.skeleton.index("right_ankle/toe");
  ASSERT_GE(toe, 0);
  EXPECT_EQ(sm.skeleton.parents[toe], ankle);
  // frame 0: the leg hangs straight down from the hip at z = 0.1
  EXPECT_NEAR((sm.at(0, knee) - Vec3(0, 0.6, 0.1)).norm(), 0, 1e-9);
  EXPECT_NEAR((sm.at(0, ankle) - Vec3(0, 0.2, 0.1)).norm(), 0, 1e-9);
  EXPECT_NEAR((sm.at(0, toe) - Vec3(0.12, 0.15, 0.1)).norm(), 0, 1e-9);
  // last frame: the knee bent 90 deg about Z swings the shin to +X
  EXPECT_NEAR((sm.at(5, ankle) - Vec3(0.4, 0.6, 0.1)).norm(), 0, 1e-5);  // (6 printed digits of pi / 2)
  // halfway: positions interpolated between the two frames
  EXPECT_NEAR((sm.at(3, ankle) - 0.4 * sm.at(0, ankle) - 0.6 * sm.at(5, ankle)).norm(), 0, 1e-9);
}

TEST(IoDeepMimic, BadFilesAreClearErrors) {
  const DeepMimicCharacter c = read_deepmimic_character(character_file());
  auto error_of = [&](const std::string& text) {
    try {
      read_deepmimic(sinc_test::write_scratch_text("deepmimic", "bad.txt", text), c);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(error_of("{\"Frames\": [").find("not valid JSON"), std::string::npos);
  EXPECT_NE(error_of("{\"Loop\": 1}").find("no Frames"), std::string::npos);
  EXPECT_NE(error_of("{\"Frames\": [" + frame(0.1, 0, 0) + "]}").find("at least 2 frames"), std::string::npos);
  EXPECT_NE(error_of("{\"Frames\": [" + frame(0.1, 0, 0) + ", [0.1, 1, 2]]}").find("frame 1: expected 17"), std::string::npos);
  EXPECT_NE(error_of("{\"Frames\": [" + frame(0, 0, 0) + ", " + frame(0, 0, 0) + "]}").find("duration"), std::string::npos);
  EXPECT_NE(error_of("{\"Frames\": [[0.1, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0], " + frame(0.1, 0, 0) + "]}")
                .find("zero quaternion"), std::string::npos);
  EXPECT_THROW(read_deepmimic_character(sinc_test::write_scratch_text("deepmimic", "c.txt", "{\"Skeleton\": {}}")), Error);
  EXPECT_THROW(read_deepmimic_character(sinc_test::write_scratch_text(
                   "deepmimic", "c2.txt", R"({"Skeleton": {"Joints": [{"ID": 0, "Name": "root", "Type": "none", "Parent": -1,
                   "AttachX": 0, "AttachY": 0, "AttachZ": 0}, {"ID": 1, "Name": "x", "Type": "prismatic", "Parent": 0,
                   "AttachX": 0, "AttachY": 0, "AttachZ": 0}]}})")), Error);
  EXPECT_THROW(read_deepmimic("/nonexistent/clip.txt", c), Error);
}

TEST(IoDeepMimicReal, EveryClipRetargetsToAStandingSmplBody) {
  const fs::path root = fs::path(cache()) / "deepmimic";
  if (!fs::is_directory(root)) GTEST_SKIP() << "deepmimic archive not unpacked in " << cache();
  fs::path motions, character;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.path().filename() == "motions") motions = e.path();
    if (e.path().filename() == "humanoid3d.txt") character = e.path();
  }
  ASSERT_FALSE(motions.empty() || character.empty());
  int clips = 0;
  for (const auto& e : fs::directory_iterator(motions)) {
    const std::string stem = e.path().stem().string();
    const Motion m = load_deepmimic_smpl(e.path().string(), character.string(), 20.0);
    EXPECT_GE(m.frames(), 10) << stem;
    EXPECT_NO_THROW(deepmimic_labels(stem.substr(std::string("humanoid3d_").size()))) << stem;
    if (stem == "humanoid3d_walk" || stem == "humanoid3d_run" || stem == "humanoid3d_punch") {
      // upright clips: the pelvis stays at a standing height (SMPL scale: ~0.9 m over the floor)
      const double z = m.translation(0).z();
      EXPECT_GT(z, 0.7) << stem;
      EXPECT_LT(z, 1.2) << stem;
    }
    ++clips;
  }
  EXPECT_EQ(clips, 20);
}
