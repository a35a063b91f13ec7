// Spatial control (sinc/control.h): a motion laid along a ground path or through waypoints.
#include "sinc/control.h"
#include "sinc/latent_fit.h"

#include "common.h"

namespace sinc_py {
namespace {

std::vector<sinc::Vec2> points_of(const py::object& obj, const std::string& name) {
  const auto a = require_array<double>(obj, name, {-1, 2});
  std::vector<sinc::Vec2> out;
  for (py::ssize_t i = 0; i < a.shape(0); ++i) out.emplace_back(a.at(i, 0), a.at(i, 1));
  return out;
}

}  // namespace

void bind_control(py::module_& mod) {
  mod.def("follow_path", [](const sinc::Motion& m, const py::object& path) {
    const auto points = points_of(path, "path");
    sinc::PathFollowInfo info;
    sinc::Motion out;
    {
      py::gil_scoped_release release;
      out = sinc::follow_path(m, points, &info);
    }
    py::dict d;
    d["path_m"] = info.path_m;
    d["track_m"] = info.track_m;
    d["speed_ratio"] = info.speed_ratio;
    return py::make_tuple(out, d);
  }, py::arg("motion"), py::arg("path"),
     "The motion laid along a ground path (N, 2) in metres, from its first point to its last over the\n"
     "clip (root warping: progress in proportion, sway kept, the body turned with the path). Returns\n"
     "(motion, {path_m, track_m, speed_ratio}). SincError names a bad path.");
  mod.def("follow_waypoints", [](const sinc::Motion& m, const py::object& times, const py::object& positions) {
    const auto t = require_array<double>(times, "times", {-1});
    const auto p = points_of(positions, "positions");
    if (static_cast<size_t>(t.shape(0)) != p.size()) throw sinc::Error("waypoints: times and positions differ in count");
    std::vector<sinc::Waypoint> w;
    for (size_t i = 0; i < p.size(); ++i) w.push_back({t.at(i), p[i]});
    py::gil_scoped_release release;
    return sinc::follow_waypoints(m, w);
  }, py::arg("motion"), py::arg("times"), py::arg("positions"),
     "The motion through ground waypoints: positions (K, 2) in metres at times (K,) in seconds.");
  mod.def("hold_targets", [](const sinc::Motion& m, const std::vector<int>& joints, const py::object& starts,
                             const py::object& ends, const py::object& positions) {
    const auto s = require_array<double>(starts, "starts", {static_cast<py::ssize_t>(joints.size())});
    const auto e = require_array<double>(ends, "ends", {static_cast<py::ssize_t>(joints.size())});
    const auto p = require_array<double>(positions, "positions", {static_cast<py::ssize_t>(joints.size()), 3});
    std::vector<sinc::Target> targets;
    for (size_t i = 0; i < joints.size(); ++i)
      targets.push_back({joints[i], s.at(i), e.at(i), sinc::Vec3(p.at(i, 0), p.at(i, 1), p.at(i, 2))});
    std::vector<double> miss;
    sinc::Motion out;
    {
      py::gil_scoped_release release;
      out = sinc::hold_targets(m, targets, &miss);
    }
    return py::make_tuple(out, miss);
  }, py::arg("motion"), py::arg("joints"), py::arg("starts"), py::arg("ends"), py::arg("positions"),
     "Hands and feet held at world points: SMPL joint indices (wrists 20/21, ankles 7/8), start and end\n"
     "times (s), points (K, 3) metres. Returns (motion, per target the largest miss over its range, m).");
  mod.def("hold_key_poses", [](const sinc::Motion& m, const py::object& times, const py::object& joints,
                               const std::vector<bool>& world, double blend_seconds) {
    const auto t = require_array<double>(times, "times", {-1});
    const auto j = require_array<double>(joints, "joints", {t.shape(0), -1, 3});
    if (static_cast<py::ssize_t>(world.size()) != t.shape(0)) throw sinc::Error("keys: times and world flags differ in count");
    std::vector<sinc::KeyPose> keys;
    for (py::ssize_t k = 0; k < t.shape(0); ++k) {
      sinc::KeyPose key;
      key.time = t.at(k);
      key.world = world[k];
      for (py::ssize_t i = 0; i < j.shape(1); ++i) key.joints.emplace_back(j.at(k, i, 0), j.at(k, i, 1), j.at(k, i, 2));
      keys.push_back(std::move(key));
    }
    std::vector<double> error;
    sinc::Motion out;
    {
      py::gil_scoped_release release;
      out = sinc::hold_key_poses(m, keys, blend_seconds, &error);
    }
    return py::make_tuple(out, error);
  }, py::arg("motion"), py::arg("times"), py::arg("joints"), py::arg("world"), py::arg("blend_seconds") = 0.5,
     "Key poses: times (K,), joints (K, 22, 3) world Z up, world (K,) flags. Returns (motion, per key the\n"
     "largest pelvis-relative joint error at its frame, m).");
  mod.def("validate_path", [](const py::object& path) { sinc::validate_path(points_of(path, "path")); },
          py::arg("path"), "Raises SincError naming what is wrong with a ground path (N, 2).");
  mod.def("path_fit", [](const sinc::Motion& m, const py::object& path) {
    const auto points = points_of(path, "path");
    const sinc::PathFit f = sinc::path_fit(m, points);
    py::dict d;
    d["mean_m"] = f.mean_m;
    d["max_m"] = f.max_m;
    d["end_m"] = f.end_m;
    return d;
  }, py::arg("motion"), py::arg("path"),
     "The pelvis ground track's distance from a path: mean_m and max_m per frame, end_m from its last point.");
  mod.def("fit_latent", [](const sinc::Model& model, const py::object& z0_in, int frames, const py::object& pelvis_xy,
                           const py::object& pelvis_weight, const py::object& heading, const py::object& heading_weight,
                           const py::object& joint_frames, const py::object& joint_index,
                           const py::object& joint_positions, const py::object& joint_root_relative,
                           const py::object& joint_weights, int iterations, double learning_rate, double prior_weight,
                           const py::object& motion, double motion_weight) {
    const auto z0 = require_array<float>(z0_in, "z0", {model.config().latent_dim});
    sinc::LatentFitConstraints c;
    if (!pelvis_xy.is_none()) {
      const auto xy = require_array<double>(pelvis_xy, "pelvis_xy", {frames, 2});
      const auto w = require_array<double>(pelvis_weight, "pelvis_weight", {frames});
      c.pelvis_xy.assign(xy.data(), xy.data() + xy.size());
      c.pelvis_weight.assign(w.data(), w.data() + w.size());
    }
    if (!heading.is_none()) {
      const auto h = require_array<double>(heading, "heading", {frames});
      const auto w = require_array<double>(heading_weight, "heading_weight", {frames});
      c.heading.assign(h.data(), h.data() + h.size());
      c.heading_weight.assign(w.data(), w.data() + w.size());
    }
    if (!joint_frames.is_none()) {
      const auto f = require_array<int>(joint_frames, "joint_frames", {-1});
      const py::ssize_t n = f.shape(0);
      const auto j = require_array<int>(joint_index, "joint_index", {n});
      const auto p = require_array<double>(joint_positions, "joint_positions", {n, 3});
      const auto r = require_array<bool>(joint_root_relative, "joint_root_relative", {n});
      const auto w = require_array<double>(joint_weights, "joint_weights", {n});
      for (py::ssize_t i = 0; i < n; ++i)
        c.joints.push_back({f.at(i), j.at(i), sinc::Vec3(p.at(i, 0), p.at(i, 1), p.at(i, 2)), r.at(i), w.at(i)});
    }
    if (!motion.is_none()) c.motion = motion.cast<sinc::Motion>();
    c.motion_weight = motion_weight;
    sinc::LatentFitParams params;
    params.iterations = iterations;
    params.learning_rate = learning_rate;
    params.prior_weight = prior_weight;
    std::vector<float> z(z0.data(), z0.data() + z0.size());
    sinc::LatentFit fit;
    {
      py::gil_scoped_release release;
      fit = sinc::fit_latent(model, z, frames, c, params);
    }
    py::dict d;
    d["motion"] = fit.motion;
    const py::ssize_t contact_frames = fit.contacts.empty() ? 0 : frames;
    d["contacts"] = to_numpy(std::move(fit.contacts), {contact_frames, 4});
    d["z"] = to_numpy(std::move(fit.z), {model.config().latent_dim});
    d["losses"] = fit.losses;
    return d;
  }, py::arg("model"), py::arg("z0"), py::arg("frames"), py::arg("pelvis_xy") = py::none(),
     py::arg("pelvis_weight") = py::none(), py::arg("heading") = py::none(), py::arg("heading_weight") = py::none(),
     py::arg("joint_frames") = py::none(), py::arg("joint_index") = py::none(),
     py::arg("joint_positions") = py::none(), py::arg("joint_root_relative") = py::none(),
     py::arg("joint_weights") = py::none(), py::arg("iterations") = sinc::LatentFitParams().iterations,
     py::arg("learning_rate") = sinc::LatentFitParams().learning_rate,
     py::arg("prior_weight") = sinc::LatentFitParams().prior_weight, py::arg("motion") = py::none(),
     py::arg("motion_weight") = sinc::LatentFitConstraints().motion_weight,
     "Optimises a latent z0 (latent_dim,) through the decoder against constraints in the decoded motion's own\n"
     "frame (pelvis starting over the origin, Z up): pelvis_xy (frames, 2) with pelvis_weight (frames,), heading (frames,) radians with\n"
     "heading_weight, and joint\n"
     "positions at frames (joint_frames, joint_index, joint_positions (J, 3), joint_root_relative, joint_weights),\n"
     "and a whole target motion (frames long, the model's fps) scored as training scores a reconstruction\n"
     "(smooth-L1 of the normalised features) times motion_weight.\n"
     "Returns {motion (no foot lock), contacts (frames, 4), z, losses}.");
}

}  // namespace sinc_py
