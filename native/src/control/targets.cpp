// Hands and feet held at world points (sinc/control.h): two-bone limb IK, blended in and out.
#include <algorithm>
#include <cmath>
#include <string>

#include "sinc/control.h"
#include "sinc/easing.h"
#include "sinc/error.h"
#include "sinc/kinematics.h"
#include "sinc/limb_ik.h"
#include "sinc/skeleton.h"

namespace sinc {
namespace {

constexpr double kBlendSeconds = 0.25;

// root, middle of the chain ending at a target joint; {-1, -1} for joints without one.
std::pair<int, int> chain_of(int joint) {
  switch (joint) {
    case SMPL_LEFT_WRIST: return {SMPL_LEFT_SHOULDER, SMPL_LEFT_ELBOW};
    case SMPL_RIGHT_WRIST: return {SMPL_RIGHT_SHOULDER, SMPL_RIGHT_ELBOW};
    case SMPL_LEFT_ANKLE: return {SMPL_LEFT_HIP, SMPL_LEFT_KNEE};
    case SMPL_RIGHT_ANKLE: return {SMPL_RIGHT_HIP, SMPL_RIGHT_KNEE};
    default: return {-1, -1};
  }
}

}  // namespace

void validate_targets(const std::vector<Target>& targets, double seconds) {
  for (size_t i = 0; i < targets.size(); ++i) {
    const Target& g = targets[i];
    const std::string name = "targets: target " + std::to_string(i);
    check(g.joint >= 0 && g.joint < kNumBodyJoints && chain_of(g.joint).first >= 0,
          name + ": joint " + std::to_string(g.joint) + " cannot be held (hands and feet: left_wrist, right_wrist, "
                 "left_ankle, right_ankle)");
    check(std::isfinite(g.start) && std::isfinite(g.end) && g.position.allFinite(), name + " is not a finite number");
    check(g.start <= g.end, name + " ends before it starts");
    check(g.start >= -1e-9 && g.end <= seconds + 1e-9,
          name + " (" + std::to_string(g.start) + " to " + std::to_string(g.end) + " s) is outside the clip (0 to " +
              std::to_string(seconds) + " s)");
  }
}

Motion hold_targets(const Motion& m, const std::vector<Target>& targets, std::vector<double>* miss) {
  m.validate("hold_targets");
  check(m.num_joints >= kNumBodyJoints, "hold_targets: the motion needs 22 joints");
  validate_targets(targets, m.frames() / m.fps);
  Motion out = m;
  if (miss) miss->assign(targets.size(), 0.0);
  for (size_t i = 0; i < targets.size(); ++i) {
    const Target& g = targets[i];
    const auto [root, middle] = chain_of(g.joint);
    const std::vector<Vec3> pos = forward_kinematics(out, kNumBodyJoints);
    const std::vector<Mat3> rot = global_rotations(out, -1, kNumBodyJoints);
    Motion next = out;
    for (int t = 0; t < m.frames(); ++t) {
      const double time = t / m.fps;
      const double w = time < g.start ? smoothstep(1 - (g.start - time) / kBlendSeconds)
                       : time > g.end ? smoothstep(1 - (time - g.end) / kBlendSeconds)
                                      : 1.0;
      if (w <= 0) continue;
      auto P = [&](int j) { return pos[static_cast<size_t>(t) * kNumBodyJoints + j]; };
      const double reach = (P(middle) - P(root)).norm() + (P(g.joint) - P(middle)).norm();
      const Vec3 wanted = P(g.joint) + w * (g.position - P(g.joint));
      // Out of reach: the closest point the limb reaches, straight towards the wanted one.
      const Vec3 from_root = wanted - P(root);
      const Vec3 target = from_root.norm() <= reach ? wanted : Vec3(P(root) + from_root.normalized() * reach);
      const Vec3 reached = reach_with_limb(next, t, pos, rot, root, middle, g.joint, target, 0.0);
      if (miss && time >= g.start - 1e-9 && time <= g.end + 1e-9)
        (*miss)[i] = std::max((*miss)[i], (reached - g.position).norm());
    }
    out = std::move(next);
  }
  return out;
}

}  // namespace sinc
