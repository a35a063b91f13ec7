// A character and its retargeted motion -> one glTF 2.0 file (sinc/io_character.h): a skinned
// mesh, its joints and one animation, for web viewers and game engines.
#include <Eigen/Geometry>
#include <cmath>
#include <cstring>

#include "gltf_common.h"
#include "sinc/error.h"
#include "sinc/file_write.h"
#include "sinc/io_character.h"
#include "sinc/skeleton.h"

namespace sinc {
namespace {

using Mat4 = Eigen::Matrix4d;

Mat4 frame_matrix(const Mat3& r, const Vec3& t) {
  Mat4 m = Mat4::Identity();
  m.topLeftCorner<3, 3>() = r;
  m.topRightCorner<3, 1>() = t;
  return m;
}

// Appends raw bytes as a buffer view (4-byte aligned) with one accessor; returns the accessor.
class Writer {
 public:
  explicit Writer(tinygltf::Model& m) : m_(m) { m_.buffers.emplace_back(); }
  template <typename T>
  int add(const std::vector<T>& values, int component, int type, int count, int target = 0,
          const std::vector<double>& min = {}, const std::vector<double>& max = {}) {
    auto& data = m_.buffers[0].data;
    while (data.size() % 4) data.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = values.size() * sizeof(T);
    view.target = target;
    const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
    data.insert(data.end(), bytes, bytes + view.byteLength);
    m_.bufferViews.push_back(view);
    tinygltf::Accessor a;
    a.bufferView = static_cast<int>(m_.bufferViews.size()) - 1;
    a.componentType = component;
    a.type = type;
    a.count = static_cast<size_t>(count);
    a.minValues = min;
    a.maxValues = max;
    m_.accessors.push_back(a);
    return static_cast<int>(m_.accessors.size()) - 1;
  }

 private:
  tinygltf::Model& m_;
};

std::vector<double> vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
std::vector<double> quat(const Mat3& r) {
  Eigen::Quaterniond q(r);
  q.normalize();
  return {q.x(), q.y(), q.z(), q.w()};
}

// Area-weighted vertex normals of the rest mesh (glTF viewers shade smooth with them).
std::vector<float> vertex_normals(const std::vector<float>& p, const std::vector<uint32_t>& tri) {
  std::vector<Vec3> n(p.size() / 3, Vec3::Zero());
  auto at = [&](uint32_t i) { return Vec3(p[i * 3], p[i * 3 + 1], p[i * 3 + 2]); };
  for (size_t t = 0; t + 2 < tri.size(); t += 3) {
    const Vec3 face = (at(tri[t + 1]) - at(tri[t])).cross(at(tri[t + 2]) - at(tri[t]));
    for (int k = 0; k < 3; ++k) n[tri[t + k]] += face;
  }
  std::vector<float> out;
  for (const Vec3& v : n) {
    const Vec3 u = v.norm() > 1e-12 ? Vec3(v.normalized()) : Vec3(0, 0, 1);
    out.insert(out.end(), {static_cast<float>(u.x()), static_cast<float>(u.y()), static_cast<float>(u.z())});
  }
  return out;
}

}  // namespace

void write_character_gltf(const Character& c, const RigMotion& channels, const std::string& path,
                          const std::string& animation) {
  validate_character(c, path);
  const size_t B = c.rig.bones.size();
  const int T = channels.frames;
  check(T >= 1 && channels.quaternions.size() == static_cast<size_t>(T) * B * 4 &&
            channels.root_location.size() == static_cast<size_t>(T) * 3,
        path + ": the motion's channels are not for this character's rig");
  check(std::isfinite(channels.fps) && channels.fps > 0, path + ": the motion's frame rate must be positive");
  const RigPose rest = rig_rest_pose(c.rig), pose = rig_pose(c.rig, channels);

  // glTF is Y up: a root node turns our Z-up world ((x, y, z) -> (x, z, -y)); below it the
  // joints keep our frames, so local transforms are the same in both.
  const Mat3 to_y_up = y_up_to_z_up().transpose();
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "SINC for Blender (sinc/io_character.h)";
  Writer w(m);
  tinygltf::Node root;
  root.name = c.name + "_armature";
  root.rotation = quat(to_y_up);
  m.nodes.push_back(root);
  const int first_joint = 1;
  auto local = [&](const std::vector<Vec3>& heads, const std::vector<Mat3>& frames, size_t base, size_t b) {
    const int p = c.rig.bones[b].parent;
    const Mat4 world = frame_matrix(frames[base + b], heads[base + b]);
    return p < 0 ? world : Mat4(frame_matrix(frames[base + p], heads[base + p]).inverse() * world);
  };
  for (size_t b = 0; b < B; ++b) {
    tinygltf::Node n;
    n.name = c.rig.bones[b].name;
    const Mat4 l = local(rest.heads, rest.frames, 0, b);
    n.translation = vec(l.topRightCorner<3, 1>());
    n.rotation = quat(l.topLeftCorner<3, 3>());
    m.nodes.push_back(n);
    const int parent = c.rig.bones[b].parent;
    m.nodes[parent < 0 ? 0 : first_joint + parent].children.push_back(first_joint + static_cast<int>(b));
  }

  // The mesh in the glTF world, bound in its rest pose.
  std::vector<float> positions, normals = vertex_normals(c.vertices, c.triangles);
  Vec3 lo = Vec3::Constant(1e30), hi = Vec3::Constant(-1e30);
  for (int v = 0; v < c.vertex_count(); ++v) {
    const Vec3 p = to_y_up * Vec3(c.vertices[v * 3], c.vertices[v * 3 + 1], c.vertices[v * 3 + 2]);
    const Vec3 n = to_y_up * Vec3(normals[v * 3], normals[v * 3 + 1], normals[v * 3 + 2]);
    for (int k = 0; k < 3; ++k) positions.push_back(static_cast<float>(p[k])), normals[v * 3 + k] = static_cast<float>(n[k]);
    lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  std::vector<float> ibm;
  const Mat4 root_matrix = frame_matrix(to_y_up, Vec3::Zero());
  for (size_t b = 0; b < B; ++b) {
    const Mat4 inverse = (root_matrix * frame_matrix(rest.frames[b], rest.heads[b])).inverse();
    for (int k = 0; k < 16; ++k) ibm.push_back(static_cast<float>(inverse(k % 4, k / 4)));  // column-major
  }
  const int V = c.vertex_count();
  const int position = w.add(positions, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, V, TINYGLTF_TARGET_ARRAY_BUFFER,
                             vec(lo), vec(hi));
  const int normal = w.add(normals, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, V, TINYGLTF_TARGET_ARRAY_BUFFER);
  const int joints = w.add(c.skin_bones, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4, V,
                           TINYGLTF_TARGET_ARRAY_BUFFER);
  const int weights = w.add(c.skin_weights, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, V, TINYGLTF_TARGET_ARRAY_BUFFER);
  tinygltf::Mesh mesh;
  mesh.name = c.name;
  for (size_t mat = 0; mat < c.materials.size(); ++mat) {
    std::vector<uint32_t> indices;
    for (int t = 0; t < c.triangle_count(); ++t)
      if (c.triangle_material[t] == mat) indices.insert(indices.end(), &c.triangles[t * 3], &c.triangles[t * 3] + 3);
    if (indices.empty()) continue;
    tinygltf::Primitive prim;
    prim.attributes = {{"POSITION", position}, {"NORMAL", normal}, {"JOINTS_0", joints}, {"WEIGHTS_0", weights}};
    prim.indices = w.add(indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, static_cast<int>(indices.size()),
                         TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    prim.material = static_cast<int>(mat);
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    mesh.primitives.push_back(prim);
    tinygltf::Material material;
    material.name = c.materials[mat].name;
    material.pbrMetallicRoughness.baseColorFactor.assign(c.materials[mat].colour.begin(), c.materials[mat].colour.end());
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = 0.5;
    m.materials.push_back(material);
  }
  m.meshes.push_back(mesh);
  tinygltf::Skin skin;
  skin.name = c.name + "_skin";
  skin.skeleton = 0;
  for (size_t b = 0; b < B; ++b) skin.joints.push_back(first_joint + static_cast<int>(b));
  skin.inverseBindMatrices = w.add(ibm, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, static_cast<int>(B));
  m.skins.push_back(skin);
  tinygltf::Node body;
  body.name = c.name;
  body.mesh = 0;
  body.skin = 0;
  m.nodes.push_back(body);

  // One animation: every joint's rotation, the root bone's translation too, a key per frame.
  std::vector<float> times;
  for (int t = 0; t < T; ++t) times.push_back(static_cast<float>(t / channels.fps));
  const int input = w.add(times, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, T, 0, {times.front()}, {times.back()});
  tinygltf::Animation anim;
  anim.name = animation;
  auto channel = [&](size_t b, const std::string& target, const std::vector<float>& values, int type) {
    tinygltf::AnimationSampler s;
    s.input = input;
    s.output = w.add(values, TINYGLTF_COMPONENT_TYPE_FLOAT, type, T);
    s.interpolation = "LINEAR";
    anim.samplers.push_back(s);
    tinygltf::AnimationChannel ch;
    ch.sampler = static_cast<int>(anim.samplers.size()) - 1;
    ch.target_node = first_joint + static_cast<int>(b);
    ch.target_path = target;
    anim.channels.push_back(ch);
  };
  for (size_t b = 0; b < B; ++b) {
    std::vector<float> rotations, translations;
    std::vector<double> previous;
    for (int t = 0; t < T; ++t) {
      const Mat4 l = local(pose.heads, pose.frames, static_cast<size_t>(t) * B, b);
      std::vector<double> q = quat(l.topLeftCorner<3, 3>());
      if (!previous.empty() && q[0] * previous[0] + q[1] * previous[1] + q[2] * previous[2] + q[3] * previous[3] < 0)
        for (double& x : q) x = -x;  // the short way round between keys
      previous = q;
      for (double x : q) rotations.push_back(static_cast<float>(x));
      for (int k = 0; k < 3; ++k) translations.push_back(static_cast<float>(l(k, 3)));
    }
    channel(b, "rotation", rotations, TINYGLTF_TYPE_VEC4);
    if (static_cast<int>(b) == channels.root_bone || c.rig.bones[b].parent < 0)
      channel(b, "translation", translations, TINYGLTF_TYPE_VEC3);
  }
  m.animations.push_back(anim);
  m.buffers[0].data.resize((m.buffers[0].data.size() + 3) / 4 * 4, 0);
  tinygltf::Scene scene;
  scene.name = c.name;
  scene.nodes = {0, static_cast<int>(m.nodes.size()) - 1};
  m.scenes.push_back(scene);
  m.defaultScene = 0;

  const bool binary = path.size() >= 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
  replace_file_with(path, [&](const std::string& tmp) {
    tinygltf::TinyGLTF writer;
    check(writer.WriteGltfSceneToFile(&m, tmp, true, true, false, binary), path + ": cannot write glTF");
  });
}

}  // namespace sinc
