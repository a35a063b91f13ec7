#include "sinc/foot_contact.h"

#include <algorithm>
#include <cmath>

#include "sinc/easing.h"
#include "sinc/error.h"
#include "sinc/kinematics.h"
#include "sinc/limb_ik.h"
#include "sinc/rotations.h"
#include "sinc/skeleton.h"

namespace sinc {

std::vector<float> foot_contact_labels(const JointTrack& t, const ContactParams& p) {
  joint_track_validate(t, "foot_contact_labels");
  std::vector<float> out(static_cast<size_t>(t.frames) * kNumContacts, 0.f);
  for (int f = 0; f < t.frames; ++f) {
    const int a = std::max(0, f - 1), b = std::min(t.frames - 1, f + 1);
    for (int c = 0; c < kNumContacts; ++c) {
      const int j = kContactJoints[c];
      const double height = c < 2 ? p.ankle_height : p.foot_height;
      double speed = 0;
      if (b > a) {
        const Vec3 d = t.at(b, j) - t.at(a, j);
        speed = std::hypot(d.x(), d.y()) * t.fps / (b - a);
      }
      out[static_cast<size_t>(f) * kNumContacts + c] = (t.at(f, j).z() < height && speed < p.contact_speed) ? 1.f : 0.f;
    }
  }
  return out;
}

std::vector<float> contacts_or_labels(const Motion& m, const std::vector<float>& predicted) {
  return predicted.empty() ? foot_contact_labels(joint_track_from_motion(m)) : predicted;
}

namespace {

constexpr int kMergeGapFrames = 2;

struct Pin {
  double weight = 0;
  Vec3 at = Vec3::Zero();
};

// Per frame, where one ankle is pinned and how strongly (weight 0 = free).
std::vector<Pin> ankle_pins(const std::vector<Vec3>& pos, int frames, double fps, int joint, double floor_z,
                            const std::vector<float>& contacts, int column, const FootLockParams& p) {
  std::vector<Pin> pins(frames);
  auto ground_speed = [&](int k) {
    const int a = std::max(0, k - 1), b = std::min(frames - 1, std::max(k, 1));
    const Vec3 d = pos[static_cast<size_t>(b) * 22 + joint] - pos[static_cast<size_t>(a) * 22 + joint];
    return std::hypot(d.x(), d.y()) * fps;
  };
  int f = 0;
  while (f < frames) {
    if (contacts[static_cast<size_t>(f) * kNumContacts + column] <= p.threshold) { ++f; continue; }
    int e = f;
    // A contact broken for up to kMergeGapFrames frames is one run: two pins a frame or two
    // apart, each blended over blend_frames, switched from one to the other at the break and
    // popped the ankle (the model's contacts flicker at the seams of long clips' windows: 149
    // m/s^2 at such a break in a 7.9 s walk, measured). Longer breaks stay two runs (merging
    // up to 6 frames while the ankle stays within 5 cm made other walks pop, measured).
    for (;;) {
      while (e + 1 < frames && contacts[static_cast<size_t>(e + 1) * kNumContacts + column] > p.threshold) ++e;
      int resume = e + 1;
      while (resume < frames && resume - e - 1 <= kMergeGapFrames &&
             contacts[static_cast<size_t>(resume) * kNumContacts + column] <= p.threshold)
        ++resume;
      if (resume >= frames || resume - e - 1 > kMergeGapFrames) break;
      e = resume;
    }
    const int next = e + 1;
    // A contact that starts or ends while the ankle still swings (a timeline fading a walk into
    // a squat fires the squat's contacts mid-step) is pinned only from/to where the ankle is slow.
    while (f <= e && ground_speed(f) > p.max_pin_speed) ++f;
    while (e >= f && ground_speed(e) > p.max_pin_speed) --e;
    if (e - f + 1 >= p.min_frames) {
      Vec3 mean = Vec3::Zero();
      for (int k = f; k <= e; ++k) mean += pos[static_cast<size_t>(k) * 22 + joint];
      mean /= (e - f + 1);
      // One strength per run (a per-frame fade would itself pop): runs whose ankle strays far
      // over the ground from the pin, i.e. a gliding body, are pinned less or not at all.
      double stray = 0;
      for (int k = f; k <= e; ++k) {
        const Vec3 d = pos[static_cast<size_t>(k) * 22 + joint] - mean;
        stray = std::max(stray, std::hypot(d.x(), d.y()));
      }
      // A foot in contact is on the floor: a run whose ankle floats above the motion's floor
      // height (generated squats lift both feet 0.2-0.35 m while the pelvis drops) is pinned down
      // to it; within floor_tolerance the run's own height is kept (a lower pin needs a longer
      // leg, which gives way: stance slip +0.05 on "stroll" without the tolerance, measured).
      mean.z() = std::min(mean.z(), floor_z + p.floor_tolerance);
      const double reach = std::clamp(2.0 - stray / p.max_offset, 0.0, 1.0);
      for (int k = std::max(0, f - p.blend_frames); k <= std::min(frames - 1, e + p.blend_frames); ++k) {
        double w = 1.0;
        if (k < f) w = smoothstep(static_cast<double>(k - (f - p.blend_frames - 1)) / (p.blend_frames + 1));
        if (k > e) w = smoothstep(static_cast<double>((e + p.blend_frames + 1) - k) / (p.blend_frames + 1));
        w *= reach;
        // Runs a short step apart overlap in their blends: the target goes from one pin to the
        // next through their weighted mean. Taking the stronger pin instead switched pins in one
        // frame and popped the ankle (0.35 m between two frames, 132 m/s^2 in a 7.9 s walk).
        pins[k].weight += w;
        pins[k].at += w * mean;
      }
    }
    f = next;
  }
  for (Pin& pin : pins)
    if (pin.weight > 0) {
      pin.at /= pin.weight;
      pin.weight = std::min(pin.weight, 1.0);
    }
  return pins;
}

}  // namespace

Motion foot_lock(const Motion& m, const std::vector<float>& contacts, const FootLockParams& p) {
  m.validate("foot_lock");
  check(m.num_joints >= 22, "foot_lock: motion needs 22 joints");
  const int T = m.frames();
  check(contacts.size() == static_cast<size_t>(T) * kNumContacts,
        "foot_lock: contacts hold " + std::to_string(contacts.size()) + " values, expected frames * 4 = " +
            std::to_string(static_cast<size_t>(T) * kNumContacts));
  for (float c : contacts) check(std::isfinite(c), "foot_lock: contact value is not finite");
  check(p.blend_frames >= 0 && p.min_frames >= 1, "foot_lock: blend_frames must be >= 0 and min_frames >= 1");
  check(p.soft_reach >= 0 && p.soft_reach < 0.5, "foot_lock: soft_reach must be in [0, 0.5)");
  check(p.max_pin_speed > 0, "foot_lock: max_pin_speed must be positive");
  check(p.floor_tolerance >= 0, "foot_lock: floor_tolerance must be >= 0");
  const std::vector<Vec3> pos = forward_kinematics(m, 22);
  const std::vector<Mat3> rot = global_rotations(m, -1, 22);
  Motion out = m;
  const int hips[2] = {SMPL_LEFT_HIP, SMPL_RIGHT_HIP}, knees[2] = {SMPL_LEFT_KNEE, SMPL_RIGHT_KNEE};
  const int ankles[2] = {SMPL_LEFT_ANKLE, SMPL_RIGHT_ANKLE};
  // The floor, as an ankle height: the 10th percentile of the lower ankle's height (the stance
  // ankle of a walk, the standing frames of a squat).
  std::vector<double> lower(T);
  for (int t = 0; t < T; ++t)
    lower[t] = std::min(pos[static_cast<size_t>(t) * 22 + SMPL_LEFT_ANKLE].z(), pos[static_cast<size_t>(t) * 22 + SMPL_RIGHT_ANKLE].z());
  std::nth_element(lower.begin(), lower.begin() + T / 10, lower.end());
  const double floor_z = lower[T / 10];
  double leg_length[2];
  for (int side = 0; side < 2; ++side)
    leg_length[side] = (pos[knees[side]] - pos[hips[side]]).norm() + (pos[ankles[side]] - pos[knees[side]]).norm();
  for (int side = 0; side < 2; ++side) {
    const auto pins = ankle_pins(pos, T, m.fps, ankles[side], floor_z, contacts, side, p);
    for (int t = 0; t < T; ++t) {
      // With soft IK every frame is solved, pinned or not: softening only pinned frames would
      // bend a nearly straight free leg in one frame where a pin starts.
      if (pins[t].weight <= 0 && p.soft_reach <= 0) continue;
      auto P = [&](int j) { return pos[static_cast<size_t>(t) * 22 + j]; };
      const Vec3 hip = P(hips[side]), ankle = P(ankles[side]);
      Vec3 target = ankle + pins[t].weight * (pins[t].at - ankle);
      target = within_reach(hip, ankle, target, leg_length[side]);
      reach_with_limb(out, t, pos, rot, hips[side], knees[side], ankles[side], target, p.soft_reach);
    }
  }
  return out;
}

}  // namespace sinc
