// Binary dataset file. Layout (little-endian):
//   "SINCDATA" | u32 version | u64 payload bytes | u32 crc32(payload) | payload
//   payload = f64 fps | u32 clips | clip*
//   clip    = str id, dataset, source, split, content, style | u32 n | str text * n
//             | u8 parts | f64 motion fps | u32 joints | u32 frames
//             | f32 poses[frames*joints*3] | f32 trans[frames*3]
//   str     = u32 length | bytes
// float32 keeps the file compact (rotations and metres need no more); the CRC catches
// corruption that still parses, the bounds checks catch truncation.
#include "sinc/dataset.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "io/zip.h"
#include "sinc/error.h"
#include "sinc/file_write.h"

namespace sinc {
namespace {

constexpr char kMagic[8] = {'S', 'I', 'N', 'C', 'D', 'A', 'T', 'A'};
constexpr uint32_t kVersion = 1;
constexpr size_t kHeaderBytes = 8 + 4 + 8 + 4;
constexpr uint32_t kMaxJoints = 64;
constexpr uint32_t kMaxTexts = 10000;

class Writer {
 public:
  std::string bytes;
  template <class T>
  void pod(T v) {
    bytes.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void str(const std::string& s) {
    check(s.size() < std::numeric_limits<uint32_t>::max(), "dataset_save: string too long");
    pod<uint32_t>(static_cast<uint32_t>(s.size()));
    bytes += s;
  }
  void floats(const std::vector<double>& v) {
    size_t at = bytes.size();
    bytes.resize(at + v.size() * sizeof(float));
    char* out = &bytes[at];
    for (double x : v) {
      float f = static_cast<float>(x);
      std::memcpy(out, &f, sizeof f);
      out += sizeof f;
    }
  }
};

class Reader {
 public:
  Reader(const std::string& path, const char* data, size_t size) : path_(path), data_(data), size_(size) {}
  template <class T>
  T pod(const char* field) {
    need(sizeof(T), field);
    T v;
    std::memcpy(&v, data_ + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string str(const char* field) {
    uint32_t n = pod<uint32_t>(field);
    need(n, field);
    std::string s(data_ + pos_, n);
    pos_ += n;
    return s;
  }
  std::vector<double> floats(size_t count, const char* field) {
    check(count <= (size_ - pos_) / sizeof(float), where(field) + ": needs " + std::to_string(count) +
                                                       " floats but only " + std::to_string(size_ - pos_) +
                                                       " bytes are left (truncated or corrupt file)");
    std::vector<double> v(count);
    for (size_t i = 0; i < count; ++i) {
      float f;
      std::memcpy(&f, data_ + pos_ + i * sizeof(float), sizeof f);
      check(std::isfinite(f), where(field) + ": value " + std::to_string(i) + " is not finite");
      v[i] = f;
    }
    pos_ += count * sizeof(float);
    return v;
  }
  size_t remaining() const { return size_ - pos_; }
  std::string where(const char* field) const {
    return path_ + ": clip " + std::to_string(clip) + " field '" + field + "' at byte " + std::to_string(pos_ + kHeaderBytes);
  }
  long clip = -1;

 private:
  void need(size_t n, const char* field) {
    check(n <= size_ - pos_, where(field) + ": needs " + std::to_string(n) + " bytes, " +
                                 std::to_string(size_ - pos_) + " left (truncated or corrupt file)");
  }
  std::string path_;
  const char* data_;
  size_t size_;
  size_t pos_ = 0;
};

bool valid_split_name(const std::string& s) { return s == "train" || s == "val" || s == "test"; }

}  // namespace

std::vector<const Clip*> Dataset::split(const std::string& name) const {
  check(valid_split_name(name) || name == "all",
        "Dataset::split: unknown split '" + name + "' (expected train, val, test or all)");
  std::vector<const Clip*> out;
  for (const Clip& c : clips)
    if (name == "all" || c.split == name) out.push_back(&c);
  return out;
}

void dataset_save(const Dataset& d, const std::string& path) {
  check(d.fps > 0 && std::isfinite(d.fps), "dataset_save: fps must be positive, got " + std::to_string(d.fps));
  Writer w;
  w.pod<double>(d.fps);
  w.pod<uint32_t>(static_cast<uint32_t>(d.clips.size()));
  for (size_t i = 0; i < d.clips.size(); ++i) {
    const Clip& c = d.clips[i];
    const std::string what = "dataset_save: clip " + std::to_string(i) + " ('" + c.id + "')";
    check(!c.id.empty(), what + ": empty id");
    check(valid_split_name(c.split), what + ": split must be train, val or test, got '" + c.split + "'");
    check(!c.texts.empty(), what + ": no texts");
    c.motion.validate(what);
    check(c.motion.num_joints > 0 && static_cast<uint32_t>(c.motion.num_joints) <= kMaxJoints,
          what + ": bad joint count");
    w.str(c.id);
    w.str(c.dataset);
    w.str(c.source);
    w.str(c.split);
    w.str(c.content);
    w.str(c.style);
    w.pod<uint32_t>(static_cast<uint32_t>(c.texts.size()));
    for (const std::string& t : c.texts) w.str(t);
    w.pod<uint8_t>(c.parts.bits);
    w.pod<double>(c.motion.fps);
    w.pod<uint32_t>(static_cast<uint32_t>(c.motion.num_joints));
    w.pod<uint32_t>(static_cast<uint32_t>(c.motion.frames()));
    w.floats(c.motion.poses);
    w.floats(c.motion.trans);
  }
  Writer header;
  header.bytes.append(kMagic, sizeof kMagic);
  header.pod<uint32_t>(kVersion);
  header.pod<uint64_t>(w.bytes.size());
  header.pod<uint32_t>(zip::crc32_of(w.bytes));

  write_file_atomically(path, header.bytes + w.bytes);
}

Dataset dataset_load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  check(in.good(), "dataset_load: cannot open '" + path + "'");
  std::string header(kHeaderBytes, '\0');
  in.read(&header[0], static_cast<std::streamsize>(kHeaderBytes));
  check(static_cast<size_t>(in.gcount()) == kHeaderBytes,
        path + ": file is " + std::to_string(in.gcount()) + " bytes, too short for a SINCDATA header");
  check(std::memcmp(header.data(), kMagic, sizeof kMagic) == 0, path + ": not a sinc dataset (magic 'SINCDATA' missing)");
  uint32_t version;
  uint64_t payload_bytes;
  uint32_t crc;
  std::memcpy(&version, header.data() + 8, 4);
  std::memcpy(&payload_bytes, header.data() + 12, 8);
  std::memcpy(&crc, header.data() + 20, 4);
  check(version == kVersion, path + ": dataset version " + std::to_string(version) + " is not supported (this build reads " +
                                 std::to_string(kVersion) + "); rebuild it with `sinc-data build`");

  in.seekg(0, std::ios::end);
  const auto file_size = static_cast<uint64_t>(in.tellg());
  check(file_size - kHeaderBytes == payload_bytes,
        path + ": header announces " + std::to_string(payload_bytes) + " payload bytes but the file holds " +
            std::to_string(file_size - kHeaderBytes) + " (truncated or corrupt file)");
  std::string payload(payload_bytes, '\0');
  in.seekg(static_cast<std::streamoff>(kHeaderBytes));
  in.read(&payload[0], static_cast<std::streamsize>(payload_bytes));
  check(static_cast<uint64_t>(in.gcount()) == payload_bytes, path + ": read error");
  check(zip::crc32_of(payload) == crc, path + ": checksum mismatch (corrupt file)");

  Reader r(path, payload.data(), payload.size());
  Dataset d;
  d.fps = r.pod<double>("fps");
  check(d.fps > 0 && d.fps < 10000, r.where("fps") + ": absurd value " + std::to_string(d.fps));
  uint32_t n = r.pod<uint32_t>("clip count");
  // Each clip needs at least ~50 bytes: a count larger than that allows is corruption.
  check(n <= r.remaining() / 40 + 1, r.where("clip count") + ": " + std::to_string(n) + " clips cannot fit in the file");
  d.clips.reserve(n);
  for (uint32_t i = 0; i < n; ++i) {
    r.clip = i;
    Clip c;
    c.id = r.str("id");
    c.dataset = r.str("dataset");
    c.source = r.str("source");
    c.split = r.str("split");
    check(valid_split_name(c.split), r.where("split") + ": '" + c.split + "' is not train, val or test");
    c.content = r.str("content");
    c.style = r.str("style");
    uint32_t texts = r.pod<uint32_t>("text count");
    check(texts >= 1 && texts <= kMaxTexts, r.where("text count") + ": " + std::to_string(texts) + " texts");
    for (uint32_t t = 0; t < texts; ++t) c.texts.push_back(r.str("text"));
    c.parts.bits = r.pod<uint8_t>("parts");
    check(c.parts.bits < (1u << kNumParts), r.where("parts") + ": bits beyond the six parts are set");
    double fps = r.pod<double>("motion fps");
    check(fps > 0 && fps < 10000, r.where("motion fps") + ": absurd value " + std::to_string(fps));
    uint32_t joints = r.pod<uint32_t>("joints");
    check(joints >= 1 && joints <= kMaxJoints, r.where("joints") + ": " + std::to_string(joints) + " joints");
    uint32_t frames = r.pod<uint32_t>("frames");
    check(frames >= 1, r.where("frames") + ": no frames");
    c.motion = Motion();
    c.motion.fps = fps;
    c.motion.num_joints = static_cast<int>(joints);
    c.motion.poses = r.floats(static_cast<size_t>(frames) * joints * 3, "poses");
    c.motion.trans = r.floats(static_cast<size_t>(frames) * 3, "trans");
    d.clips.push_back(std::move(c));
  }
  r.clip = -1;
  check(r.remaining() == 0, path + ": " + std::to_string(r.remaining()) + " unexpected bytes after the last clip");
  return d;
}

}  // namespace sinc
