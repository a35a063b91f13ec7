// ASF/AMC reader: analytic fixtures for the Acclaim conventions, real HDM05 clips
// (bone lengths, human size, feet on the floor, knees bending forward) and broken files.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sinc/error.h"
#include "test_support.h"
#include "sinc/io_amc.h"

namespace fs = std::filesystem;
using sinc::Vec3;

namespace {

std::string hdm05_dir() {
  const char* env = std::getenv("SINC_DATA_CACHE");
  const std::string cache = env && *env ? env : SINC_SOURCE_DIR "/build/data-cache";
  return cache + "/hdm05-subset/hdm05";
}

fs::path scratch_dir() { return sinc_test::scratch_dir("test_io_amc"); }

std::string write_text(const std::string& name, const std::string& text) {
  return sinc_test::write_scratch_text("test_io_amc", name, text);
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Lengths in metres (`length 0.0254` makes one unit one metre).
const char* kTinyAsf = R"(# tiny skeleton
:version 1.10
:name tiny
:units
  mass 1.0
  length 0.0254
  angle deg
:documentation
  three bones
:root
  order TX TY TZ RX RY RZ
  axis XYZ
  position 0 0 0
  orientation 0 0 0
:bonedata
  begin
    id 1
    name up
    direction 0 1 0
    length 1
    axis 0 0 0 XYZ
    dof rx
    limits (-180 180)
  end
  begin
    id 2
    name side
    direction 1 0 0
    length 1
    axis 0 0 90 XYZ
    dof rx
    limits (-180.0 180.0)
  end
  begin
    id 3
    name tip
    direction 2 0 0
    length 0.5
    axis 0 0 0 XYZ
  end
:hierarchy
  begin
    root up side
    side tip
  end
)";

std::string tiny_amc(const std::string& root, double up_rx, double side_rx) {
  std::ostringstream s;
  s << ":FULLY-SPECIFIED\n:DEGREES\n1\nroot " << root << "\nup " << up_rx << "\nside " << side_rx << "\n";
  return s.str();
}

void expect_near(const Vec3& a, const Vec3& b, double tol = 1e-9) {
  EXPECT_NEAR((a - b).norm(), 0.0, tol) << "got " << a.transpose() << " expected " << b.transpose();
}

// Throws sinc::Error whose message contains every piece.
template <class F>
void expect_error(F f, std::initializer_list<std::string> pieces) {
  sinc_test::expect_error_with(f, pieces);
}

}  // namespace

TEST(AsfRead, TinySkeletonStructure) {
  const std::string asf = write_text("tiny.asf", kTinyAsf);
  const sinc::AsfSkeleton s = sinc::read_asf(asf);
  ASSERT_EQ(s.bones.size(), 3u);
  EXPECT_EQ(s.bones[0].name, "up");
  EXPECT_EQ(s.bones[2].parent, 1);
  EXPECT_EQ(s.bones[0].parent, -1);
  EXPECT_NEAR(s.metres_per_unit(), 1.0, 1e-12);
  EXPECT_NEAR(s.bones[1].axis.z(), M_PI / 2, 1e-12);
  expect_near(s.bones[2].direction, Vec3(1, 0, 0));  // normalised
  ASSERT_EQ(s.bones[1].limits.size(), 1u);
  EXPECT_DOUBLE_EQ(s.bones[1].limits[0].second, 180.0);
  EXPECT_EQ(s.order.size(), 3u);
}

TEST(AmcRead, AcclaimConventionsOnTinySkeleton) {
  const std::string asf = write_text("tiny.asf", kTinyAsf);
  // Rest: up ends at (0,1,0); side at (1,0,0); tip at (1.5,0,0).
  {
    const auto m = sinc::read_asf_amc(asf, write_text("rest.amc", tiny_amc("0 0 0 0 0 0", 0, 0)));
    ASSERT_EQ(m.frames, 1);
    ASSERT_EQ(m.skeleton.names.size(), 4u);
    EXPECT_EQ(m.skeleton.names[0], "root");
    EXPECT_EQ(m.skeleton.parents[3], 2);
    EXPECT_EQ(m.skeleton.parents[1], 0);
    expect_near(m.at(0, 1), Vec3(0, 1, 0));
    expect_near(m.at(0, 3), Vec3(1.5, 0, 0));
  }
  // rx on a bone with identity axis: rotation about world X. (0,1,0) -> (0,0,1).
  // rx on "side" whose local x axis is world Y (axis 0 0 90): W = C Rx C^-1 turns about +Y,
  // taking (1,0,0) to (0,0,-1) (the transposed convention would give (0,0,+1)).
  {
    const auto m = sinc::read_asf_amc(asf, write_text("bend.amc", tiny_amc("0 0 0 0 0 0", 90, 90)));
    expect_near(m.at(0, 1), Vec3(0, 0, 1));
    expect_near(m.at(0, 2), Vec3(0, 0, -1));
    expect_near(m.at(0, 3), Vec3(0, 0, -1.5));  // the child inherits the rotation
  }
  // Root: translation in file units, rotation order RX RY RZ applied in that order.
  {
    const auto m = sinc::read_asf_amc(asf, write_text("root.amc", tiny_amc("1 2 3 0 90 0", 0, 0)));
    expect_near(m.at(0, 0), Vec3(1, 2, 3));
    expect_near(m.at(0, 2), Vec3(1, 2, 2));  // (1,0,0) turned +90 about Y = (0,0,-1)
    const auto r = sinc::read_asf_amc(asf, write_text("root2.amc", tiny_amc("0 0 0 90 0 90", 0, 0)));
    // Rz(90) * Rx(90) applied to side (1,0,0): Rx leaves it, Rz takes it to (0,1,0).
    expect_near(r.at(0, 2), Vec3(0, 1, 0));
    // and to up (0,1,0): Rx -> (0,0,1), Rz leaves it.
    expect_near(r.at(0, 1), Vec3(0, 0, 1));
  }
}

TEST(AmcRead, RadiansAndLengthUnits) {
  std::string text = kTinyAsf;
  text.replace(text.find("angle deg"), 9, "angle rad");
  text.replace(text.find("length 0.0254"), 13, "length 0.45");
  text.replace(text.find("axis 0 0 90 XYZ"), 15, "axis 0 0 1.5707963267948966 XYZ");
  const std::string asf = write_text("rad.asf", text);
  const std::string amc = write_text("rad.amc", "1\nroot 0 0 0 0 0 0\nup 1.5707963267948966\nside 0\n");
  const auto m = sinc::read_asf_amc(asf, amc, 60.0);
  EXPECT_DOUBLE_EQ(m.fps, 60.0);
  const double unit = 0.0254 / 0.45;
  expect_near(m.at(0, 1), Vec3(0, 0, unit), 1e-12);
  expect_near(m.at(0, 3), Vec3(1.5 * unit, 0, 0), 1e-12);
  // An AMC :DEGREES line overrides the ASF's radians for the AMC values.
  const auto d = sinc::read_asf_amc(asf, write_text("deg.amc", ":DEGREES\n1\nroot 0 0 0 0 0 0\nup 90\nside 0\n"));
  expect_near(d.at(0, 1), Vec3(0, 0, unit), 1e-12);
}

TEST(AmcRead, SeveralFramesAndRestPose) {
  const std::string asf = write_text("tiny.asf", kTinyAsf);
  std::string amc = ":FULLY-SPECIFIED\n:DEGREES\n";
  for (int f = 1; f <= 5; ++f)
    amc += std::to_string(f) + "\nroot 0 0 " + std::to_string(f) + " 0 0 0\nup " + std::to_string(f * 10) + "\nside 0\n";
  const auto m = sinc::read_asf_amc(asf, write_text("five.amc", amc));
  ASSERT_EQ(m.frames, 5);
  EXPECT_EQ(m.positions.size(), 20u);
  EXPECT_NEAR(m.at(4, 0).z(), 5.0, 1e-12);
  const double a = 50 * M_PI / 180;
  expect_near(m.at(4, 1), Vec3(0, std::cos(a), 5 + std::sin(a)));
  const auto rest = sinc::asf_rest_pose(sinc::read_asf(asf));
  ASSERT_EQ(rest.frames, 1);
  expect_near(rest.at(0, 3), Vec3(1.5, 0, 0));
}

// --- broken files ---

TEST(AsfRead, BrokenFilesNameFileAndLine) {
  const std::string name = "broken.asf";
  auto broken = [&](const std::string& text) { return write_text(name, text); };
  std::string t;

  expect_error([&] { sinc::read_asf(broken("")); }, {name, "empty"});
  expect_error([&] { sinc::read_asf((scratch_dir() / "missing.asf").string()); }, {"missing.asf", "cannot open"});
  expect_error([&] { sinc::read_asf(broken("\x01\x02garbage\n\xff\xfe")); }, {name, ":1:", "not an ASF"});

  t = kTinyAsf;
  expect_error([&] { sinc::read_asf(broken(t.substr(0, t.find(":hierarchy")))); }, {name, ":hierarchy"});
  expect_error([&] { sinc::read_asf(broken(t.substr(0, t.find(":root")) + t.substr(t.find(":bonedata")))); }, {name, ":root"});
  // Cut inside the second bone block: no 'end'.
  expect_error([&] { sinc::read_asf(broken(t.substr(0, t.find("name side") + 9))); }, {name, "without 'end'"});
  // Cut inside :hierarchy.
  expect_error([&] { sinc::read_asf(broken(t.substr(0, t.find("side tip")))); }, {name, "not closed"});

  t = kTinyAsf;
  t.replace(t.find("direction 1 0 0"), 15, "direction 1 0x 0");
  expect_error([&] { sinc::read_asf(broken(t)); }, {name + ":", "bad number '0x'", "direction"});

  t = kTinyAsf;
  t.replace(t.find("length 0.5"), 10, "length nan");
  expect_error([&] { sinc::read_asf(broken(t)); }, {name, "bad number 'nan'"});

  t = kTinyAsf;
  t.replace(t.find("side tip"), 8, "side toe");
  expect_error([&] { sinc::read_asf(broken(t)); }, {name, "unknown bone 'toe'"});

  t = kTinyAsf;
  t.replace(t.find("root up side"), 12, "root up");
  expect_error([&] { sinc::read_asf(broken(t)); }, {name, "'side' is not in :hierarchy"});

  t = kTinyAsf;
  t.replace(t.find("dof rx\n    limits (-180.0 180.0)"), 6, "dof qx");
  expect_error([&] { sinc::read_asf(broken(t)); }, {name, "unknown dof 'qx'"});

  t = kTinyAsf;
  t.replace(t.find("axis 0 0 90 XYZ"), 15, "axis 0 0 90 XYY");
  expect_error([&] { sinc::read_asf(broken(t)); }, {name, "axis order"});

  t = kTinyAsf;
  t.replace(t.find("angle deg"), 9, "angle grad");
  expect_error([&] { sinc::read_asf(broken(t)); }, {name, "deg or rad"});

  // The line number points at the offending line.
  t = kTinyAsf;
  t.replace(t.find("direction 0 1 0"), 15, "direction 0 one 0");
  int line = 1;
  for (size_t k = 0; k < t.find("direction 0 one"); ++k) line += t[k] == '\n';
  expect_error([&] { sinc::read_asf(broken(t)); }, {name + ":" + std::to_string(line) + ":"});
}

TEST(AmcRead, BrokenFilesNameFileAndLine) {
  const sinc::AsfSkeleton s = sinc::read_asf(write_text("tiny.asf", kTinyAsf));
  const std::string name = "broken.amc";
  auto read = [&](const std::string& text) { return sinc::read_amc(s, write_text(name, text)); };

  expect_error([&] { read(""); }, {name, "no frames"});
  expect_error([&] { read(":FULLY-SPECIFIED\n:DEGREES\n"); }, {name, "no frames"});
  expect_error([&] { read("1\nroot 0 0 0 0 0 0\nup 0\nside 0\nelbow 3\n"); }, {name + ":5:", "unknown bone 'elbow'"});
  expect_error([&] { read("1\nroot 0 0 0 0 0\nup 0\nside 0\n"); }, {name + ":2:", "needs 6 values, got 5"});
  expect_error([&] { read("1\nroot 0 0 0 0 0 0\nup 0 1\nside 0\n"); }, {name + ":3:", "needs 1 values, got 2"});
  expect_error([&] { read("1\nroot 0 0 0 0 0 0\nup 1e999\nside 0\n"); }, {name + ":3:", "bad number"});
  expect_error([&] { read("1\nroot 0 0 0 0 0 0\nup abc\nside 0\n"); }, {name + ":3:", "bad number 'abc'"});
  expect_error([&] { read("root 0 0 0 0 0 0\n"); }, {name + ":1:", "before the first frame"});
  expect_error([&] { read("1\nroot 0 0 0 0 0 0\nup 0\nside 0\n3\nroot 0 0 0 0 0 0\nup 0\nside 0\n"); },
               {name + ":5:", "consecutive"});
  // Truncated mid-frame: frame 2 lacks 'side'.
  expect_error([&] { read("1\nroot 0 0 0 0 0 0\nup 0\nside 0\n2\nroot 0 0 0 0 0 0\nup 0\n"); },
               {name + ":5:", "frame 2 lacks bone 'side'"});
  expect_error([&] { read("1\nroot 0 0 0 0 0 0\nup 0\nup 0\nside 0\n"); }, {name + ":4:", "twice"});
  expect_error([&] { read("1\nroot 0 0 0 0 0 0\nup 0\nside 0\ntip 1\n"); }, {name + ":5:", "needs 0 values"});
  expect_error([&] { sinc::read_amc(s, (scratch_dir() / "nope.amc").string()); }, {"nope.amc", "cannot open"});
  expect_error([&] { sinc::read_amc(s, write_text("ok.amc", "1\nroot 0 0 0 0 0 0\nup 0\nside 0\n"), 0.0); }, {"fps"});
}

// --- real HDM05 data ---

namespace {

struct RealClip {
  std::string asf, amc;
};

// A few clips: several actors and classes, including the squat used for the knee check.
std::vector<RealClip> real_clips() {
  std::vector<RealClip> out;
  const std::string root = hdm05_dir();
  if (!fs::exists(root)) return out;
  for (const char* cls : {"10", "6", "7", "5"}) {          // squat, kick, lie down, jog
    for (const char* split : {"train", "test"}) {
      const fs::path dir = fs::path(root) / split / cls;
      if (!fs::exists(dir)) continue;
      std::vector<fs::path> amcs;
      for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".amc") amcs.push_back(e.path());
      std::sort(amcs.begin(), amcs.end());
      if (amcs.empty()) continue;
      const std::string file = amcs.front().filename().string();  // HDM_<actor>_...
      const std::string actor = file.substr(0, file.find('_', 4));
      out.push_back({(dir / (actor + ".asf")).string(), amcs.front().string()});
    }
  }
  return out;
}

double height_of(const sinc::SourceMotion& m, int t) {
  double lo = 1e9, hi = -1e9;
  for (size_t j = 0; j < m.skeleton.names.size(); ++j) {
    lo = std::min(lo, m.at(t, j).y());
    hi = std::max(hi, m.at(t, j).y());
  }
  return hi - lo;
}

}  // namespace

TEST(AmcRealData, Hdm05ClipsAreHumanAndRigid) {
  const auto clips = real_clips();
  if (clips.empty()) GTEST_SKIP() << "HDM05 subset not found under " << hdm05_dir();
  ASSERT_GE(clips.size(), 4u);
  for (const RealClip& c : clips) {
    SCOPED_TRACE(c.amc);
    const sinc::AsfSkeleton s = sinc::read_asf(c.asf);
    const sinc::SourceMotion m = sinc::read_amc(s, c.amc);
    ASSERT_GT(m.frames, 30);
    ASSERT_EQ(m.skeleton.names.size(), 31u);
    EXPECT_DOUBLE_EQ(m.fps, 120.0);
    for (const char* joint : {"root", "lfemur", "rtibia", "head", "lhumerus", "rradius", "ltoes"})
      EXPECT_GE(m.skeleton.index(joint), 0) << joint;

    // Every bone keeps its ASF length (metres) in every frame.
    double worst = 0;
    for (size_t b = 0; b < s.bones.size(); ++b) {
      const double expected = s.bones[b].length * s.metres_per_unit();
      const int j = static_cast<int>(b) + 1, p = m.skeleton.parents[j];
      for (int t = 0; t < m.frames; ++t) worst = std::max(worst, std::abs((m.at(t, j) - m.at(t, p)).norm() - expected));
    }
    EXPECT_LT(worst, 1e-6);

    // Human size: rest pose 1.4..2.1 m tall, a plausible leg.
    const sinc::SourceMotion rest = sinc::asf_rest_pose(s);
    const double h = height_of(rest, 0);
    EXPECT_GT(h, 1.4);
    EXPECT_LT(h, 2.1);
    const double thigh = (rest.at(0, rest.skeleton.index("lfemur")) - rest.at(0, rest.skeleton.index("lhipjoint"))).norm();
    EXPECT_GT(thigh, 0.3);
    EXPECT_LT(thigh, 0.55);
    // Rest pose: left is +X, toes point +Z (facing +Z), head above the root.
    EXPECT_GT(rest.at(0, rest.skeleton.index("lhipjoint")).x(), rest.at(0, rest.skeleton.index("rhipjoint")).x());
    EXPECT_GT(rest.at(0, rest.skeleton.index("ltoes")).z(), rest.at(0, rest.skeleton.index("ltibia")).z());
    EXPECT_GT(rest.at(0, rest.skeleton.index("head")).y(), rest.at(0, 0).y() + 0.4);

    // First frame (all these takes start standing): upright, feet are the lowest points, on the floor.
    EXPECT_GT(height_of(m, 0), 1.3);
    int lowest = 0;
    for (size_t j = 0; j < m.skeleton.names.size(); ++j)
      if (m.at(0, j).y() < m.at(0, lowest).y()) lowest = static_cast<int>(j);
    const std::string low_name = m.skeleton.names[lowest];
    EXPECT_TRUE(low_name == "lfoot" || low_name == "rfoot" || low_name == "ltoes" || low_name == "rtoes") << low_name;
    EXPECT_GT(m.at(0, lowest).y(), -0.05);
    EXPECT_LT(m.at(0, lowest).y(), 0.12);
    EXPECT_GT(m.at(0, 0).y(), 0.75);  // pelvis height
    EXPECT_LT(m.at(0, 0).y(), 1.2);
  }
}

TEST(AmcRealData, SquatBendsKneesForward) {
  // The convention check that rigid bones cannot give: at the deepest squat frame the knees
  // sit in front of the hip-ankle line (a transposed C M C^-1 bends them sideways or back).
  const fs::path dir = fs::path(hdm05_dir()) / "train" / "10";
  const fs::path amc = dir / "HDM_bd_squat1Reps_001_120.amc";
  if (!fs::exists(amc)) GTEST_SKIP() << "HDM05 squat clip not found: " << amc;
  const auto m = sinc::read_asf_amc((dir / "HDM_bd.asf").string(), amc.string());
  int deepest = 0;
  for (int t = 0; t < m.frames; ++t)
    if (m.at(t, 0).y() < m.at(deepest, 0).y()) deepest = t;
  EXPECT_LT(m.at(deepest, 0).y(), m.at(0, 0).y() - 0.25) << "the pelvis should drop in a squat";
  const auto& k = m.skeleton;
  for (const char* side : {"l", "r"}) {
    const std::string s(side);
    const Vec3 hip = m.at(deepest, k.index(s + "hipjoint")), knee = m.at(deepest, k.index(s + "femur")),
               ankle = m.at(deepest, k.index(s + "tibia")), toe = m.at(deepest, k.index(s + "toes"));
    Vec3 forward = toe - ankle;
    forward.y() = 0;
    forward.normalize();
    const double knee_ahead = (knee - 0.5 * (hip + ankle)).dot(forward);
    EXPECT_GT(knee_ahead, 0.1) << side << " knee at frame " << deepest;
  }
}

TEST(AmcRealData, TruncatedAndCorruptedRealFilesNeverCrash) {
  const fs::path dir = fs::path(hdm05_dir()) / "train" / "10";
  const fs::path amc = dir / "HDM_bd_squat1Reps_001_120.amc";
  if (!fs::exists(amc)) GTEST_SKIP() << "HDM05 squat clip not found: " << amc;
  const std::string asf_text = read_text((dir / "HDM_bd.asf").string());
  const std::string amc_text = read_text(amc.string()).substr(0, 20000);  // ~20 frames
  const sinc::AsfSkeleton s = sinc::read_asf((dir / "HDM_bd.asf").string());
  int errors = 0, parsed = 0;
  for (size_t cut = 0; cut < asf_text.size(); cut += 131) {
    try { sinc::read_asf(write_text("cut.asf", asf_text.substr(0, cut))); ++parsed; } catch (const sinc::Error&) { ++errors; }
  }
  EXPECT_GT(errors, 0);
  for (size_t cut = 0; cut < amc_text.size(); cut += 173) {
    try { sinc::read_amc(s, write_text("cut.amc", amc_text.substr(0, cut))); ++parsed; } catch (const sinc::Error&) { ++errors; }
  }
  // Deterministic byte corruption.
  unsigned state = 12345;
  for (int trial = 0; trial < 40; ++trial) {
    std::string t = amc_text;
    for (int k = 0; k < 5; ++k) {
      state = state * 1103515245u + 12345u;
      t[(state >> 8) % t.size()] = static_cast<char>((state >> 20) & 0xff);
    }
    try { sinc::read_amc(s, write_text("garbled.amc", t)); ++parsed; } catch (const sinc::Error&) { ++errors; }
  }
  EXPECT_GT(errors, 100);
  EXPECT_GT(parsed, 0);  // cuts at frame boundaries are valid shorter takes
}
