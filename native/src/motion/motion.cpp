#include "sinc/motion.h"

#include <cmath>

#include "sinc/error.h"

namespace sinc {

Motion::Motion(int frames, double fps_, int joints) : fps(fps_), num_joints(joints) {
  check(frames >= 0, "Motion: negative frame count");
  poses.assign(static_cast<size_t>(frames) * joints * 3, 0.0);
  trans.assign(static_cast<size_t>(frames) * 3, 0.0);
}

Vec3 Motion::axis_angle(int t, int j) const {
  const double* p = &poses[(static_cast<size_t>(t) * num_joints + j) * 3];
  return Vec3(p[0], p[1], p[2]);
}

Mat3 Motion::rotation(int t, int j) const { return axis_angle_to_matrix(axis_angle(t, j)); }

void Motion::set_axis_angle(int t, int j, const Vec3& aa) {
  double* p = &poses[(static_cast<size_t>(t) * num_joints + j) * 3];
  p[0] = aa.x(); p[1] = aa.y(); p[2] = aa.z();
}

void Motion::set_rotation(int t, int j, const Mat3& R) { set_axis_angle(t, j, matrix_to_axis_angle(R)); }

Vec3 Motion::translation(int t) const {
  const double* p = &trans[static_cast<size_t>(t) * 3];
  return Vec3(p[0], p[1], p[2]);
}

void Motion::set_translation(int t, const Vec3& v) {
  double* p = &trans[static_cast<size_t>(t) * 3];
  p[0] = v.x(); p[1] = v.y(); p[2] = v.z();
}

void Motion::validate(const std::string& what) const {
  check(std::isfinite(fps) && fps > 0, what + ": fps must be a positive number, got " + std::to_string(fps));
  check(num_joints == 22 || num_joints == 24,
        what + ": expected 22 or 24 joints, got " + std::to_string(num_joints));
  check(trans.size() % 3 == 0, what + ": translation size is not a multiple of 3");
  check(poses.size() == static_cast<size_t>(frames()) * num_joints * 3,
        what + ": poses hold " + std::to_string(poses.size()) + " values, expected frames*joints*3 = " +
            std::to_string(static_cast<size_t>(frames()) * num_joints * 3));
  // Plain loops: building the message per value would dominate compose/featurise time.
  for (double v : poses)
    if (!std::isfinite(v)) throw Error(what + ": poses contain NaN or infinity");
  for (double v : trans)
    if (!std::isfinite(v)) throw Error(what + ": translation contains NaN or infinity");
}

Motion Motion::slice(int begin, int end) const {
  check(0 <= begin && begin <= end && end <= frames(),
        "Motion::slice: range [" + std::to_string(begin) + ", " + std::to_string(end) + ") outside 0.." +
            std::to_string(frames()));
  Motion out(end - begin, fps, num_joints);
  const size_t pj = static_cast<size_t>(num_joints) * 3;
  std::copy(poses.begin() + begin * pj, poses.begin() + end * pj, out.poses.begin());
  std::copy(trans.begin() + begin * 3, trans.begin() + end * 3, out.trans.begin());
  return out;
}

Motion Motion::with_joints(int n) const {
  check(n == 22 || n == 24, "Motion::with_joints: expected 22 or 24 joints");
  Motion out(frames(), fps, n);
  out.trans = trans;
  const int common = std::min(n, num_joints);
  for (int t = 0; t < frames(); ++t)
    for (int j = 0; j < common; ++j) out.set_axis_angle(t, j, axis_angle(t, j));
  return out;
}

}  // namespace sinc
