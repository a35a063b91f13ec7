// glTF animations -> SourceMotion (sinc/io_gltf.h), through Debian's tinygltf.
#include "sinc/io_gltf.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "gltf_common.h"
#include "sinc/error.h"

namespace sinc {
namespace {

// The float values of an accessor (components per element in `width`).
std::vector<float> floats(const tinygltf::Model& m, int index, int* width, const std::string& where) {
  const std::vector<double> values = gltf::accessor(m, index, width, where);
  return std::vector<float>(values.begin(), values.end());
}

struct Trs {
  Vec3 t = Vec3::Zero();
  Eigen::Quaterniond r = Eigen::Quaterniond::Identity();
  Vec3 s = Vec3::Ones();
  Eigen::Matrix4d matrix() const {
    Eigen::Matrix4d out = Eigen::Matrix4d::Identity();
    out.topLeftCorner<3, 3>() = r.toRotationMatrix() * s.asDiagonal();
    out.topRightCorner<3, 1>() = t;
    return out;
  }
};

struct Channel {
  int node = -1;
  std::string path;                 // translation, rotation, scale
  std::string interpolation;
  std::vector<float> times, values;
  int width = 0;
};

// The channel's value at time (width 3 or 4).
Eigen::Vector4d sample(const Channel& c, double time) {
  const size_t n = c.times.size();
  const bool cubic = c.interpolation == "CUBICSPLINE";  // values stored as (in-tangent, value, out-tangent)
  auto value = [&](size_t k) {
    Eigen::Vector4d v = Eigen::Vector4d::Zero();
    const size_t at = (cubic ? 3 * k + 1 : k) * c.width;
    for (int i = 0; i < c.width; ++i) v[i] = c.values[at + i];
    return v;
  };
  if (time <= c.times.front() || n == 1) return value(0);
  if (time >= c.times.back()) return value(n - 1);
  const size_t k = static_cast<size_t>(std::upper_bound(c.times.begin(), c.times.end(), time) - c.times.begin()) - 1;
  if (c.interpolation == "STEP") return value(k);
  const double u = (time - c.times[k]) / std::max(1e-12, double(c.times[k + 1] - c.times[k]));
  if (c.path == "rotation") {
    const Eigen::Vector4d a = value(k), b = value(k + 1);  // x, y, z, w
    const Eigen::Quaterniond qa(a[3], a[0], a[1], a[2]), qb(b[3], b[0], b[1], b[2]);
    const Eigen::Quaterniond q = qa.normalized().slerp(u, qb.normalized());
    return Eigen::Vector4d(q.x(), q.y(), q.z(), q.w());
  }
  return (1 - u) * value(k) + u * value(k + 1);
}

}  // namespace

std::vector<std::string> gltf_animation_names(const std::string& path) {
  const auto m = gltf::load(path);
  std::vector<std::string> names;
  for (const auto& a : m->animations) names.push_back(a.name);
  return names;
}

SourceMotion read_gltf_animation(const std::string& path, const std::string& animation, double fps) {
  check(std::isfinite(fps) && fps > 0 && fps <= 1000, path + ": fps must be in (0, 1000]");
  const auto model = gltf::load(path);
  const tinygltf::Model& m = *model;
  const std::string where = path + ": animation '" + animation + "'";
  const tinygltf::Animation* anim = nullptr;
  for (const auto& a : m.animations)
    if (a.name == animation) anim = &a;
  check(anim != nullptr, path + ": no animation named '" + animation + "'");

  const size_t N = m.nodes.size();
  check(N > 0, path + ": no nodes");
  const std::vector<int> parent = gltf::node_parents(m, path);
  // Rest TRS of every node; a node given as a matrix keeps it (animations of such nodes are
  // not allowed by glTF).
  std::vector<Trs> rest(N);
  std::vector<bool> has_matrix(N, false);
  std::vector<Eigen::Matrix4d> fixed(N, Eigen::Matrix4d::Identity());
  for (size_t i = 0; i < N; ++i) {
    const auto& n = m.nodes[i];
    if (n.matrix.size() == 16) {
      has_matrix[i] = true;
      fixed[i] = gltf::rest_local(n);
    }
    if (n.translation.size() == 3) rest[i].t = Vec3(n.translation[0], n.translation[1], n.translation[2]);
    if (n.rotation.size() == 4) rest[i].r = Eigen::Quaterniond(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]).normalized();
    if (n.scale.size() == 3) rest[i].s = Vec3(n.scale[0], n.scale[1], n.scale[2]);
  }
  std::vector<Channel> channels;
  double t0 = 1e30, t1 = -1e30;
  for (const auto& ch : anim->channels) {
    if (ch.target_path != "translation" && ch.target_path != "rotation" && ch.target_path != "scale") continue;
    check(ch.sampler >= 0 && ch.sampler < static_cast<int>(anim->samplers.size()), where + ": sampler out of range");
    check(ch.target_node >= 0 && ch.target_node < static_cast<int>(N), where + ": channel targets no node");
    const auto& s = anim->samplers[ch.sampler];
    Channel c;
    c.node = ch.target_node;
    c.path = ch.target_path;
    c.interpolation = s.interpolation.empty() ? "LINEAR" : s.interpolation;
    int w = 0;
    c.times = floats(m, s.input, &w, where);
    check(w == 1 && !c.times.empty(), where + ": a channel has no key times");
    check(std::is_sorted(c.times.begin(), c.times.end()), where + ": key times are not increasing");
    c.values = floats(m, s.output, &c.width, where);
    const size_t per_key = c.interpolation == "CUBICSPLINE" ? 3 : 1;
    check(c.width == (c.path == "rotation" ? 4 : 3) && c.values.size() == c.times.size() * per_key * c.width,
          where + ": key values do not match the key times");
    t0 = std::min<double>(t0, c.times.front());
    t1 = std::max<double>(t1, c.times.back());
    channels.push_back(std::move(c));
  }
  check(!channels.empty(), where + ": no transform channels");

  SourceMotion sm;
  sm.path = path + "#" + animation;
  sm.fps = fps;
  for (size_t i = 0; i < N; ++i) {
    sm.skeleton.names.push_back(m.nodes[i].name.empty() ? "node" + std::to_string(i) : m.nodes[i].name);
    sm.skeleton.parents.push_back(parent[i]);
  }
  // glTF lists parents anywhere; positions need a parent-first order.
  const std::vector<int> order = gltf::parent_first(parent, path);

  sm.frames = static_cast<int>(std::floor((t1 - t0) * fps + 1e-9)) + 1;
  sm.positions.resize(static_cast<size_t>(sm.frames) * N);
  std::vector<Eigen::Matrix4d> world(N);
  for (int f = 0; f < sm.frames; ++f) {
    const double time = t0 + f / fps;
    std::vector<Trs> pose = rest;
    for (const Channel& c : channels) {
      const Eigen::Vector4d v = sample(c, time);
      if (c.path == "translation") pose[c.node].t = v.head<3>();
      else if (c.path == "scale") pose[c.node].s = v.head<3>();
      else pose[c.node].r = Eigen::Quaterniond(v[3], v[0], v[1], v[2]).normalized();
    }
    for (int i : order) {
      const Eigen::Matrix4d local = has_matrix[i] ? fixed[i] : pose[i].matrix();
      world[i] = parent[i] >= 0 ? Eigen::Matrix4d(world[parent[i]] * local) : local;
      sm.positions[static_cast<size_t>(f) * N + i] = world[i].topRightCorner<3, 1>();
    }
  }
  return sm;
}

}  // namespace sinc
