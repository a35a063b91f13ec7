#include "sinc/io_bvh.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "sinc/error.h"
#include "sinc/log.h"
#include "sinc/skeleton.h"

namespace sinc {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr int kMaxFrames = 100000000;  // guards against absurd counts before any allocation
constexpr double kMaxMagnitude = 1e7;  // larger BVH numbers are corrupt, not data

std::string where(const std::string& path, int line) {
  return path + ":" + std::to_string(line) + ": ";
}

// Strict number parsing: the whole token must be a finite decimal number.
bool parse_number(const char* begin, const char* end, double* out) {
  if (begin == end || end - begin > 64) return false;
  char buf[72];
  std::memcpy(buf, begin, static_cast<size_t>(end - begin));
  buf[end - begin] = '\0';
  // strtod also accepts hex floats, "inf" and "nan": BVH numbers are plain decimals.
  for (const char* c = buf; *c; ++c)
    if (!(std::isdigit(static_cast<unsigned char>(*c)) || *c == '-' || *c == '+' || *c == '.' ||
          *c == 'e' || *c == 'E'))
      return false;
  char* stop = nullptr;
  const double v = std::strtod(buf, &stop);
  // Finite and of a size a skeleton or an angle can have (cm, mm or degrees).
  if (stop != buf + (end - begin) || !std::isfinite(v) || std::fabs(v) > kMaxMagnitude) return false;
  *out = v;
  return true;
}

struct Token {
  std::string text;
  int line;
};

// Splits the HIERARCHY part into tokens (braces are tokens of their own) up to and
// including the MOTION keyword; *motion_pos receives the offset just after it.
std::vector<Token> tokenize_hierarchy(const std::string& text, size_t* motion_pos, int* motion_line) {
  std::vector<Token> tokens;
  int line = 1;
  size_t i = 0;
  const size_t n = text.size();
  while (i < n) {
    const char c = text[i];
    if (c == '\n') { ++line; ++i; continue; }
    if (std::isspace(static_cast<unsigned char>(c))) { ++i; continue; }
    if (c == '{' || c == '}') { tokens.push_back({std::string(1, c), line}); ++i; continue; }
    const size_t start = i;
    while (i < n && !std::isspace(static_cast<unsigned char>(text[i])) && text[i] != '{' && text[i] != '}') ++i;
    tokens.push_back({text.substr(start, i - start), line});
    if (tokens.back().text == "MOTION") {
      *motion_pos = i;
      *motion_line = line;
      return tokens;
    }
  }
  *motion_pos = std::string::npos;
  *motion_line = line;
  return tokens;
}

bool channel_from_name(std::string name, BvhChannel* out) {
  for (auto& ch : name) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  static const char* names[6] = {"xposition", "yposition", "zposition", "xrotation", "yrotation", "zrotation"};
  for (int k = 0; k < 6; ++k)
    if (name == names[k]) { *out = static_cast<BvhChannel>(k); return true; }
  return false;
}

class HierarchyParser {
 public:
  HierarchyParser(const std::vector<Token>& tokens, const std::string& path, int eof_line)
      : tokens_(tokens), path_(path), eof_line_(eof_line) {}

  void parse(BvhFile* bvh) {
    expect("HIERARCHY");
    std::vector<int> open;         // stack of joints whose '{' is open
    int column = 0;
    while (true) {
      const Token& tok = next("ROOT, JOINT, End Site, OFFSET, CHANNELS, '}' or MOTION");
      if (tok.text == "MOTION") {
        if (!open.empty())
          fail(tok.line, "MOTION before the closing '}' of joint '" + bvh->joints[open.back()].name + "'");
        break;
      }
      if (tok.text == "ROOT" || tok.text == "JOINT") {
        if (tok.text == "ROOT" && !open.empty()) fail(tok.line, "ROOT inside another joint");
        if (tok.text == "JOINT" && open.empty()) fail(tok.line, "JOINT outside any ROOT");
        BvhJoint joint;
        joint.name = next("joint name").text;
        if (joint.name == "{" || joint.name == "}") fail(tok.line, "missing joint name after " + tok.text);
        joint.parent = open.empty() ? -1 : open.back();
        joint.first_channel = column;
        expect("{");
        bvh->joints.push_back(joint);
        open.push_back(static_cast<int>(bvh->joints.size()) - 1);
        seen_offset_.push_back(false);
        seen_channels_.push_back(false);
      } else if (tok.text == "End") {
        const Token& site = next("'Site'");
        if (site.text != "Site") fail(site.line, "expected 'Site' after 'End', found '" + site.text + "'");
        if (open.empty()) fail(tok.line, "End Site outside any joint");
        BvhJoint& joint = bvh->joints[open.back()];
        if (joint.has_end_site) fail(tok.line, "joint '" + joint.name + "' has two End Sites");
        expect("{");
        expect("OFFSET");
        joint.end_site = read_vec3();
        joint.has_end_site = true;
        expect("}");
      } else if (tok.text == "OFFSET") {
        if (open.empty()) fail(tok.line, "OFFSET outside any joint");
        const int j = open.back();
        if (seen_offset_[j]) fail(tok.line, "second OFFSET for joint '" + bvh->joints[j].name + "'");
        bvh->joints[j].offset = read_vec3();
        seen_offset_[j] = true;
      } else if (tok.text == "CHANNELS") {
        if (open.empty()) fail(tok.line, "CHANNELS outside any joint");
        const int j = open.back();
        BvhJoint& joint = bvh->joints[j];
        if (seen_channels_[j]) fail(tok.line, "second CHANNELS for joint '" + joint.name + "'");
        if (joint.first_channel != column)
          fail(tok.line, "CHANNELS of joint '" + joint.name + "' after its child joints");
        const Token& count_tok = next("channel count");
        double count = 0;
        if (!parse_number(count_tok.text.data(), count_tok.text.data() + count_tok.text.size(), &count) ||
            count != std::floor(count) || count < 0 || count > 6)
          fail(count_tok.line, "channel count must be 0..6, found '" + count_tok.text + "'");
        for (int k = 0; k < static_cast<int>(count); ++k) {
          const Token& ch = next("channel name");
          BvhChannel c;
          if (!channel_from_name(ch.text, &c)) fail(ch.line, "unknown channel '" + ch.text + "'");
          if (std::find(joint.channels.begin(), joint.channels.end(), c) != joint.channels.end())
            fail(ch.line, "channel '" + ch.text + "' repeated in joint '" + joint.name + "'");
          joint.channels.push_back(c);
        }
        column += static_cast<int>(count);
        seen_channels_[j] = true;
      } else if (tok.text == "}") {
        if (open.empty()) fail(tok.line, "unbalanced '}'");
        const int j = open.back();
        if (!seen_offset_[j]) fail(tok.line, "joint '" + bvh->joints[j].name + "' has no OFFSET");
        open.pop_back();
      } else {
        fail(tok.line, "unexpected '" + tok.text + "' in HIERARCHY");
      }
    }
    if (bvh->joints.empty()) fail(tokens_.back().line, "HIERARCHY has no joints");
    bvh->channels_per_frame = column;
  }

 private:
  [[noreturn]] void fail(int line, const std::string& msg) const { throw Error(where(path_, line) + msg); }

  const Token& next(const std::string& expected) {
    if (pos_ >= tokens_.size())
      fail(eof_line_, "unexpected end of file (expected " + expected + ")");
    return tokens_[pos_++];
  }
  void expect(const std::string& word) {
    const Token& tok = next("'" + word + "'");
    if (tok.text != word) fail(tok.line, "expected '" + word + "', found '" + tok.text + "'");
  }
  Vec3 read_vec3() {
    Vec3 v;
    for (int k = 0; k < 3; ++k) {
      const Token& tok = next("a number");
      if (!parse_number(tok.text.data(), tok.text.data() + tok.text.size(), &v[k]))
        fail(tok.line, "expected a number, found '" + tok.text + "'");
    }
    return v;
  }

  const std::vector<Token>& tokens_;
  const std::string& path_;
  int eof_line_;
  size_t pos_ = 0;
  std::vector<bool> seen_offset_, seen_channels_;
};

// Line cursor over the MOTION section.
class LineReader {
 public:
  LineReader(const std::string& text, size_t pos, int line) : text_(text), pos_(pos), line_(line) {}
  // Next line (without the newline); false at end of text. `line()` is its number.
  bool next(const char** begin, const char** end) {
    if (pos_ >= text_.size()) return false;
    if (started_) ++line_;
    started_ = true;
    const size_t stop = text_.find('\n', pos_);
    const size_t e = stop == std::string::npos ? text_.size() : stop;
    *begin = text_.data() + pos_;
    *end = text_.data() + e;
    if (*end > *begin && (*end)[-1] == '\r') --*end;
    pos_ = stop == std::string::npos ? text_.size() : stop + 1;
    return true;
  }
  int line() const { return line_; }

 private:
  const std::string& text_;
  size_t pos_;
  int line_;
  bool started_ = false;
};

bool is_blank(const char* b, const char* e) {
  for (; b < e; ++b)
    if (!std::isspace(static_cast<unsigned char>(*b))) return false;
  return true;
}

// Reads "<label> <number>" (label may be "Frames:" or "Frame Time:"), skipping blank lines.
double read_header_value(LineReader& lines, const std::string& label, const std::string& path) {
  const char *b, *e;
  while (lines.next(&b, &e)) {
    if (is_blank(b, e)) continue;
    std::string s(b, e);
    const size_t colon = s.find(':');
    std::string key = colon == std::string::npos ? "" : s.substr(0, colon);
    key.erase(std::remove_if(key.begin(), key.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); }), key.end());
    std::string want = label;
    want.erase(std::remove(want.begin(), want.end(), ' '), want.end());
    if (key != want) throw Error(where(path, lines.line()) + "expected '" + label + ":', found '" + s + "'");
    std::string rest = s.substr(colon + 1);
    const size_t a = rest.find_first_not_of(" \t");
    const size_t z = rest.find_last_not_of(" \t");
    double v = 0;
    if (a == std::string::npos || !parse_number(rest.data() + a, rest.data() + z + 1, &v))
      throw Error(where(path, lines.line()) + "'" + label + ":' needs a number, found '" + rest + "'");
    return v;
  }
  throw Error(where(path, lines.line()) + "unexpected end of file (expected '" + label + ":')");
}

void parse_motion(const std::string& text, size_t pos, int line, BvhFile* bvh) {
  const std::string& path = bvh->path;
  LineReader lines(text, pos, line);
  // The rest of the MOTION line must be empty.
  const char *b, *e;
  if (lines.next(&b, &e) && !is_blank(b, e))
    throw Error(where(path, lines.line()) + "unexpected text after MOTION");
  const double frames = read_header_value(lines, "Frames", path);
  if (frames != std::floor(frames) || frames < 0 || frames > kMaxFrames)
    throw Error(where(path, lines.line()) + "Frames: must be a whole number 0.." + std::to_string(kMaxFrames));
  const double frame_time = read_header_value(lines, "Frame Time", path);
  if (!(frame_time > 0 && frame_time < 10))
    throw Error(where(path, lines.line()) + "Frame Time: must be in (0, 10) seconds");
  bvh->frames = static_cast<int>(frames);
  bvh->frame_time = frame_time;
  const int C = bvh->channels_per_frame;
  int read = 0;
  while (read < bvh->frames) {
    if (!lines.next(&b, &e))
      throw Error(where(path, lines.line()) + "Frames: says " + std::to_string(bvh->frames) +
                  " but the file ends after " + std::to_string(read) + " frame lines");
    if (is_blank(b, e)) {
      if (C == 0) ++read;
      continue;
    }
    const char* p = b;
    for (int k = 0; k < C; ++k) {
      while (p < e && std::isspace(static_cast<unsigned char>(*p))) ++p;
      const char* q = p;
      while (q < e && !std::isspace(static_cast<unsigned char>(*q))) ++q;
      double v = 0;
      if (p == q)
        throw Error(where(path, lines.line()) + "frame " + std::to_string(read) + " has " + std::to_string(k) +
                    " numbers, expected " + std::to_string(C));
      if (!parse_number(p, q, &v))
        throw Error(where(path, lines.line()) + "frame " + std::to_string(read) + ", value " + std::to_string(k + 1) +
                    ": not a finite number of sane size: '" + std::string(p, std::min(q, p + 32)) + "'");
      bvh->values.push_back(v);
      p = q;
    }
    if (!is_blank(p, e))
      throw Error(where(path, lines.line()) + "frame " + std::to_string(read) + " has more than " +
                  std::to_string(C) + " numbers");
    ++read;
  }
  while (lines.next(&b, &e)) {
    if (!is_blank(b, e)) {
      log_message(SINC_LOG_WARN, where(path, lines.line()) + "text after the last of the " +
                                     std::to_string(bvh->frames) + " frames ignored");
      break;
    }
  }
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open BVH file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Per-joint channel columns, resolved once for fast per-frame evaluation.
struct JointChannels {
  int position_column[3] = {-1, -1, -1};
  std::vector<std::pair<char, int>> rotations;  // axis, column
};

std::vector<JointChannels> resolve_channels(const BvhFile& bvh) {
  std::vector<JointChannels> out(bvh.joints.size());
  for (size_t j = 0; j < bvh.joints.size(); ++j) {
    const BvhJoint& joint = bvh.joints[j];
    for (size_t k = 0; k < joint.channels.size(); ++k) {
      const int column = joint.first_channel + static_cast<int>(k);
      const BvhChannel c = joint.channels[k];
      if (c <= BVH_Z_POSITION) out[j].position_column[c] = column;
      else out[j].rotations.push_back({static_cast<char>('X' + (c - BVH_X_ROTATION)), column});
    }
  }
  return out;
}

Mat3 local_rotation(const BvhFile& bvh, const JointChannels& jc, int t) {
  Mat3 R = Mat3::Identity();
  for (const auto& [axis, column] : jc.rotations) R = R * axis_rotation(axis, bvh.value(t, column) * kDegToRad);
  return R;
}

Vec3 local_translation(const BvhFile& bvh, const JointChannels& jc, int t, int j) {
  const BvhJoint& joint = bvh.joints[j];
  Vec3 v = joint.offset;
  for (int a = 0; a < 3; ++a) {
    if (jc.position_column[a] < 0) continue;
    const double p = bvh.value(t, jc.position_column[a]);
    if (joint.parent < 0) v[a] += p;  // root: channels move the joint from its OFFSET
    else v[a] = p;                    // others: channels replace the OFFSET (Bandai-Namco)
  }
  return v;
}

// World positions (file units) and rotations of all joints at frame t.
void frame_fk(const BvhFile& bvh, const std::vector<JointChannels>& jcs, int t, Vec3* P, Mat3* G) {
  for (size_t j = 0; j < bvh.joints.size(); ++j) {
    const int parent = bvh.joints[j].parent;
    const Mat3 L = local_rotation(bvh, jcs[j], t);
    const Vec3 off = local_translation(bvh, jcs[j], t, static_cast<int>(j));
    if (parent < 0) {
      G[j] = L;
      P[j] = off;
    } else {
      G[j] = G[parent] * L;
      P[j] = P[parent] + G[parent] * off;
    }
  }
}

}  // namespace

int BvhFile::index(const std::string& name) const {
  for (size_t j = 0; j < joints.size(); ++j)
    if (joints[j].name == name) return static_cast<int>(j);
  return -1;
}

BvhFile bvh_parse_text(const std::string& text, const std::string& path) {
  BvhFile bvh;
  bvh.path = path;
  if (is_blank(text.data(), text.data() + text.size())) throw Error(path + ":1: empty BVH file");
  size_t motion_pos = 0;
  int motion_line = 1;
  const std::vector<Token> tokens = tokenize_hierarchy(text, &motion_pos, &motion_line);
  HierarchyParser(tokens, path, motion_line).parse(&bvh);
  if (motion_pos == std::string::npos)
    throw Error(where(path, motion_line) + "unexpected end of file (no MOTION section)");
  parse_motion(text, motion_pos, motion_line, &bvh);
  if (bvh.frames == 0) throw Error(path + ": BVH file has no frames");
  return bvh;
}

BvhFile bvh_parse(const std::string& path) { return bvh_parse_text(read_file(path), path); }

Mat3 bvh_local_rotation(const BvhFile& bvh, int t, int j) {
  check(t >= 0 && t < bvh.frames && j >= 0 && j < static_cast<int>(bvh.joints.size()),
        bvh.path + ": bvh_local_rotation: frame or joint out of range");
  return local_rotation(bvh, resolve_channels(bvh)[j], t);
}

Vec3 bvh_local_translation(const BvhFile& bvh, int t, int j) {
  check(t >= 0 && t < bvh.frames && j >= 0 && j < static_cast<int>(bvh.joints.size()),
        bvh.path + ": bvh_local_translation: frame or joint out of range");
  return local_translation(bvh, resolve_channels(bvh)[j], t, j);
}

double bvh_unit_scale(const BvhFile& bvh) {
  const size_t J = bvh.joints.size();
  const auto jcs = resolve_channels(bvh);
  std::vector<Vec3> P(J);
  std::vector<Mat3> G(J);
  frame_fk(bvh, jcs, 0, P.data(), G.data());
  // Extent of the body at frame 0. Roots may sit far from the body (Bandai's static
  // joint_Root at the origin while Hips walks away): skip them.
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  int counted = 0;
  for (size_t j = 0; j < J; ++j) {
    if (bvh.joints[j].parent < 0) continue;
    lo = lo.cwiseMin(P[j]);
    hi = hi.cwiseMax(P[j]);
    ++counted;
  }
  if (counted < 2) return 1.0;
  const double extent = (hi - lo).maxCoeff();
  if (extent < 5.0) return 1.0;      // a body of up to 5 units: metres
  if (extent < 500.0) return 0.01;   // centimetres (Bandai-Namco, CMU)
  return 0.001;                      // millimetres
}

double bvh_fps(const BvhFile& bvh) {
  // Files print Frame Time with few digits (0.0333333): snap to the whole rate it stands for.
  const double fps = 1.0 / bvh.frame_time;
  const double whole = std::round(fps);
  return std::fabs(fps - whole) < 1e-4 * fps ? whole : fps;
}

SourceMotion bvh_to_source_motion(const BvhFile& bvh, bool with_end_sites) {
  SourceMotion sm;
  sm.path = bvh.path;
  const size_t J = bvh.joints.size();
  std::vector<int> ends;  // joints whose End Site becomes a point
  for (size_t j = 0; j < J; ++j) {
    sm.skeleton.names.push_back(bvh.joints[j].name);
    sm.skeleton.parents.push_back(bvh.joints[j].parent);
    if (with_end_sites && bvh.joints[j].has_end_site) ends.push_back(static_cast<int>(j));
  }
  for (int j : ends) {
    sm.skeleton.names.push_back(bvh.joints[j].name + "/end");
    sm.skeleton.parents.push_back(j);
  }
  const size_t points = J + ends.size();
  sm.fps = bvh_fps(bvh);
  sm.frames = bvh.frames;
  sm.positions.resize(static_cast<size_t>(bvh.frames) * points);
  const double scale = bvh_unit_scale(bvh);
  const auto jcs = resolve_channels(bvh);
  std::vector<Mat3> G(J);
  std::vector<Vec3> P(J);
  for (int t = 0; t < bvh.frames; ++t) {
    Vec3* out = &sm.positions[static_cast<size_t>(t) * points];
    frame_fk(bvh, jcs, t, P.data(), G.data());
    for (size_t j = 0; j < J; ++j) out[j] = scale * P[j];
    for (size_t e = 0; e < ends.size(); ++e)
      out[J + e] = scale * (P[ends[e]] + G[ends[e]] * bvh.joints[ends[e]].end_site);
  }
  return sm;
}

SourceMotion read_bvh(const std::string& path) { return bvh_to_source_motion(bvh_parse(path)); }

namespace {

int smpl_joint_count_in(const BvhFile& bvh) {
  const auto& names = smpl_joint_names();
  const auto& parents = smpl_parents();
  int count = 0;
  for (int j = 0; j < kNumSmplJoints; ++j) {
    const int idx = bvh.index(names[j]);
    if (idx < 0) break;
    if (j > 0) {
      const int p = bvh.joints[idx].parent;
      if (p < 0 || bvh.joints[p].name != names[parents[j]]) break;
    }
    count = j + 1;
  }
  return count;
}

}  // namespace

bool bvh_is_smpl(const BvhFile& bvh) { return smpl_joint_count_in(bvh) >= kNumBodyJoints; }

Motion bvh_to_smpl_motion(const BvhFile& bvh) {
  const int count = smpl_joint_count_in(bvh);
  if (count < kNumBodyJoints)
    throw Error(bvh.path + ": not an SMPL-skeleton BVH (joint '" + smpl_joint_names()[count] +
                "' missing or misplaced)");
  const int J = count >= kNumSmplJoints ? kNumSmplJoints : kNumBodyJoints;
  Motion m(bvh.frames, bvh_fps(bvh), J);
  const double scale = bvh_unit_scale(bvh);
  const Mat3 C = y_up_to_z_up();
  const auto jcs = resolve_channels(bvh);
  std::vector<int> index(J);
  for (int j = 0; j < J; ++j) index[j] = bvh.index(smpl_joint_names()[j]);
  const size_t NJ = bvh.joints.size();
  std::vector<Vec3> P(NJ);
  std::vector<Mat3> G(NJ);
  for (int t = 0; t < bvh.frames; ++t) {
    // The pelvis may sit under other joints (a scene root): use its world transform.
    frame_fk(bvh, jcs, t, P.data(), G.data());
    m.set_rotation(t, 0, C * G[index[0]]);
    m.set_translation(t, C * (P[index[0]] * scale));
    for (int j = 1; j < J; ++j) m.set_rotation(t, j, local_rotation(bvh, jcs[index[j]], t));
  }
  return m;
}

namespace {

void append_number(std::string* out, double v, const char* fmt) {
  char buf[64];
  if (std::fabs(v) < 5e-10) v = 0.0;  // no "-0.000000"
  std::snprintf(buf, sizeof buf, fmt, v);
  out->append(buf);
}

void append_vec(std::string* out, const Vec3& v) {
  for (int k = 0; k < 3; ++k) {
    out->push_back(' ');
    append_number(out, v[k], "%.6f");
  }
}

// End Site offsets for the leaves of the SMPL tree (Y up, metres): a short bone along the
// direction the body part points in the rest pose, so viewers draw the leaf bone.
Vec3 end_site_offset(int j) {
  switch (j) {
    case SMPL_HEAD: return Vec3(0.0, 0.15, 0.02);
    case SMPL_LEFT_FOOT: case SMPL_RIGHT_FOOT: return Vec3(0.0, -0.02, 0.06);
    case SMPL_LEFT_WRIST: return smpl_rest_offsets()[SMPL_LEFT_HAND];
    case SMPL_RIGHT_WRIST: return smpl_rest_offsets()[SMPL_RIGHT_HAND];
    case SMPL_LEFT_HAND: return Vec3(0.08, 0.0, 0.0);
    case SMPL_RIGHT_HAND: return Vec3(-0.08, 0.0, 0.0);
    default: return Vec3(0.0, 0.05, 0.0);
  }
}

constexpr const char* kWriteOrder = "YZX";  // middle axis Z: knees (X) and elbows (Y) bend freely

void write_joint(std::string* out, int j, int J, int depth, std::vector<int>* file_order) {
  const auto& parents = smpl_parents();
  const std::string indent(static_cast<size_t>(depth), '\t');
  file_order->push_back(j);
  *out += indent + (j == 0 ? "ROOT " : "JOINT ") + smpl_joint_names()[j] + "\n" + indent + "{\n";
  *out += indent + "\tOFFSET";
  append_vec(out, j == 0 ? Vec3::Zero() : smpl_rest_offsets()[j]);
  *out += "\n" + indent + "\tCHANNELS " + (j == 0 ? "6 Xposition Yposition Zposition " : "3 ");
  for (int k = 0; k < 3; ++k) *out += std::string(1, kWriteOrder[k]) + "rotation" + (k < 2 ? " " : "");
  *out += "\n";
  bool leaf = true;
  for (int c = 1; c < J; ++c) {
    if (parents[c] != j) continue;
    leaf = false;
    write_joint(out, c, J, depth + 1, file_order);
  }
  if (leaf) {
    *out += indent + "\tEnd Site\n" + indent + "\t{\n" + indent + "\t\tOFFSET";
    append_vec(out, end_site_offset(j));
    *out += "\n" + indent + "\t}\n";
  }
  *out += indent + "}\n";
}

}  // namespace

std::string bvh_write_text(const Motion& m) {
  m.validate("save_bvh");
  check(m.num_joints == kNumBodyJoints || m.num_joints == kNumSmplJoints,
        "save_bvh: motion must have 22 or 24 joints, has " + std::to_string(m.num_joints));
  check(m.frames() > 0, "save_bvh: motion has no frames");
  const int J = m.num_joints;
  std::string out = "HIERARCHY\n";
  std::vector<int> order;
  write_joint(&out, 0, J, 0, &order);
  out += "MOTION\nFrames: " + std::to_string(m.frames()) + "\nFrame Time: ";
  append_number(&out, 1.0 / m.fps, "%.10f");
  out += "\n";
  const Mat3 Ct = y_up_to_z_up().transpose();
  out.reserve(out.size() + static_cast<size_t>(m.frames()) * (J * 3 + 3) * 12);
  for (int t = 0; t < m.frames(); ++t) {
    const Vec3 root = Ct * m.translation(t);
    for (int k = 0; k < 3; ++k) {
      if (k) out.push_back(' ');
      append_number(&out, root[k], "%.7f");
    }
    for (int j : order) {
      // The file is Y up: the pelvis's world rotation loses the Y-up -> Z-up part.
      const Mat3 R = j == 0 ? Mat3(Ct * m.rotation(t, 0)) : m.rotation(t, j);
      const Vec3 e = matrix_to_euler(kWriteOrder, R) / kDegToRad;
      for (int k = 0; k < 3; ++k) {
        out.push_back(' ');
        append_number(&out, e[k], "%.6f");
      }
    }
    out.push_back('\n');
  }
  return out;
}

void save_bvh(const Motion& m, const std::string& path) {
  const std::string text = bvh_write_text(m);
  std::ofstream f(path, std::ios::binary);
  if (!f) throw Error(path + ": cannot open for writing");
  f << text;
  if (!f) throw Error(path + ": write failed");
}

}  // namespace sinc
