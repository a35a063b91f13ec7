// Walks backwards and walks in a circle made from forward walks (see locomotion_augment.h).
#include "sinc/locomotion_augment.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "sinc/error.h"
#include "sinc/gait.h"
#include "sinc/kinematics.h"
#include "sinc/metrics.h"
#include "sinc/rotations.h"
#include "sinc/skeleton.h"
#include "sinc/strings.h"

namespace sinc {

Motion time_reversed(const Motion& m) {
  Motion r = m;
  const int T = m.frames(), J = m.num_joints;
  for (int t = 0; t < T; ++t) {
    for (int k = 0; k < J * 3; ++k) r.poses[static_cast<size_t>(t) * J * 3 + k] = m.poses[static_cast<size_t>(T - 1 - t) * J * 3 + k];
    for (int k = 0; k < 3; ++k) r.trans[static_cast<size_t>(t) * 3 + k] = m.trans[static_cast<size_t>(T - 1 - t) * 3 + k];
  }
  return r;
}

namespace {
// The motion turned about Z by yaw[t] (radians) at frame t. New world point x' = R_t x + b_t
// with R_t = Rz(yaw[t]); between frames t and t+1 the increment keeps the stance ankle s_t fixed:
// b_{t+1} = b_t + R_t s_t - R_{t+1} s_t (ground plane only), so a planted foot stays planted.
Motion turned_progressively(const Motion& m, const std::vector<double>& yaw) {
  const int T = m.frames();
  Motion out = m;
  if (T == 0) return out;
  const auto joints = forward_kinematics(m, kNumBodyJoints);
  Vec3 b = Vec3::Zero();
  for (int t = 0; t < T; ++t) {
    const Mat3 R = axis_rotation('z', yaw[t]);
    out.set_rotation(t, 0, R * m.rotation(t, 0));
    out.set_translation(t, R * m.translation(t) + b);
    if (t + 1 == T) break;
    const Vec3& left = joints[static_cast<size_t>(t) * kNumBodyJoints + SMPL_LEFT_ANKLE];
    const Vec3& right = joints[static_cast<size_t>(t) * kNumBodyJoints + SMPL_RIGHT_ANKLE];
    Vec3 s = left.z() <= right.z() ? left : right;
    s.z() = 0.0;
    b += R * s - axis_rotation('z', yaw[t + 1]) * s;
  }
  return out;
}

// The body's heading (radians, unwrapped) smoothed by a straight-line fit over a centred window
// of about one stride (shorter at the ends): the path's turning without the pelvis' sway in
// each step, which a straightened gait keeps.
std::vector<double> stride_smoothed_heading(const Motion& m) {
  constexpr double kStrideSeconds = 1.0;  // a jog's stride is ~0.9 s, a walk's ~1.1 s
  const JointTrack track = joint_track_from_motion(m);
  const int T = track.frames, half = std::max(1, static_cast<int>(std::lround(0.5 * kStrideSeconds * m.fps)));
  std::vector<double> heading(static_cast<size_t>(T));
  for (int t = 0; t < T; ++t) {
    const double h = joint_track_heading(track, t);
    heading[t] = t == 0 ? h : heading[t - 1] + std::remainder(h - heading[t - 1], 2 * M_PI);
  }
  std::vector<double> smooth(static_cast<size_t>(T));
  for (int t = 0; t < T; ++t) {
    const int a = std::max(0, t - half), b = std::min(T - 1, t + half);
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int k = a; k <= b; ++k) {
      const double x = k - t;
      n += 1, sx += x, sy += heading[k], sxx += x * x, sxy += x * heading[k];
    }
    const double det = n * sxx - sx * sx;
    // The fitted line's value at x = 0 (frame t): (sy sxx - sx sxy) / det.
    smooth[t] = det > 1e-12 ? (sy * sxx - sx * sxy) / det : sy / n;
  }
  return smooth;
}
}  // namespace

Motion bent_onto_circle(const Motion& m, double degrees_per_second) {
  const double w = degrees_per_second * M_PI / 180.0 / m.fps;
  std::vector<double> yaw(static_cast<size_t>(m.frames()));
  for (int t = 0; t < m.frames(); ++t) yaw[t] = w * t;
  return turned_progressively(m, yaw);
}

Motion straightened(const Motion& m) {
  m.validate("straightened");
  const int T = m.frames();
  if (T < 2) return m;
  // Turned back by its own smoothed heading, frame by frame: HDM05's circling jogs start almost
  // straight and turn hard at the end, and a constant counter-turn left them facing 30-60 degrees
  // off their first frame's heading for most of the clip (a "straight" jog that curved).
  const std::vector<double> smooth = stride_smoothed_heading(m);
  std::vector<double> yaw(static_cast<size_t>(T));
  for (int t = 0; t < T; ++t) yaw[t] = smooth[0] - smooth[t];
  return turned_progressively(m, yaw);
}

namespace {
constexpr const char* kStraightSuffix = "#straight";  // id suffix of straightened_jogs' clips

// A made clip: the source's split, style and parts, a new id suffix, content, texts and motion.
Clip derived_clip(const Clip& source, const std::string& id_suffix, const std::string& content,
                  std::vector<std::string> texts, Motion motion) {
  Clip c = source;
  c.id += id_suffix;
  c.content = content;
  c.texts = std::move(texts);
  c.motion = std::move(motion);
  return c;
}
}  // namespace

std::vector<Clip> straightened_jogs(const std::vector<const Clip*>& clips) {
  std::vector<Clip> out;
  for (const Clip* c : clips)
    if (c->content == "jogLeftCircle4StepsRstart")
      out.push_back(derived_clip(*c, kStraightSuffix, "jog", {"jog", "jog straight ahead", "jog in a straight line"},
                                 straightened(c->motion)));
  return out;
}

std::vector<Clip> locomotion_augmentations(const std::vector<const Clip*>& clips, uint64_t seed) {
  std::mt19937_64 rng(seed ^ 0x10c0a06e17ULL);
  std::uniform_real_distribution<double> rate(60.0, 90.0);
  std::vector<Clip> out;
  for (const Clip* c : clips) {
    if (c->content != "walk") continue;
    out.push_back(derived_clip(*c, "#back", "walk-back", {"walk backwards", "walk backward", "step backwards"},
                               time_reversed(c->motion)));
    const bool left = rng() & 1;
    const double degrees = rate(rng);
    const std::string side = left ? "left" : "right";
    out.push_back(derived_clip(*c, "#circle", "walk-circle",
                               {"walk in a circle", "walk around in a circle", "walk in a circle to the " + side},
                               bent_onto_circle(c->motion, left ? degrees : -degrees)));
  }
  return out;
}

namespace {
int min_cycle_frames(double min_cycle_seconds, double fps) {
  return std::max(2, static_cast<int>(std::lround(min_cycle_seconds * fps)));
}
// Too short to hold two cycles (and the frame after the second): nothing to loop.
bool holds_two_cycles(int frames, int min_cycle) { return frames >= 2 * min_cycle + 1; }

// Per frame: the 22 joints relative to the pelvis and their velocities (scaled by 0.1 s, so a
// 1 m/s mismatch weighs as 0.1 m), both in the body's heading frame: what must match at a seam.
std::vector<Vec3> heading_frame_pose(const JointTrack& track) {
  const int T = track.frames, J = kNumBodyJoints;
  std::vector<Vec3> out(static_cast<size_t>(T) * 2 * J);
  for (int t = 0; t < T; ++t) {
    const Mat3 undo = axis_rotation('z', -joint_track_heading(track, t));
    const int next = std::min(T - 1, t + 1), prev = next - 1;
    for (int j = 0; j < J; ++j) {
      Vec3 rel = track.at(t, j) - track.at(t, SMPL_PELVIS);
      rel.z() = track.at(t, j).z();  // heights stay absolute: a crouch must not match a stand
      out[static_cast<size_t>(t) * 2 * J + j] = undo * rel;
      out[static_cast<size_t>(t) * 2 * J + J + j] = undo * (track.at(next, j) - track.at(prev, j)) * (0.1 * track.fps);
    }
  }
  return out;
}
}  // namespace

GaitCycle best_gait_cycle(const Motion& m, double min_cycle_seconds) {
  m.validate("best_gait_cycle");
  const JointTrack track = joint_track_from_motion(m);
  const int T = track.frames, J = kNumBodyJoints;
  const int min_cycle = min_cycle_frames(min_cycle_seconds, m.fps);
  check(holds_two_cycles(T, min_cycle), "best_gait_cycle: " + std::to_string(T) + " frames are fewer than two cycles of " +
                                    std::to_string(min_cycle) + " frames");
  const std::vector<Vec3> pose = heading_frame_pose(track);
  GaitCycle best;
  best.error = std::numeric_limits<double>::infinity();
  for (int a = 0; a + min_cycle < T - 1; ++a)
    for (int b = a + min_cycle; b < T - 1; ++b) {  // b < T-1: frame b's successor exists for the tail
      double sum = 0;
      for (int k = 0; k < 2 * J; ++k)
        sum += (pose[static_cast<size_t>(a) * 2 * J + k] - pose[static_cast<size_t>(b) * 2 * J + k]).squaredNorm();
      const double e = std::sqrt(sum / (2 * J));
      if (e < best.error) best = {a, b, e};
    }
  return best;
}

Motion looped_gait(const Motion& m, const GaitCycle& cycle, double seconds) {
  m.validate("looped_gait");
  const int T = m.frames();
  check(cycle.a >= 0 && cycle.a < cycle.b && cycle.b < T,
        "looped_gait: cycle " + std::to_string(cycle.a) + ".." + std::to_string(cycle.b) + " is not inside " +
            std::to_string(T) + " frames");
  check(std::isfinite(seconds) && seconds <= 600, "looped_gait: seconds must be finite and at most 600");
  const int target = static_cast<int>(std::ceil(seconds * m.fps));
  if (T >= target) return m;
  const JointTrack track = joint_track_from_motion(m);
  // The rigid move taking frame a's pelvis and heading onto frame b's (ground plane only).
  const double turn = joint_track_heading(track, cycle.b) - joint_track_heading(track, cycle.a);
  const Mat3 R = axis_rotation('z', turn);
  Vec3 shift = m.translation(cycle.b) - R * m.translation(cycle.a);
  shift.z() = 0;
  const int period = cycle.b - cycle.a, repeats = (target - T + period - 1) / period;
  Motion out(T + repeats * period, m.fps, m.num_joints);
  int f = 0;
  auto copy = [&](int src, const Mat3& Rg, const Vec3& tg) {
    for (int j = 1; j < m.num_joints; ++j) out.set_rotation(f, j, m.rotation(src, j));
    out.set_rotation(f, 0, Rg * m.rotation(src, 0));
    out.set_translation(f, Rg * m.translation(src) + tg);
    ++f;
  };
  Mat3 Rg = Mat3::Identity();
  Vec3 tg = Vec3::Zero();
  for (int src = 0; src < cycle.b; ++src) copy(src, Rg, tg);
  for (int r = 0; r < repeats; ++r) {
    tg = Rg * shift + tg;  // G_{r+1} = G_r o G_1
    Rg = Rg * R;
    for (int src = cycle.a; src < cycle.b; ++src) copy(src, Rg, tg);
  }
  for (int src = cycle.b; src < T; ++src) copy(src, Rg, tg);
  return out;
}

bool is_loopable_gait(const std::string& content) {
  // (a turn is not a cycle: looped, it would spiral)
  return content == "run" || content == "dash" || content == "jogLeftCircle4StepsRstart" || content == "jog" ||
         content == "walk" ||
         content == "walk-left" || content == "walk-right" || content == "sneak2StepsLStart";
}

std::vector<Clip> looped_gaits(const std::vector<const Clip*>& clips, double seconds, double max_seam_m) {
  std::vector<Clip> out;
  for (const Clip* c : clips) {
    if (!is_loopable_gait(c->content) || c->motion.seconds() >= seconds) continue;
    if (!holds_two_cycles(c->motion.frames(), min_cycle_frames(kMinGaitCycleSeconds, c->motion.fps))) continue;
    const GaitCycle cycle = best_gait_cycle(c->motion);
    if (cycle.error > max_seam_m) continue;
    Motion looped = looped_gait(c->motion, cycle, seconds);
    // A straightened clip turns 0 in all but not within each cycle (its source's turn was not
    // uniform): repeating its best cycle would jog a circle again (67-191 degrees in 6 s for the
    // data's jogs), so the loop is straightened once more.
    if (ends_with(c->id, kStraightSuffix)) looped = straightened(looped);
    out.push_back(derived_clip(*c, "#loop", c->content, c->texts, std::move(looped)));
  }
  return out;
}

}  // namespace sinc
