#include "sinc/velocity_baseline.h"

#include <cmath>

#include "sinc/error.h"
#include "sinc/kinematics.h"

namespace sinc {
namespace {
constexpr double kTurnRadius = 0.3;  // metres: converts the root's angular speed to a speed
}

PartSpeeds part_speeds(const Motion& m) {
  m.validate("part_speeds");
  const int T = m.frames();
  check(T >= 2, "part_speeds: need at least 2 frames, got " + std::to_string(T));
  const int J = 22;
  const std::vector<Vec3> world = forward_kinematics(m, J);
  // Joint positions in the pelvis frame.
  std::vector<Vec3> local(world.size());
  for (int t = 0; t < T; ++t) {
    const Mat3 Rt = m.rotation(t, 0).transpose();
    const Vec3 pelvis = world[static_cast<size_t>(t) * J];
    for (int j = 0; j < J; ++j) local[static_cast<size_t>(t) * J + j] = Rt * (world[static_cast<size_t>(t) * J + j] - pelvis);
  }
  PartSpeeds s{};
  for (int t = 1; t < T; ++t) {
    const size_t now = static_cast<size_t>(t) * J, before = static_cast<size_t>(t - 1) * J;
    const double linear = (world[now] - world[before]).norm();
    const Mat3 dR = m.rotation(t - 1, 0).transpose() * m.rotation(t, 0);
    const double angle = std::acos(std::max(-1.0, std::min(1.0, (dR.trace() - 1.0) / 2.0)));
    s[PART_GLOBAL] += (linear + kTurnRadius * angle) * m.fps;
    for (int p = PART_TORSO; p < kNumParts; ++p) {
      const auto& joints = part_joints(static_cast<BodyPart>(p));
      double sum = 0;
      for (int j : joints) sum += (local[now + j] - local[before + j]).norm();
      s[p] += sum / joints.size() * m.fps;
    }
  }
  for (double& v : s) v /= (T - 1);
  return s;
}

PartSpeedStats PartSpeedStats::fit(const std::vector<PartSpeeds>& speeds) {
  check(speeds.size() >= 2, "PartSpeedStats::fit: need at least 2 motions");
  PartSpeedStats st;
  for (const auto& s : speeds)
    for (int p = 0; p < kNumParts; ++p) st.mean[p] += s[p] / speeds.size();
  for (const auto& s : speeds)
    for (int p = 0; p < kNumParts; ++p) st.std[p] += (s[p] - st.mean[p]) * (s[p] - st.mean[p]) / speeds.size();
  for (double& v : st.std) v = std::sqrt(v);
  return st;
}

PartSet velocity_parts(const PartSpeeds& speeds, const PartSpeedStats& stats, double threshold) {
  PartSet out;
  for (int p = 0; p < kNumParts; ++p) {
    const double z = (speeds[p] - stats.mean[p]) / (stats.std[p] + 1e-9);
    out.set(static_cast<BodyPart>(p), z > threshold);
  }
  return out;
}

}  // namespace sinc
