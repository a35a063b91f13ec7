// PNG encoder (signature, chunk CRCs, exact pixels after decoding) and strips (size, where
// the figure's colours land, the raw-source strip of a real HDM05 clip, bad arguments).
#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sinc/error.h"
#include "sinc/io_amc.h"
#include "sinc/render.h"
#include "sinc/skeleton.h"

namespace fs = std::filesystem;

namespace {

fs::path scratch_dir() {
  fs::path d = fs::temp_directory_path() / ("sinc_test_render_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}
std::string scratch(const std::string& name) { return (scratch_dir() / name).string(); }

uint32_t be32(const std::string& b, size_t at) {
  return (uint32_t(uint8_t(b[at])) << 24) | (uint32_t(uint8_t(b[at + 1])) << 16) | (uint32_t(uint8_t(b[at + 2])) << 8) |
         uint32_t(uint8_t(b[at + 3]));
}

struct Png {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  const unsigned char* at(int x, int y) const { return &rgb[(size_t(y) * width + x) * 3]; }
};

// Decodes the subset our encoder writes (8-bit RGB, filter 0), checking every CRC.
Png decode_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  const std::string b = s.str();
  Png png;
  EXPECT_GE(b.size(), 8u);
  EXPECT_EQ(b.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  std::string idat;
  bool ended = false;
  for (size_t at = 8; at + 12 <= b.size();) {
    const uint32_t len = be32(b, at);
    const std::string type = b.substr(at + 4, 4);
    EXPECT_LE(at + 12 + len, b.size());
    const uint32_t crc = uint32_t(crc32(0, reinterpret_cast<const Bytef*>(b.data() + at + 4), len + 4));
    EXPECT_EQ(crc, be32(b, at + 8 + len)) << "bad CRC in chunk " << type;
    if (type == "IHDR") {
      png.width = int(be32(b, at + 8));
      png.height = int(be32(b, at + 12));
      EXPECT_EQ(uint8_t(b[at + 16]), 8);  // bit depth
      EXPECT_EQ(uint8_t(b[at + 17]), 2);  // RGB
    } else if (type == "IDAT") {
      idat += b.substr(at + 8, len);
    } else if (type == "IEND") {
      ended = true;
    }
    at += 12 + len;
  }
  EXPECT_TRUE(ended);
  const size_t stride = size_t(png.width) * 3 + 1;
  std::string raw(stride * png.height, '\0');
  uLongf raw_len = raw.size();
  EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(&raw[0]), &raw_len, reinterpret_cast<const Bytef*>(idat.data()), idat.size()), Z_OK);
  EXPECT_EQ(raw_len, raw.size());
  png.rgb.resize(size_t(png.width) * png.height * 3);
  for (int y = 0; y < png.height; ++y) {
    EXPECT_EQ(raw[y * stride], '\0');
    std::memcpy(&png.rgb[size_t(y) * png.width * 3], &raw[y * stride + 1], size_t(png.width) * 3);
  }
  return png;
}

// SMPL rest pose standing in the Z-up world (AMASS root rotation), pelvis 0.95 m up,
// walking 1 m along -Y over the clip (the way a rest-pose SMPL body faces).
sinc::Motion standing_motion(int frames) {
  sinc::Motion m(frames, 20.0);
  for (int t = 0; t < frames; ++t) {
    m.set_rotation(t, 0, sinc::y_up_to_z_up());
    m.set_translation(t, sinc::Vec3(0, -1.0 * t / std::max(1, frames - 1), 0.95));
  }
  return m;
}

bool is_colour(const unsigned char* p, unsigned hex) {
  return p[0] == ((hex >> 16) & 0xff) && p[1] == ((hex >> 8) & 0xff) && p[2] == (hex & 0xff);
}

template <class F>
void expect_error(F f, const std::string& piece) {
  try {
    f();
    ADD_FAILURE() << "no sinc::Error thrown";
  } catch (const sinc::Error& e) {
    EXPECT_NE(std::string(e.what()).find(piece), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(Png, EncodesExactPixelsWithValidCrcs) {
  const int w = 7, h = 5;
  std::vector<unsigned char> rgb(w * h * 3);
  for (size_t k = 0; k < rgb.size(); ++k) rgb[k] = static_cast<unsigned char>((k * 37) & 0xff);
  const std::string path = scratch("tiny.png");
  sinc::write_png_rgb(path, w, h, rgb);
  const Png png = decode_png(path);
  EXPECT_EQ(png.width, w);
  EXPECT_EQ(png.height, h);
  EXPECT_EQ(png.rgb, rgb);
  EXPECT_THROW(sinc::write_png_rgb(path, w, h, std::vector<unsigned char>(5)), sinc::Error);
  EXPECT_THROW(sinc::write_png_rgb(path, 0, h, {}), sinc::Error);
  expect_error([&] { sinc::write_png_rgb("/nonexistent-dir/a.png", w, h, rgb); }, "/nonexistent-dir/a.png");
}

TEST(Strip, SizeAndFigureWhereExpected) {
  sinc::StripParams p;
  p.frames = 4;
  p.cell = 120;
  p.title = "rest pose";
  const std::string path = scratch("strip.png");
  sinc::write_png_strip(standing_motion(30), path, p);
  const Png png = decode_png(path);
  ASSERT_EQ(png.width, 4 * 120);
  const int band = png.height - 2 * 120;
  ASSERT_GT(band, 0);
  ASSERT_LT(band, 40);

  const unsigned left_arm = 0x1f5fd6, right_arm = 0xd62728, left_leg = 0x12a3a8;
  for (int row = 0; row < 2; ++row) {
    for (int c = 0; c < 4; ++c) {
      SCOPED_TRACE("row " + std::to_string(row) + " cell " + std::to_string(c));
      long n_left = 0, n_right = 0, n_leg = 0;
      double x_left = 0, x_right = 0, y_leg = 0;
      for (int y = band + row * 120; y < band + (row + 1) * 120; ++y)
        for (int x = c * 120; x < (c + 1) * 120; ++x) {
          const unsigned char* q = png.at(x, y);
          if (is_colour(q, left_arm)) { ++n_left; x_left += x - c * 120; }
          if (is_colour(q, right_arm)) { ++n_right; x_right += x - c * 120; }
          if (is_colour(q, left_leg)) { ++n_leg; y_leg += y - band - row * 120; }
        }
      ASSERT_GT(n_leg, 20);
      EXPECT_GT(y_leg / n_leg, 60) << "legs in the lower half of the cell";
      if (row == 0) {
        // Front view (looking along +Y at a body facing -Y): its left (+X) is on the image's right.
        ASSERT_GT(n_left, 20);
        ASSERT_GT(n_right, 20);
        EXPECT_GT(x_left / n_left, 60 + 10);
        EXPECT_LT(x_right / n_right, 60 - 10);
      }
    }
  }
  // The title band carries ink.
  long ink = 0;
  for (int y = 0; y < band; ++y)
    for (int x = 0; x < 200; ++x) ink += png.at(x, y)[0] < 100;
  EXPECT_GT(ink, 30);
}

TEST(Strip, JointColoursOverrideAndBadArguments) {
  sinc::StripParams p;
  p.frames = 2;
  p.cell = 64;
  p.side = false;
  p.joint_colours.assign(22, 0x00ff00);
  const std::string path = scratch("green.png");
  sinc::write_png_strip(standing_motion(5), path, p);
  const Png png = decode_png(path);
  EXPECT_EQ(png.height - 64 < 40, true);
  long green = 0;
  for (int y = 0; y < png.height; ++y)
    for (int x = 0; x < png.width; ++x) green += is_colour(png.at(x, y), 0x00ff00);
  EXPECT_GT(green, 50);

  p.joint_colours.assign(5, 0);
  expect_error([&] { sinc::write_png_strip(standing_motion(5), path, p); }, "joint_colours");
  p.joint_colours.clear();
  p.frames = 0;
  expect_error([&] { sinc::write_png_strip(standing_motion(5), path, p); }, "frames");
  p.frames = 3;
  p.cell = 8;
  expect_error([&] { sinc::write_png_strip(standing_motion(5), path, p); }, "cell");
  p.cell = 64;
  p.front = false;
  expect_error([&] { sinc::write_png_strip(standing_motion(5), path, p); }, "view");
  p.front = true;
  sinc::Motion bad = standing_motion(5);
  bad.trans[4] = std::nan("");
  expect_error([&] { sinc::write_png_strip(bad, path, p); }, "NaN");
  expect_error([&] { sinc::write_png_strip(sinc::Motion(0, 20.0), path, p); }, "no frames");
  expect_error([&] { sinc::write_png_strip(standing_motion(5), "/nonexistent-dir/s.png", p); }, "/nonexistent-dir/s.png");
  // More frames asked than the motion has: one cell per frame.
  p.frames = 10;
  sinc::write_png_strip(standing_motion(3), path, p);
  EXPECT_EQ(decode_png(path).width, 3 * 64);
}

TEST(Strip, RawHdm05SourceSkeleton) {
  const char* env = std::getenv("SINC_DATA_CACHE");
  const std::string cache = env && *env ? env : SINC_SOURCE_DIR "/build/data-cache";
  const fs::path dir = fs::path(cache) / "hdm05-subset/hdm05/train/10";
  const fs::path amc = dir / "HDM_bd_squat1Reps_001_120.amc";
  if (!fs::exists(amc)) GTEST_SKIP() << "HDM05 squat clip not found: " << amc;
  const sinc::SourceMotion m = sinc::read_asf_amc((dir / "HDM_bd.asf").string(), amc.string());
  const std::string path = scratch("squat.png");
  sinc::StripParams p;
  p.cell = 100;
  sinc::write_png_strip_source(m, path, p);
  const Png png = decode_png(path);
  EXPECT_EQ(png.width, 8 * 100);
  // Both legs are recognised from the ASF names (lfemur/rfemur...): both leg colours drawn.
  long left = 0, right = 0;
  for (int y = 0; y < png.height; ++y)
    for (int x = 0; x < png.width; ++x) {
      left += is_colour(png.at(x, y), 0x12a3a8);
      right += is_colour(png.at(x, y), 0xf08a0c);
    }
  EXPECT_GT(left, 100);
  EXPECT_GT(right, 100);
}

TEST(Strip, SourceStripHidesAStaticRootAboveTheMovingHips) {
  // Bandai-Namco style: joint_Root stays at the origin while Hips walks 10 m away.
  sinc::SourceMotion m;
  m.skeleton.names = {"joint_Root", "Hips", "Head", "UpperLeg_L", "UpperLeg_R"};
  m.skeleton.parents = {-1, 0, 1, 1, 1};
  m.frames = 20;
  m.fps = 30;
  for (int t = 0; t < m.frames; ++t) {
    const sinc::Vec3 hips(10.0 * t / (m.frames - 1), 0.9, 0.0);
    for (const sinc::Vec3& v : {sinc::Vec3(0, 0, 0), hips, sinc::Vec3(hips + sinc::Vec3(0, 0.8, 0)),
                                sinc::Vec3(hips + sinc::Vec3(0.1, -0.9, 0)), sinc::Vec3(hips + sinc::Vec3(-0.1, -0.9, 0))})
      m.positions.push_back(v);
  }
  sinc::StripParams p;
  p.frames = 3;
  p.cell = 100;
  p.side = false;
  const std::string path = scratch("static_root.png");
  sinc::write_png_strip_source(m, path, p);
  const Png png = decode_png(path);
  const int band = png.height - 100;
  for (int c = 0; c < 3; ++c) {
    int top = 1000, bottom = -1;
    for (int y = band + 14; y < png.height - 8; ++y)  // below the labels, above the floor line
      for (int x = c * 100 + 2; x < (c + 1) * 100 - 2; ++x)
        if (png.at(x, y)[0] < 120) { top = std::min(top, y); bottom = std::max(bottom, y); }
    EXPECT_GT(bottom - top, 50) << "figure in cell " << c << " is drawn at full size";
  }
}

TEST(Strip, AbsurdExtentsFailOrDrawWithoutHanging) {
  sinc::StripParams p;
  p.frames = 2;
  p.cell = 64;
  sinc::Motion far = standing_motion(4);
  far.trans[3 * 3 + 2] = 1e200;  // one frame's pelvis absurdly high: nothing sensible to draw
  expect_error([&] { sinc::write_png_strip(far, scratch("far.png"), p); }, "too large");
  sinc::Motion travel = standing_motion(4);
  for (int t = 0; t < 4; ++t) travel.trans[t * 3] = 1e9 * t;  // far travel, sane body: draws
  sinc::write_png_strip(travel, scratch("travel.png"), p);
  EXPECT_EQ(decode_png(scratch("travel.png")).width, 2 * 64);
}
