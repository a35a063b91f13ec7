// SMPL motion -> any humanoid armature by bone directions (the method: rig_retarget.h).
#include "sinc/rig_retarget.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "sinc/error.h"
#include "sinc/kinematics.h"

namespace sinc {
namespace {

// The SMPL child whose direction defines each joint's bone (-1: the pelvis, solved from two
// vectors, or a leaf, which keeps its parent's rest correction).
constexpr std::array<int, kNumBodyJoints> kDirectionChild = {
    -1, SMPL_LEFT_KNEE, SMPL_RIGHT_KNEE, SMPL_SPINE2, SMPL_LEFT_ANKLE, SMPL_RIGHT_ANKLE, SMPL_SPINE3,
    SMPL_LEFT_FOOT, SMPL_RIGHT_FOOT, SMPL_NECK, -1, -1, SMPL_HEAD, SMPL_LEFT_SHOULDER, SMPL_RIGHT_SHOULDER, -1,
    SMPL_LEFT_ELBOW, SMPL_RIGHT_ELBOW, SMPL_LEFT_WRIST, SMPL_RIGHT_WRIST, -1, -1};
constexpr std::array<int, 4> kFootJoints = {SMPL_LEFT_ANKLE, SMPL_RIGHT_ANKLE, SMPL_LEFT_FOOT, SMPL_RIGHT_FOOT};

std::string matchable(const std::string& name) {  // "mixamorig1:LeftArm" -> "leftarm"
  std::string s = name.substr(name.rfind(':') == std::string::npos ? 0 : name.rfind(':') + 1);
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

int find_bone(const Rig& rig, const std::string& wanted) {
  if (wanted.empty()) return -1;
  const int exact = rig.index(wanted);
  if (exact >= 0) return exact;
  const std::string w = matchable(wanted);
  for (size_t i = 0; i < rig.bones.size(); ++i)
    if (matchable(rig.bones[i].name) == w) return static_cast<int>(i);
  return -1;
}

int smpl_joint(const std::string& name) {
  const int j = smpl_joint_index(name);
  return j >= 0 && j < kNumBodyJoints ? j : -1;
}

// The map with every entry resolved to the rig's own bone name ("" where the rig lacks it).
RigMap resolved(const RigMap& map, const Rig& rig) {
  RigMap out = map;
  for (auto& b : out.bones) {
    const int i = find_bone(rig, b);
    b = i >= 0 ? rig.bones[i].name : "";
  }
  return out;
}

Mat3 orthonormal(const Mat3& m) {
  Eigen::JacobiSVD<Mat3> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 r = svd.matrixU() * svd.matrixV().transpose();
  if (r.determinant() < 0) throw Error("rig: a rest rotation is a reflection (negative scale?)");
  return r;
}

double uniform_scale(const Mat3& to_world) {
  const double s = std::cbrt(to_world.determinant());
  if (!(s > 1e-9) || !std::isfinite(s)) throw Error("rig: to_world must be a rotation times a positive scale");
  return s;
}

double angle_deg(const Vec3& a, const Vec3& b) {
  const double na = a.norm(), nb = b.norm();
  if (na < 1e-12 || nb < 1e-12) return 0.0;
  return std::acos(std::clamp(a.dot(b) / (na * nb), -1.0, 1.0)) * 180.0 / M_PI;
}

// The rig at rest in the world: heads (metres) and orthonormal bone frames.
struct WorldRest {
  std::vector<Vec3> heads;
  std::vector<Mat3> frames;
  double scale = 1.0;  // armature units -> metres
};

WorldRest world_rest(const Rig& rig) {
  if (rig.bones.empty()) throw Error("rig: no bones");
  WorldRest w;
  w.scale = uniform_scale(rig.to_world);
  const Mat3 rotation = orthonormal(rig.to_world / w.scale);
  for (size_t i = 0; i < rig.bones.size(); ++i) {
    const RigBone& b = rig.bones[i];
    if (b.parent >= static_cast<int>(i) || b.parent < -1)
      throw Error("rig: bone '" + b.name + "' comes before its parent (bones must be parent-first)");
    if (!b.head.allFinite() || !b.tail.allFinite() || !b.rest.allFinite())
      throw Error("rig: bone '" + b.name + "' has a non-finite rest pose");
    w.heads.push_back(rig.to_world * b.head);
    w.frames.push_back(rotation * orthonormal(b.rest));
  }
  return w;
}

std::array<int, kNumBodyJoints> bones_of(const RigMap& map, const Rig& rig) {
  std::array<int, kNumBodyJoints> out{};
  for (int j = 0; j < kNumBodyJoints; ++j) {
    out[j] = find_bone(rig, map.bones[j]);
    if (!map.bones[j].empty() && out[j] < 0)
      throw Error("rig: map '" + map.name + "' names bone '" + map.bones[j] + "' for " + smpl_joint_names()[j] +
                  ", which the rig lacks");
  }
  std::vector<std::string> missing;
  for (int j = 0; j < kNumBodyJoints; ++j)
    if (rig_joint_required(j) && out[j] < 0) missing.push_back(smpl_joint_names()[j]);
  if (!missing.empty()) {
    std::string list;
    for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
    throw Error("rig: map '" + map.name + "' has no bone for " + list);
  }
  return out;
}

// SMPL's rest joints in the Z-up world (pelvis at the origin) and its global rest frame.
std::array<Vec3, kNumBodyJoints> smpl_rest_world() {
  const auto rest = smpl_rest_positions();
  std::array<Vec3, kNumBodyJoints> out;
  for (int j = 0; j < kNumBodyJoints; ++j) out[j] = y_up_to_z_up() * rest[j];
  return out;
}

double leg_length(const std::array<Vec3, kNumBodyJoints>& p) {
  auto leg = [&](int hip, int knee, int ankle) { return (p[knee] - p[hip]).norm() + (p[ankle] - p[knee]).norm(); };
  return 0.5 * (leg(SMPL_LEFT_HIP, SMPL_LEFT_KNEE, SMPL_LEFT_ANKLE) + leg(SMPL_RIGHT_HIP, SMPL_RIGHT_KNEE, SMPL_RIGHT_ANKLE));
}

// What retargeting derives from the rest poses alone.
struct Alignment {
  WorldRest rest;
  std::array<int, kNumBodyJoints> bone{};
  std::vector<int> joint_of;                      // per rig bone: its SMPL joint or -1
  std::array<Mat3, kNumBodyJoints> correction{};  // A_j (world)
  Mat3 facing = Mat3::Identity();                 // F
  double facing_deg = 0, scale = 1;
  Vec3 standing_hips = Vec3::Zero();              // SMPL's hip centre when standing on z = 0
  Vec3 rig_hips = Vec3::Zero();                   // the rig's hip centre at rest (world)
  Vec3 rig_standing_hips = Vec3::Zero();          // where it is when the rig stands as SMPL does
  std::array<double, 2> ankle_lift{};             // rig ankle height - scaled SMPL's, standing (m)
  std::array<double, 2> toe_floor{};              // each toe bone's tip height at rest (world), NaN: none
};

bool torso_joint(int j) {
  return j == SMPL_PELVIS || j == SMPL_SPINE1 || j == SMPL_SPINE2 || j == SMPL_SPINE3 || j == SMPL_NECK ||
         j == SMPL_HEAD;
}

Alignment align(const Rig& rig, const RigMap& map) {
  Alignment a;
  a.rest = world_rest(rig);
  a.bone = bones_of(map, rig);
  a.joint_of.assign(rig.bones.size(), -1);
  for (int j = 0; j < kNumBodyJoints; ++j)
    if (a.bone[j] >= 0) {
      if (a.joint_of[a.bone[j]] >= 0)
        throw Error("rig: bone '" + rig.bones[a.bone[j]].name + "' is mapped to two SMPL joints");
      a.joint_of[a.bone[j]] = j;
    }
  const auto s = smpl_rest_world();
  const auto& h = a.rest.heads;
  auto rig_point = [&](int j) { return h[a.bone[j]]; };
  auto direction = [&](int j, int c, const char* what) {
    Vec3 d = rig_point(c) - rig_point(j);
    if (d.norm() < 1e-6 * a.rest.scale)
      throw Error("rig: bones '" + rig.bones[a.bone[j]].name + "' and '" + rig.bones[a.bone[c]].name +
                  "' have their heads in one place at rest (" + what + ")");
    return d;
  };
  // F: yaw of the rig's hip line (left -> right) against SMPL's, on the ground plane.
  Vec3 rig_hip_line = direction(SMPL_LEFT_HIP, SMPL_RIGHT_HIP, "hip line"), smpl_hips = s[SMPL_RIGHT_HIP] - s[SMPL_LEFT_HIP];
  a.facing_deg = (std::atan2(rig_hip_line.y(), rig_hip_line.x()) - std::atan2(smpl_hips.y(), smpl_hips.x())) * 180.0 / M_PI;
  a.facing_deg = std::remainder(a.facing_deg, 360.0);
  a.facing = axis_rotation('Z', a.facing_deg * M_PI / 180.0);
  const Mat3& F = a.facing;
  // A_j, parents first (SMPL joint order is parent-first).
  const auto& parents = smpl_parents();
  std::array<bool, kNumBodyJoints> done{};
  for (int j = 0; j < kNumBodyJoints; ++j) {
    if (a.bone[j] < 0) continue;
    const int c = kDirectionChild[j];
    if (torso_joint(j)) {
      // Both rest poses stand upright and look ahead: where a skeleton puts its pelvis, spine,
      // neck and head joints is anatomy, not pose (SMPL's head joint sits 30 degrees forward of
      // its neck, a Rigify rig's 11; SMPL's spine1 behind its pelvis). Matching those bone
      // directions bent the mannequin's neck 19 degrees down and tilted its hips 31; the torso
      // instead turns by SMPL's rotations from rest and keeps the rig's own carriage.
      a.correction[j] = Mat3::Identity();
    } else if (c >= 0 && a.bone[c] >= 0) {
      a.correction[j] = rotation_between(direction(j, c, "bone direction"), F * (s[c] - s[j]));
    } else {  // a leaf: the correction of the nearest mapped SMPL ancestor
      int p = parents[j];
      while (p >= 0 && !done[p]) p = parents[p];
      a.correction[j] = p >= 0 ? a.correction[p] : Mat3::Identity();
    }
    done[j] = true;
  }
  std::array<Vec3, kNumBodyJoints> rig_joints;
  for (int j = 0; j < kNumBodyJoints; ++j) rig_joints[j] = a.bone[j] >= 0 ? rig_point(j) : Vec3::Zero();
  a.scale = leg_length(rig_joints) / leg_length(s);
  double lowest = 0;
  for (int j : kFootJoints) lowest = std::min(lowest, s[j].z());
  a.standing_hips = 0.5 * (s[SMPL_LEFT_HIP] + s[SMPL_RIGHT_HIP]) + Vec3(0, 0, -lowest);
  a.rig_hips = 0.5 * (rig_point(SMPL_LEFT_HIP) + rig_point(SMPL_RIGHT_HIP));
  // Standing as SMPL stands: the rig's ankles at their rest height and its thighs and shins
  // pointing where SMPL's rest legs point (SMPL stands with bent knees and its feet apart; a rig
  // at rest is usually straighter) put its hip centre at this height (both legs' mean).
  const Vec3 smpl_centre = 0.5 * (s[SMPL_LEFT_HIP] + s[SMPL_RIGHT_HIP]);
  double hips_z = 0;
  for (const auto& leg : {std::array<int, 3>{SMPL_LEFT_HIP, SMPL_LEFT_KNEE, SMPL_LEFT_ANKLE},
                          std::array<int, 3>{SMPL_RIGHT_HIP, SMPL_RIGHT_KNEE, SMPL_RIGHT_ANKLE}}) {
    double z = rig_point(leg[2]).z();
    for (int k = 1; k < 3; ++k)
      z -= (rig_point(leg[k]) - rig_point(leg[k - 1])).norm() * (s[leg[k]] - s[leg[k - 1]]).normalized().z();
    hips_z += 0.5 * z;
  }
  a.rig_standing_hips = Vec3(a.rig_hips.x(), a.rig_hips.y(), hips_z);
  // A rig's ankle sits higher above its sole than SMPL's (the mannequin's 9 cm, SMPL's 6): each
  // ankle keeps its own standing height, scaled SMPL ankle motion on top.
  for (int leg = 0; leg < 2; ++leg) {
    const int ankle = leg == 0 ? SMPL_LEFT_ANKLE : SMPL_RIGHT_ANKLE, toe = leg == 0 ? SMPL_LEFT_FOOT : SMPL_RIGHT_FOOT;
    a.ankle_lift[leg] = rig_point(ankle).z() - hips_z - a.scale * (s[ankle].z() - smpl_centre.z());
    // Only a toe bone lying forward at rest has a tip on the floor (SMPL's own armature's
    // bones all point up, and are left alone).
    a.toe_floor[leg] = std::numeric_limits<double>::quiet_NaN();
    if (a.bone[toe] >= 0) {
      const RigBone& t = rig.bones[a.bone[toe]];
      const Vec3 along = rig.to_world * (t.tail - t.head);
      if (std::abs(along.z()) < 0.5 * along.norm()) a.toe_floor[leg] = (rig.to_world * t.tail).z();
    }
  }
  return a;
}

// Two-bone leg IK: hip, knee, ankle of each leg (SMPL joints).
constexpr int kLegs[2][3] = {{SMPL_LEFT_HIP, SMPL_LEFT_KNEE, SMPL_LEFT_ANKLE},
                             {SMPL_RIGHT_HIP, SMPL_RIGHT_KNEE, SMPL_RIGHT_ANKLE}};

constexpr int kToes[2] = {SMPL_LEFT_FOOT, SMPL_RIGHT_FOOT};

// SMPL's toe joint rarely bends (mocap has no toes), so at toe-off a rig's toe bone points
// down through the floor: this turns it up about its own lateral axis until its tip is no
// lower than at rest. `toe` is the bone's head-to-tail vector in the world, `head` its head.
Mat3 toe_above_floor(const Vec3& toe, const Vec3& head, double floor) {
  const double length = toe.norm(), rise = floor - head.z();  // the tip's lowest allowed z - head z
  if (length < 1e-9 || toe.z() >= rise) return Mat3::Identity();
  const Vec3 ground(toe.x(), toe.y(), 0.0);
  if (ground.norm() < 1e-9) return Mat3::Identity();
  const double z = std::clamp(rise, -length, length);
  const Vec3 wanted = ground.normalized() * std::sqrt(length * length - z * z) + Vec3(0, 0, z);
  return rotation_between(toe, wanted);
}

struct LegFit {
  std::array<double, 2> thigh{}, shin{};  // the rig's segment lengths (world, metres)
};

LegFit leg_fit(const Alignment& a) {
  LegFit f;
  const auto& h = a.rest.heads;
  for (int leg = 0; leg < 2; ++leg) {
    f.thigh[leg] = (h[a.bone[kLegs[leg][1]]] - h[a.bone[kLegs[leg][0]]]).norm();
    f.shin[leg] = (h[a.bone[kLegs[leg][2]]] - h[a.bone[kLegs[leg][1]]]).norm();
  }
  return f;
}

// The rotations that re-aim the rig's thigh and shin (which point where SMPL's do) from its hip
// to `ankle`: SMPL's ankle scaled about the hip centre as the root is (so a planted SMPL foot
// is a planted rig foot). A rig whose hips are wider or whose thigh and shin differ in
// proportion from SMPL's would otherwise move a planted foot as the pelvis turns or the knee
// bends. The knee stays in the plane of SMPL's knee; out of reach, the leg straightens.
void fit_leg(const LegFit& f, int leg, const Vec3* J, const Vec3& hip, const Vec3& ankle, const Mat3& F, Mat3* thigh_fix,
             Mat3* shin_fix) {
  *thigh_fix = *shin_fix = Mat3::Identity();
  const Vec3 hip_s = J[kLegs[leg][0]], knee_s = J[kLegs[leg][1]], ankle_s = J[kLegs[leg][2]];
  const Vec3 d1 = (F * (knee_s - hip_s)).normalized(), d2 = (F * (ankle_s - knee_s)).normalized();
  const Vec3 reach = ankle - hip;
  const double L1 = f.thigh[leg], L2 = f.shin[leg];
  double D = reach.norm();
  if (D < 1e-6 || L1 < 1e-6 || L2 < 1e-6) return;
  const Vec3 u = reach / D;
  Vec3 v = d1 - d1.dot(u) * u;  // towards the knee
  if (v.norm() < 1e-6) v = -(d2 - d2.dot(u) * u);
  if (v.norm() < 1e-6) return;  // a straight leg: nothing to bend
  v.normalize();
  D = std::clamp(D, std::abs(L1 - L2) + 1e-6, L1 + L2 - 1e-9);
  const double c = std::clamp((L1 * L1 + D * D - L2 * L2) / (2 * L1 * D), -1.0, 1.0);
  const Vec3 knee = L1 * (c * u + std::sqrt(1 - c * c) * v);
  *thigh_fix = rotation_between(d1, knee / L1);
  *shin_fix = rotation_between(d2, (D * u - knee) / L2);
}

Quat quat_of(const Mat3& m) {
  Quat q(m);
  q.normalize();
  return q;
}

}  // namespace

int Rig::index(const std::string& name) const {
  for (size_t i = 0; i < bones.size(); ++i)
    if (bones[i].name == name) return static_cast<int>(i);
  return -1;
}

Rig rig_from_source_skeleton(const SourceMotion& sm, int frame) {
  const int J = static_cast<int>(sm.skeleton.names.size());
  if (J == 0 || frame < 0 || frame >= sm.frames) throw Error("rig_from_source_skeleton: no such frame in " + sm.path);
  Rig rig;
  rig.to_world = y_up_to_z_up();
  for (int j = 0; j < J; ++j) {
    RigBone b;
    b.name = sm.skeleton.names[j];
    b.parent = sm.skeleton.parents[j];
    if (b.parent >= j) throw Error("rig_from_source_skeleton: joints of " + sm.path + " are not parent-first");
    b.head = sm.at(frame, j);
    int child = -1;
    for (int c = j + 1; c < J && child < 0; ++c)
      if (sm.skeleton.parents[c] == j && (sm.at(frame, c) - b.head).norm() > 1e-6) child = c;
    Vec3 along = child >= 0 ? Vec3(sm.at(frame, child) - b.head)
                 : b.parent >= 0 ? Vec3(b.head - sm.at(frame, b.parent)) : Vec3(0, 1, 0);
    if (along.norm() < 1e-9) along = Vec3(0, 1, 0);
    b.tail = child >= 0 ? sm.at(frame, child) : Vec3(b.head + 0.05 * along.normalized());
    b.rest = rotation_between(Vec3::UnitY(), along);
    rig.bones.push_back(std::move(b));
  }
  return rig;
}

bool rig_joint_required(int j) {
  switch (j) {
    case SMPL_SPINE2: case SMPL_SPINE3: case SMPL_LEFT_FOOT: case SMPL_RIGHT_FOOT: case SMPL_NECK:
    case SMPL_LEFT_COLLAR: case SMPL_RIGHT_COLLAR: return false;
    default: return j >= 0 && j < kNumBodyJoints;
  }
}

std::vector<std::string> rig_map_missing(const RigMap& map, const Rig& rig, bool required_only) {
  std::vector<std::string> required, optional;
  for (int j = 0; j < kNumBodyJoints; ++j)
    if (find_bone(rig, map.bones[j]) < 0) (rig_joint_required(j) ? required : optional).push_back(smpl_joint_names()[j]);
  if (!required_only) required.insert(required.end(), optional.begin(), optional.end());
  return required;
}

RigMap detect_rig_map(const Rig& rig, const std::vector<std::pair<std::string, std::string>>& overrides) {
  if (rig.bones.empty()) throw Error("rig: the armature has no bones");
  const RigMap* best = nullptr;
  const RigMap* closest = nullptr;
  size_t best_found = 0, closest_missing = std::numeric_limits<size_t>::max();
  std::vector<RigMap> candidates;
  for (const RigMap& m : builtin_rig_maps()) {
    RigMap r = resolved(m, rig);
    for (const auto& [joint, bone] : overrides) {
      const int j = smpl_joint(joint);
      if (j < 0) throw Error("rig: override for unknown SMPL joint '" + joint + "'");
      if (!bone.empty() && find_bone(rig, bone) < 0) throw Error("rig: override bone '" + bone + "' is not in the armature");
      r.bones[j] = bone.empty() ? "" : rig.bones[find_bone(rig, bone)].name;
    }
    candidates.push_back(std::move(r));
  }
  for (const RigMap& r : candidates) {
    const size_t missing = rig_map_missing(r, rig).size();
    size_t found = 0;
    for (const auto& b : r.bones) found += !b.empty();
    if (missing == 0 && found > best_found) best = &r, best_found = found;
    if (missing < closest_missing) closest = &r, closest_missing = missing;
  }
  if (best) return *best;
  std::string list;
  for (const auto& m : rig_map_missing(*closest, rig)) list += (list.empty() ? "" : ", ") + m;
  throw Error("rig: no bone map fits this armature; the closest, '" + closest->name + "', finds no bone for: " + list +
              " (pick those bones by hand)");
}

RigMotion retarget_to_rig(const Motion& motion, const Rig& rig, const RigMap& map, const RigRetargetOptions& options) {
  motion.validate("retarget_to_rig");
  if (motion.frames() == 0) throw Error("retarget_to_rig: the motion has no frames");
  const Alignment a = align(rig, map);
  const int T = motion.frames(), B = static_cast<int>(rig.bones.size());
  const auto global = global_rotations(motion, -1, kNumBodyJoints);
  const auto joints = forward_kinematics(motion, kNumBodyJoints);
  const Mat3 rest_inverse = y_up_to_z_up().transpose();  // SMPL's global rest frame, inverted
  const Mat3& F = a.facing;
  RigMotion out;
  out.frames = T;
  out.fps = motion.fps;
  out.root_bone = a.bone[SMPL_PELVIS];
  out.scale = a.scale;
  out.facing_deg = a.facing_deg;
  out.quaternions.assign(static_cast<size_t>(T) * B * 4, 0.0);
  out.root_location.assign(static_cast<size_t>(T) * 3, 0.0);
  std::vector<Mat3> W(B);
  std::vector<Vec3> head(B);
  std::vector<Quat> previous(B, Quat::Identity());
  const auto& R = a.rest.frames;
  const auto& H = a.rest.heads;
  const LegFit legs = leg_fit(a);
  std::array<Mat3, 2> shin_fix{Mat3::Identity(), Mat3::Identity()};  // this frame's, per leg
  for (int t = 0; t < T; ++t) {
    for (int b = 0; b < B; ++b) {
      const int p = rig.bones[b].parent, j = a.joint_of[b];
      // Where the bone's frame sits when its own pose is the identity.
      const Mat3 carried = p < 0 ? R[b] : Mat3(W[p] * R[p].transpose() * R[b]);
      const Vec3 carried_head = p < 0 ? H[b] : Vec3(head[p] + W[p] * R[p].transpose() * (H[b] - H[p]));
      W[b] = j < 0 ? carried
                   : Mat3(F * global[static_cast<size_t>(t) * kNumBodyJoints + j] * rest_inverse * F.transpose() *
                          a.correction[j] * R[b]);
      head[b] = carried_head;
      if (options.leg_ik && j >= 0) {
        const Vec3* J = &joints[static_cast<size_t>(t) * kNumBodyJoints];
        for (int leg = 0; leg < 2; ++leg) {
          if (j == kLegs[leg][0]) {
            Mat3 thigh_fix;
            const Vec3 ankle = a.rig_standing_hips + a.scale * (F * (J[kLegs[leg][2]] - a.standing_hips)) +
                               Vec3(0, 0, a.ankle_lift[leg]);
            fit_leg(legs, leg, J, head[b], ankle, F, &thigh_fix, &shin_fix[leg]);
            W[b] = thigh_fix * W[b];
          } else if (j == kLegs[leg][1]) {
            W[b] = shin_fix[leg] * W[b];
          } else if (j == kToes[leg] && !std::isnan(a.toe_floor[leg])) {
            const Vec3 toe = W[b] * R[b].transpose() * (rig.to_world * (rig.bones[b].tail - rig.bones[b].head));
            W[b] = toe_above_floor(toe, head[b], a.toe_floor[leg]) * W[b];
          }
        }
      }
      if (b == out.root_bone) {
        // The legs hang from the hips, so the hips' centre follows SMPL's (scaled, turned), not
        // the pelvis joint: rigs put their pelvis bone's head anywhere from SMPL's (8 cm above
        // the hip line) to level with the hips and behind them (Rigify's DEF-hips), and a
        // pelvis-anchored root floats or sinks such a rig's feet when the pelvis tilts.
        const Vec3* J = &joints[static_cast<size_t>(t) * kNumBodyJoints];
        const Vec3 hips = 0.5 * (J[SMPL_LEFT_HIP] + J[SMPL_RIGHT_HIP]);
        const Vec3 target = a.rig_standing_hips + a.scale * (F * (hips - a.standing_hips)) -
                            W[b] * R[b].transpose() * (a.rig_hips - H[b]);
        const Vec3 loc = carried.transpose() * (target - carried_head) / a.rest.scale;
        for (int k = 0; k < 3; ++k) out.root_location[static_cast<size_t>(t) * 3 + k] = loc[k];
        head[b] = target;
      }
      Quat q = quat_of(carried.transpose() * W[b]);
      if (t > 0 && q.dot(previous[b]) < 0) q.coeffs() = -q.coeffs();
      previous[b] = q;
      double* o = &out.quaternions[(static_cast<size_t>(t) * B + b) * 4];
      o[0] = q.w(), o[1] = q.x(), o[2] = q.y(), o[3] = q.z();
    }
  }
  return out;
}

RigPose rig_pose(const Rig& rig, const RigMotion& c) {
  const WorldRest rest = world_rest(rig);
  const int B = static_cast<int>(rig.bones.size());
  if (c.quaternions.size() != static_cast<size_t>(c.frames) * B * 4 || c.root_location.size() != static_cast<size_t>(c.frames) * 3)
    throw Error("rig_pose: channel sizes do not match the rig");
  RigPose pose;
  pose.heads.resize(static_cast<size_t>(c.frames) * B);
  pose.frames.resize(static_cast<size_t>(c.frames) * B);
  const auto& R = rest.frames;
  const auto& H = rest.heads;
  for (int t = 0; t < c.frames; ++t)
    for (int b = 0; b < B; ++b) {
      const size_t i = static_cast<size_t>(t) * B + b;
      const int p = rig.bones[b].parent;
      const double* q = &c.quaternions[i * 4];
      const Mat3 basis = Quat(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
      const Mat3 carried = p < 0 ? R[b] : Mat3(pose.frames[i - b + p] * R[p].transpose() * R[b]);
      Vec3 h = p < 0 ? H[b] : Vec3(pose.heads[i - b + p] + pose.frames[i - b + p] * R[p].transpose() * (H[b] - H[p]));
      if (b == c.root_bone) h += carried * Vec3(c.root_location[t * 3], c.root_location[t * 3 + 1], c.root_location[t * 3 + 2]) * rest.scale;
      pose.frames[i] = carried * basis;
      pose.heads[i] = h;
    }
  return pose;
}

RigPose rig_rest_pose(const Rig& rig) {
  WorldRest rest = world_rest(rig);
  return RigPose{std::move(rest.heads), std::move(rest.frames)};
}

RigRetargetQuality rig_retarget_quality(const Motion& motion, const Rig& rig, const RigMap& map, const RigMotion& c) {
  const Alignment a = align(rig, map);
  const RigPose pose = rig_pose(rig, c);
  const auto joints = forward_kinematics(motion, kNumBodyJoints);
  const int B = static_cast<int>(rig.bones.size());
  RigRetargetQuality q;
  double sum = 0, limb_sum = 0, floor = std::numeric_limits<double>::infinity();
  int count = 0, limb_count = 0, feet = 0;
  for (int j : kFootJoints)
    if (a.bone[j] >= 0) floor = std::min(floor, a.rest.heads[a.bone[j]].z()), ++feet;
  q.min_foot_height = std::numeric_limits<double>::infinity();
  for (int j = 0; j < kNumBodyJoints; ++j) {
    const int ch = kDirectionChild[j];
    q.bones_compared += a.bone[j] >= 0 && ch >= 0 && a.bone[ch] >= 0;
  }
  for (int t = 0; t < c.frames; ++t) {
    const size_t base = static_cast<size_t>(t) * B;
    for (int j = 0; j < kNumBodyJoints; ++j) {
      const int ch = kDirectionChild[j];
      if (a.bone[j] < 0 || ch < 0 || a.bone[ch] < 0) continue;
      const Vec3 rig_dir = pose.heads[base + a.bone[ch]] - pose.heads[base + a.bone[j]];
      const size_t s = static_cast<size_t>(t) * kNumBodyJoints;
      const double e = angle_deg(rig_dir, a.facing * (joints[s + ch] - joints[s + j]));
      sum += e, ++count;
      q.max_angle_deg = std::max(q.max_angle_deg, e);
      if (!torso_joint(j)) {
        limb_sum += e, ++limb_count;
        q.limb_max_angle_deg = std::max(q.limb_max_angle_deg, e);
      }
    }
    double lowest = std::numeric_limits<double>::infinity(), smpl_lowest = lowest;
    for (int j : kFootJoints) {
      if (a.bone[j] >= 0) lowest = std::min(lowest, pose.heads[base + a.bone[j]].z());
      smpl_lowest = std::min(smpl_lowest, joints[static_cast<size_t>(t) * kNumBodyJoints + j].z());
    }
    if (feet) {
      q.min_foot_height = std::min(q.min_foot_height, lowest - floor);
      q.mean_lowest_foot += (lowest - floor) / c.frames;
    }
    q.smpl_mean_lowest_foot += a.scale * smpl_lowest / c.frames;
  }
  q.mean_angle_deg = count ? sum / count : 0.0;
  q.limb_mean_angle_deg = limb_count ? limb_sum / limb_count : 0.0;
  if (!feet) q.min_foot_height = 0;
  return q;
}

}  // namespace sinc
