// The .sincchar character format (sinc/io_character.h).
#include "sinc/io_character.h"

#include <cstring>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "sinc/error.h"
#include "sinc/file_write.h"
#include "sinc/paths.h"
#include "zip.h"

namespace sinc {
namespace {

constexpr char kMagic[8] = {'S', 'I', 'N', 'C', 'C', 'H', 'R', '1'};
constexpr int kFormatVersion = 1;

template <typename T>
void append(std::string& out, const std::vector<T>& v) {
  out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

void append_u32(std::string& out, uint32_t x) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((x >> (8 * k)) & 0xff));
}

uint32_t u32_at(const std::string& bytes, size_t at) {
  uint32_t x = 0;
  for (int k = 0; k < 4; ++k) x |= static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + k])) << (8 * k);
  return x;
}

// Reads `count` elements at `at`, advancing it; throws naming the array when the file ends.
template <typename T>
std::vector<T> take(const std::string& bytes, size_t& at, size_t end, size_t count, const std::string& where,
                    const char* what) {
  check(count <= (end - at) / sizeof(T), where + ": truncated (the " + what + " array runs past the end)");
  std::vector<T> v(count);
  std::memcpy(v.data(), bytes.data() + at, count * sizeof(T));
  at += count * sizeof(T);
  return v;
}

Vec3 vec3(const nlohmann::json& j) { return Vec3(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()); }
nlohmann::json json_of(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  check(static_cast<bool>(in), path + ": cannot open character file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

void write_character(const Character& c, const std::string& path) {
  validate_character(c, path);
  nlohmann::ordered_json bones = nlohmann::ordered_json::array(), materials = nlohmann::ordered_json::array();
  for (const RigBone& b : c.rig.bones) {
    nlohmann::ordered_json rest = nlohmann::ordered_json::array();
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) rest.push_back(b.rest(r, k));
    bones.push_back({{"name", b.name}, {"parent", b.parent}, {"head", json_of(b.head)}, {"tail", json_of(b.tail)},
                     {"rest", rest}});
  }
  for (const CharacterMaterial& m : c.materials)
    materials.push_back({{"name", m.name}, {"colour", {m.colour[0], m.colour[1], m.colour[2], m.colour[3]}}});
  const nlohmann::ordered_json header = {
      {"format", kFormatVersion}, {"name", c.name}, {"source", c.source}, {"licence", c.licence},
      {"vertices", c.vertex_count()}, {"triangles", c.triangle_count()}, {"bones", bones}, {"materials", materials}};
  const std::string text = header.dump();
  std::string out(kMagic, sizeof kMagic);
  append_u32(out, static_cast<uint32_t>(text.size()));
  out += text;
  append(out, c.vertices);
  append(out, c.triangles);
  append(out, c.triangle_material);
  append(out, c.skin_bones);
  append(out, c.skin_weights);
  append_u32(out, zip::crc32_of(out));
  write_file_atomically(path, out);
}

Character read_character(const std::string& path) {
  const std::string bytes = read_bytes(path);
  check(bytes.size() >= sizeof kMagic + 8 && std::memcmp(bytes.data(), kMagic, sizeof kMagic) == 0,
        path + ": not a SINC character file (no SINCCHR1 magic)");
  const size_t end = bytes.size() - 4;
  check(zip::crc32_of(bytes.substr(0, end)) == u32_at(bytes, end), path + ": corrupt or truncated (CRC-32 mismatch)");
  const uint32_t header_bytes = u32_at(bytes, sizeof kMagic);
  size_t at = sizeof kMagic + 4;
  check(header_bytes <= end - at, path + ": truncated header");
  Character c;
  size_t V = 0, F = 0;
  try {
    const nlohmann::json h = nlohmann::json::parse(bytes.substr(at, header_bytes));
    check(h.at("format").get<int>() == kFormatVersion,
          path + ": character format " + std::to_string(h.at("format").get<int>()) + ", this build reads " +
              std::to_string(kFormatVersion));
    c.name = h.at("name").get<std::string>();
    c.source = h.at("source").get<std::string>();
    c.licence = h.at("licence").get<std::string>();
    V = h.at("vertices").get<size_t>();
    F = h.at("triangles").get<size_t>();
    check(V <= (1u << 26) && F <= (1u << 26), path + ": absurd vertex or triangle count");
    for (const auto& b : h.at("bones")) {
      RigBone bone;
      bone.name = b.at("name").get<std::string>();
      bone.parent = b.at("parent").get<int>();
      bone.head = vec3(b.at("head"));
      bone.tail = vec3(b.at("tail"));
      const auto& r = b.at("rest");
      check(r.size() == 9, path + ": bone '" + bone.name + "': rest frame needs 9 numbers");
      for (int k = 0; k < 9; ++k) bone.rest(k / 3, k % 3) = r.at(k).get<double>();
      c.rig.bones.push_back(bone);
    }
    for (const auto& m : h.at("materials")) {
      CharacterMaterial mat;
      mat.name = m.at("name").get<std::string>();
      for (int k = 0; k < 4; ++k) mat.colour[k] = m.at("colour").at(k).get<float>();
      c.materials.push_back(mat);
    }
  } catch (const nlohmann::json::exception& e) {
    throw Error(path + ": bad character header (" + e.what() + ")");
  }
  at += header_bytes;
  c.vertices = take<float>(bytes, at, end, V * 3, path, "vertex");
  c.triangles = take<uint32_t>(bytes, at, end, F * 3, path, "triangle");
  c.triangle_material = take<uint8_t>(bytes, at, end, F, path, "triangle material");
  c.skin_bones = take<uint16_t>(bytes, at, end, V * kSkinInfluences, path, "skin bone");
  c.skin_weights = take<float>(bytes, at, end, V * kSkinInfluences, path, "skin weight");
  check(at == end, path + ": " + std::to_string(end - at) + " unexpected bytes after the arrays");
  validate_character(c, path);
  return c;
}

std::string default_character_path() { return models_dir() + "/characters/mannequin.sincchar"; }

}  // namespace sinc
