// glTF animations -> SourceMotion (sinc/io_gltf.h), through Debian's tinygltf.
#include "sinc/io_gltf.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

#ifdef SINC_TINYGLTF_HEADER_ONLY  // no tinygltf library on this system: its implementation here
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#else
#define TINYGLTF_NO_INCLUDE_STB_IMAGE
#define TINYGLTF_NO_INCLUDE_STB_IMAGE_WRITE
#endif
#include <tiny_gltf.h>

#include "sinc/error.h"

namespace sinc {
namespace {

std::shared_ptr<const tinygltf::Model> load(const std::string& path) {
  auto model = std::make_shared<tinygltf::Model>();
  tinygltf::TinyGLTF loader;
  // Images are not needed for motion: skip decoding them.
  loader.SetImageLoader([](tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                           void*) { return true; }, nullptr);
  std::string err, warn;
  const bool binary = path.size() >= 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
  const bool ok = binary ? loader.LoadBinaryFromFile(model.get(), &err, &warn, path)
                         : loader.LoadASCIIFromFile(model.get(), &err, &warn, path);
  check(ok, path + ": cannot read glTF (" + (err.empty() ? std::string("unknown error") : err) + ")");
  return model;
}

// The float values of an accessor (components per element in `width`).
std::vector<float> floats(const tinygltf::Model& m, int index, int* width, const std::string& where) {
  check(index >= 0 && index < static_cast<int>(m.accessors.size()), where + ": accessor " + std::to_string(index) + " out of range");
  const tinygltf::Accessor& a = m.accessors[index];
  check(a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT, where + ": only float animation data is supported");
  const int n = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
  check(n >= 1 && n <= 16, where + ": unsupported accessor type");
  *width = n;
  std::vector<float> out(a.count * n, 0.0f);
  if (a.bufferView < 0) return out;  // all zeros (glTF: an accessor without a view)
  check(a.bufferView < static_cast<int>(m.bufferViews.size()), where + ": buffer view out of range");
  const tinygltf::BufferView& v = m.bufferViews[a.bufferView];
  check(v.buffer >= 0 && v.buffer < static_cast<int>(m.buffers.size()), where + ": buffer out of range");
  const auto& data = m.buffers[v.buffer].data;
  const size_t stride = v.byteStride ? v.byteStride : n * sizeof(float);
  const size_t begin = v.byteOffset + a.byteOffset;
  check(a.count == 0 || begin + (a.count - 1) * stride + n * sizeof(float) <= data.size(),
        where + ": accessor runs past the end of its buffer");
  for (size_t i = 0; i < a.count; ++i) std::memcpy(&out[i * n], &data[begin + i * stride], n * sizeof(float));
  for (float x : out) check(std::isfinite(x), where + ": non-finite value");
  return out;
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
  const auto m = load(path);
  std::vector<std::string> names;
  for (const auto& a : m->animations) names.push_back(a.name);
  return names;
}

SourceMotion read_gltf_animation(const std::string& path, const std::string& animation, double fps) {
  check(std::isfinite(fps) && fps > 0 && fps <= 1000, path + ": fps must be in (0, 1000]");
  const auto model = load(path);
  const tinygltf::Model& m = *model;
  const std::string where = path + ": animation '" + animation + "'";
  const tinygltf::Animation* anim = nullptr;
  for (const auto& a : m.animations)
    if (a.name == animation) anim = &a;
  check(anim != nullptr, path + ": no animation named '" + animation + "'");

  const size_t N = m.nodes.size();
  check(N > 0, path + ": no nodes");
  std::vector<int> parent(N, -1);
  for (size_t i = 0; i < N; ++i)
    for (int c : m.nodes[i].children) {
      check(c >= 0 && c < static_cast<int>(N) && parent[c] < 0 && c != static_cast<int>(i), path + ": broken node tree");
      parent[c] = static_cast<int>(i);
    }
  // Rest TRS of every node; a node given as a matrix keeps it (animations of such nodes are
  // not allowed by glTF).
  std::vector<Trs> rest(N);
  std::vector<bool> has_matrix(N, false);
  std::vector<Eigen::Matrix4d> fixed(N, Eigen::Matrix4d::Identity());
  for (size_t i = 0; i < N; ++i) {
    const auto& n = m.nodes[i];
    if (n.matrix.size() == 16) {
      has_matrix[i] = true;
      for (int k = 0; k < 16; ++k) fixed[i](k % 4, k / 4) = n.matrix[k];  // column-major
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
  std::vector<int> order;
  std::vector<int> depth(N, 0);
  for (size_t i = 0; i < N; ++i)
    for (int p = parent[i], guard = 0; p >= 0; p = parent[p], ++guard) {
      check(guard < static_cast<int>(N), path + ": node tree has a cycle");
      ++depth[i];
    }
  for (size_t i = 0; i < N; ++i) order.push_back(static_cast<int>(i));
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return depth[a] < depth[b]; });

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
