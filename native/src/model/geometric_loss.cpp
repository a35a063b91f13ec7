// Geometric losses on joint positions (after MDM, Tevet et al. 2023): the decoder's features
// go through differentiable forward kinematics, so a leg that does not swing is penalised in
// metres, not only as a small residual of normalised 6D rotation channels.
#include "model_impl.h"
#include "sinc/foot_contact.h"
#include "sinc/skeleton.h"

namespace sinc {
namespace detail {

namespace {
constexpr double kAccelerationScale = 0.01;  // m/s^2 errors likewise: 1 m/s^2 weighs as 1 cm

// Rotation matrices [.., 3, 3] from 6D (first two rows), Gram-Schmidt as rotation_6d_to_matrix.
torch::Tensor rotations_from_6d(const torch::Tensor& d6) {
  auto a1 = d6.narrow(-1, 0, 3), a2 = d6.narrow(-1, 3, 3);
  auto b1 = torch::nn::functional::normalize(a1, torch::nn::functional::NormalizeFuncOptions().dim(-1).eps(1e-8));
  auto b2 = a2 - (b1 * a2).sum(-1, true) * b1;
  b2 = torch::nn::functional::normalize(b2, torch::nn::functional::NormalizeFuncOptions().dim(-1).eps(1e-8));
  auto b3 = torch::cross(b1, b2, -1);
  return torch::stack({b1, b2, b3}, -2);
}
}  // namespace

Geometry geometry_make(const Normalizer& norm, double fps, torch::Device device, RootVelocityFrame root_velocity) {
  Geometry g;
  g.root_velocity = root_velocity;
  g.mean = torch::from_blob(const_cast<float*>(norm.mean.data()), {kFeatureDim}, torch::kFloat32).clone().to(device);
  g.scale = (torch::from_blob(const_cast<float*>(norm.std.data()), {kFeatureDim}, torch::kFloat32).clone() +
             Normalizer::kEps).to(device);
  const auto& offsets = smpl_rest_offsets();
  auto off = torch::zeros({kNumBodyJoints, 3});
  for (int j = 0; j < kNumBodyJoints; ++j)
    for (int k = 0; k < 3; ++k) off[j][k] = offsets[j][k];
  g.offsets = off.to(device);
  g.fps = fps;
  return g;
}

// Root-relative joint positions [B,T,22,3] (global orientation applied, root at the origin).
torch::Tensor local_joints(const torch::Tensor& features, const Geometry& g) {
  const auto& parents = smpl_parents();
  auto R = rotations_from_6d(
      features.narrow(-1, 3, kNumBodyJoints * 6).reshape({features.size(0), features.size(1), kNumBodyJoints, 6}));
  std::vector<torch::Tensor> global(kNumBodyJoints), pos(kNumBodyJoints);
  global[0] = R.select(-3, 0);
  pos[0] = torch::zeros_like(features.narrow(-1, 0, 3));
  for (int j = 1; j < kNumBodyJoints; ++j) {
    const int p = parents[j];
    global[j] = torch::matmul(global[p], R.select(-3, j));
    pos[j] = pos[p] + torch::matmul(global[p], g.offsets[j]);
  }
  return torch::stack(pos, -2);
}

torch::Tensor root_ground_displacement(const torch::Tensor& features, const Geometry& g) {
  auto d = features.narrow(-1, 1, 2);
  if (g.root_velocity == RootVelocityFrame::World) return d;
  // root_heading (features.cpp): the root's forward axis (rest +Z, the matrix's third column)
  // on the ground, its up axis (second column) when lying flat.
  auto R = rotations_from_6d(features.narrow(-1, 3, 6));  // [B,T,3,3]
  auto ground = [&](int column) { return R.select(-1, column).narrow(-1, 0, 2); };
  auto forward = ground(2), up = ground(1);
  auto flat = forward.norm(2, -1, true) < 1e-3;
  auto f = torch::where(flat, up, forward);
  f = f / f.norm(2, -1, true).clamp_min(1e-8);
  auto c = f.select(-1, 0), s = f.select(-1, 1), x = d.select(-1, 0), y = d.select(-1, 1);
  return torch::stack({c * x - s * y, s * x + c * y}, -1);
}

torch::Tensor root_forward_on_ground(const torch::Tensor& features) {
  return rotations_from_6d(features.narrow(-1, 3, 6)).select(-1, 2).narrow(-1, 0, 2);
}

torch::Tensor geometric_loss(const torch::Tensor& pred_normalised, const torch::Tensor& target_normalised,
                             const torch::Tensor& contacts, const torch::Tensor& valid, const Geometry& g,
                             const GeometricWeights& weights, const torch::Tensor& frame_weights,
                             const BatchReduce* reduce) {
  auto unnormalise = [&](const torch::Tensor& x) { return x.narrow(-1, 0, kFeatureDim) * g.scale + g.mean; };
  const auto pred = unnormalise(pred_normalised), target = unnormalise(target_normalised);
  const auto p_pred = local_joints(pred, g), p_true = local_joints(target, g);  // [B,T,22,3]
  auto w = valid.to(pred.dtype());                                             // [B,T]
  // Frame weights scale each frame (a pair or triple below as its last frame); the normalisers
  // stay the valid counts (of the global batch: batch_denominator).
  const auto weight = frame_weights.defined() ? frame_weights.to(pred.dtype())
                                              : torch::ones({w.size(0), 1}, w.options());
  const auto frames = batch_denominator(w.sum(), reduce);
  const auto w_frames = w * weight;
  // The weights of the frames from `first` on, `count` of them ([B,1] weights broadcast as they are).
  auto weight_from = [&](int64_t first, int64_t count) {
    return weight.size(1) == 1 ? weight : weight.narrow(1, first, count);
  };
  auto position = weights.position * ((p_pred - p_true).abs().mean({-1, -2}) * w_frames).sum() / frames;
  if (weights.height > 0) {
    // Heights above the floor: the root's own height (channel 0) lifts every root-relative joint.
    auto height = [](const torch::Tensor& f, const torch::Tensor& p) { return p.select(-1, 2) + f.narrow(-1, 0, 1); };
    position = position +
               weights.height * ((height(pred, p_pred) - height(target, p_true)).abs().mean(-1) * w_frames).sum() / frames;
  }
  // World velocities: joints relative to the root, plus the root's own ground velocity and height change.
  auto world_velocity = [&](const torch::Tensor& f, const torch::Tensor& p) {
    const int64_t T = p.size(1);
    auto local = p.narrow(1, 1, T - 1) - p.narrow(1, 0, T - 1);
    auto root = torch::cat({root_ground_displacement(f.narrow(1, 1, T - 1), g),
                            f.narrow(1, 1, T - 1).narrow(-1, 0, 1) - f.narrow(1, 0, T - 1).narrow(-1, 0, 1)}, -1);
    return (local + root.unsqueeze(-2)) * g.fps;  // [B,T-1,22,3] m/s
  };
  if (pred.size(1) < 2) return position;
  const int64_t T = pred.size(1);
  auto valid_pairs = w.narrow(1, 1, T - 1) * w.narrow(1, 0, T - 1);
  const auto pairs = batch_denominator(valid_pairs.sum(), reduce);
  auto w_pairs = valid_pairs * weight_from(1, T - 1);
  const auto v_pred = world_velocity(pred, p_pred), v_true = world_velocity(target, p_true);
  auto velocity = ((v_pred - v_true).abs().mean({-1, -2}) * w_pairs).sum() / pairs;
  // A foot in contact in the real motion does not move (MDM's foot-contact loss).
  std::vector<torch::Tensor> feet;
  for (int c = 0; c < kNumContacts; ++c) feet.push_back(v_pred.select(-2, kContactJoints[c]).norm(2, -1));
  auto foot_speed = torch::stack(feet, -1);                                   // [B,T-1,4]
  auto planted = contacts.narrow(1, 1, T - 1) * w_pairs.unsqueeze(-1);
  auto foot = (foot_speed * planted).sum() / (pairs * kNumContacts);
  auto total = position + weights.velocity * velocity + weights.foot * foot;
  if (weights.root_path > 0) {
    // The root's ground path from the first frame: a pelvis 0.14 m/s too slow (a reconstructed
    // jog) costs 0.014 per frame in the velocity term but is 0.7 m behind after 5 s here.
    // The root (joint 0) sits at the origin of local_joints, so its world velocity is its ground
    // displacement (and height change) times fps.
    auto path = [&](const torch::Tensor& v) {
      return torch::cumsum(v.select(-2, 0).narrow(-1, 0, 2) / g.fps * valid_pairs.unsqueeze(-1), 1);
    };
    auto drift = ((path(v_pred) - path(v_true)).abs().mean(-1) * w_pairs).sum() / pairs;
    total = total + weights.root_path * drift;
  }
  if (weights.root_heading > 0) {
    // The angle between the decoded and the real pelvis' forward axes on the ground (features
    // are canonical at frame 0, so this is the turn since the first frame). Frames where the
    // real body lies (its forward axis vertical) have no heading and are left out.
    const auto fp = root_forward_on_ground(pred), ft = root_forward_on_ground(target);  // [B,T,2]
    const auto np = fp.norm(2, -1), nt = ft.norm(2, -1);
    const auto cross = fp.select(-1, 0) * ft.select(-1, 1) - fp.select(-1, 1) * ft.select(-1, 0);
    const auto angle = torch::atan2(cross.abs(), (fp * ft).sum(-1));  // [B,T], radians
    const auto upright = (nt > 0.3).to(pred.dtype()) * (np > 1e-3).to(pred.dtype());
    total = total + weights.root_heading * (angle * w_frames * upright).sum() / frames;
  }
  if (weights.root_tilt > 0) {
    // The angle between the decoded and the real pelvis' up axes (rest +Y, the second column):
    // a bow's 34 deg forward tilt decoded upright costs 0.6 rad in every frame it lasts.
    const auto up = [](const torch::Tensor& f) { return rotations_from_6d(f.narrow(-1, 3, 6)).select(-1, 1); };
    const auto up_pred = up(pred), up_true = up(target);  // [B,T,3]
    const auto angle = torch::atan2(torch::cross(up_pred, up_true, -1).norm(2, -1), (up_pred * up_true).sum(-1));
    total = total + weights.root_tilt * (angle * w_frames).sum() / frames;
  }
  if (weights.root_acceleration > 0 && T >= 3) {
    // The root's acceleration: the positions' L1 lets the pelvis reach each frame's height by
    // lurches (a squat that drops 15 cm in one frame); real pelvis paths are smooth.
    auto root_acceleration = [&](const torch::Tensor& v) {
      auto root = v.select(-2, 0);  // [B,T-1,3]: joint 0 is the root
      return (root.narrow(1, 1, T - 2) - root.narrow(1, 0, T - 2)) * g.fps;
    };
    auto valid_triples = valid_pairs.narrow(1, 1, T - 2) * valid_pairs.narrow(1, 0, T - 2);
    auto accel = ((root_acceleration(v_pred) - root_acceleration(v_true)).abs().mean(-1) * valid_triples *
                  weight_from(2, T - 2)).sum() /
                 batch_denominator(valid_triples.sum(), reduce);
    total = total + weights.root_acceleration * kAccelerationScale * accel;
  }
  return total;
}

}  // namespace detail
}  // namespace sinc
