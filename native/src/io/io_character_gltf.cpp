// A glTF skinned mesh -> Character (sinc/io_character.h).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>

#include "gltf_common.h"
#include "sinc/error.h"
#include "sinc/io_character.h"
#include "sinc/skeleton.h"

namespace sinc {
namespace {

Mat3 orthonormal_part(const Mat3& m) {
  Eigen::JacobiSVD<Mat3> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 r = svd.matrixU() * svd.matrixV().transpose();
  if (r.determinant() < 0) r = -r;
  return r;
}

struct Primitive {
  std::vector<double> positions, joints, weights;
  std::vector<uint32_t> indices;
  int material = -1;
};

Primitive read_primitive(const tinygltf::Model& m, const tinygltf::Primitive& p, const std::string& where) {
  check(p.mode == TINYGLTF_MODE_TRIANGLES || p.mode == -1, where + ": only triangle primitives are supported");
  auto attribute = [&](const char* name, bool integers, int want) {
    const auto it = p.attributes.find(name);
    check(it != p.attributes.end(), where + ": no " + name + " attribute");
    int width = 0;
    std::vector<double> v = gltf::accessor(m, it->second, &width, where + " " + name, integers);
    check(width == want, where + ": " + name + " must have " + std::to_string(want) + " components");
    return v;
  };
  Primitive out;
  out.positions = attribute("POSITION", false, 3);
  out.joints = attribute("JOINTS_0", true, 4);
  out.weights = attribute("WEIGHTS_0", true, 4);
  const size_t V = out.positions.size() / 3;
  check(out.joints.size() == V * 4 && out.weights.size() == V * 4, where + ": JOINTS_0 / WEIGHTS_0 counts differ from POSITION");
  if (p.indices >= 0) {
    int width = 0;
    for (double i : gltf::accessor(m, p.indices, &width, where + " indices", true)) {
      check(i < V, where + ": index " + std::to_string(static_cast<long long>(i)) + " out of range");
      out.indices.push_back(static_cast<uint32_t>(i));
    }
  } else {
    for (size_t i = 0; i < V; ++i) out.indices.push_back(static_cast<uint32_t>(i));
  }
  check(!out.indices.empty() && out.indices.size() % 3 == 0, where + ": no whole triangles");
  out.material = p.material;
  return out;
}

}  // namespace

Character character_from_gltf(const std::string& path, const std::string& mesh_name) {
  const auto model = gltf::load(path);
  const tinygltf::Model& m = *model;
  const std::vector<int> parents = gltf::node_parents(m, path);
  const std::vector<Eigen::Matrix4d> world = gltf::rest_world(m, path);
  int node = -1;
  for (size_t i = 0; i < m.nodes.size() && node < 0; ++i) {
    const auto& n = m.nodes[i];
    if (n.mesh < 0 || n.skin < 0) continue;
    check(n.mesh < static_cast<int>(m.meshes.size()), path + ": node '" + n.name + "' names a mesh out of range");
    if (mesh_name.empty() || n.name == mesh_name || m.meshes[n.mesh].name == mesh_name) node = static_cast<int>(i);
  }
  check(node >= 0, path + (mesh_name.empty() ? std::string(": no skinned mesh") : ": no skinned mesh named '" + mesh_name + "'"));
  const tinygltf::Node& mesh_node = m.nodes[node];
  const tinygltf::Mesh& mesh = m.meshes[mesh_node.mesh];
  check(mesh_node.skin < static_cast<int>(m.skins.size()), path + ": skin out of range");
  const tinygltf::Skin& skin = m.skins[mesh_node.skin];
  const std::string where = path + ": mesh '" + mesh.name + "'";
  const size_t J = skin.joints.size();
  check(J > 0 && J <= 65535, where + ": its skin has " + std::to_string(J) + " joints");

  // Bind pose of each joint: the inverse of its inverse bind matrix (the node's rest world
  // matrix when the file gives none, as glTF's identity default means).
  std::vector<Eigen::Matrix4d> inverse_bind(J, Eigen::Matrix4d::Identity()), bind(J);
  if (skin.inverseBindMatrices >= 0) {
    int width = 0;
    const std::vector<double> ibm = gltf::accessor(m, skin.inverseBindMatrices, &width, where + " inverse bind matrices");
    check(width == 16 && ibm.size() == J * 16, where + ": inverse bind matrices do not match the joints");
    for (size_t k = 0; k < J; ++k)
      for (int e = 0; e < 16; ++e) inverse_bind[k](e % 4, e / 4) = ibm[k * 16 + e];  // column-major
  }
  std::map<int, int> joint_of_node;
  for (size_t k = 0; k < J; ++k) {
    const int n = skin.joints[k];
    check(n >= 0 && n < static_cast<int>(m.nodes.size()), where + ": skin joint node out of range");
    check(joint_of_node.emplace(n, static_cast<int>(k)).second, where + ": a node is listed twice as a joint");
    bind[k] = skin.inverseBindMatrices >= 0 ? Eigen::Matrix4d(inverse_bind[k].inverse()) : world[n];
    check(bind[k].allFinite(), where + ": singular inverse bind matrix");
  }
  // Bones parent-first; a bone's parent is its nearest ancestor node that is a joint.
  std::vector<int> joint_parent(J, -1);
  for (size_t k = 0; k < J; ++k)
    for (int p = parents[skin.joints[k]]; p >= 0; p = parents[p])
      if (auto it = joint_of_node.find(p); it != joint_of_node.end()) {
        joint_parent[k] = it->second;
        break;
      }
  const std::vector<int> order = gltf::parent_first(joint_parent, path);
  std::vector<int> bone_of_joint(J);
  for (size_t b = 0; b < J; ++b) bone_of_joint[order[b]] = static_cast<int>(b);

  const Mat3 to_z_up = y_up_to_z_up();
  Character c;
  c.name = mesh.name.empty() ? mesh_node.name : mesh.name;
  c.source = path.substr(path.find_last_of('/') + 1);
  for (size_t b = 0; b < J; ++b) {
    const int k = order[b];
    RigBone bone;
    bone.name = m.nodes[skin.joints[k]].name.empty() ? "joint" + std::to_string(k) : m.nodes[skin.joints[k]].name;
    bone.parent = joint_parent[k] < 0 ? -1 : bone_of_joint[joint_parent[k]];
    bone.head = to_z_up * bind[k].topRightCorner<3, 1>();
    bone.rest = to_z_up * orthonormal_part(bind[k].topLeftCorner<3, 3>());
    c.rig.bones.push_back(bone);
  }

  // The mesh in its bind pose: sum_i w_i bind_i inverse_bind_i v (v itself when the file's
  // inverse bind matrices are the bind pose's).
  std::map<int, uint8_t> material_of;
  std::map<int, uint32_t> first_vertex_of;  // POSITION accessor -> its first vertex (primitives may share one)
  for (const tinygltf::Primitive& p : mesh.primitives) {
    const Primitive prim = read_primitive(m, p, where);
    const int position_accessor = p.attributes.at("POSITION");
    const auto shared = first_vertex_of.find(position_accessor);
    const uint32_t first = shared != first_vertex_of.end() ? shared->second : static_cast<uint32_t>(c.vertices.size() / 3);
    first_vertex_of.emplace(position_accessor, first);
    const size_t V = shared != first_vertex_of.end() ? 0 : prim.positions.size() / 3;
    for (size_t v = 0; v < V; ++v) {
      // The 4 influences, renormalised; unused slots weigh 0 and name bone 0.
      double sum = 0;
      for (int i = 0; i < 4; ++i) {
        check(prim.weights[v * 4 + i] <= 0 || prim.joints[v * 4 + i] < J,
              where + ": vertex bound to joint " + std::to_string(static_cast<long long>(prim.joints[v * 4 + i])) +
                  " of " + std::to_string(J));
        sum += std::max(0.0, prim.weights[v * 4 + i]);
      }
      check(sum > 1e-8, where + ": vertex " + std::to_string(first + v) + " has no skin weight");
      Vec3 rest = Vec3::Zero();
      const Eigen::Vector4d x(prim.positions[v * 3], prim.positions[v * 3 + 1], prim.positions[v * 3 + 2], 1.0);
      for (int i = 0; i < 4; ++i) {
        const double w = std::max(0.0, prim.weights[v * 4 + i]) / sum;
        const int k = w > 0 ? static_cast<int>(prim.joints[v * 4 + i]) : 0;
        if (w > 0) rest += w * (bind[k] * inverse_bind[k] * x).head<3>();
        c.skin_bones.push_back(static_cast<uint16_t>(w > 0 ? bone_of_joint[k] : 0));
        c.skin_weights.push_back(static_cast<float>(w));
      }
      const Vec3 z_up = to_z_up * rest;
      for (int a = 0; a < 3; ++a) c.vertices.push_back(static_cast<float>(z_up[a]));
    }
    for (uint32_t i : prim.indices) c.triangles.push_back(first + i);
    auto [it, added] = material_of.emplace(prim.material, static_cast<uint8_t>(c.materials.size()));
    if (added) {
      check(c.materials.size() < 255, where + ": more than 255 materials");
      CharacterMaterial mat;
      if (prim.material >= 0 && prim.material < static_cast<int>(m.materials.size())) {
        const tinygltf::Material& g = m.materials[prim.material];
        mat.name = g.name;
        const auto& f = g.pbrMetallicRoughness.baseColorFactor;
        for (int k = 0; k < 4 && k < static_cast<int>(f.size()); ++k) mat.colour[k] = static_cast<float>(f[k]);
      }
      if (mat.name.empty()) mat.name = "material" + std::to_string(c.materials.size());
      c.materials.push_back(mat);
    }
    c.triangle_material.insert(c.triangle_material.end(), prim.indices.size() / 3, it->second);
  }

  // Tails: along the bone's Y axis, as far as the child it points to; a bone pointing at no
  // child reaches as far along Y as the vertices it moves most; else half its parent's length.
  const size_t B = c.rig.bones.size();
  for (size_t b = 0; b < B; ++b) {
    RigBone& bone = c.rig.bones[b];
    const Vec3 y = bone.rest.col(1);
    double length = 0, best = 0.9;  // cosine a child needs to count as "pointed at"
    for (size_t ch = b + 1; ch < B; ++ch) {
      if (c.rig.bones[ch].parent != static_cast<int>(b)) continue;
      const Vec3 d = c.rig.bones[ch].head - bone.head;
      const double n = d.norm();
      if (n > 1e-6 && d.dot(y) / n > best) best = d.dot(y) / n, length = d.dot(y);
    }
    if (length <= 1e-6)
      for (size_t v = 0; v < c.vertices.size() / 3; ++v) {
        const size_t s = v * 4;
        const auto strongest = std::max_element(c.skin_weights.begin() + s, c.skin_weights.begin() + s + 4) - c.skin_weights.begin();
        if (c.skin_bones[strongest] != b || c.skin_weights[strongest] < 0.5f) continue;
        length = std::max(length, (Vec3(c.vertices[v * 3], c.vertices[v * 3 + 1], c.vertices[v * 3 + 2]) - bone.head).dot(y));
      }
    if (length <= 1e-3) {
      const int p = bone.parent;
      length = p >= 0 ? 0.5 * (c.rig.bones[p].tail - c.rig.bones[p].head).norm() : 0.1;
    }
    bone.tail = bone.head + length * y;
  }
  validate_character(c, where);
  return c;
}

}  // namespace sinc
