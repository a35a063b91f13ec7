#include "sinc/armature.h"

#include <algorithm>

#include "sinc/error.h"
#include "sinc/parts.h"
#include "sinc/skeleton.h"

namespace sinc {
namespace {

Vec3 rest_head(int j) { return y_up_to_z_up() * smpl_rest_positions()[j]; }

// First child of every joint (-1 for end joints), in joint order.
std::vector<int> first_children() {
  std::vector<int> child(kNumSmplJoints, -1);
  const auto& parents = smpl_parents();
  for (int j = kNumSmplJoints - 1; j > 0; --j) child[parents[j]] = j;
  return child;
}

BodyPart bone_part(int j) {
  if (j == SMPL_LEFT_HAND) return PART_LEFT_ARM;
  if (j == SMPL_RIGHT_HAND) return PART_RIGHT_ARM;
  return joint_part(j);
}

// Half thickness of the box that starts at joint j (metres): a rough human silhouette.
double bone_radius(int j) {
  switch (bone_part(j)) {
    case PART_GLOBAL: return 0.08;
    case PART_TORSO: return (j == SMPL_NECK || j == SMPL_HEAD) ? 0.05 : 0.09;
    case PART_LEFT_LEG: case PART_RIGHT_LEG: return (j == SMPL_LEFT_ANKLE || j == SMPL_RIGHT_ANKLE) ? 0.045 : 0.065;
    default: return (j == SMPL_LEFT_COLLAR || j == SMPL_RIGHT_COLLAR) ? 0.05 : 0.04;
  }
}

void add_box(MannequinMesh& mesh, const Vec3& a, const Vec3& b, double r0, double r1, int bone, BodyPart part) {
  Vec3 d = b - a;
  const double len = d.norm();
  if (len < 1e-9) return;
  d /= len;
  // Any unit vector not parallel to d gives the box's side axes; (u, v, d) is right-handed.
  const Vec3 helper = std::abs(d.z()) < 0.9 ? Vec3(0, 0, 1) : Vec3(1, 0, 0);
  const Vec3 u = helper.cross(d).normalized();
  const Vec3 v = d.cross(u);
  const int base = static_cast<int>(mesh.vertices.size() / 3);
  const double su[4] = {1, -1, -1, 1}, sv[4] = {1, 1, -1, -1};
  for (int ring = 0; ring < 2; ++ring) {
    const Vec3 c = ring == 0 ? a : b;
    const double r = ring == 0 ? r0 : r1;
    for (int k = 0; k < 4; ++k) {
      const Vec3 p = c + r * (su[k] * u + sv[k] * v);
      mesh.vertices.insert(mesh.vertices.end(), {float(p.x()), float(p.y()), float(p.z())});
      mesh.vertex_bone.push_back(bone);
    }
  }
  // Counter-clockwise seen from outside: caps facing -d and +d, then the four sides.
  const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  for (const auto& q : quads) {
    for (int k = 0; k < 4; ++k) mesh.faces.push_back(base + q[k]);
    mesh.face_part.push_back(part);
  }
}

}  // namespace

std::vector<double> armature_rest_heads() {
  std::vector<double> out;
  out.reserve(kNumSmplJoints * 3);
  for (int j = 0; j < kNumSmplJoints; ++j) {
    const Vec3 h = rest_head(j);
    out.insert(out.end(), {h.x(), h.y(), h.z()});
  }
  return out;
}

std::vector<double> armature_bone_lengths() {
  const auto child = first_children();
  std::vector<double> out(kNumSmplJoints, 0.05);
  for (int j = 0; j < kNumSmplJoints; ++j)
    if (child[j] >= 0) out[j] = std::max(0.03, (rest_head(child[j]) - rest_head(j)).norm());
  return out;
}

ArmatureChannels armature_channels(const Motion& m) {
  m.validate("armature_channels: motion");
  ArmatureChannels c;
  c.frames = m.frames();
  c.bones = kNumSmplJoints;
  c.quaternions.resize(static_cast<size_t>(c.frames) * c.bones * 4);
  c.root_location.resize(static_cast<size_t>(c.frames) * 3);
  const Mat3 to_bone = y_up_to_z_up().transpose();
  for (int t = 0; t < c.frames; ++t) {
    for (int j = 0; j < c.bones; ++j) {
      Quat q = Quat::Identity();
      if (j < m.num_joints) q = j == 0 ? Quat(to_bone * m.rotation(t, 0)) : axis_angle_to_quat(m.axis_angle(t, j));
      q.normalize();
      float* out = &c.quaternions[(static_cast<size_t>(t) * c.bones + j) * 4];
      if (t > 0) {
        const float* prev = out - static_cast<size_t>(c.bones) * 4;
        const double dot = prev[0] * q.w() + prev[1] * q.x() + prev[2] * q.y() + prev[3] * q.z();
        if (dot < 0) q.coeffs() *= -1.0;
      }
      out[0] = float(q.w()); out[1] = float(q.x()); out[2] = float(q.y()); out[3] = float(q.z());
    }
    const Vec3 loc = to_bone * m.translation(t);
    for (int k = 0; k < 3; ++k) c.root_location[static_cast<size_t>(t) * 3 + k] = float(loc[k]);
  }
  return c;
}

Motion motion_from_armature_channels(const ArmatureChannels& c, double fps, int joints) {
  check(joints == 22 || joints == 24, "motion_from_armature_channels: joints must be 22 or 24");
  check(c.bones >= joints, "motion_from_armature_channels: channels hold fewer bones than requested joints");
  check(c.quaternions.size() == static_cast<size_t>(c.frames) * c.bones * 4,
        "motion_from_armature_channels: quaternions must hold frames * bones * 4 values");
  check(c.root_location.size() == static_cast<size_t>(c.frames) * 3,
        "motion_from_armature_channels: root_location must hold frames * 3 values");
  check(fps > 0, "motion_from_armature_channels: fps must be > 0");
  Motion m(c.frames, fps, joints);
  for (int t = 0; t < c.frames; ++t) {
    for (int j = 0; j < joints; ++j) {
      const float* q = &c.quaternions[(static_cast<size_t>(t) * c.bones + j) * 4];
      Quat quat(q[0], q[1], q[2], q[3]);
      check(quat.norm() > 1e-6, "motion_from_armature_channels: zero quaternion at frame " + std::to_string(t) +
                                    ", bone " + smpl_joint_names()[j]);
      const Mat3 R = quat.normalized().toRotationMatrix();
      m.set_rotation(t, j, j == 0 ? Mat3(y_up_to_z_up() * R) : R);
    }
    const float* l = &c.root_location[static_cast<size_t>(t) * 3];
    m.set_translation(t, y_up_to_z_up() * Vec3(l[0], l[1], l[2]));
  }
  m.validate("armature motion");
  return m;
}

MannequinMesh mannequin_mesh() {
  MannequinMesh mesh;
  const auto& parents = smpl_parents();
  for (int j = 1; j < kNumSmplJoints; ++j) {
    const int p = parents[j];
    // Segments out of the pelvis and spine3 branch three ways; draw them thinner so they overlap less.
    const bool branch = p == SMPL_PELVIS || p == SMPL_SPINE3;
    const double r = branch ? 0.6 * bone_radius(p) : bone_radius(p);
    add_box(mesh, rest_head(p), rest_head(j), r, 0.85 * r, p, bone_part(p));
  }
  // End stubs: hands continue their forearm direction, feet go forward, the head gets a block.
  for (int hand : {SMPL_LEFT_HAND, SMPL_RIGHT_HAND}) {
    const Vec3 a = rest_head(hand), dir = (a - rest_head(parents[hand])).normalized();
    add_box(mesh, a, a + 0.08 * dir, 0.03, 0.025, hand, bone_part(hand));
  }
  for (int foot : {SMPL_LEFT_FOOT, SMPL_RIGHT_FOOT}) {
    const Vec3 a = rest_head(foot);
    add_box(mesh, a, a + Vec3(0, -0.06, 0), 0.035, 0.03, foot, bone_part(foot));
  }
  const Vec3 head = rest_head(SMPL_HEAD);
  add_box(mesh, head - Vec3(0, 0, 0.04), head + Vec3(0, 0, 0.16), 0.075, 0.065, SMPL_HEAD, PART_TORSO);
  return mesh;
}

}  // namespace sinc
