// Two-bone limb IK (sinc/limb_ik.h), moved here from foot lock unchanged but for the names.
#include "sinc/limb_ik.h"

#include <algorithm>
#include <cmath>

#include "sinc/rotations.h"
#include "sinc/skeleton.h"

namespace sinc {

Vec3 within_reach(const Vec3& root, const Vec3& end, const Vec3& target, double reach) {
  const Vec3 a = end - root, d = target - end;
  if ((target - root).norm() <= reach) return target;
  if (a.norm() >= reach) return end;
  // |a + s d| = reach for s in (0, 1): the larger root of |d|^2 s^2 + 2 a.d s + |a|^2 - reach^2 = 0.
  const double A = d.squaredNorm(), B = 2 * a.dot(d), C = a.squaredNorm() - reach * reach;
  const double s = (-B + std::sqrt(std::max(0.0, B * B - 4 * A * C))) / (2 * A);
  return end + std::clamp(s, 0.0, 1.0) * d;
}

Vec3 solve_middle(const Vec3& root, const Vec3& middle, const Vec3& end, Vec3& target, double soft) {
  const double l1 = (middle - root).norm(), l2 = (end - middle).norm();
  Vec3 to = target - root;
  double d = to.norm();
  const double lo = std::abs(l1 - l2) + 1e-4, hi = (l1 + l2) * 0.9999;
  const Vec3 u = d > 1e-9 ? Vec3(to / d) : Vec3((end - root).normalized());
  const double ease = soft * (l1 + l2), eased_from = (l1 + l2) - ease;
  if (ease > 0 && d > eased_from) d = eased_from + ease * (1 - std::exp(-(d - eased_from) / ease));
  d = std::clamp(d, lo, hi);
  target = root + u * d;
  Vec3 pole = (middle - root) - (middle - root).dot(u) * u;
  if (pole.norm() < 1e-9) pole = u.unitOrthogonal();
  pole.normalize();
  const double along = (l1 * l1 - l2 * l2 + d * d) / (2 * d);
  const double radius = std::sqrt(std::max(0.0, l1 * l1 - along * along));
  return root + u * along + pole * radius;
}

Vec3 reach_with_limb(Motion& out, int t, const std::vector<Vec3>& pos, const std::vector<Mat3>& rot, int root,
                     int middle, int end, const Vec3& target_in, double soft) {
  auto P = [&](int j) { return pos[static_cast<size_t>(t) * 22 + j]; };
  auto G = [&](int j) { return rot[static_cast<size_t>(t) * 22 + j]; };
  const Vec3 a = P(root), b = P(middle), c = P(end);
  Vec3 target = target_in;
  const Vec3 new_middle = solve_middle(a, b, c, target, soft);
  const Mat3 turn_upper = rotation_between(b - a, new_middle - a);
  const Mat3 turn_lower = rotation_between(turn_upper * (c - b), target - new_middle);
  const Mat3 g_root = turn_upper * G(root);
  const Mat3 g_middle = turn_lower * turn_upper * G(middle);
  const int parent = smpl_parents()[root];
  out.set_rotation(t, root, G(parent).transpose() * g_root);
  out.set_rotation(t, middle, g_root.transpose() * g_middle);
  out.set_rotation(t, end, g_middle.transpose() * G(end));  // the end keeps its world orientation
  return target;
}

}  // namespace sinc
