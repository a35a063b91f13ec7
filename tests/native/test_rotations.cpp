#include <gtest/gtest.h>

#include <random>

#include "sinc/rotations.h"

using namespace sinc;

namespace {
Vec3 random_aa(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vec3 axis(u(rng), u(rng), u(rng));
  axis.normalize();
  std::uniform_real_distribution<double> ang(0.0, M_PI * 0.999);
  return axis * ang(rng);
}
}  // namespace

TEST(Rotations, AxisAngleMatrixRoundTrip) {
  std::mt19937 rng(1);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 aa = random_aa(rng);
    const Mat3 R = axis_angle_to_matrix(aa);
    EXPECT_NEAR((R * R.transpose() - Mat3::Identity()).norm(), 0.0, 1e-12);
    EXPECT_NEAR((matrix_to_axis_angle(R) - aa).norm(), 0.0, 1e-9);
  }
}

TEST(Rotations, SmallAndZeroAngles) {
  EXPECT_NEAR((axis_angle_to_matrix(Vec3::Zero()) - Mat3::Identity()).norm(), 0.0, 1e-15);
  const Vec3 tiny(1e-14, -2e-14, 3e-14);
  EXPECT_NEAR((matrix_to_axis_angle(axis_angle_to_matrix(tiny)) - tiny).norm(), 0.0, 1e-18);
}

TEST(Rotations, QuaternionRoundTrip) {
  std::mt19937 rng(2);
  for (int i = 0; i < 500; ++i) {
    const Vec3 aa = random_aa(rng);
    EXPECT_NEAR((quat_to_axis_angle(axis_angle_to_quat(aa)) - aa).norm(), 0.0, 1e-9);
    EXPECT_NEAR((axis_angle_to_quat(aa).toRotationMatrix() - axis_angle_to_matrix(aa)).norm(), 0.0, 1e-12);
  }
}

TEST(Rotations, SixDIsFirstTwoRowsAndRoundTrips) {
  std::mt19937 rng(3);
  for (int i = 0; i < 500; ++i) {
    const Mat3 R = axis_angle_to_matrix(random_aa(rng));
    const Vec6 d = matrix_to_6d(R);
    EXPECT_DOUBLE_EQ(d[1], R(0, 1));
    EXPECT_DOUBLE_EQ(d[3], R(1, 0));
    EXPECT_NEAR((rotation_6d_to_matrix(d) - R).norm(), 0.0, 1e-12);
    // Gram-Schmidt recovers a rotation from a perturbed, scaled 6D vector.
    const Mat3 Q = rotation_6d_to_matrix(d * 3.0 + Vec6::Constant(1e-3));
    EXPECT_NEAR((Q * Q.transpose() - Mat3::Identity()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(Q.determinant(), 1.0, 1e-12);
  }
}

TEST(Rotations, EulerAllOrdersRoundTrip) {
  std::mt19937 rng(4);
  const char* orders[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
  for (const char* order : orders) {
    for (int i = 0; i < 200; ++i) {
      const Mat3 R = axis_angle_to_matrix(random_aa(rng));
      const Vec3 e = matrix_to_euler(order, R);
      EXPECT_NEAR((euler_to_matrix(order, e) - R).norm(), 0.0, 1e-9) << order;
    }
  }
}

TEST(Rotations, EulerConventionIsIntrinsicInNamedOrder) {
  const Mat3 R = euler_to_matrix("ZXY", Vec3(0.3, -0.2, 0.5));
  const Mat3 expected = axis_rotation('Z', 0.3) * axis_rotation('X', -0.2) * axis_rotation('Y', 0.5);
  EXPECT_NEAR((R - expected).norm(), 0.0, 1e-15);
  EXPECT_THROW(euler_to_matrix("ZX", Vec3::Zero()), std::runtime_error);
  EXPECT_THROW(euler_to_matrix("ZXQ", Vec3::Zero()), std::runtime_error);
}

TEST(Rotations, AlignTwoVectors) {
  std::mt19937 rng(5);
  for (int i = 0; i < 200; ++i) {
    const Mat3 R = axis_angle_to_matrix(random_aa(rng));
    const Vec3 a1(0.3, 1.0, -0.2), a2(1.0, 0.1, 0.4);
    const Mat3 Q = rotation_align_two(a1, a2, R * a1, R * a2);
    EXPECT_NEAR((Q - R).norm(), 0.0, 1e-9);
  }
  const Mat3 B = rotation_between(Vec3::UnitX(), Vec3::UnitY());
  EXPECT_NEAR((B * Vec3::UnitX() - Vec3::UnitY()).norm(), 0.0, 1e-12);
}

TEST(Rotations, SlerpShortestArc) {
  const Quat a = axis_angle_to_quat(Vec3(0, 0, 0.2));
  Quat b = axis_angle_to_quat(Vec3(0, 0, 0.6));
  b.coeffs() = -b.coeffs();  // same rotation, opposite hemisphere
  const Vec3 mid = quat_to_axis_angle(quat_slerp(a, b, 0.5));
  EXPECT_NEAR((mid - Vec3(0, 0, 0.4)).norm(), 0.0, 1e-9);
}
