#include "sinc/retarget.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "sinc/error.h"
#include "sinc/kinematics.h"
#include "sinc/log.h"

namespace sinc {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

const Vec3 kRestLeft(1, 0, 0);     // SMPL rest frame: left = +X
const Vec3 kRestForward(0, 0, 1);  // facing +Z

Vec3 rest_offset(int j) { return smpl_rest_offsets()[j]; }

Vec3 unit_or(const Vec3& v, const Vec3& fallback) {
  const double n = v.norm();
  return n > 1e-9 ? Vec3(v / n) : fallback;
}

// Least-squares rotation R minimising sum |R a_i - b_i|^2 over unit directions (Kabsch).
Mat3 kabsch(const std::vector<Vec3>& rest_dirs, const std::vector<Vec3>& world_dirs) {
  Mat3 H = Mat3::Zero();
  for (size_t i = 0; i < rest_dirs.size(); ++i)
    H += unit_or(world_dirs[i], Vec3::Zero()) * unit_or(rest_dirs[i], Vec3::Zero()).transpose();
  Eigen::JacobiSVD<Mat3> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 D = Mat3::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) D(2, 2) = -1;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

// Elbow hinge in the rest frame: the axis about which the forearm bends forward.
Vec3 rest_elbow_hinge(int shoulder) {
  return unit_or(rest_offset(shoulder == SMPL_LEFT_SHOULDER ? SMPL_LEFT_ELBOW : SMPL_RIGHT_ELBOW)
                     .normalized()
                     .cross(kRestForward),
                 Vec3::UnitY());
}

// Global rotations (SMPL rest Y-up frame -> Z-up world) for one frame of mapped points X.
void solve_frame(const Vec3* X, Mat3* G) {
  auto dir = [&](int a, int b) { return Vec3(X[b] - X[a]); };

  // Pelvis: hips and spine together.
  G[SMPL_PELVIS] = kabsch({rest_offset(SMPL_LEFT_HIP), rest_offset(SMPL_RIGHT_HIP), rest_offset(SMPL_SPINE1)},
                          {dir(SMPL_PELVIS, SMPL_LEFT_HIP), dir(SMPL_PELVIS, SMPL_RIGHT_HIP),
                           dir(SMPL_PELVIS, SMPL_SPINE1)});

  // Spine: each bone exact, left-right axis blended from the hips to the shoulders.
  const Vec3 hip_axis = unit_or(dir(SMPL_RIGHT_HIP, SMPL_LEFT_HIP), G[SMPL_PELVIS] * kRestLeft);
  const Vec3 shoulder_axis = unit_or(dir(SMPL_RIGHT_SHOULDER, SMPL_LEFT_SHOULDER), hip_axis);
  G[SMPL_SPINE1] = rotation_align_two(rest_offset(SMPL_SPINE2), kRestLeft, dir(SMPL_SPINE1, SMPL_SPINE2),
                                      (2.0 * hip_axis + shoulder_axis) / 3.0);
  G[SMPL_SPINE2] = rotation_align_two(rest_offset(SMPL_SPINE3), kRestLeft, dir(SMPL_SPINE2, SMPL_SPINE3),
                                      (hip_axis + 2.0 * shoulder_axis) / 3.0);
  // Spine3: neck and both collars together.
  G[SMPL_SPINE3] = kabsch({rest_offset(SMPL_NECK), rest_offset(SMPL_LEFT_COLLAR), rest_offset(SMPL_RIGHT_COLLAR)},
                          {dir(SMPL_SPINE3, SMPL_NECK), dir(SMPL_SPINE3, SMPL_LEFT_COLLAR),
                           dir(SMPL_SPINE3, SMPL_RIGHT_COLLAR)});
  G[SMPL_NECK] = rotation_align_two(rest_offset(SMPL_HEAD), kRestLeft, dir(SMPL_NECK, SMPL_HEAD),
                                    G[SMPL_SPINE3] * kRestLeft);
  G[SMPL_HEAD] = G[SMPL_NECK];

  // Legs: the knee hinge (thigh x shin) fixes the twist of the whole leg; near a straight
  // knee the foot (foot x shin) takes over, then the pelvis axis.
  const int hips[2] = {SMPL_LEFT_HIP, SMPL_RIGHT_HIP};
  for (int side = 0; side < 2; ++side) {
    const int hip = hips[side], knee = hip + 3, ankle = knee + 3, foot = ankle + 3;
    const Vec3 thigh = unit_or(dir(hip, knee), Vec3::Zero());
    const Vec3 shin = unit_or(dir(knee, ankle), Vec3::Zero());
    const Vec3 foot_dir = unit_or(dir(ankle, foot), Vec3::Zero());
    const Vec3 hinge = thigh.cross(shin) + 0.1 * foot_dir.cross(shin) + 0.01 * (G[SMPL_PELVIS] * kRestLeft);
    G[hip] = rotation_align_two(rest_offset(knee), kRestLeft, dir(hip, knee), hinge);
    G[knee] = rotation_align_two(rest_offset(ankle), kRestLeft, dir(knee, ankle), hinge);
    G[ankle] = rotation_align_two(rest_offset(foot), kRestLeft, dir(ankle, foot), hinge);
    G[foot] = G[ankle];
  }

  // Arms: collar follows the chest's forward axis; the elbow hinge fixes shoulder and
  // elbow twist, blended with the no-twist swing from the collar when the arm is straight.
  const int collars[2] = {SMPL_LEFT_COLLAR, SMPL_RIGHT_COLLAR};
  for (int side = 0; side < 2; ++side) {
    const int collar = collars[side], shoulder = collar + 3, elbow = shoulder + 2, wrist = elbow + 2;
    G[collar] = rotation_align_two(rest_offset(shoulder), kRestForward, dir(collar, shoulder),
                                   G[SMPL_SPINE3] * kRestForward);
    const Vec3 upper = unit_or(dir(shoulder, elbow), Vec3::Zero());
    const Vec3 fore = unit_or(dir(elbow, wrist), Vec3::Zero());
    const Vec3 rest_hinge = rest_elbow_hinge(shoulder);
    const Mat3 swing = rotation_between(unit_or(G[collar] * rest_offset(elbow), Vec3::UnitX()),
                                        unit_or(upper, Vec3::UnitX())) * G[collar];
    // The swing term (weight ~ sin 15 deg) decides the twist of a nearly straight arm, where
    // the bend plane is noise, and hands over smoothly as the elbow bends.
    const Vec3 hinge = upper.cross(fore) + 0.25 * (swing * rest_hinge);
    G[shoulder] = rotation_align_two(rest_offset(elbow), rest_hinge, dir(shoulder, elbow), hinge);
    G[elbow] = rotation_align_two(rest_offset(wrist), rest_hinge, dir(elbow, wrist), hinge);
    G[wrist] = G[elbow];
  }
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

double leg_length(const Vec3* X) {
  return 0.5 * ((X[SMPL_LEFT_HIP] - X[SMPL_LEFT_KNEE]).norm() + (X[SMPL_LEFT_KNEE] - X[SMPL_LEFT_ANKLE]).norm() +
                (X[SMPL_RIGHT_HIP] - X[SMPL_RIGHT_KNEE]).norm() + (X[SMPL_RIGHT_KNEE] - X[SMPL_RIGHT_ANKLE]).norm());
}

double angle_deg(const Vec3& a, const Vec3& b) {
  const double na = a.norm(), nb = b.norm();
  if (!(na > 1e-12 && nb > 1e-12)) return 0;
  return std::atan2(a.cross(b).norm(), a.dot(b)) * kRadToDeg;
}

// A T-pose frame: both upper arms and forearms within 20 degrees of horizontal, elbows straight.
bool is_tpose(const Vec3* X) {
  for (int side = 0; side < 2; ++side) {
    const int shoulder = SMPL_LEFT_SHOULDER + side, elbow = shoulder + 2, wrist = elbow + 2;
    const Vec3 upper = X[elbow] - X[shoulder], fore = X[wrist] - X[elbow];
    const Vec3 up = Vec3::UnitZ();
    if (std::fabs(90.0 - angle_deg(upper, up)) > 20.0 || std::fabs(90.0 - angle_deg(fore, up)) > 20.0) return false;
    if (angle_deg(upper, fore) > 20.0) return false;
  }
  return true;
}

// Largest joint displacement between two frames of mapped points.
double max_jump(const Vec3* a, const Vec3* b) {
  double m = 0;
  for (int j = 0; j < kNumBodyJoints; ++j) m = std::max(m, (b[j] - a[j]).norm());
  return m;
}
constexpr double kTeleport = 0.3;  // metres in one frame: no body part moves that fast

const int kFootJoints[4] = {SMPL_LEFT_ANKLE, SMPL_RIGHT_ANKLE, SMPL_LEFT_FOOT, SMPL_RIGHT_FOOT};

}  // namespace

RetargetParams retarget_default_params() { return RetargetParams{}; }

std::vector<std::string> joint_map_missing(const JointMap& map, const SourceSkeleton& skeleton) {
  std::vector<std::string> missing;
  auto need = [&](const std::string& name) {
    if (name.empty() || skeleton.index(name) >= 0) return;
    if (std::find(missing.begin(), missing.end(), name) == missing.end()) missing.push_back(name);
  };
  for (const JointTarget& t : map.joints) {
    need(t.a);
    need(t.b);
    need(t.c);
  }
  return missing;
}

const JointMap& detect_joint_map(const SourceSkeleton& skeleton) {
  const auto& maps = builtin_joint_maps();
  const JointMap* closest = nullptr;
  std::vector<std::string> closest_missing;
  for (const JointMap& map : maps) {
    const auto missing = joint_map_missing(map, skeleton);
    if (missing.empty()) return map;
    if (!closest || missing.size() < closest_missing.size()) {
      closest = &map;
      closest_missing = missing;
    }
  }
  std::string list;
  for (const auto& name : closest_missing) list += (list.empty() ? "" : ", ") + name;
  throw Error("unknown skeleton (" + std::to_string(skeleton.names.size()) + " joints): closest joint map '" +
              (closest ? closest->name : std::string("none")) + "' lacks " + list);
}

std::vector<Vec3> map_source_points(const SourceMotion& sm, const JointMap& map) {
  const auto missing = joint_map_missing(map, sm.skeleton);
  if (!missing.empty()) {
    std::string list;
    for (const auto& name : missing) list += (list.empty() ? "" : ", ") + name;
    throw Error(sm.path + ": skeleton lacks joints needed by joint map '" + map.name + "': " + list);
  }
  const size_t J = sm.skeleton.names.size();
  check(sm.positions.size() == static_cast<size_t>(sm.frames) * J,
        sm.path + ": source motion has " + std::to_string(sm.positions.size()) + " positions, expected frames * joints");
  int ia[kNumBodyJoints], ib[kNumBodyJoints], ic[kNumBodyJoints];
  for (int j = 0; j < kNumBodyJoints; ++j) {
    ia[j] = sm.skeleton.index(map.joints[j].a);
    ib[j] = map.joints[j].b.empty() ? -1 : sm.skeleton.index(map.joints[j].b);
    ic[j] = map.joints[j].c.empty() ? -1 : sm.skeleton.index(map.joints[j].c);
  }
  const Mat3 C = y_up_to_z_up();
  const auto& parents = smpl_parents();
  std::vector<Vec3> X(static_cast<size_t>(sm.frames) * kNumBodyJoints);
  for (int t = 0; t < sm.frames; ++t) {
    Vec3* Xt = &X[static_cast<size_t>(t) * kNumBodyJoints];
    for (int j = 0; j < kNumBodyJoints; ++j) {
      const Vec3& a = sm.at(t, ia[j]);
      Vec3 p = a;
      if (ib[j] >= 0) p += map.joints[j].t * (sm.at(t, ib[j]) - a);
      if (ic[j] >= 0) p += map.joints[j].u * (sm.at(t, ic[j]) - a);
      Xt[j] = C * p;
    }
    for (int j = 1; j < kNumBodyJoints; ++j) {
      if (map.joints[j].tilt_deg == 0.0) continue;
      const Vec3 left = parents[j] == SMPL_PELVIS
                            ? unit_or(Xt[SMPL_LEFT_HIP] - Xt[SMPL_RIGHT_HIP], Vec3::UnitX())
                            : unit_or(Xt[SMPL_LEFT_SHOULDER] - Xt[SMPL_RIGHT_SHOULDER], Vec3::UnitX());
      const Vec3& pivot = Xt[parents[j]];
      Xt[j] = pivot + Eigen::AngleAxisd(map.joints[j].tilt_deg * M_PI / 180.0, left) * (Xt[j] - pivot);
    }
  }
  return X;
}

RetargetResult retarget_to_smpl(const SourceMotion& sm, const JointMap& map, const RetargetParams& params) {
  check(sm.frames > 0, sm.path + ": no frames to retarget");
  check(std::isfinite(sm.fps) && sm.fps > 0, sm.path + ": frame rate must be positive");
  std::vector<Vec3> X = map_source_points(sm, map);
  RetargetResult result;
  const int J = kNumBodyJoints;

  // Converted CMU takes may open with the rig's T-pose, somewhere else, then jump to the take.
  if (map.drop_leading_tpose && params.drop_leading_tpose && sm.frames > 1 && is_tpose(&X[0]) &&
      max_jump(&X[0], &X[J]) > kTeleport) {
    result.first_frame = 1;
    log_message(SINC_LOG_DEBUG, sm.path + ": leading T-pose frame dropped");
  }
  const int T = sm.frames - result.first_frame;
  if (result.first_frame > 0) X.erase(X.begin(), X.begin() + static_cast<long>(result.first_frame) * J);

  // Rigid source bones: a coincident pair means a broken mapping or broken file.
  const auto& parents = smpl_parents();
  for (int j = 1; j < J; ++j)
    check((X[j] - X[parents[j]]).norm() > 1e-6,
          sm.path + ": source points for SMPL joints '" + smpl_joint_names()[parents[j]] + "' and '" +
              smpl_joint_names()[j] + "' coincide (joint map '" + map.name + "')");

  std::vector<double> legs(static_cast<size_t>(T));
  for (int t = 0; t < T; ++t) legs[t] = leg_length(&X[static_cast<size_t>(t) * J]);
  const double source_leg = median(legs);
  const Vec3* rest = smpl_rest_offsets().data();
  const double smpl_leg = 0.5 * (rest[SMPL_LEFT_KNEE].norm() + rest[SMPL_LEFT_ANKLE].norm() +
                                 rest[SMPL_RIGHT_KNEE].norm() + rest[SMPL_RIGHT_ANKLE].norm());
  check(source_leg > 1e-6, sm.path + ": source legs have zero length");
  result.scale = smpl_leg / source_leg;

  Motion m(T, sm.fps, J);
  std::vector<Mat3> G(J);
  for (int t = 0; t < T; ++t) {
    const Vec3* Xt = &X[static_cast<size_t>(t) * J];
    solve_frame(Xt, G.data());
    for (int j = 0; j < J; ++j) m.set_rotation(t, j, parents[j] < 0 ? G[j] : Mat3(G[parents[j]].transpose() * G[j]));
    m.set_translation(t, result.scale * Xt[SMPL_PELVIS]);
  }

  // Feet on the floor: lowest ankle/foot joint over the whole clip at z = 0.
  const std::vector<Vec3> P = forward_kinematics(m, J);
  double low = std::numeric_limits<double>::infinity();
  for (int t = 0; t < T; ++t)
    for (int j : kFootJoints) low = std::min(low, P[static_cast<size_t>(t) * J + j].z());
  result.floor_shift = -low;
  for (int t = 0; t < T; ++t) m.set_translation(t, m.translation(t) + Vec3(0, 0, result.floor_shift));
  m.validate(sm.path + ": retargeted motion");

  for (auto& x : X) x = result.scale * x + Vec3(0, 0, result.floor_shift);
  result.targets = std::move(X);
  result.motion = std::move(m);
  return result;
}

RetargetQuality retarget_quality(const RetargetResult& r) {
  RetargetQuality q;
  const int J = kNumBodyJoints, T = r.motion.frames();
  q.frames = T;
  check(r.targets.size() == static_cast<size_t>(T) * J, "retarget_quality: targets do not match the motion");
  const std::vector<Vec3> P = forward_kinematics(r.motion, J);
  const auto& parents = smpl_parents();
  double sum = 0, pos_sum = 0, lowest_sum = 0;
  q.min_foot_height = std::numeric_limits<double>::infinity();
  for (int t = 0; t < T; ++t) {
    const Vec3* Pt = &P[static_cast<size_t>(t) * J];
    const Vec3* Xt = &r.targets[static_cast<size_t>(t) * J];
    for (int j = 1; j < J; ++j) {
      const double a = angle_deg(Pt[j] - Pt[parents[j]], Xt[j] - Xt[parents[j]]);
      q.bone_mean_deg[j] += a;
      sum += a;
      q.max_angle_deg = std::max(q.max_angle_deg, a);
    }
    for (int j = 0; j < J; ++j) pos_sum += (Pt[j] - Xt[j]).norm();
    double lowest = std::numeric_limits<double>::infinity();
    for (int j : kFootJoints) lowest = std::min(lowest, Pt[j].z());
    lowest_sum += lowest;
    q.min_foot_height = std::min(q.min_foot_height, lowest);
  }
  if (T > 0) {
    q.mean_angle_deg = sum / (static_cast<double>(T) * (J - 1));
    for (auto& b : q.bone_mean_deg) b /= T;
    q.mean_position_error = pos_sum / (static_cast<double>(T) * J);
    q.mean_lowest_foot = lowest_sum / T;
  }
  return q;
}

}  // namespace sinc
