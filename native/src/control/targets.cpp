// Hands, feet and the head held at world points (sinc/control.h): two-bone limb IK for hands
// and feet, the spine bent towards the point for the head; blended in and out.
#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Geometry>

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

// The spine's joints that bend to move the head, pelvis side first.
constexpr int kSpineChain[] = {SMPL_SPINE1, SMPL_SPINE2, SMPL_SPINE3, SMPL_NECK};

// Frame t of `out` with the spine bent so the head moves towards `target` (cyclic coordinate
// descent from the neck down, each joint turning half of what would aim the head at the target,
// a few passes: the bend spreads over the spine instead of folding the neck). The head keeps
// its world orientation; arms and shoulders ride on the spine. Returns the head's position.
Vec3 reach_with_spine(Motion& out, int t, const std::vector<Vec3>& pos, const std::vector<Mat3>& rot,
                      const Vec3& target) {
  constexpr int kPasses = 10;
  constexpr int n = sizeof(kSpineChain) / sizeof(kSpineChain[0]);
  const size_t base = static_cast<size_t>(t) * kNumBodyJoints;
  Vec3 p[n + 1];
  Mat3 g[n + 1];
  for (int k = 0; k < n; ++k) {
    p[k] = pos[base + kSpineChain[k]];
    g[k] = rot[base + kSpineChain[k]];
  }
  p[n] = pos[base + SMPL_HEAD];
  g[n] = rot[base + SMPL_HEAD];
  for (int pass = 0; pass < kPasses; ++pass)
    for (int k = n - 1; k >= 0; --k) {
      const Vec3 a = p[n] - p[k], b = target - p[k];
      if (a.norm() < 1e-9 || b.norm() < 1e-9) continue;
      const Mat3 turn = Eigen::Quaterniond::Identity()
                            .slerp(0.5, Eigen::Quaterniond::FromTwoVectors(a, b))
                            .toRotationMatrix();
      for (int c = k + 1; c <= n; ++c) p[c] = p[k] + turn * (p[c] - p[k]);
      for (int c = k; c < n; ++c) g[c] = turn * g[c];
    }
  // Local rotations from the new globals: each chain joint under its (new) parent; the head
  // keeps its world orientation under the turned neck.
  Mat3 parent = rot[base + smpl_parents()[kSpineChain[0]]];
  for (int k = 0; k < n; ++k) {
    out.set_rotation(t, kSpineChain[k], parent.transpose() * g[k]);
    parent = g[k];
  }
  out.set_rotation(t, SMPL_HEAD, parent.transpose() * g[n]);
  return p[n];
}

}  // namespace

void validate_targets(const std::vector<Target>& targets, double seconds) {
  for (size_t i = 0; i < targets.size(); ++i) {
    const Target& g = targets[i];
    const std::string name = "targets: target " + std::to_string(i);
    check(g.joint >= 0 && g.joint < kNumBodyJoints && (chain_of(g.joint).first >= 0 || g.joint == SMPL_HEAD),
          name + ": joint " + std::to_string(g.joint) + " cannot be held (left_wrist, right_wrist, "
                 "left_ankle, right_ankle, head)");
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
      if (g.joint == SMPL_HEAD) {
        const Vec3 reached = reach_with_spine(next, t, pos, rot, P(SMPL_HEAD) + w * (g.position - P(SMPL_HEAD)));
        if (miss && time >= g.start - 1e-9 && time <= g.end + 1e-9)
          (*miss)[i] = std::max((*miss)[i], (reached - g.position).norm());
        continue;
      }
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
