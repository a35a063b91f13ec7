// Fitting a generated sample to the animator's constraints by optimising its latent through
// the decoder (after DNO, Karunratanakul et al. CVPR 2024, with the VAE's z in place of the
// diffusion noise): the body's own legs and turns make the path, the key poses, the held
// hands, instead of a warp or IK bending a motion made without them. Exact hits are left to
// the control layer's warp and IK afterwards (sinc/control.h).
#pragma once
#include <optional>
#include <vector>

#include "sinc/model.h"
#include "sinc/motion.h"

namespace sinc {

// Constraints in the decoded motion's own frame (features_to_motion: the pelvis starts over the
// origin, Z up), each with a weight; a loss term per kind, mean squared error in metres.
struct LatentFitConstraints {
  // The pelvis' ground position per frame: frames * 2 (x, y) and frames weights (0 = free).
  std::vector<double> pelvis_xy;
  std::vector<double> pelvis_weight;
  // The body's heading per frame (radians, sinc/features.h root_heading: the pelvis' forward
  // axis on the ground) and its weights: without it a fit follows a curve sideways.
  std::vector<double> heading;
  std::vector<double> heading_weight;
  struct Joint {
    int frame = 0;
    int joint = 0;                  // SMPL-22 index
    Vec3 position = Vec3::Zero();
    bool root_relative = true;      // position minus the pelvis' (the pose and its facing), else world
    double weight = 1.0;
  };
  std::vector<Joint> joints;
  // A whole clip to decode (frames long, the model's fps): the training's reconstruction term,
  // smooth-L1 of the normalised features (sinc/features.h, the model's root velocity frame),
  // times motion_weight. Encoding by optimisation: how far the encoder's latent is from the best
  // the decoder can do on the loss it was trained with (scripts/latent-headroom.py).
  std::optional<Motion> motion;
  double motion_weight = 1.0;
};

struct LatentFitParams {
  int iterations = 40;            // Adam steps on z
  double learning_rate = 0.05;
  // Weight of |z - z0|^2 / latent_dim: keeps the fitted latent near the sampled one (where the
  // decoder makes motions like the data's) so the constraints bend the sample, not replace it.
  double prior_weight = 0.05;
};

struct LatentFit {
  std::vector<float> z;               // latent_dim floats
  Motion motion;                      // decoded from z, no foot lock
  std::vector<float> contacts;        // frames * 4 contact probabilities (empty without contact outputs)
  std::vector<double> losses;         // constraint loss before each step, then after the last
};

// Optimises one latent z0 (latent_dim floats, e.g. from Model::sample_latents) for `frames`
// frames. Throws sinc::Error on a wrong-sized z0, frames outside the model's range, constraint
// arrays of the wrong length, joints or frames out of range or non-finite values.
LatentFit fit_latent(const Model& model, const std::vector<float>& z0, int frames,
                     const LatentFitConstraints& constraints, const LatentFitParams& params = LatentFitParams());

}  // namespace sinc
