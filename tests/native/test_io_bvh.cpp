// BVH reader/writer: hand-written fixtures with known forward kinematics, channel-order and
// position-channel semantics, unit detection, SMPL write/read round trips and broken files.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "sinc/error.h"
#include "test_support.h"
#include "sinc/io_bvh.h"
#include "sinc/kinematics.h"
#include "sinc/load.h"
#include "sinc/skeleton.h"

namespace fs = std::filesystem;
using namespace sinc;

namespace {

fs::path scratch_dir() { return sinc_test::scratch_dir("test_io_bvh"); }

std::string write_text(const std::string& name, const std::string& text) {
  return sinc_test::write_scratch_text("test_io_bvh", name, text);
}

// A three-joint leg in centimetres: Hips (6 channels) -> Knee -> Ankle (End Site).
std::string leg_bvh(const std::string& knee_channels, const std::string& frame) {
  return "HIERARCHY\n"
         "ROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
         "  JOINT Knee\n  {\n    OFFSET 0 -40 0\n    CHANNELS " + knee_channels + "\n"
         "    JOINT Ankle\n    {\n      OFFSET 0 -45 0\n      CHANNELS 3 Zrotation Xrotation Yrotation\n"
         "      End Site\n      {\n        OFFSET 0 -5 10\n      }\n    }\n  }\n}\n"
         "MOTION\nFrames: 1\nFrame Time: 0.02\n" + frame + "\n";
}

Motion random_motion(int frames, int joints, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Motion m(frames, 30.0, joints);
  for (int t = 0; t < frames; ++t) {
    for (int j = 0; j < joints; ++j) {
      Vec3 axis(u(rng), u(rng), u(rng));
      if (axis.norm() < 1e-3) axis = Vec3::UnitX();
      m.set_axis_angle(t, j, axis.normalized() * (1.5 * (u(rng) + 1.0)));  // angles 0..3 rad
    }
    m.set_translation(t, Vec3(u(rng), u(rng), 1.0 + 0.2 * u(rng)));
  }
  return m;
}

void expect_error_mentions(const std::string& path, const std::string& what) {
  try {
    bvh_parse(path);
    FAIL() << "no sinc::Error for " << what;
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << what << ": message lacks the file: " << msg;
    EXPECT_NE(msg.find(path + ":"), std::string::npos) << what << ": message lacks a line: " << msg;
  }
}

}  // namespace

TEST(IoBvh, KnownForwardKinematicsInCentimetres) {
  // Root at (10, 90, 0) cm turned 90 degrees about Z; the knee bent 90 degrees about X.
  const std::string path =
      write_text("leg.bvh", leg_bvh("3 Zrotation Xrotation Yrotation", "10 90 0 90 0 0 0 90 0 0 0 0"));
  const BvhFile bvh = bvh_parse(path);
  ASSERT_EQ(bvh.joints.size(), 3u);
  EXPECT_EQ(bvh.channels_per_frame, 12);
  EXPECT_TRUE(bvh.joints[2].has_end_site);
  EXPECT_DOUBLE_EQ(bvh_unit_scale(bvh), 0.01);
  const SourceMotion sm = bvh_to_source_motion(bvh);
  EXPECT_DOUBLE_EQ(sm.fps, 50.0);
  ASSERT_EQ(sm.frames, 1);
  // Rz(90) maps (0, -40, 0) to (40, 0, 0): knee at (50, 90, 0) cm.
  EXPECT_LT((sm.at(0, 0) - Vec3(0.10, 0.90, 0.0)).norm(), 1e-12);
  EXPECT_LT((sm.at(0, 1) - Vec3(0.50, 0.90, 0.0)).norm(), 1e-12);
  // Knee: Rz(90) * Rx(90) applied to (0, -45, 0): Rx(90) gives (0, 0, -45), Rz keeps it.
  EXPECT_LT((sm.at(0, 2) - Vec3(0.50, 0.90, -0.45)).norm(), 1e-12);
}

TEST(IoBvh, RotationChannelsComposeInFileOrder) {
  const std::string frame = "0 90 0 0 0 0 30 50 70 0 0 0";
  const BvhFile zxy = bvh_parse_text(leg_bvh("3 Zrotation Xrotation Yrotation", frame), "zxy.bvh");
  const BvhFile yxz = bvh_parse_text(leg_bvh("3 Yrotation Xrotation Zrotation", frame), "yxz.bvh");
  const double d = M_PI / 180.0;
  EXPECT_LT((bvh_local_rotation(zxy, 0, 1) - euler_to_matrix("ZXY", Vec3(30, 50, 70) * d)).norm(), 1e-12);
  EXPECT_LT((bvh_local_rotation(yxz, 0, 1) - euler_to_matrix("YXZ", Vec3(30, 50, 70) * d)).norm(), 1e-12);
  EXPECT_GT((bvh_local_rotation(zxy, 0, 1) - bvh_local_rotation(yxz, 0, 1)).norm(), 0.1);
}

TEST(IoBvh, PositionChannelsReplaceNonRootOffsetsAndAddToRoot) {
  // Bandai-style: the knee's position channels repeat its offset; adding would double the bone.
  const std::string six = "6 Xposition Yposition Zposition Zrotation Xrotation Yrotation";
  const SourceMotion same = bvh_to_source_motion(
      bvh_parse_text(leg_bvh(six, "0 90 0 0 0 0 0 -40 0 0 0 0 0 0 0"), "same.bvh"));
  EXPECT_LT((same.at(0, 1) - Vec3(0, 0.50, 0)).norm(), 1e-12);
  EXPECT_LT((same.at(0, 2) - Vec3(0, 0.05, 0)).norm(), 1e-12);
  // Position channels that differ from the offset win.
  const SourceMotion moved = bvh_to_source_motion(
      bvh_parse_text(leg_bvh(six, "0 90 0 0 0 0 3 -30 0 0 0 0 0 0 0"), "moved.bvh"));
  EXPECT_LT((moved.at(0, 1) - Vec3(0.03, 0.60, 0)).norm(), 1e-12);
  // The root's channels move it from its OFFSET (CMU: hip height in the OFFSET).
  std::string text = leg_bvh("3 Zrotation Xrotation Yrotation", "1 5 2 0 0 0 0 0 0 0 0 0");
  text.replace(text.find("OFFSET 0 0 0"), 12, "OFFSET 0 100 0");
  const SourceMotion root = bvh_to_source_motion(bvh_parse_text(text, "root.bvh"));
  EXPECT_LT((root.at(0, 0) - Vec3(0.01, 1.05, 0.02)).norm(), 1e-12);
}

TEST(IoBvh, DetectsMetres) {
  std::string text = leg_bvh("3 Zrotation Xrotation Yrotation", "0 0.9 0 0 0 0 0 0 0 0 0 0");
  text.replace(text.find("OFFSET 0 -40 0"), 14, "OFFSET 0 -0.40 0");
  text.replace(text.find("OFFSET 0 -45 0"), 14, "OFFSET 0 -0.45 0");
  const BvhFile bvh = bvh_parse_text(text, "metres.bvh");
  EXPECT_DOUBLE_EQ(bvh_unit_scale(bvh), 1.0);
  EXPECT_LT((bvh_to_source_motion(bvh).at(0, 2) - Vec3(0, 0.05, 0)).norm(), 1e-12);
}

TEST(IoBvh, SmplRoundTrip22And24Joints) {
  for (int joints : {22, 24}) {
    const Motion m = random_motion(25, joints, 7 + joints);
    const std::string path = (scratch_dir() / ("smpl" + std::to_string(joints) + ".bvh")).string();
    save_bvh(m, path);
    const BvhFile bvh = bvh_parse(path);
    ASSERT_TRUE(bvh_is_smpl(bvh));
    const Motion back = bvh_to_smpl_motion(bvh);
    ASSERT_EQ(back.num_joints, joints);
    ASSERT_EQ(back.frames(), m.frames());
    EXPECT_NEAR(back.fps, m.fps, 1e-6);
    double worst_rot = 0, worst_trans = 0;
    for (int t = 0; t < m.frames(); ++t) {
      worst_trans = std::max(worst_trans, (back.translation(t) - m.translation(t)).norm());
      for (int j = 0; j < joints; ++j) {
        worst_rot = std::max(worst_rot, (back.axis_angle(t, j) - m.axis_angle(t, j)).norm());
      }
    }
    EXPECT_LT(worst_rot, 1e-5) << joints << " joints";
    EXPECT_LT(worst_trans, 1e-5) << joints << " joints";

    // Any standard BVH reader computes the same joints: our generic FK agrees with SMPL FK.
    const SourceMotion sm = bvh_to_source_motion(bvh);
    const std::vector<Vec3> P = forward_kinematics(m, joints);
    const Mat3 C = y_up_to_z_up();
    double worst_pos = 0;
    for (int t = 0; t < m.frames(); ++t)
      for (int j = 0; j < joints; ++j)
        worst_pos = std::max(worst_pos, (C * sm.at(t, sm.skeleton.index(smpl_joint_names()[j])) -
                                         P[static_cast<size_t>(t) * joints + j]).norm());
    EXPECT_LT(worst_pos, 1e-5);
  }
}

TEST(IoBvh, LoadBvhSmplReadsOurFilesDirectly) {
  const Motion m = random_motion(31, 22, 3);
  const std::string path = (scratch_dir() / "direct.bvh").string();
  save_bvh(m, path);
  const Motion back = load_bvh_smpl(path);
  ASSERT_EQ(back.frames(), 31);
  for (int t = 0; t < 31; ++t)
    for (int j = 0; j < 22; ++j)
      EXPECT_LT(rotation_angle_between(back.rotation(t, j), m.rotation(t, j)), 1e-5);
  const Motion slow = load_bvh_smpl(path, 10.0);
  EXPECT_DOUBLE_EQ(slow.fps, 10.0);
  EXPECT_EQ(slow.frames(), 11);  // 30 frames of 1/30 s = 1 s -> 10 intervals at 10 fps
  const Motion via_dispatch = load_motion_file(path);
  EXPECT_EQ(via_dispatch.frames(), 31);
}

TEST(IoBvh, WriterOutputIsStandardBvh) {
  const std::string text = bvh_write_text(Motion(2, 20.0, 22));
  EXPECT_EQ(text.rfind("HIERARCHY\nROOT pelvis\n{\n\tOFFSET 0.000000 0.000000 0.000000\n"
                       "\tCHANNELS 6 Xposition Yposition Zposition Yrotation Zrotation Xrotation\n", 0), 0u);
  // Position channels on the root only; an End Site for each of the five leaves.
  size_t positions = 0, ends = 0;
  for (size_t p = text.find("Xposition"); p != std::string::npos; p = text.find("Xposition", p + 1)) ++positions;
  for (size_t p = text.find("End Site"); p != std::string::npos; p = text.find("End Site", p + 1)) ++ends;
  EXPECT_EQ(positions, 1u);
  EXPECT_EQ(ends, 5u);
  EXPECT_NE(text.find("MOTION\nFrames: 2\nFrame Time: 0.0500000000\n"), std::string::npos);
  EXPECT_THROW(bvh_write_text(Motion(0, 20.0, 22)), Error);
}

TEST(IoBvh, BrokenFilesNameFileAndLine) {
  const std::string good = leg_bvh("3 Zrotation Xrotation Yrotation", "10 90 0 90 0 0 0 90 0 0 0 0");
  EXPECT_NO_THROW(bvh_parse(write_text("good.bvh", good)));

  std::string no_brace = good;
  no_brace.erase(no_brace.find("  }\n}\nMOTION"), 4);
  expect_error_mentions(write_text("no_brace.bvh", no_brace), "missing brace");

  expect_error_mentions(write_text("truncated.bvh", good.substr(0, good.size() / 2)), "truncated hierarchy");
  expect_error_mentions(write_text("no_frames_line.bvh", good.substr(0, good.find("10 90"))), "no frame lines");

  // The good file with one piece replaced must fail with a message naming the problem.
  auto fails_when_edited = [&](const std::string& name, const std::string& piece, const std::string& with,
                               const std::string& message) {
    std::string edited = good;
    edited.replace(edited.find(piece), piece.size(), with);
    expect_error_mentions(write_text(name, edited), message);
  };
  fails_when_edited("short_line.bvh", "10 90 0 90 0 0 0 90 0 0 0 0", "10 90 0 90 0 0 0 90", "too few numbers");
  fails_when_edited("word.bvh", "10 90 0 90", "10 ninety 0 90", "non-numeric value");
  fails_when_edited("nan.bvh", "10 90 0 90", "10 nan 0 90", "NaN");
  fails_when_edited("more_frames.bvh", "Frames: 1", "Frames: 5000000", "Frames: larger than the data");
  fails_when_edited("bad_channel.bvh", "CHANNELS 3 Zrotation", "CHANNELS 3 Wrotation", "unknown channel");

  expect_error_mentions(write_text("empty.bvh", ""), "empty file");
  expect_error_mentions(write_text("spaces.bvh", "  \n\n "), "blank file");
  expect_error_mentions(write_text("motion_only.bvh", "MOTION\nFrames: 1\nFrame Time: 0.1\n0\n"), "no HIERARCHY");
  EXPECT_THROW(bvh_parse((scratch_dir() / "does_not_exist.bvh").string()), Error);
}

TEST(IoBvh, GarbageNeverCrashesOrHangs) {
  // Deterministic mutations of a valid file: each parse either succeeds or throws sinc::Error.
  const std::string good = leg_bvh("6 Xposition Yposition Zposition Zrotation Xrotation Yrotation",
                                   "10 90 0 90 0 0 0 -40 0 0 90 0 0 0 0");
  std::mt19937 rng(12345);
  const std::string alphabet = "{}\n \t-.0123456789eE:ROOTJOINTEndSiteOFFSETCHANNELSMOTIONFrames";
  int errors = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::string text = good;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits && !text.empty(); ++e) {
      const size_t pos = rng() % text.size();
      switch (rng() % 4) {
        case 0: text.erase(pos, 1 + rng() % 8); break;
        case 1: text.insert(pos, 1, alphabet[rng() % alphabet.size()]); break;
        case 2: text[pos] = static_cast<char>(rng() % 256); break;
        default: text.resize(pos); break;
      }
    }
    try {
      const BvhFile bvh = bvh_parse_text(text, "fuzz.bvh");
      const SourceMotion sm = bvh_to_source_motion(bvh);
      for (const Vec3& p : sm.positions) ASSERT_TRUE(p.allFinite());
    } catch (const Error&) {
      ++errors;
    }
  }
  EXPECT_GT(errors, 1000);  // most mutations break the file, and say so
}
