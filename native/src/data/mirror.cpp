// Left-right mirrored clips (see mirror.h).
#include "sinc/mirror.h"

#include <array>
#include <cctype>

#include "sinc/error.h"

namespace sinc {

namespace {

// SMPL joint -> its mirror (22 body joints, then the two hands).
constexpr std::array<int, 24> kMirrorJoint = {0,  2,  1,  3,  5,  4,  6,  8,  7,  9,  11, 10,
                                              12, 14, 13, 15, 17, 16, 19, 18, 21, 20, 23, 22};

bool is_lower_or_digit(char c) { return std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)); }

// `replacement` (lower case) in the case of `word`: "Left" -> "Right", "LEFT" -> "RIGHT".
std::string swap_case_like(const std::string& word, const std::string& replacement) {
  std::string out = replacement;
  bool all_upper = word.size() > 1;
  for (char c : word) all_upper = all_upper && std::isupper(static_cast<unsigned char>(c));
  if (all_upper)
    for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  else if (!word.empty() && std::isupper(static_cast<unsigned char>(word[0])))
    out[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(out[0])));
  return out;
}

}  // namespace

Motion mirrored(const Motion& m) {
  m.validate("mirrored");
  check(m.num_joints == 22 || m.num_joints == 24,
        "mirrored: needs 22 or 24 SMPL joints, got " + std::to_string(m.num_joints));
  Motion out = m;
  const int T = m.frames(), J = m.num_joints;
  for (int t = 0; t < T; ++t) {
    for (int j = 0; j < J; ++j) {
      const double* src = &m.poses[(static_cast<size_t>(t) * J + kMirrorJoint[j]) * 3];
      double* dst = &out.poses[(static_cast<size_t>(t) * J + j) * 3];
      dst[0] = src[0];
      dst[1] = -src[1];
      dst[2] = -src[2];
    }
    out.trans[static_cast<size_t>(t) * 3] = -m.trans[static_cast<size_t>(t) * 3];
  }
  return out;
}

std::string mirrored_text(const std::string& text) {
  std::string out;
  size_t i = 0;
  while (i < text.size()) {
    if (!std::isalpha(static_cast<unsigned char>(text[i]))) {
      out += text[i++];
      continue;
    }
    size_t e = i;
    while (e < text.size() && std::isalpha(static_cast<unsigned char>(text[e]))) ++e;
    const std::string word = text.substr(i, e - i);
    std::string lower = word;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower == "left" || lower == "leftward" || lower == "leftwards")
      out += swap_case_like(word, "right" + lower.substr(4));
    else if (lower == "right" || lower == "rightward" || lower == "rightwards")
      out += swap_case_like(word, "left" + lower.substr(5));
    else
      out += word;
    i = e;
  }
  return out;
}

std::string mirrored_content(const std::string& content) {
  auto at = [&](size_t k, const char* s) { return content.compare(k, std::char_traits<char>::length(s), s) == 0; };
  // A word ends at the label's end or where no lower-case letter follows.
  auto word_end = [&](size_t k) { return k == content.size() || !std::islower(static_cast<unsigned char>(content[k])); };
  auto separated = [&](size_t k) { return k == 0 || content[k - 1] == '-' || content[k - 1] == '_' || content[k - 1] == ' '; };
  std::string out;
  size_t i = 0;
  while (i < content.size()) {
    // Whole words: "left"/"right" between separators, "Left"/"Right" in camel case.
    if (separated(i) && at(i, "left") && word_end(i + 4)) { out += "right"; i += 4; continue; }
    if (separated(i) && at(i, "right") && word_end(i + 5)) { out += "left"; i += 5; continue; }
    if (at(i, "Left") && word_end(i + 4)) { out += "Right"; i += 4; continue; }
    if (at(i, "Right") && word_end(i + 5)) { out += "Left"; i += 5; continue; }
    // HDM05's side letter: an L or R after a lower-case letter or digit, before a capital, the
    // end, or its "start" / "elbow" ("sneak2StepsLStart", "depositFloorR", "Rstart", "Lelbow").
    if ((content[i] == 'L' || content[i] == 'R') && i > 0 && is_lower_or_digit(content[i - 1]) &&
        (i + 1 == content.size() || std::isupper(static_cast<unsigned char>(content[i + 1])) || at(i + 1, "start") ||
         at(i + 1, "elbow"))) {
      out += content[i] == 'L' ? 'R' : 'L';
      ++i;
      continue;
    }
    out += content[i++];
  }
  return out;
}

PartSet mirrored_parts(PartSet parts) {
  PartSet out = parts;
  out.set(PART_LEFT_ARM, parts.has(PART_RIGHT_ARM));
  out.set(PART_RIGHT_ARM, parts.has(PART_LEFT_ARM));
  out.set(PART_LEFT_LEG, parts.has(PART_RIGHT_LEG));
  out.set(PART_RIGHT_LEG, parts.has(PART_LEFT_LEG));
  return out;
}

std::vector<Clip> mirrored_clips(const std::vector<const Clip*>& clips) {
  std::vector<Clip> out;
  out.reserve(clips.size());
  for (const Clip* c : clips) {
    Clip m = *c;
    m.id += "#mirror";
    m.motion = mirrored(c->motion);
    m.content = mirrored_content(c->content);
    m.parts = mirrored_parts(c->parts);
    for (std::string& t : m.texts) t = mirrored_text(t);
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace sinc
