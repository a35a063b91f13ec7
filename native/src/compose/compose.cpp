// Body-part compositor, the reference algorithm of DESIGN §2:
//  1. both motions canonicalised (B first resampled to A's fps);
//  2. swapped when A has fewer parts than B, so the overlay B has fewer (ties: no swap);
//  3. trimmed to the shorter length, from the start or centred;
//  4. an overlay using a leg or the global orientation provides both legs, the global
//     orientation and the translation; otherwise the base does;
//  5. every other overlay part comes from the overlay, the rest from the base;
//  6. the composite is re-canonicalised.
#include "sinc/compose.h"

#include <algorithm>

#include "sinc/error.h"
#include "sinc/features.h"
#include "sinc/resample.h"

namespace sinc {
namespace {

Motion trim(const Motion& m, int frames, TrimMode mode) {
  if (m.frames() == frames) return m;
  const int begin = mode == TRIM_CENTERED ? (m.frames() - frames) / 2 : 0;
  return m.slice(begin, begin + frames);
}

}  // namespace

bool parts_compatible(PartSet a, PartSet b) { return !a.empty() && !b.empty() && a.disjoint(b); }

ComposeResult compose_motions(const Motion& a_in, PartSet parts_a, const Motion& b_in, PartSet parts_b,
                              TrimMode trim_mode) {
  a_in.validate("compose_motions: motion A");
  b_in.validate("compose_motions: motion B");
  check(a_in.frames() > 0 && b_in.frames() > 0, "compose_motions: both motions need at least one frame");
  check(trim_mode == TRIM_FROM_START || trim_mode == TRIM_CENTERED, "compose_motions: unknown trim mode");

  // Joint count of the result: 24 only when both carry the SMPL hands.
  const int joints = (a_in.num_joints == 24 && b_in.num_joints == 24) ? 24 : 22;
  Motion a = a_in.num_joints == joints ? a_in : a_in.with_joints(joints);
  Motion b = b_in.num_joints == joints ? b_in : b_in.with_joints(joints);
  if (b.fps != a.fps) b = resample(b, a.fps);
  a = canonicalize(a);
  b = canonicalize(b);

  ComposeResult r;
  if (parts_a.count() < parts_b.count()) {
    std::swap(a, b);
    std::swap(parts_a, parts_b);
    r.swapped = true;
  }
  r.base_parts = parts_a;
  r.overlay_parts = parts_b;

  const int frames = std::min(a.frames(), b.frames());
  a = trim(a, frames, trim_mode);
  b = trim(b, frames, trim_mode);

  const bool overlay_lower = parts_b.has(PART_GLOBAL) || parts_b.has(PART_LEFT_LEG) || parts_b.has(PART_RIGHT_LEG);
  PartSet from_overlay = parts_b;
  if (overlay_lower) {
    from_overlay.set(PART_GLOBAL);
    from_overlay.set(PART_LEFT_LEG);
    from_overlay.set(PART_RIGHT_LEG);
  }
  r.joint_source.assign(joints, 0);
  for (int j = 0; j < joints; ++j) r.joint_source[j] = from_overlay.has(joint_part(j))  /* hands follow their wrist */ ? 1 : 0;

  Motion out = a;  // base: rotations and translation of A
  const size_t stride = static_cast<size_t>(joints) * 3;
  for (int t = 0; t < frames; ++t)
    for (int j = 0; j < joints; ++j)
      if (r.joint_source[j]) {
        const size_t k = t * stride + static_cast<size_t>(j) * 3;
        std::copy(b.poses.begin() + k, b.poses.begin() + k + 3, out.poses.begin() + k);
      }
  if (overlay_lower) out.trans = b.trans;
  r.motion = canonicalize(out);
  return r;
}

Motion with_parts_of(const Motion& base_in, const Motion& donor_in, PartSet parts) {
  base_in.validate("with_parts_of: base");
  donor_in.validate("with_parts_of: donor");
  check(base_in.num_joints == donor_in.num_joints, "with_parts_of: base and donor have different joint counts");
  const Motion base = canonicalize(base_in);
  const Motion donor = canonicalize(donor_in.fps == base_in.fps ? donor_in : resample(donor_in, base_in.fps));
  const int frames = std::min(base.frames(), donor.frames());
  check(frames >= 1, "with_parts_of: no common frame");
  Motion out = base.slice(0, frames);
  for (int t = 0; t < frames; ++t) {
    for (int j = 0; j < out.num_joints; ++j)
      if (parts.has(joint_part(j))) out.set_rotation(t, j, donor.rotation(t, j));  // joint 0 is PART_GLOBAL
    if (parts.has(PART_GLOBAL)) out.set_translation(t, donor.translation(t));
  }
  return out;
}

int sample_compatible_partner(const std::vector<PartSet>& parts, int i, std::mt19937_64& rng,
                              const std::function<bool(int, int)>& exclude) {
  check(i >= 0 && i < static_cast<int>(parts.size()),
        "sample_compatible_partner: index " + std::to_string(i) + " outside 0.." + std::to_string(parts.size()));
  if (parts[i].empty()) return -1;
  std::vector<int> candidates;
  for (int j = 0; j < static_cast<int>(parts.size()); ++j)
    if (j != i && parts_compatible(parts[i], parts[j]) && !(exclude && exclude(i, j))) candidates.push_back(j);
  if (candidates.empty()) return -1;
  // Own modulo draw instead of std::uniform_int_distribution: the same seed gives the same
  // partner with every standard library (bias < size / 2^64, negligible).
  return candidates[rng() % candidates.size()];
}

}  // namespace sinc
