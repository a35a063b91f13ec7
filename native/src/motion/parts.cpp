#include "sinc/parts.h"

#include <algorithm>
#include <cctype>

#include "sinc/error.h"

namespace sinc {

int PartSet::count() const {
  int n = 0;
  for (int i = 0; i < kNumParts; ++i) n += (bits >> i) & 1u;
  return n;
}

const std::array<const char*, kNumParts>& part_names() {
  static const std::array<const char*, kNumParts> names = {"global",    "torso",    "left_arm",
                                                            "right_arm", "left_leg", "right_leg"};
  return names;
}

BodyPart part_from_name(const std::string& name) {
  std::string key;
  for (char c : name) key += (c == ' ' || c == '-') ? '_' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const auto& names = part_names();
  for (int i = 0; i < kNumParts; ++i)
    if (key == names[i]) return static_cast<BodyPart>(i);
  std::string valid;
  for (const char* n : names) valid += std::string(valid.empty() ? "" : ", ") + n;
  throw Error("unknown body part '" + name + "' (valid: " + valid + ")");
}

PartSet part_set_from_names(const std::vector<std::string>& names) {
  PartSet s;
  for (const auto& n : names) s.set(part_from_name(n));
  return s;
}

std::vector<std::string> part_set_names(PartSet s) {
  std::vector<std::string> out;
  for (int i = 0; i < kNumParts; ++i)
    if (s.has(static_cast<BodyPart>(i))) out.push_back(part_names()[i]);
  return out;
}

const std::vector<int>& part_joints(BodyPart p) {
  static const std::array<std::vector<int>, kNumParts> joints = {
      std::vector<int>{0},
      std::vector<int>{3, 6, 9, 12, 15},
      std::vector<int>{13, 16, 18, 20},
      std::vector<int>{14, 17, 19, 21},
      std::vector<int>{1, 4, 7, 10},
      std::vector<int>{2, 5, 8, 11}};
  check(p >= 0 && p < kNumParts, "part_joints: invalid part index");
  return joints[p];
}

BodyPart joint_part(int joint) {
  check(joint >= 0 && joint < 24, "joint_part: joint index out of range: " + std::to_string(joint));
  if (joint == 22) return PART_LEFT_ARM;   // left_hand
  if (joint == 23) return PART_RIGHT_ARM;  // right_hand
  for (int p = 0; p < kNumParts; ++p) {
    const auto& js = part_joints(static_cast<BodyPart>(p));
    if (std::find(js.begin(), js.end(), joint) != js.end()) return static_cast<BodyPart>(p);
  }
  throw Error("joint_part: joint not in any part");
}

PartSet part_set_from_scores(const PartScores& scores, float threshold) {
  PartSet s;
  for (int i = 0; i < kNumParts; ++i) s.set(static_cast<BodyPart>(i), scores[i] >= threshold);
  return s;
}

}  // namespace sinc
