// Timelines with a scripted generator whose motions are known: which entry drives which part
// when, continuity at every boundary, windows, and errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "sinc/error.h"
#include "sinc/features.h"
#include "sinc/gait.h"
#include "sinc/kinematics.h"
#include "sinc/load.h"
#include "sinc/resample.h"
#include "sinc/metrics.h"
#include "sinc/rotations.h"
#include "sinc/skeleton.h"
#include "sinc/timeline.h"

namespace sinc {
namespace {

constexpr double kFps = 20.0;

// Each window starts at the origin facing the same way, as the model's canonical outputs do.
GeneratedMotion scripted(const std::string& text, int frames, uint64_t seed) {
  Motion m(frames, kFps);
  const double phase = 0.37 * static_cast<double>(seed % 7);
  for (int t = 0; t < frames; ++t) {
    const double s = t / kFps;
    m.set_rotation(t, 0, y_up_to_z_up());
    double height = 0.92;
    if (text == "walk forward") {
      const double a = 0.35 * std::sin(2 * M_PI * 0.9 * s + phase);
      m.set_axis_angle(t, SMPL_LEFT_HIP, Vec3(a, 0, 0));
      m.set_axis_angle(t, SMPL_RIGHT_HIP, Vec3(-a, 0, 0));
      m.set_translation(t, Vec3(0, -1.2 * s, height));  // along its facing (-Y)
      continue;
    }
    if (text == "wave with the right hand") m.set_axis_angle(t, SMPL_RIGHT_SHOULDER, Vec3(0, 0, -1.3 - 0.3 * std::sin(6 * s)));
    if (text == "squat") {
      const double d = 0.5 * (1 - std::cos(std::min(1.0, s) * M_PI));  // down within a second, stays down
      height -= 0.35 * d;
      for (int j : {SMPL_LEFT_HIP, SMPL_RIGHT_HIP}) m.set_axis_angle(t, j, Vec3(-1.4 * d, 0, 0));
      for (int j : {SMPL_LEFT_KNEE, SMPL_RIGHT_KNEE}) m.set_axis_angle(t, j, Vec3(2.0 * d, 0, 0));
    }
    m.set_translation(t, Vec3(0, 0, height));
  }
  return {m, {}};
}

PartSet parts_of(const std::string& text) {
  if (text == "walk forward" || text == "squat")
    return part_set_from_names({"global", "left_leg", "right_leg"});
  if (text == "wave with the right hand") return part_set_from_names({"right_arm"});
  return PartSet();
}

TimelineParams params() {
  TimelineParams p;
  p.fps = kFps;
  return p;
}

// Height of the right wrist above the right shoulder per frame.
std::vector<double> right_hand_raise(const Motion& m) {
  const auto pos = forward_kinematics(m);
  std::vector<double> out;
  for (int t = 0; t < m.frames(); ++t)
    out.push_back(pos[t * 22 + SMPL_RIGHT_WRIST].z() - pos[t * 22 + SMPL_RIGHT_SHOULDER].z());
  return out;
}

TEST(Timeline, IntervalsSplitWhereTheActiveSetChanges) {
  std::vector<TimelineEntry> shot = {{"walk forward", 0, 6, 0}, {"wave with the right hand", 2, 4, 1}};
  const auto iv = timeline_intervals(shot, 8);
  ASSERT_EQ(iv.size(), 4u);
  EXPECT_EQ(iv[0].active, std::vector<int>({0}));
  EXPECT_EQ(iv[1].active, std::vector<int>({0, 1}));
  EXPECT_EQ(iv[2].active, std::vector<int>({0}));
  EXPECT_TRUE(iv[3].active.empty());
  EXPECT_DOUBLE_EQ(iv[3].start, 6);
  EXPECT_DOUBLE_EQ(iv[3].end, 8);
}

TEST(Timeline, WalkWaveSquatDoEachThingInItsTime) {
  // The example: walk 0-6 s + wave the right hand 2-4 s, a squat 6-8 s after the walk.
  std::vector<TimelineEntry> shot = {{"walk forward", 0, 6, 0}, {"wave with the right hand", 2, 4, 1}, {"squat", 6, 8, 0}};
  const TimelineResult r = compose_timeline(shot, params(), scripted, parts_of);
  const Motion& m = r.motion;
  ASSERT_EQ(m.frames(), 160);
  m.validate("timeline");
  // The right hand is up inside 2-4 s (away from the blends) and not outside (the scripted rest
  // arm is level with the shoulder).
  const auto raise = right_hand_raise(m);
  const auto alone = right_hand_raise(scripted("wave with the right hand", 10, 0).motion);
  ASSERT_GT(alone[0], 0.3) << "the scripted wave must raise the hand";
  for (int t = 0; t < m.frames(); ++t) {
    const double s = t / kFps;
    if (s > 2.3 && s < 3.7) EXPECT_GT(raise[t], 0.3) << "t = " << s;
    if (s < 1.7 || s > 4.3) EXPECT_LT(raise[t], 0.05) << "t = " << s;
  }
  // The legs step through the walk (each second of 0-6 s) and the pelvis travels forwards.
  const JointTrack track = joint_track_from_motion(m);
  for (int sec = 0; sec < 6; ++sec) {
    JointTrack part = track;
    part.frames = 20;
    part.xyz.assign(track.xyz.begin() + sec * 20 * 22, track.xyz.begin() + (sec + 1) * 20 * 22);
    EXPECT_GT(gait_figures(part).thigh_swing_deg, 8.0) << "second " << sec;
  }
  const GaitFigures walk = gait_figures(joint_track_head(track, 118));
  EXPECT_GT(walk.travel_along_facing_m, 6.5);  // 1.2 m/s for ~5.9 s, no restart at the window seam
  // The squat drops the pelvis only after the walk.
  for (int t = 0; t < m.frames(); ++t) {
    const double s = t / kFps;
    if (s < 5.7) EXPECT_GT(m.translation(t).z(), 0.9) << "t = " << s;
    if (s > 7.2) EXPECT_LT(m.translation(t).z(), 0.65) << "t = " << s;
  }
  EXPECT_GE(r.generated_windows, 5);  // walk in 2 windows, wave, squat, background in 2
}

TEST(Timeline, NoJumpsAtBoundariesOrWindowSeams) {
  std::vector<TimelineEntry> shot = {{"walk forward", 0, 12, 0}, {"wave with the right hand", 3, 5, 1}};
  const Motion m = compose_timeline(shot, params(), scripted, parts_of).motion;
  const auto pos = forward_kinematics(m);
  double worst_step = 0, worst_joint_speed = 0;
  for (int t = 1; t < m.frames(); ++t) {
    const Vec3 d = m.translation(t) - m.translation(t - 1);
    worst_step = std::max(worst_step, std::hypot(d.x(), d.y()));
    for (int j = 0; j < 22; ++j)
      worst_joint_speed = std::max(worst_joint_speed, (pos[t * 22 + j] - pos[(t - 1) * 22 + j]).norm() * kFps);
  }
  EXPECT_LT(worst_step, 1.2 / kFps * 1.05);  // never faster than the walk itself: the root never jumps
  EXPECT_LT(worst_joint_speed, 6.0);         // m/s; a pop to a new window would be tens of m/s
}

// Joint accelerations (m/s^2) per frame t in [1, T-1) and joint, as the pytest continuity test
// measures them: |p(t+1) - 2 p(t) + p(t-1)| * fps^2.
std::vector<double> joint_accelerations(const Motion& m) {
  const auto p = forward_kinematics(m, 22);
  std::vector<double> a;
  for (int t = 1; t + 1 < m.frames(); ++t)
    for (int j = 0; j < 22; ++j)
      a.push_back((p[(t + 1) * 22 + j] - 2 * p[t * 22 + j] + p[(t - 1) * 22 + j]).norm() * m.fps * m.fps);
  return a;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[static_cast<size_t>(std::min<double>(v.size() - 1, q / 100.0 * (v.size() - 1)))];
}

// The cross-fade judged on real mocap: a real Bandai-Namco walk (each window from another
// offset, as the model's windows come in other phases) into a real HDM05 squat. This is the
// walk -> squat boundary of tests/python/test_timeline.py with real motion as the generator, so
// whatever that test finds at the boundary beyond this is the generated motion's, not the fade's.
TEST(Timeline, RealWalkIntoRealSquatAddsNoAccelerationAtTheBoundary) {
  const char* env = std::getenv("SINC_DATA_CACHE");
  const std::string cache = env && *env ? env : std::string(SINC_SOURCE_DIR) + "/build/data-cache";
  const std::string walk_path = cache + "/bandai-namco-2/Bandai-Namco-Research-Motiondataset-2/data/dataset-2_walk_normal_001.bvh";
  const std::string squat_path = cache + "/hdm05-subset/hdm05/test/10/HDM_mm_squat1Reps_040_120.amc";
  if (!std::ifstream(walk_path) || !std::ifstream(squat_path)) GTEST_SKIP() << "real data not unpacked under " << cache;
  const Motion walk = load_bvh_smpl(walk_path, kFps);
  const Motion squat = resample(load_motion_file(squat_path), kFps);
  ASSERT_GE(walk.frames(), 120);
  auto real = [&](const std::string& text, int frames, uint64_t seed) -> GeneratedMotion {
    Motion m(frames, kFps);
    const Motion& src = text == "walk forward" ? walk : squat;
    const int offset = text == "walk forward" ? static_cast<int>(seed % 17) : 0;
    for (int t = 0; t < frames; ++t) {
      const int k = text == "walk forward" ? std::min(walk.frames() - 1, offset + t)
                    : text == "squat"      ? std::min(squat.frames() - 1, t)
                                           : 0;  // the background stands in the squat's first pose
      m.set_translation(t, src.translation(k));
      for (int j = 0; j < 22; ++j) m.set_rotation(t, j, src.rotation(k, j));
    }
    return {canonicalize(m), {}};
  };
  const std::vector<TimelineEntry> shot = {{"walk forward", 0, 6, 0}, {"squat", 6, 8, 0}};
  const Motion m = compose_timeline(shot, params(), real, parts_of).motion;
  const std::vector<double> a = joint_accelerations(m);  // row t-1 = frame t
  const int boundary = static_cast<int>(6 * kFps);
  std::vector<double> in_window, away;
  for (size_t i = 0; i < a.size(); ++i) {
    const int t = static_cast<int>(i / 22) + 1;
    (std::abs(t - boundary) <= 6 ? in_window : away).push_back(a[i]);
  }
  const double squat_own95 = percentile(joint_accelerations(squat), 95);
  EXPECT_LE(percentile(in_window, 95), percentile(away, 99))
      << "the walk -> squat fade adds acceleration beyond the motion's own; the squat alone: " << squat_own95;
}

TEST(Timeline, ErrorsNameTheEntry) {
  auto fails_with = [](std::vector<TimelineEntry> shot, const std::string& what) {
    try {
      compose_timeline(shot, params(), scripted, parts_of);
      ADD_FAILURE() << "expected an error about " << what;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  fails_with({}, "no entries");
  fails_with({{"walk forward", 2, 1}}, "end must be after start");
  fails_with({{"walk forward", -1, 1}}, "before 0");
  fails_with({{"  ", 0, 1}}, "empty text");
  fails_with({{"walk forward", 0, 4, 0}, {"squat", 3, 5, 0}}, "overlaps entry 0");
  fails_with({{"walk forward", 0, 1000}}, "ends after");
}

// Tracks are assigned in one place: an entry without one gets the lowest track that no entry
// with a track uses during its span; given tracks are kept.
TEST(Timeline, EntriesWithoutATrackGetTheLowestFreeOne) {
  const auto tracked = timeline_with_tracks({{"walk forward", 0, 4}, {"wave with the right hand", 1, 2},
                                             {"clap", 1.5, 3}, {"bow", 5, 6}, {"run", 0, 1, 7}});
  std::vector<int> tracks;
  for (const auto& e : tracked) tracks.push_back(e.track);
  EXPECT_EQ(tracks, (std::vector<int>{0, 1, 2, 0, 7}));
  timeline_validate(tracked, TimelineParams());  // no two of them overlap on a track
}

}  // namespace
}  // namespace sinc
