// .npy parsing/writing, .npz archives (zip.h) and the Motion <-> AMASS mapping.
#include "sinc/io_npz.h"

#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>

#include "sinc/error.h"
#include "zip.h"

namespace sinc {
namespace {

const char kMagic[] = "\x93NUMPY";

// Skips spaces; returns the position of the value after "'key':" in a header dict.
size_t find_value(const std::string& h, const std::string& key, const std::string& where) {
  size_t at = h.find("'" + key + "'");
  if (at == std::string::npos) at = h.find("\"" + key + "\"");
  if (at == std::string::npos) throw Error(where + ": .npy header lacks '" + key + "'");
  at = h.find(':', at + key.size() + 2);
  if (at == std::string::npos) throw Error(where + ": malformed .npy header near '" + key + "'");
  ++at;
  while (at < h.size() && h[at] == ' ') ++at;
  return at;
}

struct Dtype {
  char kind = 'f';  // f, i, u, b
  int size = 8;
  bool big_endian = false;
};

// Parses "<f8", "|u1", ">i4", ... ; `supported` false for strings, objects, structs.
bool parse_descr(const std::string& d, Dtype& t) {
  if (d.size() < 3) return false;
  const char order = d[0];
  if (order != '<' && order != '>' && order != '|' && order != '=') return false;
  t.big_endian = order == '>';
  t.kind = d[1];
  const std::string digits = d.substr(2);
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) return false;
  t.size = std::stoi(digits);
  switch (t.kind) {
    case 'f': return t.size == 4 || t.size == 8;
    case 'i': case 'u': return t.size == 1 || t.size == 2 || t.size == 4 || t.size == 8;
    case 'b': return t.size == 1;
    default: return false;
  }
}

double element(const char* p, const Dtype& t) {
  unsigned char buf[8];
  std::memcpy(buf, p, t.size);
  if (t.big_endian)
    for (int i = 0; i < t.size / 2; ++i) std::swap(buf[i], buf[t.size - 1 - i]);
  switch (t.kind) {
    case 'f': {
      if (t.size == 4) { float f; std::memcpy(&f, buf, 4); return f; }
      double d; std::memcpy(&d, buf, 8); return d;
    }
    case 'i': {
      if (t.size == 1) { int8_t v; std::memcpy(&v, buf, 1); return v; }
      if (t.size == 2) { int16_t v; std::memcpy(&v, buf, 2); return v; }
      if (t.size == 4) { int32_t v; std::memcpy(&v, buf, 4); return v; }
      int64_t v; std::memcpy(&v, buf, 8); return static_cast<double>(v);
    }
    case 'u': {
      if (t.size == 1) return buf[0];
      if (t.size == 2) { uint16_t v; std::memcpy(&v, buf, 2); return v; }
      if (t.size == 4) { uint32_t v; std::memcpy(&v, buf, 4); return v; }
      uint64_t v; std::memcpy(&v, buf, 8); return static_cast<double>(v);
    }
    default: return buf[0] != 0 ? 1.0 : 0.0;  // 'b'
  }
}

// Reorders Fortran-order data (first index fastest) to C order.
std::vector<double> fortran_to_c(const std::vector<double>& f, const std::vector<size_t>& shape) {
  std::vector<double> c(f.size());
  const size_t n = shape.size();
  std::vector<size_t> index(n, 0);
  for (size_t k = 0; k < c.size(); ++k) {  // k walks C order; compute the Fortran offset
    size_t off = 0, stride = 1;
    for (size_t d = 0; d < n; ++d) { off += index[d] * stride; stride *= shape[d]; }
    c[k] = f[off];
    for (size_t d = n; d-- > 0;) {
      if (++index[d] < shape[d]) break;
      index[d] = 0;
    }
  }
  return c;
}

struct ParsedMember {
  bool supported = false;
  std::string why;  // when unsupported
  NpyArray array;
};

ParsedMember parse_npy(const std::string& b, const std::string& where) {
  if (b.size() < 10 || b.compare(0, 6, kMagic, 6) != 0) throw Error(where + ": not an .npy array (bad magic)");
  const int major = static_cast<unsigned char>(b[6]);
  size_t header_len, header_at;
  if (major == 1) {
    header_len = static_cast<unsigned char>(b[8]) | (static_cast<unsigned char>(b[9]) << 8);
    header_at = 10;
  } else if (major == 2 || major == 3) {
    if (b.size() < 12) throw Error(where + ": truncated .npy header");
    header_len = 0;
    for (int i = 3; i >= 0; --i) header_len = (header_len << 8) | static_cast<unsigned char>(b[8 + i]);
    header_at = 12;
  } else {
    throw Error(where + ": unsupported .npy version " + std::to_string(major));
  }
  if (header_at + header_len > b.size()) throw Error(where + ": truncated .npy header");
  const std::string h = b.substr(header_at, header_len);

  ParsedMember out;
  size_t at = find_value(h, "descr", where);
  if (at >= h.size() || (h[at] != '\'' && h[at] != '"')) {
    out.why = "structured dtype";
    return out;
  }
  const size_t close = h.find(h[at], at + 1);
  if (close == std::string::npos) throw Error(where + ": malformed descr in .npy header");
  const std::string descr = h.substr(at + 1, close - at - 1);
  Dtype t;
  if (!parse_descr(descr, t)) {
    out.why = "dtype '" + descr + "' is not numeric";
    return out;
  }
  at = find_value(h, "fortran_order", where);
  bool fortran;
  if (h.compare(at, 4, "True") == 0) fortran = true;
  else if (h.compare(at, 5, "False") == 0) fortran = false;
  else throw Error(where + ": malformed fortran_order in .npy header");
  at = find_value(h, "shape", where);
  if (at >= h.size() || h[at] != '(') throw Error(where + ": malformed shape in .npy header");
  const size_t shape_end = h.find(')', at);
  if (shape_end == std::string::npos) throw Error(where + ": malformed shape in .npy header");
  size_t count = 1;
  for (size_t p = at + 1; p < shape_end;) {
    while (p < shape_end && (h[p] == ' ' || h[p] == ',')) ++p;
    if (p >= shape_end) break;
    size_t q = p;
    while (q < shape_end && std::isdigit(static_cast<unsigned char>(h[q]))) ++q;
    if (q == p || q - p > 12) throw Error(where + ": malformed shape in .npy header");
    const size_t dim = std::stoull(h.substr(p, q - p));
    if (dim != 0 && count > std::numeric_limits<size_t>::max() / 16 / dim)
      throw Error(where + ": .npy shape too large");
    count *= dim;
    out.array.shape.push_back(dim);
    p = q;
  }
  const size_t data_at = header_at + header_len;
  const size_t need = count * static_cast<size_t>(t.size);
  if (b.size() - data_at != need)
    throw Error(where + ": .npy data has " + std::to_string(b.size() - data_at) + " bytes, shape needs " +
                std::to_string(need) + (b.size() - data_at < need ? " (truncated)" : ""));
  out.array.data.resize(count);
  for (size_t k = 0; k < count; ++k) out.array.data[k] = element(b.data() + data_at + k * t.size, t);
  if (fortran && out.array.shape.size() > 1) out.array.data = fortran_to_c(out.array.data, out.array.shape);
  out.supported = true;
  return out;
}

std::string serialize_npy(const NpyArray& a, const std::string& name) {
  size_t count = 1;
  for (size_t d : a.shape) count *= d;
  check(count == a.data.size(), "npz_write: array '" + name + "' has " + std::to_string(a.data.size()) +
                                    " values but its shape holds " + std::to_string(count));
  std::string shape = "(";
  for (size_t i = 0; i < a.shape.size(); ++i) shape += std::to_string(a.shape[i]) + (a.shape.size() == 1 || i + 1 < a.shape.size() ? "," : "");
  // numpy writes "(3,)" for one dimension and "(2, 3)" for more; spaces do not matter to readers.
  shape += ")";
  std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': " + shape + ", }";
  const size_t unpadded = 10 + header.size() + 1;  // magic + version + length + dict + '\n'
  header.append((64 - unpadded % 64) % 64, ' ');
  header += '\n';
  std::string out(kMagic, 6);
  out.push_back('\x01');
  out.push_back('\x00');
  out.push_back(static_cast<char>(header.size() & 0xff));
  out.push_back(static_cast<char>(header.size() >> 8));
  out += header;
  const size_t at = out.size();
  out.resize(at + count * 8);
  std::memcpy(&out[at], a.data.data(), count * 8);  // x86/ARM little-endian doubles
  return out;
}

struct NpzContents {
  std::map<std::string, NpyArray> arrays;
  std::map<std::string, std::string> skipped;  // name -> why
};

NpzContents read_npz_contents(const std::string& path) {
  NpzContents c;
  for (const zip::Member& m : zip::read_file(path)) {
    if (m.name.size() < 4 || m.name.compare(m.name.size() - 4, 4, ".npy") != 0) continue;
    const std::string name = m.name.substr(0, m.name.size() - 4);
    ParsedMember p = parse_npy(m.data, path + ": member '" + name + "'");
    if (p.supported) c.arrays[name] = std::move(p.array);
    else c.skipped[name] = p.why;
  }
  return c;
}

const NpyArray& require(const NpzContents& c, const std::string& name, const std::string& path) {
  auto it = c.arrays.find(name);
  if (it != c.arrays.end()) return it->second;
  auto sk = c.skipped.find(name);
  if (sk != c.skipped.end()) throw Error(path + ": member '" + name + "' unusable: " + sk->second);
  std::string have;
  for (const auto& kv : c.arrays) have += (have.empty() ? "" : ", ") + kv.first;
  throw Error(path + ": missing '" + name + "' (members: " + (have.empty() ? "none" : have) + ")");
}

void require_finite(const NpyArray& a, const std::string& name, const std::string& path, size_t row_size) {
  for (size_t k = 0; k < a.data.size(); ++k)
    if (!std::isfinite(a.data[k]))
      throw Error(path + ": '" + name + "' has a non-finite value at frame " + std::to_string(k / row_size) +
                  ", column " + std::to_string(k % row_size));
}

}  // namespace

NpyArray npy_parse(const std::string& bytes, const std::string& where) {
  ParsedMember p = parse_npy(bytes, where);
  if (!p.supported) throw Error(where + ": " + p.why);
  return p.array;
}

std::string npy_serialize(const NpyArray& array) { return serialize_npy(array, "array"); }

std::map<std::string, NpyArray> npz_read(const std::string& path) { return read_npz_contents(path).arrays; }

void npz_write(const std::string& path, const std::map<std::string, NpyArray>& arrays) {
  std::vector<zip::Member> members;
  for (const auto& kv : arrays) members.push_back({kv.first + ".npy", serialize_npy(kv.second, kv.first)});
  zip::write_file(path, members);
}

Motion load_npz(const std::string& path) {
  const NpzContents c = read_npz_contents(path);
  const NpyArray& poses = require(c, "poses", path);
  const NpyArray& trans = require(c, "trans", path);
  const NpyArray* rate = nullptr;
  for (const char* key : {"mocap_framerate", "mocap_frame_rate"})
    if (c.arrays.count(key)) rate = &c.arrays.at(key);
  if (!rate) throw Error(path + ": missing 'mocap_framerate' (frame rate)");

  // poses: (T, C) with C = 3 * joints, or (T, J, 3).
  size_t T = 0, columns = 0;
  if (poses.shape.size() == 2) {
    T = poses.shape[0];
    columns = poses.shape[1];
  } else if (poses.shape.size() == 3 && poses.shape[2] == 3) {
    T = poses.shape[0];
    columns = poses.shape[1] * 3;
  } else {
    throw Error(path + ": 'poses' must have shape (T, 66+) or (T, J, 3)");
  }
  if (columns < 66 || columns % 3 != 0)
    throw Error(path + ": 'poses' has " + std::to_string(columns) + " columns; need at least 66 (22 joints x 3)");
  if (T == 0) throw Error(path + ": 'poses' has no frames");
  if (trans.shape.size() != 2 || trans.shape[1] != 3) throw Error(path + ": 'trans' must have shape (T, 3)");
  if (trans.shape[0] != T)
    throw Error(path + ": 'poses' has " + std::to_string(T) + " frames but 'trans' has " + std::to_string(trans.shape[0]));
  if (rate->data.size() != 1) throw Error(path + ": 'mocap_framerate' must be a scalar");
  const double fps = rate->data[0];
  if (!(fps > 0) || !std::isfinite(fps)) throw Error(path + ": 'mocap_framerate' must be > 0, got " + std::to_string(fps));

  // 72 columns = SMPL's 24 joints (with the hand joints); SMPL-H (156) hands are not SMPL's: keep 22.
  const int joints = columns == 72 ? 24 : 22;
  Motion m(static_cast<int>(T), fps, joints);
  for (size_t t = 0; t < T; ++t)
    for (int k = 0; k < joints * 3; ++k) m.poses[t * joints * 3 + k] = poses.data[t * columns + k];
  m.trans = trans.data;
  NpyArray used_poses{{T, static_cast<size_t>(joints * 3)}, m.poses};
  require_finite(used_poses, "poses", path, joints * 3);
  require_finite(trans, "trans", path, 3);
  m.validate(path);
  return m;
}

void save_npz(const Motion& m, const std::string& path) {
  m.validate("save_npz('" + path + "')");
  const size_t T = static_cast<size_t>(m.frames());
  std::map<std::string, NpyArray> arrays;
  arrays["poses"] = NpyArray{{T, static_cast<size_t>(m.num_joints * 3)}, m.poses};
  arrays["trans"] = NpyArray{{T, 3}, m.trans};
  arrays["mocap_framerate"] = NpyArray{{}, {m.fps}};
  npz_write(path, arrays);
}

}  // namespace sinc
