// glTF loading shared by the animation and character readers (gltf_common.h).
#ifdef SINC_TINYGLTF_HEADER_ONLY  // no tinygltf library on this system: its implementation here
#define TINYGLTF_IMPLEMENTATION
#endif
#include "gltf_common.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <Eigen/Geometry>

#include "sinc/error.h"

namespace sinc::gltf {

std::shared_ptr<const tinygltf::Model> load(const std::string& path) {
  auto model = std::make_shared<tinygltf::Model>();
  tinygltf::TinyGLTF loader;
  // Images are not needed for motion or meshes: skip decoding them.
  loader.SetImageLoader([](tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                           void*) { return true; }, nullptr);
  std::string err, warn;
  const bool binary = path.size() >= 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
  const bool ok = binary ? loader.LoadBinaryFromFile(model.get(), &err, &warn, path)
                         : loader.LoadASCIIFromFile(model.get(), &err, &warn, path);
  check(ok, path + ": cannot read glTF (" + (err.empty() ? std::string("unknown error") : err) + ")");
  return model;
}

std::vector<double> accessor(const tinygltf::Model& m, int index, int* width, const std::string& where, bool integers) {
  check(index >= 0 && index < static_cast<int>(m.accessors.size()), where + ": accessor " + std::to_string(index) + " out of range");
  const tinygltf::Accessor& a = m.accessors[index];
  const int type = a.componentType;
  const bool is_float = type == TINYGLTF_COMPONENT_TYPE_FLOAT;
  const bool is_integer = type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                          type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  check(is_float || (integers && is_integer),
        where + (integers ? ": only float or unsigned integer data is supported" : ": only float data is supported"));
  const int n = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
  check(n >= 1 && n <= 16, where + ": unsupported accessor type");
  *width = n;
  std::vector<double> out(a.count * n, 0.0);
  if (a.bufferView < 0) return out;  // all zeros (glTF: an accessor without a view)
  check(a.bufferView < static_cast<int>(m.bufferViews.size()), where + ": buffer view out of range");
  const tinygltf::BufferView& v = m.bufferViews[a.bufferView];
  check(v.buffer >= 0 && v.buffer < static_cast<int>(m.buffers.size()), where + ": buffer out of range");
  const auto& data = m.buffers[v.buffer].data;
  const size_t component = static_cast<size_t>(tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(type)));
  const size_t stride = v.byteStride ? v.byteStride : n * component;
  const size_t begin = v.byteOffset + a.byteOffset;
  check(a.count == 0 || begin + (a.count - 1) * stride + n * component <= data.size(),
        where + ": accessor runs past the end of its buffer");
  const double scale = !a.normalized || is_float ? 1.0
                       : type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ? 1.0 / 255.0
                       : type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 1.0 / 65535.0
                                                                        : 1.0 / 4294967295.0;
  for (size_t i = 0; i < a.count; ++i)
    for (int k = 0; k < n; ++k) {
      const unsigned char* p = &data[begin + i * stride + k * component];
      double x = 0;
      if (is_float) {
        float f;
        std::memcpy(&f, p, sizeof f);
        x = f;
      } else if (component == 1) {
        x = *p;
      } else if (component == 2) {
        uint16_t u;
        std::memcpy(&u, p, sizeof u);
        x = u;
      } else {
        uint32_t u;
        std::memcpy(&u, p, sizeof u);
        x = u;
      }
      check(std::isfinite(x), where + ": non-finite value");
      out[i * n + k] = x * scale;
    }
  return out;
}

std::vector<int> node_parents(const tinygltf::Model& m, const std::string& path) {
  const size_t N = m.nodes.size();
  std::vector<int> parent(N, -1);
  for (size_t i = 0; i < N; ++i)
    for (int c : m.nodes[i].children) {
      check(c >= 0 && c < static_cast<int>(N) && parent[c] < 0 && c != static_cast<int>(i), path + ": broken node tree");
      parent[c] = static_cast<int>(i);
    }
  return parent;
}

std::vector<int> parent_first(const std::vector<int>& parents, const std::string& path) {
  const size_t N = parents.size();
  std::vector<int> depth(N, 0), order(N);
  for (size_t i = 0; i < N; ++i)
    for (int p = parents[i], guard = 0; p >= 0; p = parents[p], ++guard) {
      check(guard < static_cast<int>(N), path + ": node tree has a cycle");
      ++depth[i];
    }
  for (size_t i = 0; i < N; ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return depth[a] < depth[b]; });
  return order;
}

Eigen::Matrix4d rest_local(const tinygltf::Node& n) {
  Eigen::Matrix4d out = Eigen::Matrix4d::Identity();
  if (n.matrix.size() == 16) {
    for (int k = 0; k < 16; ++k) out(k % 4, k / 4) = n.matrix[k];  // column-major
    return out;
  }
  Eigen::Quaterniond r = Eigen::Quaterniond::Identity();
  if (n.rotation.size() == 4) r = Eigen::Quaterniond(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]).normalized();
  Eigen::Vector3d s = Eigen::Vector3d::Ones();
  if (n.scale.size() == 3) s = Eigen::Vector3d(n.scale[0], n.scale[1], n.scale[2]);
  out.topLeftCorner<3, 3>() = r.toRotationMatrix() * s.asDiagonal();
  if (n.translation.size() == 3) out.topRightCorner<3, 1>() = Eigen::Vector3d(n.translation[0], n.translation[1], n.translation[2]);
  return out;
}

std::vector<Eigen::Matrix4d> rest_world(const tinygltf::Model& m, const std::string& path) {
  const std::vector<int> parents = node_parents(m, path);
  std::vector<Eigen::Matrix4d> world(parents.size());
  for (int i : parent_first(parents, path)) {
    const Eigen::Matrix4d local = rest_local(m.nodes[i]);
    world[i] = parents[i] >= 0 ? Eigen::Matrix4d(world[parents[i]] * local) : local;
  }
  return world;
}

}  // namespace sinc::gltf
