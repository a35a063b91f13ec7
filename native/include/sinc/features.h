// The 135-d model features (DESIGN §1, "global velocity and y" layout) and their inverse.
// Per frame: [0] root height (trans z); [1:3] ground-plane velocity of trans (x, y), frame
// difference, first frame 0; [3:135] 22 joints x 6D rotation (first two rows).
// Features are computed on the canonicalised motion. The velocity is in the canonical world
// frame (DESIGN §1) or, RootVelocityFrame::Heading, in the frame's own heading frame (as
// HumanML3D): a walk in a circle then has a constant velocity instead of one that turns
// through every direction, and a heading error turns the path, not the body against it.
#pragma once
#include <string>
#include <vector>

#include "sinc/motion.h"

namespace sinc {

constexpr int kFeatureDim = 135;

enum class RootVelocityFrame { World, Heading };

// The heading angle (about Z, from +X) of a global root orientation: the body's forward
// direction (rest +Z) in the ground plane, its up axis when lying flat.
double root_heading(const Mat3& global_orientation);

// Canonicalise: R = rotation about Z by the frame-0 heading (the body's forward direction,
// exact; see features.cpp for why not the reference's axis-angle shortcut), so the body faces
// world -X at frame 0; every frame's global orientation G -> R^T G, translation xy rotated by R^T's 2x2 block,
// trajectory shifted to start at the xy origin (height kept).
Motion canonicalize(const Motion& m);
// frames * 135 floats, row-major. Uses the first 22 joints.
std::vector<float> motion_to_features(const Motion& m, RootVelocityFrame frame = RootVelocityFrame::World);
// Inverse: cumulative sum of velocities, trajectory starting at the origin.
Motion features_to_motion(const float* features, int frames, double fps,
                          RootVelocityFrame frame = RootVelocityFrame::World);

// Per-dimension normalisation (x - mean) / (std + 1e-5).
struct Normalizer {
  std::vector<float> mean;  // kFeatureDim
  std::vector<float> std;   // kFeatureDim
  static constexpr float kEps = 1e-5f;
  // Statistics over all frames of the given feature arrays (each frames*135).
  static Normalizer fit(const std::vector<std::vector<float>>& feature_sets);
  void apply(float* x, int frames) const;
  void inverse(float* x, int frames) const;
  bool valid() const { return mean.size() == kFeatureDim && std.size() == kFeatureDim; }
};

}  // namespace sinc
