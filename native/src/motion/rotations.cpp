#include "sinc/rotations.h"

#include <cmath>

#include "sinc/error.h"

namespace sinc {

Mat3 axis_angle_to_matrix(const Vec3& aa) {
  const double angle = aa.norm();
  if (angle < 1e-12) {
    // First-order Rodrigues keeps tiny rotations differentiable-looking and exact to 1e-24.
    Mat3 K;
    K << 0, -aa.z(), aa.y(), aa.z(), 0, -aa.x(), -aa.y(), aa.x(), 0;
    return Mat3::Identity() + K;
  }
  return Eigen::AngleAxisd(angle, aa / angle).toRotationMatrix();
}

Vec3 quat_to_axis_angle(const Quat& q_in) {
  Quat q = q_in.normalized();
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // angle in [0, pi]
  const Vec3 v = q.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v;
  const double angle = 2.0 * std::atan2(s, q.w());
  return v * (angle / s);
}

Vec3 matrix_to_axis_angle(const Mat3& R) { return quat_to_axis_angle(Quat(R)); }

Quat axis_angle_to_quat(const Vec3& aa) {
  const double angle = aa.norm();
  if (angle < 1e-12) return Quat(1.0, 0.5 * aa.x(), 0.5 * aa.y(), 0.5 * aa.z()).normalized();
  return Quat(Eigen::AngleAxisd(angle, aa / angle));
}

Vec6 matrix_to_6d(const Mat3& R) {
  Vec6 d;
  d << R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2);
  return d;
}

Mat3 rotation_6d_to_matrix(const Vec6& d6) {
  Vec3 a1(d6[0], d6[1], d6[2]);
  Vec3 a2(d6[3], d6[4], d6[5]);
  const double n1 = a1.norm();
  if (!(n1 > 1e-12)) return Mat3::Identity();  // degenerate network output: no rotation
  Vec3 b1 = a1 / n1;
  Vec3 b2 = a2 - b1.dot(a2) * b1;
  double n2 = b2.norm();
  if (!(n2 > 1e-12)) {
    // a2 parallel to a1: pick any perpendicular direction.
    b2 = b1.unitOrthogonal();
  } else {
    b2 /= n2;
  }
  Mat3 R;
  R.row(0) = b1;
  R.row(1) = b2;
  R.row(2) = b1.cross(b2);
  return R;
}

static Vec3 axis_vector(char axis) {
  switch (axis) {
    case 'X': case 'x': return Vec3::UnitX();
    case 'Y': case 'y': return Vec3::UnitY();
    case 'Z': case 'z': return Vec3::UnitZ();
    default: throw Error(std::string("unknown rotation axis '") + axis + "' (expected X, Y or Z)");
  }
}

Mat3 axis_rotation(char axis, double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, axis_vector(axis)).toRotationMatrix();
}

static void check_order(const std::string& order) {
  check(order.size() == 3, "Euler order must name three axes, got '" + order + "'");
}

Mat3 euler_to_matrix(const std::string& order, const Vec3& a) {
  check_order(order);
  return axis_rotation(order[0], a[0]) * axis_rotation(order[1], a[1]) * axis_rotation(order[2], a[2]);
}

static int axis_index(char axis) {
  const Vec3 v = axis_vector(axis);
  return v.x() != 0 ? 0 : (v.y() != 0 ? 1 : 2);
}

Vec3 matrix_to_euler(const std::string& order, const Mat3& R) {
  check_order(order);
  // Eigen's eulerAngles(a0, a1, a2) returns angles with R = R_a0 * R_a1 * R_a2, our convention.
  const Vec3 e = R.eulerAngles(axis_index(order[0]), axis_index(order[1]), axis_index(order[2]));
  return e;
}

Quat quat_slerp(const Quat& a, const Quat& b, double t) { return a.slerp(t, b); }

Mat3 rotation_between(const Vec3& a, const Vec3& b) {
  return Quat::FromTwoVectors(a, b).toRotationMatrix();
}

// Orthonormal frame whose first axis is u and whose second lies in the (u, v) plane.
static bool frame_from(const Vec3& u, const Vec3& v, Mat3* F) {
  const double nu = u.norm();
  if (!(nu > 1e-12)) return false;
  const Vec3 e1 = u / nu;
  Vec3 e2 = v - e1.dot(v) * e1;
  const double n2 = e2.norm();
  if (!(n2 > 1e-9 * std::max(1.0, v.norm()))) return false;
  e2 /= n2;
  F->col(0) = e1;
  F->col(1) = e2;
  F->col(2) = e1.cross(e2);
  return true;
}

Mat3 rotation_align_two(const Vec3& a1, const Vec3& a2, const Vec3& b1, const Vec3& b2) {
  Mat3 A, B;
  if (frame_from(a1, a2, &A) && frame_from(b1, b2, &B)) return B * A.transpose();
  return rotation_between(a1, b1);
}

double rotation_angle_between(const Mat3& A, const Mat3& B) {
  return matrix_to_axis_angle(A.transpose() * B).norm();
}

}  // namespace sinc
