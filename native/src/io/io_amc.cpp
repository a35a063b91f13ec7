// ASF/AMC reader: line-based parsers with file:line errors, Acclaim forward kinematics.
#include "sinc/io_amc.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "sinc/error.h"

namespace sinc {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string read_whole_file(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(std::string("cannot open ") + what + " file '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A file as tokenised lines, with the 1-based line number of each for messages.
struct Line {
  int number = 0;
  std::vector<std::string> tokens;
};

std::vector<Line> tokenise(const std::string& text, bool keep_comment_lines) {
  std::vector<Line> lines;
  size_t pos = 0;
  int number = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    ++number;
    Line line;
    line.number = number;
    size_t i = pos;
    while (i < end) {
      while (i < end && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      size_t start = i;
      while (i < end && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      if (i > start) line.tokens.emplace_back(text, start, i - start);
    }
    pos = end + 1;
    if (line.tokens.empty()) continue;
    if (!keep_comment_lines && line.tokens[0][0] == '#') continue;
    lines.push_back(std::move(line));
  }
  return lines;
}

std::string where(const std::string& path, int line) { return path + ":" + std::to_string(line) + ": "; }

double parse_number(const std::string& token, const std::string& path, int line, const std::string& field,
                    bool allow_infinite = false) {
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0' || (!allow_infinite && (!std::isfinite(v) || errno == ERANGE)) || std::isnan(v))
    throw Error(where(path, line) + "bad number '" + token + "' for " + field);
  return v;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

AsfDof parse_dof(const std::string& token, const std::string& path, int line) {
  const std::string t = lower(token);
  if (t == "rx") return ASF_DOF_RX;
  if (t == "ry") return ASF_DOF_RY;
  if (t == "rz") return ASF_DOF_RZ;
  if (t == "tx") return ASF_DOF_TX;
  if (t == "ty") return ASF_DOF_TY;
  if (t == "tz") return ASF_DOF_TZ;
  if (t == "l") return ASF_DOF_L;
  throw Error(where(path, line) + "unknown dof '" + token + "' (expected rx ry rz tx ty tz l)");
}

std::string parse_axis_order(const std::string& token, const std::string& path, int line) {
  std::string o = token;
  for (char& c : o) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  bool ok = o.size() == 3 && o.find('X') != std::string::npos && o.find('Y') != std::string::npos &&
            o.find('Z') != std::string::npos;
  if (!ok) throw Error(where(path, line) + "bad axis order '" + token + "' (expected a permutation of XYZ)");
  return o;
}

Vec3 parse_vec3(const Line& l, size_t first, const std::string& path, const std::string& field) {
  if (l.tokens.size() < first + 3) throw Error(where(path, l.number) + field + " needs 3 numbers");
  return Vec3(parse_number(l.tokens[first], path, l.number, field), parse_number(l.tokens[first + 1], path, l.number, field),
              parse_number(l.tokens[first + 2], path, l.number, field));
}

bool is_section(const Line& l) { return l.tokens[0][0] == ':'; }

// Rotation from x/y/z angles (radians) applied in `order` read left to right.
Mat3 ordered_rotation(const std::string& order, const Vec3& xyz) {
  Mat3 R = Mat3::Identity();
  for (char axis : order) {
    const int k = axis - 'X';
    R = Eigen::AngleAxisd(xyz[k], Vec3::Unit(k)).toRotationMatrix() * R;
  }
  return R;
}

// --- ASF sections ---

void parse_units(const std::vector<Line>& lines, size_t& i, AsfSkeleton& s) {
  for (; i < lines.size() && !is_section(lines[i]); ++i) {
    const Line& l = lines[i];
    const std::string key = lower(l.tokens[0]);
    if (l.tokens.size() < 2) throw Error(where(s.path, l.number) + "':units " + key + "' needs a value");
    if (key == "mass") {
      s.mass = parse_number(l.tokens[1], s.path, l.number, "units mass");
    } else if (key == "length") {
      s.length_scale = parse_number(l.tokens[1], s.path, l.number, "units length");
      if (!(s.length_scale > 0)) throw Error(where(s.path, l.number) + "units length must be > 0");
    } else if (key == "angle") {
      const std::string a = lower(l.tokens[1]);
      if (a == "deg" || a == "degree" || a == "degrees") s.degrees = true;
      else if (a == "rad" || a == "radian" || a == "radians") s.degrees = false;
      else throw Error(where(s.path, l.number) + "units angle must be deg or rad, got '" + l.tokens[1] + "'");
    }
  }
}

void parse_root(const std::vector<Line>& lines, size_t& i, AsfSkeleton& s, double to_rad) {
  bool have_order = false;
  for (; i < lines.size() && !is_section(lines[i]); ++i) {
    const Line& l = lines[i];
    const std::string key = lower(l.tokens[0]);
    if (key == "order") {
      s.root_order.clear();
      for (size_t k = 1; k < l.tokens.size(); ++k) s.root_order.push_back(parse_dof(l.tokens[k], s.path, l.number));
      have_order = true;
    } else if (key == "axis") {
      if (l.tokens.size() < 2) throw Error(where(s.path, l.number) + "root axis needs an order");
      s.root_axis_order = parse_axis_order(l.tokens[1], s.path, l.number);
    } else if (key == "position") {
      s.root_position = parse_vec3(l, 1, s.path, "root position");
    } else if (key == "orientation") {
      s.root_orientation = parse_vec3(l, 1, s.path, "root orientation") * to_rad;
    }
  }
  if (!have_order) s.root_order = {ASF_DOF_TX, ASF_DOF_TY, ASF_DOF_TZ, ASF_DOF_RX, ASF_DOF_RY, ASF_DOF_RZ};
}

void parse_bonedata(const std::vector<Line>& lines, size_t& i, AsfSkeleton& s, double to_rad) {
  for (; i < lines.size() && !is_section(lines[i]); ++i) {
    const Line& begin = lines[i];
    if (lower(begin.tokens[0]) != "begin")
      throw Error(where(s.path, begin.number) + "expected 'begin' in :bonedata, got '" + begin.tokens[0] + "'");
    AsfBone bone;
    bool have_name = false, have_direction = false, have_length = false, ended = false;
    for (++i; i < lines.size(); ++i) {
      const Line& l = lines[i];
      if (is_section(l)) break;
      const std::string key = lower(l.tokens[0]);
      if (key == "end") { ended = true; break; }
      if (key == "id") {
        if (l.tokens.size() < 2) throw Error(where(s.path, l.number) + "id needs a value");
        const double id = parse_number(l.tokens[1], s.path, l.number, "bone id");
        // Cast only what fits an int (fuzzing found 1.1e25: undefined behaviour).
        if (!(std::abs(id) <= 1e6) || id != std::floor(id))
          throw Error(where(s.path, l.number) + "bone id must be a whole number in [-1000000, 1000000]");
        bone.id = static_cast<int>(id);
      } else if (key == "name") {
        if (l.tokens.size() < 2) throw Error(where(s.path, l.number) + "name needs a value");
        bone.name = l.tokens[1];
        have_name = true;
      } else if (key == "direction") {
        bone.direction = parse_vec3(l, 1, s.path, "bone direction");
        have_direction = true;
      } else if (key == "length") {
        if (l.tokens.size() < 2) throw Error(where(s.path, l.number) + "length needs a value");
        bone.length = parse_number(l.tokens[1], s.path, l.number, "bone length");
        if (bone.length < 0) throw Error(where(s.path, l.number) + "bone length must be >= 0");
        have_length = true;
      } else if (key == "axis") {
        bone.axis = parse_vec3(l, 1, s.path, "bone axis") * to_rad;
        if (l.tokens.size() >= 5) bone.axis_order = parse_axis_order(l.tokens[4], s.path, l.number);
      } else if (key == "dof") {
        for (size_t k = 1; k < l.tokens.size(); ++k) bone.dofs.push_back(parse_dof(l.tokens[k], s.path, l.number));
      } else if (key == "limits" || key[0] == '(') {
        // "limits (a b)" then one "(a b)" line per further dof; "(a" "b)" are the tokens.
        std::string joined;
        for (size_t k = (key == "limits" ? 1 : 0); k < l.tokens.size(); ++k) joined += l.tokens[k] + " ";
        for (char& c : joined) if (c == '(' || c == ')') c = ' ';
        std::istringstream ls(joined);
        std::string a, b;
        if (!(ls >> a >> b)) throw Error(where(s.path, l.number) + "limits need two numbers");
        bone.limits.emplace_back(parse_number(a, s.path, l.number, "limit", true),
                                 parse_number(b, s.path, l.number, "limit", true));
      }
      // Other keys (bodymass, cofmass, ...) do not affect the kinematics.
    }
    if (!ended) throw Error(where(s.path, begin.number) + "bone block without 'end' (truncated :bonedata?)");
    if (!have_name) throw Error(where(s.path, begin.number) + "bone without a name");
    if (!have_direction || !have_length)
      throw Error(where(s.path, begin.number) + "bone '" + bone.name + "' needs direction and length");
    const double n = bone.direction.norm();
    if (n < 1e-12) {
      if (bone.length > 0) throw Error(where(s.path, begin.number) + "bone '" + bone.name + "' has a zero direction");
    } else {
      bone.direction /= n;
    }
    if (!bone.limits.empty() && bone.limits.size() != bone.dofs.size())
      throw Error(where(s.path, begin.number) + "bone '" + bone.name + "' has " + std::to_string(bone.dofs.size()) +
                  " dofs but " + std::to_string(bone.limits.size()) + " limits");
    if (s.bone_index(bone.name) >= 0 || lower(bone.name) == "root")
      throw Error(where(s.path, begin.number) + "duplicate bone name '" + bone.name + "'");
    s.bones.push_back(std::move(bone));  // i is at 'end'; the loop's ++i moves past it
  }
}

void parse_hierarchy(const std::vector<Line>& lines, size_t& i, AsfSkeleton& s) {
  std::vector<bool> assigned(s.bones.size(), false);
  bool began = false, ended = false;
  for (; i < lines.size() && !is_section(lines[i]); ++i) {
    const Line& l = lines[i];
    const std::string key = lower(l.tokens[0]);
    if (key == "begin") { began = true; continue; }
    if (key == "end") { ended = true; ++i; break; }
    if (!began) throw Error(where(s.path, l.number) + "expected 'begin' in :hierarchy");
    int parent = -1;
    if (lower(l.tokens[0]) != "root") {
      parent = s.bone_index(l.tokens[0]);
      if (parent < 0) throw Error(where(s.path, l.number) + "unknown bone '" + l.tokens[0] + "' in :hierarchy");
    }
    for (size_t k = 1; k < l.tokens.size(); ++k) {
      const int child = s.bone_index(l.tokens[k]);
      if (child < 0) throw Error(where(s.path, l.number) + "unknown bone '" + l.tokens[k] + "' in :hierarchy");
      if (assigned[child]) throw Error(where(s.path, l.number) + "bone '" + l.tokens[k] + "' has two parents");
      assigned[child] = true;
      s.bones[child].parent = parent;
    }
  }
  if (!began || !ended) throw Error(s.path + ": :hierarchy is not closed by 'end' (truncated file?)");
  for (size_t b = 0; b < s.bones.size(); ++b)
    if (!assigned[b]) throw Error(s.path + ": bone '" + s.bones[b].name + "' is not in :hierarchy");
  // Parents-first order; a bone never reached from the root is part of a cycle.
  std::vector<int> state(s.bones.size(), 0);  // 0 unvisited, 1 placed
  s.order.clear();
  bool progress = true;
  while (s.order.size() < s.bones.size() && progress) {
    progress = false;
    for (size_t b = 0; b < s.bones.size(); ++b) {
      if (state[b]) continue;
      const int p = s.bones[b].parent;
      if (p < 0 || state[p]) {
        state[b] = 1;
        s.order.push_back(static_cast<int>(b));
        progress = true;
      }
    }
  }
  if (s.order.size() < s.bones.size()) throw Error(s.path + ": :hierarchy has a cycle");
}

// --- kinematics ---

struct BoneFrames {
  std::vector<Mat3> C, C_inv;
};

BoneFrames bone_frames(const AsfSkeleton& s) {
  BoneFrames f;
  for (const AsfBone& b : s.bones) {
    f.C.push_back(ordered_rotation(b.axis_order, b.axis));
    f.C_inv.push_back(f.C.back().transpose());
  }
  return f;
}

// Rotation and translation from dof values in declaration order (angles in radians).
void dof_transform(const std::vector<AsfDof>& dofs, const double* values, Mat3& R, Vec3& t, double& dl) {
  R.setIdentity();
  t.setZero();
  dl = 0.0;
  for (size_t k = 0; k < dofs.size(); ++k) {
    switch (dofs[k]) {
      case ASF_DOF_RX: R = Eigen::AngleAxisd(values[k], Vec3::UnitX()).toRotationMatrix() * R; break;
      case ASF_DOF_RY: R = Eigen::AngleAxisd(values[k], Vec3::UnitY()).toRotationMatrix() * R; break;
      case ASF_DOF_RZ: R = Eigen::AngleAxisd(values[k], Vec3::UnitZ()).toRotationMatrix() * R; break;
      case ASF_DOF_TX: t.x() = values[k]; break;
      case ASF_DOF_TY: t.y() = values[k]; break;
      case ASF_DOF_TZ: t.z() = values[k]; break;
      case ASF_DOF_L: dl = values[k]; break;
    }
  }
}

bool is_rotation(AsfDof d) { return d == ASF_DOF_RX || d == ASF_DOF_RY || d == ASF_DOF_RZ; }

SourceSkeleton source_skeleton(const AsfSkeleton& s) {
  SourceSkeleton k;
  k.names.push_back("root");
  k.parents.push_back(-1);
  for (const AsfBone& b : s.bones) {
    k.names.push_back(b.name);
    k.parents.push_back(b.parent + 1);
  }
  return k;
}

// One frame of values (root: root_order values; bone b: its dofs), angles already radians,
// translations in file units -> joint positions in metres appended to `out`.
void pose_frame(const AsfSkeleton& s, const BoneFrames& f, const std::vector<double>& root_values,
                const std::vector<std::vector<double>>& bone_values, std::vector<Vec3>& out) {
  const double m = s.metres_per_unit();
  Mat3 M;
  Vec3 t;
  double dl;
  dof_transform(s.root_order, root_values.data(), M, t, dl);
  const Mat3 C_root = ordered_rotation(s.root_axis_order, s.root_orientation);
  const Mat3 W_root = C_root * M * C_root.transpose();
  bool root_translates = false;
  for (AsfDof d : s.root_order) root_translates |= !is_rotation(d) && d != ASF_DOF_L;
  const Vec3 root_pos = (root_translates ? t : s.root_position) * m;

  const size_t base = out.size();
  out.resize(base + 1 + s.bones.size());
  out[base] = root_pos;
  std::vector<Mat3> W(s.bones.size());
  for (int b : s.order) {
    const AsfBone& bone = s.bones[b];
    const int p = bone.parent;
    const Mat3& W_parent = p < 0 ? W_root : W[p];
    const Vec3& start = p < 0 ? root_pos : out[base + 1 + p];
    dof_transform(bone.dofs, bone_values[b].data(), M, t, dl);
    W[b] = W_parent * f.C[b] * M * f.C_inv[b];
    out[base + 1 + b] = start + W[b] * bone.direction * ((bone.length + dl) * m) + W_parent * f.C[b] * t * m;
  }
}

}  // namespace

int AsfSkeleton::bone_index(const std::string& name) const {
  for (size_t i = 0; i < bones.size(); ++i)
    if (bones[i].name == name) return static_cast<int>(i);
  return -1;
}

AsfSkeleton read_asf(const std::string& asf_path) {
  const std::string text = read_whole_file(asf_path, "ASF");
  const std::vector<Line> lines = tokenise(text, false);
  AsfSkeleton s;
  s.path = asf_path;
  if (lines.empty()) throw Error(asf_path + ": empty ASF file");
  // :units comes before the angles that depend on it in every file we know; read it first anyway.
  for (size_t i = 0; i < lines.size(); ++i) {
    if (lower(lines[i].tokens[0]) == ":units") {
      size_t j = i + 1;
      parse_units(lines, j, s);
      break;
    }
  }
  const double to_rad = s.degrees ? kPi / 180.0 : 1.0;
  bool have_root = false, have_bones = false, have_hierarchy = false;
  size_t i = 0;
  while (i < lines.size()) {
    const Line& l = lines[i];
    if (!is_section(l)) {
      if (i == 0) throw Error(where(asf_path, l.number) + "not an ASF file (expected a ':' keyword, got '" + l.tokens[0] + "')");
      throw Error(where(asf_path, l.number) + "unexpected '" + l.tokens[0] + "' outside a section");
    }
    const std::string key = lower(l.tokens[0]);
    ++i;
    if (key == ":root") { parse_root(lines, i, s, to_rad); have_root = true; }
    else if (key == ":bonedata") { parse_bonedata(lines, i, s, to_rad); have_bones = true; }
    else if (key == ":hierarchy") {
      if (!have_bones) throw Error(where(asf_path, l.number) + ":hierarchy before :bonedata");
      parse_hierarchy(lines, i, s);
      have_hierarchy = true;
    } else {
      // :version, :name, :units (read above), :documentation, ... : skip their lines.
      while (i < lines.size() && !is_section(lines[i])) ++i;
    }
  }
  if (!have_root) throw Error(asf_path + ": missing :root section");
  if (!have_bones || s.bones.empty()) throw Error(asf_path + ": missing or empty :bonedata section");
  if (!have_hierarchy) throw Error(asf_path + ": missing :hierarchy section");
  return s;
}

SourceMotion read_amc(const AsfSkeleton& s, const std::string& amc_path, double fps) {
  check(fps > 0 && std::isfinite(fps), "read_amc: fps must be > 0 for '" + amc_path + "'");
  const std::string text = read_whole_file(amc_path, "AMC");
  const std::vector<Line> lines = tokenise(text, false);
  bool degrees = s.degrees;
  const BoneFrames frames_of_bones = bone_frames(s);
  std::map<std::string, int> bone_by_name;
  for (size_t b = 0; b < s.bones.size(); ++b) bone_by_name[s.bones[b].name] = static_cast<int>(b);

  SourceMotion out;
  out.path = amc_path;
  out.skeleton = source_skeleton(s);
  out.fps = fps;

  // Every frame must set every bone that has dofs (HDM05/CMU files are :FULLY-SPECIFIED).
  std::vector<double> root_raw(s.root_order.size(), 0.0);
  std::vector<std::vector<double>> bone_raw(s.bones.size());
  for (size_t b = 0; b < s.bones.size(); ++b) bone_raw[b].assign(s.bones[b].dofs.size(), 0.0);
  std::vector<int> seen(s.bones.size() + 1, 0);  // last frame (1-based count) a bone was set in; 0 = root

  auto to_radians = [&](const std::vector<AsfDof>& dofs, std::vector<double> v) {
    if (degrees)
      for (size_t k = 0; k < dofs.size(); ++k)
        if (is_rotation(dofs[k])) v[k] *= kPi / 180.0;
    return v;
  };
  int frame_count = 0;   // frame headers read so far
  int frame_number = 0;  // current frame id as written in the file
  int frame_line = 0;
  auto emit = [&]() {
    for (size_t slot = 0; slot < seen.size(); ++slot) {
      const bool has_values = slot == 0 ? !s.root_order.empty() : !s.bones[slot - 1].dofs.empty();
      if (has_values && seen[slot] != frame_count)
        throw Error(where(amc_path, frame_line) + "frame " + std::to_string(frame_number) + " lacks bone '" +
                    (slot == 0 ? std::string("root") : s.bones[slot - 1].name) + "' (truncated file?)");
    }
    std::vector<std::vector<double>> bone_rad(s.bones.size());
    for (size_t b = 0; b < s.bones.size(); ++b) bone_rad[b] = to_radians(s.bones[b].dofs, bone_raw[b]);
    pose_frame(s, frames_of_bones, to_radians(s.root_order, root_raw), bone_rad, out.positions);
    ++out.frames;
  };

  for (const Line& l : lines) {
    const std::string& first = l.tokens[0];
    if (first[0] == ':') {
      const std::string key = lower(first);
      if (frame_count > 0) throw Error(where(amc_path, l.number) + "keyword '" + first + "' after the first frame");
      if (key == ":degrees") degrees = true;
      else if (key == ":radians") degrees = false;
      continue;  // :FULLY-SPECIFIED and others
    }
    if (std::isdigit(static_cast<unsigned char>(first[0]))) {
      if (l.tokens.size() != 1) throw Error(where(amc_path, l.number) + "expected a frame number alone, got '" + first + " ...'");
      char* end = nullptr;
      errno = 0;
      const long n = std::strtol(first.c_str(), &end, 10);
      if (*end != '\0' || errno == ERANGE || n > 1000000000L)
        throw Error(where(amc_path, l.number) + "bad frame number '" + first + "'");
      if (frame_count > 0) {
        if (n != frame_number + 1)
          throw Error(where(amc_path, l.number) + "frame " + first + " follows frame " + std::to_string(frame_number) +
                      " (frames must be consecutive)");
        emit();
      }
      ++frame_count;
      frame_number = static_cast<int>(n);
      frame_line = l.number;
      continue;
    }
    if (frame_count == 0) throw Error(where(amc_path, l.number) + "bone values '" + first + "' before the first frame number");
    const bool is_root = lower(first) == "root";
    int b = -1;
    if (!is_root) {
      auto it = bone_by_name.find(first);
      if (it == bone_by_name.end())
        throw Error(where(amc_path, l.number) + "unknown bone '" + first + "' (not in " + s.path + ")");
      b = it->second;
    }
    const size_t slot = static_cast<size_t>(b + 1);
    if (seen[slot] == frame_count)
      throw Error(where(amc_path, l.number) + "bone '" + first + "' appears twice in frame " + std::to_string(frame_number));
    seen[slot] = frame_count;
    std::vector<double>& values = is_root ? root_raw : bone_raw[b];
    if (l.tokens.size() - 1 != values.size())
      throw Error(where(amc_path, l.number) + "bone '" + first + "' needs " + std::to_string(values.size()) +
                  " values, got " + std::to_string(l.tokens.size() - 1));
    for (size_t k = 0; k < values.size(); ++k)
      values[k] = parse_number(l.tokens[k + 1], amc_path, l.number, "bone '" + first + "'");
  }
  if (frame_count == 0) throw Error(amc_path + ": no frames in AMC file");
  emit();  // the last frame; a file truncated mid-frame fails the completeness check
  return out;
}

SourceMotion read_asf_amc(const std::string& asf_path, const std::string& amc_path, double fps) {
  return read_amc(read_asf(asf_path), amc_path, fps);
}

SourceMotion asf_rest_pose(const AsfSkeleton& s, double fps) {
  SourceMotion out;
  out.path = s.path;
  out.skeleton = source_skeleton(s);
  out.fps = fps;
  std::vector<double> root(s.root_order.size(), 0.0);
  for (size_t k = 0; k < s.root_order.size(); ++k) {
    const AsfDof d = s.root_order[k];
    if (d == ASF_DOF_TX) root[k] = s.root_position.x();
    if (d == ASF_DOF_TY) root[k] = s.root_position.y();
    if (d == ASF_DOF_TZ) root[k] = s.root_position.z();
  }
  std::vector<std::vector<double>> bones(s.bones.size());
  for (size_t b = 0; b < s.bones.size(); ++b) bones[b].assign(s.bones[b].dofs.size(), 0.0);
  pose_frame(s, bone_frames(s), root, bones, out.positions);
  out.frames = 1;
  return out;
}

}  // namespace sinc
