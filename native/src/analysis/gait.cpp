#include "sinc/gait.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "sinc/error.h"
#include "sinc/skeleton.h"

namespace sinc {

namespace {
double horizontal_speed(const JointTrack& t, int f, int joint) {
  const Vec3 d = t.at(f, joint) - t.at(f - 1, joint);
  return std::hypot(d.x(), d.y()) * t.fps;
}

double wrap_angle(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a < -M_PI) a += 2 * M_PI;
  return a;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  double m = v[mid];
  if (v.size() % 2 == 0) m = 0.5 * (m + *std::max_element(v.begin(), v.begin() + mid));
  return m;
}

double stddev(const std::vector<double>& v) {
  double mean = 0;
  for (double x : v) mean += x;
  mean /= v.size();
  double var = 0;
  for (double x : v) var += (x - mean) * (x - mean);
  return std::sqrt(var / v.size());
}
}  // namespace

GaitFigures gait_figures(const JointTrack& t, const GaitParams& p) {
  joint_track_validate(t, "gait_figures");
  check(t.frames >= 2, "gait_figures: need at least 2 frames, have " + std::to_string(t.frames));
  GaitFigures g;
  g.seconds = t.frames / t.fps;

  // Stance slip and pelvis speed.
  std::vector<double> ratios;
  double speed_sum = 0;
  for (int f = 1; f < t.frames; ++f) {
    const double pelvis = horizontal_speed(t, f, SMPL_PELVIS);
    speed_sum += pelvis;
    if (pelvis <= p.moving_speed) continue;
    const int lower = t.at(f, SMPL_LEFT_ANKLE).z() <= t.at(f, SMPL_RIGHT_ANKLE).z() ? SMPL_LEFT_ANKLE : SMPL_RIGHT_ANKLE;
    ratios.push_back(horizontal_speed(t, f, lower) / pelvis);
  }
  g.pelvis_speed = speed_sum / (t.frames - 1);
  g.moving_frames = static_cast<int>(ratios.size());
  g.stance_slip = median(std::move(ratios));

  // Cadence: which ankle is lower, switching only past the hysteresis.
  int lower = 0, switches = 0;  // -1 left lower, +1 right lower, 0 undecided
  for (int f = 0; f < t.frames; ++f) {
    const double dz = t.at(f, SMPL_LEFT_ANKLE).z() - t.at(f, SMPL_RIGHT_ANKLE).z();  // > 0: right lower
    const int now = dz > p.cadence_hysteresis ? 1 : dz < -p.cadence_hysteresis ? -1 : 0;
    if (now == 0) continue;
    if (lower != 0 && now != lower) ++switches;
    lower = now;
  }
  g.cadence = switches / g.seconds;

  // Thigh swing in each frame's own facing frame, and the heading's turn.
  std::vector<double> angle[2];
  double turn = 0, previous = joint_track_heading(t, 0);
  for (int f = 0; f < t.frames; ++f) {
    const double heading = joint_track_heading(t, f);
    if (f > 0) turn += wrap_angle(heading - previous);
    previous = heading;
    const double fx = std::cos(heading), fy = std::sin(heading);
    const int hips[2] = {SMPL_LEFT_HIP, SMPL_RIGHT_HIP}, knees[2] = {SMPL_LEFT_KNEE, SMPL_RIGHT_KNEE};
    for (int s = 0; s < 2; ++s) {
      const Vec3 thigh = t.at(f, knees[s]) - t.at(f, hips[s]);
      const double forward = thigh.x() * fx + thigh.y() * fy;
      angle[s].push_back(std::atan2(forward, -thigh.z()));
    }
  }
  g.thigh_swing_deg = 0.5 * (stddev(angle[0]) + stddev(angle[1])) * 180.0 / M_PI;
  g.turn_deg = turn * 180.0 / M_PI;

  const double h0 = joint_track_heading(t, 0);
  const Vec3 d = t.at(t.frames - 1, SMPL_PELVIS) - t.at(0, SMPL_PELVIS);
  g.travel_along_facing_m = d.x() * std::cos(h0) + d.y() * std::sin(h0);
  return g;
}

}  // namespace sinc
