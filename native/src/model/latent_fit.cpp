// fit_latent (sinc/latent_fit.h): Adam on the latent z through the decoder and differentiable
// forward kinematics (geometric_loss.cpp's), against the constraints plus a pull towards z0.
#include "sinc/latent_fit.h"

#include <cmath>
#include <string>

#include "model_impl.h"
#include "sinc/error.h"
#include "sinc/features.h"
#include "sinc/foot_contact.h"
#include "sinc/skeleton.h"

namespace sinc {

namespace {
void check_constraints(const LatentFitConstraints& c, int frames, double fps) {
  if (!c.pelvis_xy.empty() || !c.pelvis_weight.empty()) {
    check(c.pelvis_xy.size() == static_cast<size_t>(frames) * 2,
          "fit_latent: pelvis_xy needs frames * 2 values (" + std::to_string(frames * 2) + "), got " +
              std::to_string(c.pelvis_xy.size()));
    check(c.pelvis_weight.size() == static_cast<size_t>(frames),
          "fit_latent: pelvis_weight needs one weight per frame (" + std::to_string(frames) + "), got " +
              std::to_string(c.pelvis_weight.size()));
    for (double v : c.pelvis_xy) check(std::isfinite(v), "fit_latent: non-finite pelvis position");
    for (double w : c.pelvis_weight) check(std::isfinite(w) && w >= 0, "fit_latent: pelvis weights must be finite and >= 0");
  }
  if (!c.heading.empty() || !c.heading_weight.empty()) {
    check(c.heading.size() == static_cast<size_t>(frames) && c.heading_weight.size() == static_cast<size_t>(frames),
          "fit_latent: heading and heading_weight need one value per frame (" + std::to_string(frames) + ")");
    for (size_t i = 0; i < c.heading.size(); ++i)
      check(std::isfinite(c.heading[i]) && std::isfinite(c.heading_weight[i]) && c.heading_weight[i] >= 0,
            "fit_latent: non-finite heading or negative weight");
  }
  for (const auto& j : c.joints) {
    check(j.frame >= 0 && j.frame < frames, "fit_latent: joint constraint at frame " + std::to_string(j.frame) +
                                                " outside the clip's " + std::to_string(frames) + " frames");
    check(j.joint >= 0 && j.joint < kNumBodyJoints, "fit_latent: joint index " + std::to_string(j.joint) +
                                                        " outside SMPL's 22 joints");
    check(j.position.allFinite() && std::isfinite(j.weight) && j.weight >= 0,
          "fit_latent: non-finite joint constraint or negative weight");
  }
  if (c.motion) {
    check(c.motion->frames() == frames, "fit_latent: the target motion has " + std::to_string(c.motion->frames()) +
                                            " frames, the fit " + std::to_string(frames));
    check(std::abs(c.motion->fps - fps) < 1e-6,
          "fit_latent: the target motion must be at the model's " + std::to_string(fps) + " fps");
    check(std::isfinite(c.motion_weight) && c.motion_weight >= 0, "fit_latent: motion_weight must be finite and >= 0");
    c.motion->validate("fit_latent: target motion");
  }
}

// The root's forward axis on the ground, unit length [T,2], from un-normalised features [1,T,135].
torch::Tensor root_forward(const torch::Tensor& f) {
  auto forward = detail::root_forward_on_ground(f).squeeze(0);
  return forward / forward.norm(2, -1, true).clamp_min(1e-6);
}

torch::Tensor tensor_of(const std::vector<double>& v, std::vector<int64_t> shape) {
  return torch::tensor(v, torch::kFloat64).to(torch::kFloat32).reshape(shape);
}
}  // namespace

LatentFit fit_latent(const Model& model, const std::vector<float>& z0, int frames,
                     const LatentFitConstraints& constraints, const LatentFitParams& params) {
  const ModelConfig& cfg = model.config();
  const int64_t d = cfg.latent_dim;
  check(z0.size() == static_cast<size_t>(d),
        "fit_latent: z0 needs latent_dim (" + std::to_string(d) + ") floats, got " + std::to_string(z0.size()));
  for (float v : z0) check(std::isfinite(v), "fit_latent: non-finite z0");
  check(frames >= 2 && frames <= cfg.max_frames,
        "fit_latent: frames must be in [2, " + std::to_string(cfg.max_frames) + "], got " + std::to_string(frames));
  check(params.iterations >= 0 && params.iterations <= 10000, "fit_latent: iterations must be in [0, 10000]");
  check(std::isfinite(params.learning_rate) && params.learning_rate > 0, "fit_latent: learning_rate must be > 0");
  check(std::isfinite(params.prior_weight) && params.prior_weight >= 0, "fit_latent: prior_weight must be >= 0");
  check_constraints(constraints, frames, cfg.fps);
  check(model.normalizer().valid(), "fit_latent: model has no normalisation statistics");

  // Generation is serialised by the model's mutex (eval mode, the decoder's cache); the
  // decoder's parameters are only read: gradients are taken with respect to z alone.
  auto& impl = const_cast<Model&>(model).impl();
  std::lock_guard<std::mutex> lock(impl.mutex);
  impl.vae->eval();
  const auto device = impl.device;
  const detail::Geometry g = detail::geometry_make(impl.normalizer, cfg.fps, device, cfg.root_velocity);

  const auto start = torch::from_blob(const_cast<float*>(z0.data()), {1, d}, torch::kFloat32).clone().to(device);
  auto z = start.clone().requires_grad_(true);
  auto valid = torch::ones({1, frames}, torch::TensorOptions().dtype(torch::kBool).device(device));

  const bool has_pelvis = !constraints.pelvis_xy.empty();
  torch::Tensor pelvis_target, pelvis_w;
  if (has_pelvis) {
    pelvis_target = tensor_of(constraints.pelvis_xy, {frames, 2}).to(device);
    pelvis_w = tensor_of(constraints.pelvis_weight, {frames}).to(device);
  }
  const bool has_heading = !constraints.heading.empty();
  torch::Tensor heading_target, heading_w;
  if (has_heading) {
    std::vector<double> unit;
    for (double h : constraints.heading) {
      unit.push_back(std::cos(h));
      unit.push_back(std::sin(h));
    }
    heading_target = tensor_of(unit, {frames, 2}).to(device);
    heading_w = tensor_of(constraints.heading_weight, {frames}).to(device);
  }
  torch::Tensor motion_target;  // normalised features [1,T,135]
  if (constraints.motion) {
    auto f = motion_to_features(*constraints.motion, cfg.root_velocity);
    impl.normalizer.apply(f.data(), frames);
    motion_target = torch::from_blob(f.data(), {1, frames, kFeatureDim}, torch::kFloat32).clone().to(device);
  }
  std::vector<int64_t> jt_frame, jt_joint;
  std::vector<double> jt_pos, jt_rel, jt_w;
  for (const auto& j : constraints.joints) {
    jt_frame.push_back(j.frame);
    jt_joint.push_back(j.joint);
    for (int k = 0; k < 3; ++k) jt_pos.push_back(j.position[k]);
    jt_rel.push_back(j.root_relative ? 1.0 : 0.0);
    jt_w.push_back(j.weight);
  }
  const int64_t J = static_cast<int64_t>(jt_frame.size());
  torch::Tensor j_frame, j_joint, j_pos, j_rel, j_w;
  if (J > 0) {
    j_frame = torch::tensor(jt_frame, torch::kInt64).to(device);
    j_joint = torch::tensor(jt_joint, torch::kInt64).to(device);
    j_pos = tensor_of(jt_pos, {J, 3}).to(device);
    j_rel = tensor_of(jt_rel, {J, 1}).to(device);
    j_w = tensor_of(jt_w, {J}).to(device);
  }

  // The constraint loss of a decoded clip [1,T,135+C] (normalised features).
  auto constraint_loss = [&](const torch::Tensor& out) {
    auto f = out.narrow(-1, 0, kFeatureDim) * g.scale + g.mean;  // [1,T,135]
    auto loss = torch::zeros({}, f.options());
    if (motion_target.defined())
      loss = loss + constraints.motion_weight *
                        torch::smooth_l1_loss(out.narrow(-1, 0, kFeatureDim), motion_target, at::Reduction::Mean, 1.0);
    // The pelvis' ground track as features_to_motion integrates it: frame 0 at the origin.
    auto step = detail::root_ground_displacement(f, g).squeeze(0);              // [T,2]
    step = torch::cat({torch::zeros({1, 2}, step.options()), step.narrow(0, 1, frames - 1)}, 0);
    auto track = torch::cumsum(step, 0);                                         // [T,2]
    if (has_pelvis)
      loss = loss + ((track - pelvis_target).pow(2).sum(-1) * pelvis_w).sum() / pelvis_w.sum().clamp_min(1e-8);
    if (has_heading)  // a unit vector's squared distance: 2 (1 - cos) of the angle's error
      loss = loss + ((root_forward(f) - heading_target).pow(2).sum(-1) * heading_w).sum() /
                        heading_w.sum().clamp_min(1e-8);
    if (J > 0) {
      auto local = detail::local_joints(f, g).squeeze(0);                        // [T,22,3], pelvis at 0
      auto root = torch::cat({track, f.squeeze(0).narrow(-1, 0, 1)}, -1);        // [T,3]
      auto picked = local.index({j_frame, j_joint});                             // [J,3]
      auto world = picked + root.index_select(0, j_frame) * (1.0 - j_rel);
      loss = loss + ((world - j_pos).pow(2).sum(-1) * j_w).sum() / j_w.sum().clamp_min(1e-8);
    }
    return loss;
  };

  LatentFit fit;
  // Adam (Kingma & Ba) by hand on the one tensor.
  auto m = torch::zeros_like(start), v = torch::zeros_like(start);
  const double beta1 = 0.9, beta2 = 0.999, eps = 1e-8;
  for (int it = 0; it < params.iterations; ++it) {
    auto out = impl.vae->decoder->forward(z, valid, true);
    auto c = constraint_loss(out);
    fit.losses.push_back(c.item<double>());
    auto total = c + params.prior_weight * (z - start).pow(2).sum() / static_cast<double>(d);
    auto grad = torch::autograd::grad({total}, {z})[0];
    torch::NoGradGuard no_grad;
    m = beta1 * m + (1 - beta1) * grad;
    v = beta2 * v + (1 - beta2) * grad * grad;
    const double c1 = 1 - std::pow(beta1, it + 1), c2 = 1 - std::pow(beta2, it + 1);
    z.sub_(params.learning_rate * (m / c1) / ((v / c2).sqrt() + eps));
  }
  torch::Tensor out;
  {
    torch::NoGradGuard no_grad;
    out = impl.vae->decoder->forward(z, valid, true);
    fit.losses.push_back(constraint_loss(out).item<double>());
  }
  auto zc = z.detach().to(torch::kCPU).contiguous();
  fit.z.assign(zc.data_ptr<float>(), zc.data_ptr<float>() + d);
  auto cpu = out.to(torch::kCPU).contiguous();
  auto feature_part = cpu.narrow(-1, 0, kFeatureDim).contiguous();
  std::vector<float> features(feature_part.data_ptr<float>(), feature_part.data_ptr<float>() + frames * kFeatureDim);
  impl.normalizer.inverse(features.data(), frames);
  fit.motion = features_to_motion(features.data(), frames, cfg.fps, cfg.root_velocity);
  if (cpu.size(-1) > kFeatureDim) {
    auto p = torch::sigmoid(cpu.narrow(-1, kFeatureDim, kNumContacts)).contiguous();
    fit.contacts.assign(p.data_ptr<float>(), p.data_ptr<float>() + frames * kNumContacts);
  }
  return fit;
}

}  // namespace sinc
