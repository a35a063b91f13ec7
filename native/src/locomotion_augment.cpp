// Walks backwards and walks in a circle made from forward walks (see locomotion_augment.h).
#include "sinc/locomotion_augment.h"

#include <cmath>
#include <random>

#include "sinc/kinematics.h"
#include "sinc/skeleton.h"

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

Motion bent_onto_circle(const Motion& m, double degrees_per_second) {
  // New world point x' = R_t x + b_t with R_t = Rz(w t). Between frames t and t+1 the increment
  // keeps the stance ankle s_t fixed: b_{t+1} = b_t + R_t s_t - R_{t+1} s_t (ground plane only).
  const int T = m.frames();
  Motion out = m;
  if (T == 0) return out;
  const auto joints = forward_kinematics(m, kNumBodyJoints);
  const double w = degrees_per_second * M_PI / 180.0 / m.fps;
  Vec3 b = Vec3::Zero();
  for (int t = 0; t < T; ++t) {
    const Mat3 R = axis_rotation('z', w * t);
    out.set_rotation(t, 0, R * m.rotation(t, 0));
    out.set_translation(t, R * m.translation(t) + b);
    if (t + 1 == T) break;
    const Vec3& left = joints[static_cast<size_t>(t) * kNumBodyJoints + SMPL_LEFT_ANKLE];
    const Vec3& right = joints[static_cast<size_t>(t) * kNumBodyJoints + SMPL_RIGHT_ANKLE];
    Vec3 s = left.z() <= right.z() ? left : right;
    s.z() = 0.0;
    b += R * s - axis_rotation('z', w * (t + 1)) * s;
  }
  return out;
}

std::vector<Clip> locomotion_augmentations(const std::vector<const Clip*>& clips, uint64_t seed) {
  std::mt19937_64 rng(seed ^ 0x10c0a06e17ULL);
  std::uniform_real_distribution<double> rate(60.0, 90.0);
  std::vector<Clip> out;
  for (const Clip* c : clips) {
    if (c->content != "walk") continue;
    Clip back = *c;
    back.id += "#back";
    back.content = "walk-back";
    back.texts = {"walk backwards", "walk backward", "step backwards"};
    back.motion = time_reversed(c->motion);
    out.push_back(std::move(back));

    const bool left = rng() & 1;
    const double degrees = rate(rng);
    Clip circle = *c;
    circle.id += "#circle";
    circle.content = "walk-circle";
    const char* side = left ? "left" : "right";
    circle.texts = {"walk in a circle", "walk around in a circle", std::string("walk in a circle to the ") + side};
    circle.motion = bent_onto_circle(c->motion, left ? degrees : -degrees);
    out.push_back(std::move(circle));
  }
  return out;
}

}  // namespace sinc
