// Rotation conversions (Eigen, double precision). Conventions:
// - axis-angle: Vector3d whose direction is the axis and norm the angle (radians);
// - quaternion: Eigen::Quaterniond (w, x, y, z), unit;
// - 6D: the first two ROWS of the rotation matrix, row-major [r00 r01 r02 r10 r11 r12]
//   (PyTorch3D's matrix_to_rotation_6d); back to a matrix by Gram-Schmidt;
// - Euler: angles in the order the axes are named; R = R_a0(angle0) * R_a1(angle1) * R_a2(angle2),
//   i.e. intrinsic rotations applied in the named order (BVH channel order, ASF axis strings
//   read left to right).
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace sinc {

using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
using Vec6 = Eigen::Matrix<double, 6, 1>;

Mat3 axis_angle_to_matrix(const Vec3& aa);
Vec3 matrix_to_axis_angle(const Mat3& R);   // angle in [0, pi]
Quat axis_angle_to_quat(const Vec3& aa);
Vec3 quat_to_axis_angle(const Quat& q);
Vec6 matrix_to_6d(const Mat3& R);
Mat3 rotation_6d_to_matrix(const Vec6& d6);  // Gram-Schmidt; rows = b1, b2, b1 x b2
Mat3 euler_to_matrix(const std::string& order, const Vec3& angles_rad);  // order e.g. "ZXY"
Vec3 matrix_to_euler(const std::string& order, const Mat3& R);          // inverse of the above
// Elementary rotation about axis 'X', 'Y' or 'Z'.
Mat3 axis_rotation(char axis, double angle_rad);
// Spherical interpolation along the shortest arc.
Quat quat_slerp(const Quat& a, const Quat& b, double t);
// Smallest rotation taking unit direction a onto unit direction b.
Mat3 rotation_between(const Vec3& a, const Vec3& b);
// Rotation R with R*a1 || b1 exactly and R*a2 as close as possible to b2 (two-vector alignment).
Mat3 rotation_align_two(const Vec3& a1, const Vec3& a2, const Vec3& b1, const Vec3& b2);
// Angle between two rotations, radians.
double rotation_angle_between(const Mat3& A, const Mat3& B);

}  // namespace sinc
