// The model file format ("SINCMODL"), version 1, little-endian:
//   magic "SINCMODL" | u32 version | u64 header bytes | header text ("key value" lines:
//   the ModelConfig, word_vectors_name, word_vectors_checksum, tensor_count)
//   | tensor_count x { u32 name bytes | name | u32 ndim | i64 dims[ndim] | f32 data }
//   | u64 FNV-1a checksum of every byte before it | "SINCEND." .
// The normaliser is stored as the tensors "normalizer.mean" / "normalizer.std". The word
// vectors are not copied (they are ~130 MB); their store's name and content checksum are.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "model_impl.h"
#include "sinc/error.h"
#include "sinc/file_write.h"

namespace sinc {
namespace detail {

namespace {
constexpr char kMagic[8] = {'S', 'I', 'N', 'C', 'M', 'O', 'D', 'L'};
constexpr char kEndMagic[8] = {'S', 'I', 'N', 'C', 'E', 'N', 'D', '.'};
constexpr uint64_t kMaxTensors = 100000;

uint64_t fnv1a(const unsigned char* p, size_t n, uint64_t h = 1469598103934665603ull) {
  for (size_t i = 0; i < n; ++i) { h ^= p[i]; h *= 1099511628211ull; }
  return h;
}

template <typename T>
void put(std::string& out, T v) { out.append(reinterpret_cast<const char*>(&v), sizeof(T)); }

// Bounds-checked reader over the file bytes.
struct Reader {
  const std::string& bytes;
  const std::string& path;
  size_t pos = 0;
  void need(size_t n, const char* what) {
    if (n > bytes.size() - pos)
      throw Error(path + ": truncated model file (reading " + what + " at byte " + std::to_string(pos) + ")");
  }
  template <typename T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, bytes.data() + pos, sizeof(T));
    pos += sizeof(T);
    return v;
  }
  std::string str(size_t n, const char* what) {
    need(n, what);
    std::string s = bytes.substr(pos, n);
    pos += n;
    return s;
  }
};
}  // namespace

uint64_t word_vectors_checksum(const WordVectors& v) {
  uint64_t h = 1469598103934665603ull;
  for (int i = 0; i < v.size(); ++i) {
    const std::string& w = v.word(i);
    h = fnv1a(reinterpret_cast<const unsigned char*>(w.data()), w.size() + 1, h);  // incl. '\0'
  }
  // Vectors hashed 8 bytes at a time (fast on a 130 MB store).
  const size_t n = static_cast<size_t>(v.size()) * WordVectors::kDim * sizeof(float);
  const unsigned char* p = v.size() ? reinterpret_cast<const unsigned char*>(v.vector(0)) : nullptr;
  for (size_t i = 0; i + 8 <= n; i += 8) {
    uint64_t word;
    std::memcpy(&word, p + i, 8);
    h ^= word;
    h *= 1099511628211ull;
  }
  return h;
}

void checkpoint_write(const std::string& path, const CheckpointData& data) {
  std::ostringstream header;
  header << model_config_to_text(data.config);
  header << "word_vectors_name " << data.word_vectors_name << "\n";
  header << "word_vectors_checksum " << std::hex << data.word_vectors_checksum << std::dec << "\n";
  std::vector<std::pair<std::string, torch::Tensor>> tensors = data.tensors;
  check(data.normalizer.valid(), path + ": cannot save a model without normalisation statistics");
  tensors.emplace_back("normalizer.mean", torch::tensor(data.normalizer.mean));
  tensors.emplace_back("normalizer.std", torch::tensor(data.normalizer.std));
  header << "tensor_count " << tensors.size() << "\n";

  std::string out(kMagic, 8);
  put<uint32_t>(out, kCheckpointVersion);
  const std::string h = header.str();
  put<uint64_t>(out, h.size());
  out += h;
  for (const auto& [name, t0] : tensors) {
    auto t = t0.detach().to(torch::kCPU, torch::kFloat32).contiguous();
    put<uint32_t>(out, static_cast<uint32_t>(name.size()));
    out += name;
    put<uint32_t>(out, static_cast<uint32_t>(t.dim()));
    for (auto s : t.sizes()) put<int64_t>(out, s);
    out.append(reinterpret_cast<const char*>(t.data_ptr<float>()), t.numel() * sizeof(float));
  }
  put<uint64_t>(out, fnv1a(reinterpret_cast<const unsigned char*>(out.data()), out.size()));
  out.append(kEndMagic, 8);

  write_file_atomically(path, out);
}

CheckpointData checkpoint_read(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error(path + ": cannot open model file");
  std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kMagic, 8) != 0)
    throw Error(path + ": not a SINC model file (bad magic)");
  if (bytes.size() < 8 + 4 + 8 + 16 || std::memcmp(bytes.data() + bytes.size() - 8, kEndMagic, 8) != 0)
    throw Error(path + ": truncated model file (end marker missing)");
  Reader r{bytes, path};
  r.pos = 8;
  const uint32_t version = r.get<uint32_t>("version");
  if (version != kCheckpointVersion)
    throw Error(path + ": model file version " + std::to_string(version) + " is not supported (expected " +
                std::to_string(kCheckpointVersion) + ")");
  const size_t body_end = bytes.size() - 16;
  uint64_t stored;
  std::memcpy(&stored, bytes.data() + body_end, 8);
  if (stored != fnv1a(reinterpret_cast<const unsigned char*>(bytes.data()), body_end))
    throw Error(path + ": corrupt model file (checksum mismatch)");

  const uint64_t header_size = r.get<uint64_t>("header size");
  if (header_size > body_end) throw Error(path + ": corrupt model file (header size)");
  const std::string header = r.str(header_size, "header");

  CheckpointData data;
  std::istringstream hs(header);
  std::string line, config_text;
  uint64_t tensor_count = 0;
  bool have_count = false;
  while (std::getline(hs, line)) {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "word_vectors_name") ls >> data.word_vectors_name;
    else if (key == "word_vectors_checksum") ls >> std::hex >> data.word_vectors_checksum;
    else if (key == "tensor_count") { ls >> tensor_count; have_count = true; }
    else config_text += line + "\n";
  }
  if (!have_count || tensor_count > kMaxTensors) throw Error(path + ": corrupt model header (tensor_count)");
  data.config = model_config_from_text(config_text, path + " (header)");

  for (uint64_t i = 0; i < tensor_count; ++i) {
    const uint32_t name_size = r.get<uint32_t>("tensor name size");
    if (name_size > 1024) throw Error(path + ": corrupt model file (tensor name size)");
    std::string name = r.str(name_size, "tensor name");
    const uint32_t ndim = r.get<uint32_t>("tensor rank");
    if (ndim > 8) throw Error(path + ": corrupt model file (rank of " + name + ")");
    std::vector<int64_t> dims(ndim);
    uint64_t numel = 1;
    for (auto& d : dims) {
      d = r.get<int64_t>("tensor shape");
      if (d < 0 || d > (int64_t(1) << 32)) throw Error(path + ": corrupt model file (shape of " + name + ")");
      numel *= static_cast<uint64_t>(d);
    }
    if (numel * sizeof(float) > body_end - r.pos)
      throw Error(path + ": truncated model file (data of " + name + ")");
    auto t = torch::empty(dims, torch::kFloat32);
    // An empty tensor has no storage (data_ptr is null): nothing to copy (fuzzing found the
    // memcpy from a null pointer, tests/fuzz/checkpoint/zero-element-tensor).
    if (numel > 0) std::memcpy(t.data_ptr<float>(), bytes.data() + r.pos, numel * sizeof(float));
    r.pos += numel * sizeof(float);
    if (name == "normalizer.mean") data.normalizer.mean.assign(t.data_ptr<float>(), t.data_ptr<float>() + numel);
    else if (name == "normalizer.std") data.normalizer.std.assign(t.data_ptr<float>(), t.data_ptr<float>() + numel);
    else data.tensors.emplace_back(std::move(name), t);
  }
  if (r.pos != body_end) throw Error(path + ": corrupt model file (trailing bytes)");
  if (!data.normalizer.valid()) throw Error(path + ": model file lacks normalisation statistics");
  return data;
}

}  // namespace detail
}  // namespace sinc
