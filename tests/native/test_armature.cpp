// The Blender armature convention (armature.h): channels evaluated the way Blender evaluates a
// pose (rest matrix of every bone = y_up_to_z_up(), head at the rest joint) give the same
// joint positions as forward_kinematics; the inverse recovers the motion; the mesh is sane.
#include <gtest/gtest.h>

#include <random>

#include "sinc/armature.h"
#include "sinc/error.h"
#include "sinc/kinematics.h"
#include "sinc/skeleton.h"
#include "test_support.h"

using namespace sinc;

namespace {

// Blender: pose_matrix(child) = pose_matrix(parent) * rest(parent)^-1 * rest(child) * basis(child),
// basis = [rotation_quaternion | location]; armature-space head = translation of pose_matrix.
std::vector<Vec3> blender_heads(const ArmatureChannels& c, int t) {
  const auto heads = armature_rest_heads();
  const auto& parents = smpl_parents();
  const Mat3 rest_rot = y_up_to_z_up();
  std::vector<Eigen::Affine3d> pose(kNumSmplJoints);
  std::vector<Vec3> out(kNumSmplJoints);
  for (int j = 0; j < kNumSmplJoints; ++j) {
    const float* q = &c.quaternions[(static_cast<size_t>(t) * c.bones + j) * 4];
    Eigen::Affine3d basis = Eigen::Affine3d::Identity();
    basis.linear() = Quat(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
    if (j == 0) {
      const float* l = &c.root_location[static_cast<size_t>(t) * 3];
      basis.translation() = Vec3(l[0], l[1], l[2]);
    }
    Eigen::Affine3d rest = Eigen::Affine3d::Identity();
    rest.linear() = rest_rot;
    rest.translation() = Vec3(heads[j * 3], heads[j * 3 + 1], heads[j * 3 + 2]);
    if (parents[j] < 0) {
      pose[j] = rest * basis;
    } else {
      Eigen::Affine3d parent_rest = Eigen::Affine3d::Identity();
      parent_rest.linear() = rest_rot;
      const int p = parents[j];
      parent_rest.translation() = Vec3(heads[p * 3], heads[p * 3 + 1], heads[p * 3 + 2]);
      pose[j] = pose[p] * parent_rest.inverse() * rest * basis;
    }
    out[j] = pose[j].translation();
  }
  return out;
}

}  // namespace

TEST(Armature, RestHeadsAreTheRestJointsTurnedZUp) {
  const auto heads = armature_rest_heads();
  const auto rest = smpl_rest_positions();
  ASSERT_EQ(heads.size(), static_cast<size_t>(kNumSmplJoints) * 3);
  for (int j = 0; j < kNumSmplJoints; ++j) {
    EXPECT_NEAR(heads[j * 3 + 0], rest[j].x(), 1e-12);
    EXPECT_NEAR(heads[j * 3 + 1], -rest[j].z(), 1e-12);
    EXPECT_NEAR(heads[j * 3 + 2], rest[j].y(), 1e-12);
  }
  for (double len : armature_bone_lengths()) EXPECT_GT(len, 0.0);
}

TEST(Armature, BlenderStylePoseEvaluationEqualsForwardKinematics) {
  for (int joints : {22, 24}) {
    const Motion m = sinc_test::random_pose_motion(12, joints, 7 + joints);
    const ArmatureChannels c = armature_channels(m);
    const auto fk = forward_kinematics(m, 24);
    for (int t = 0; t < m.frames(); ++t) {
      const auto heads = blender_heads(c, t);
      for (int j = 0; j < kNumSmplJoints; ++j)
        EXPECT_LT((heads[j] - fk[static_cast<size_t>(t) * 24 + j]).norm(), 1e-5) << "t=" << t << " j=" << j;
    }
  }
}

TEST(Armature, QuaternionsAreSignContinuousAndInvertible) {
  Motion m(40, 30.0, 22);
  for (int t = 0; t < 40; ++t)  // a rotation that sweeps through pi: q and -q alternate without care
    for (int j = 0; j < 22; ++j) m.set_axis_angle(t, j, Vec3(0, 0, 0.2 * t));
  const ArmatureChannels c = armature_channels(m);
  for (int t = 1; t < c.frames; ++t)
    for (int j = 0; j < c.bones; ++j) {
      const float* a = &c.quaternions[(static_cast<size_t>(t) * c.bones + j) * 4];
      const float* b = a - c.bones * 4;
      EXPECT_GE(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3], 0.0f);
    }
  const Motion back = motion_from_armature_channels(c, 30.0, 22);
  const auto fa = forward_kinematics(m), fb = forward_kinematics(back);
  for (size_t i = 0; i < fa.size(); ++i) EXPECT_LT((fa[i] - fb[i]).norm(), 1e-5);
}

TEST(Armature, BadChannelsAreRejected) {
  ArmatureChannels c;
  c.frames = 2;
  c.bones = 24;
  c.quaternions.assign(2 * 24 * 4, 0.0f);  // zero quaternions
  c.root_location.assign(6, 0.0f);
  EXPECT_THROW(motion_from_armature_channels(c, 20.0), Error);
  c.root_location.resize(5);
  EXPECT_THROW(motion_from_armature_channels(c, 20.0), Error);
  Motion bad(3, 20.0, 22);
  bad.fps = -1;
  EXPECT_THROW(armature_channels(bad), Error);
}

TEST(Armature, MannequinMeshIsConsistent) {
  const MannequinMesh mesh = mannequin_mesh();
  const size_t nv = mesh.vertex_bone.size();
  ASSERT_EQ(mesh.vertices.size(), nv * 3);
  ASSERT_EQ(mesh.faces.size(), mesh.face_part.size() * 4);
  for (int f : mesh.faces) {
    EXPECT_GE(f, 0);
    EXPECT_LT(f, static_cast<int>(nv));
  }
  for (int b : mesh.vertex_bone) {
    EXPECT_GE(b, 0);
    EXPECT_LT(b, kNumSmplJoints);
  }
}
