// The six coarse body parts of SINC and sets of them.
// Order follows the reference: [global, torso, left arm, right arm, left leg, right leg].
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sinc {

constexpr int kNumParts = 6;

enum BodyPart {
  PART_GLOBAL = 0,     // global orientation (joint 0) + root translation
  PART_TORSO = 1,
  PART_LEFT_ARM = 2,
  PART_RIGHT_ARM = 3,
  PART_LEFT_LEG = 4,
  PART_RIGHT_LEG = 5,
};

// Bit set of parts: bit i = BodyPart i.
struct PartSet {
  uint8_t bits = 0;
  bool has(BodyPart p) const { return (bits >> p) & 1u; }
  void set(BodyPart p, bool on = true) {
    if (on) bits = static_cast<uint8_t>(bits | (1u << p)); else bits = static_cast<uint8_t>(bits & ~(1u << p));
  }
  int count() const;
  bool empty() const { return bits == 0; }
  bool disjoint(PartSet o) const { return (bits & o.bits) == 0; }
  bool operator==(PartSet o) const { return bits == o.bits; }
  bool operator!=(PartSet o) const { return bits != o.bits; }
};

// Part names as used in Python dicts and on the command line:
// "global", "torso", "left_arm", "right_arm", "left_leg", "right_leg".
const std::array<const char*, kNumParts>& part_names();
// Parses one part name (also accepts "left arm", "left-arm"); throws sinc::Error listing the valid names.
BodyPart part_from_name(const std::string& name);
// Builds a set from names; throws on an unknown name.
PartSet part_set_from_names(const std::vector<std::string>& names);
std::vector<std::string> part_set_names(PartSet s);
// SMPL body joint indices (of the 22) that belong to a part.
const std::vector<int>& part_joints(BodyPart p);
// Which part each of the 22 body joints belongs to.
BodyPart joint_part(int joint);

// Scores in [0,1] per part (labeler output); a part is involved when score >= 0.5.
using PartScores = std::array<float, kNumParts>;
PartSet part_set_from_scores(const PartScores& scores, float threshold = 0.5f);

}  // namespace sinc
