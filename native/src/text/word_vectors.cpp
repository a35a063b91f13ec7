// Word-vector store: a small versioned binary file (fp16 vectors) shared by the labeler
// and the text encoder.
//
// Layout (little-endian):
//   char[8]  magic "SINCWVEC"
//   uint32   version (1)
//   uint32   dim (100)
//   uint32   count (number of words)
//   uint32   words_bytes (size of the word block)
//   words    count x { uint8 length, length bytes (lower-case UTF-8) }
//   vectors  count x dim x fp16 (IEEE half)
//   uint32   crc32 of everything before it (zlib)
#include "sinc/word_vectors.h"

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "sinc/error.h"
#include "sinc/paths.h"

namespace sinc {
namespace {

constexpr char kMagic[8] = {'S', 'I', 'N', 'C', 'W', 'V', 'E', 'C'};
constexpr uint32_t kVersion = 1;
constexpr size_t kHeaderBytes = 8 + 4 * 4;

// IEEE-754 binary16 <-> binary32, round to nearest even; no library needed.
uint16_t float_to_half(float value) {
  uint32_t x;
  std::memcpy(&x, &value, 4);
  const uint32_t sign = (x >> 16) & 0x8000u;
  const int32_t exponent = static_cast<int32_t>((x >> 23) & 0xffu) - 127 + 15;
  uint32_t mantissa = x & 0x7fffffu;
  if (((x >> 23) & 0xffu) == 0xffu) return static_cast<uint16_t>(sign | 0x7c00u | (mantissa ? 0x200u : 0));
  if (exponent >= 31) return static_cast<uint16_t>(sign | 0x7c00u);  // overflow -> inf
  if (exponent <= 0) {                                                 // subnormal or zero
    if (exponent < -10) return static_cast<uint16_t>(sign);
    mantissa |= 0x800000u;
    const int shift = 14 - exponent;
    uint32_t half = mantissa >> shift;
    const uint32_t rest = mantissa & ((1u << shift) - 1);
    const uint32_t halfway = 1u << (shift - 1);
    if (rest > halfway || (rest == halfway && (half & 1u))) ++half;
    return static_cast<uint16_t>(sign | half);
  }
  uint32_t half = sign | (static_cast<uint32_t>(exponent) << 10) | (mantissa >> 13);
  const uint32_t rest = mantissa & 0x1fffu;
  if (rest > 0x1000u || (rest == 0x1000u && (half & 1u))) ++half;  // may carry into exponent: correct
  return static_cast<uint16_t>(half);
}

float half_to_float(uint16_t h) {
  const uint32_t sign = (static_cast<uint32_t>(h) & 0x8000u) << 16;
  const uint32_t exponent = (h >> 10) & 0x1fu;
  uint32_t mantissa = h & 0x3ffu;
  uint32_t x;
  if (exponent == 0) {
    if (mantissa == 0) {
      x = sign;
    } else {  // subnormal: normalise
      int e = -1;
      do { ++e; mantissa <<= 1; } while ((mantissa & 0x400u) == 0);
      x = sign | (static_cast<uint32_t>(127 - 15 - e) << 23) | ((mantissa & 0x3ffu) << 13);
    }
  } else if (exponent == 31) {
    x = sign | 0x7f800000u | (mantissa << 13);
  } else {
    x = sign | ((exponent + 127 - 15) << 23) | (mantissa << 13);
  }
  float f;
  std::memcpy(&f, &x, 4);
  return f;
}

void put_u32(std::string& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
}

uint32_t get_u32(const unsigned char* p) {
  return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
         (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
}

std::string lower(const std::string& s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

WordVectors::WordVectors(std::vector<std::string> words, std::vector<float> vectors)
    : words_(std::move(words)), vectors_(std::move(vectors)) {
  check(vectors_.size() == words_.size() * static_cast<size_t>(kDim),
        "WordVectors: " + std::to_string(words_.size()) + " words need " +
            std::to_string(words_.size() * kDim) + " floats, got " + std::to_string(vectors_.size()));
  index_.reserve(words_.size());
  // Plain `if`s, not check(): these run per word / per value, and check() builds its message.
  for (size_t i = 0; i < words_.size(); ++i) {
    const std::string& w = words_[i];
    if (w.empty() || w.size() > 255)
      throw Error("WordVectors: word " + std::to_string(i) + " is empty or longer than 255 bytes");
    if (std::any_of(w.begin(), w.end(), [](char c) { return c >= 'A' && c <= 'Z'; }))
      throw Error("WordVectors: word '" + w + "' is not lower-case");
    if (!index_.emplace(w, static_cast<int>(i)).second) throw Error("WordVectors: duplicate word '" + w + "'");
  }
  for (size_t i = 0; i < vectors_.size(); ++i)
    if (!std::isfinite(vectors_[i])) throw Error("WordVectors: vector of '" + words_[i / kDim] + "' is not finite");
}

int WordVectors::index(const std::string& word) const {
  auto it = index_.find(word);
  if (it == index_.end()) {
    const std::string lw = lower(word);
    if (lw == word) return -1;
    it = index_.find(lw);
    if (it == index_.end()) return -1;
  }
  return it->second;
}

bool WordVectors::lookup(const std::string& word, float* out) const {
  const int i = index(word);
  if (i < 0) {
    std::fill(out, out + kDim, 0.0f);
    return false;
  }
  std::copy(vector(i), vector(i) + kDim, out);
  return true;
}

std::vector<std::string> WordVectors::tokenize(const std::string& text) {
  std::vector<std::string> tokens;
  std::string current;
  auto flush = [&]() {
    // Apostrophes only inside a word ("don't"), not as quotes around it.
    while (!current.empty() && current.back() == '\'') current.pop_back();
    size_t start = 0;
    while (start < current.size() && current[start] == '\'') ++start;
    if (start < current.size()) tokens.push_back(current.substr(start));
    current.clear();
  };
  unsigned char previous = 0;
  for (unsigned char c : text) {
    // Identifier-style names split into words: "ZombieWalk" -> zombie walk, "Lunges001" ->
    // lunges 001 (mocap take names; CamelCase hid every word of them from the store).
    const bool case_step = std::isupper(c) && std::islower(previous);
    const bool digit_step = std::isalnum(c) && std::isalnum(previous) && !std::isdigit(c) != !std::isdigit(previous);
    if (case_step || digit_step) flush();
    previous = c;
    if (std::isalnum(c) || c == '\'') {
      current.push_back(static_cast<char>(std::tolower(c)));
    } else if (c >= 0x80) {
      current.push_back(static_cast<char>(c));  // keep UTF-8 bytes of non-ASCII words intact
    } else {
      flush();
    }
  }
  flush();
  return tokens;
}

std::string WordVectors::default_path() {
  if (const char* env = std::getenv("SINC_WORD_VECTORS"); env && *env) return env;
  return models_dir() + "/word-vectors-100d.bin";
}

void WordVectors::save(const std::string& path) const {
  std::string blob(kMagic, kMagic + 8);
  put_u32(blob, kVersion);
  put_u32(blob, kDim);
  put_u32(blob, static_cast<uint32_t>(words_.size()));
  size_t words_bytes = 0;
  for (const auto& w : words_) words_bytes += 1 + w.size();
  put_u32(blob, static_cast<uint32_t>(words_bytes));
  for (const auto& w : words_) {
    blob.push_back(static_cast<char>(w.size()));
    blob += w;
  }
  for (float v : vectors_) {
    const uint16_t h = float_to_half(v);
    blob.push_back(static_cast<char>(h & 0xffu));
    blob.push_back(static_cast<char>(h >> 8));
  }
  const uint32_t crc = static_cast<uint32_t>(
      crc32(0L, reinterpret_cast<const Bytef*>(blob.data()), static_cast<uInt>(blob.size())));
  put_u32(blob, crc);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  check(static_cast<bool>(out), "WordVectors::save: cannot open '" + path + "' for writing");
  out.write(blob.data(), static_cast<std::streamsize>(blob.size()));
  out.close();
  check(static_cast<bool>(out), "WordVectors::save: write to '" + path + "' failed");
}

std::shared_ptr<const WordVectors> WordVectors::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  check(static_cast<bool>(in), "word vectors: cannot open '" + path +
                                   "' (build it with scripts/build-word-vectors.sh or set SINC_WORD_VECTORS)");
  const std::streamoff file_size = in.tellg();
  check(file_size >= 0, "word vectors: cannot read the size of '" + path + "'");
  std::string blob(static_cast<size_t>(file_size), '\0');
  in.seekg(0);
  in.read(blob.data(), file_size);
  check(static_cast<bool>(in), "word vectors: read error in '" + path + "'");
  const auto* p = reinterpret_cast<const unsigned char*>(blob.data());
  const std::string where = "word vectors '" + path + "': ";
  check(blob.size() >= kHeaderBytes, where + "file is " + std::to_string(blob.size()) +
                                         " bytes, shorter than the " + std::to_string(kHeaderBytes) + "-byte header");
  check(std::memcmp(p, kMagic, 8) == 0, where + "bad magic (not a SINCWVEC file)");
  const uint32_t version = get_u32(p + 8), dim = get_u32(p + 12), count = get_u32(p + 16),
                 words_bytes = get_u32(p + 20);
  check(version == kVersion, where + "version " + std::to_string(version) + ", this build reads version " +
                                 std::to_string(kVersion));
  check(dim == static_cast<uint32_t>(kDim), where + "dim " + std::to_string(dim) + ", expected " + std::to_string(kDim));
  const uint64_t expected = kHeaderBytes + static_cast<uint64_t>(words_bytes) +
                            static_cast<uint64_t>(count) * dim * 2 + 4;
  check(blob.size() == expected, where + "size " + std::to_string(blob.size()) + " bytes, header (count " +
                                     std::to_string(count) + ", words_bytes " + std::to_string(words_bytes) +
                                     ") implies " + std::to_string(expected) +
                                     (blob.size() < expected ? " (truncated)" : " (trailing bytes)"));
  const uint32_t stored_crc = get_u32(p + blob.size() - 4);
  const uint32_t crc = static_cast<uint32_t>(crc32(0L, p, static_cast<uInt>(blob.size() - 4)));
  check(crc == stored_crc, where + "checksum mismatch (corrupt file)");

  std::vector<std::string> words;
  words.reserve(count);
  size_t pos = kHeaderBytes;
  const size_t words_end = kHeaderBytes + words_bytes;
  for (uint32_t i = 0; i < count; ++i) {
    if (pos >= words_end) throw Error(where + "word block ends before word " + std::to_string(i));
    const size_t len = p[pos++];
    if (len == 0 || pos + len > words_end) throw Error(where + "word " + std::to_string(i) + " runs past the word block");
    words.emplace_back(blob.data() + pos, len);
    pos += len;
  }
  check(pos == words_end, where + "word block has " + std::to_string(words_end - pos) + " unused bytes");
  std::vector<float> vectors(static_cast<size_t>(count) * dim);
  for (size_t k = 0; k < vectors.size(); ++k, pos += 2)
    vectors[k] = half_to_float(static_cast<uint16_t>(p[pos] | (p[pos + 1] << 8)));
  try {
    return std::make_shared<const WordVectors>(std::move(words), std::move(vectors));
  } catch (const Error& e) {
    throw Error(where + e.what());
  }
}

std::vector<std::string> WordVectors::unknown_words(const std::string& text) const {
  std::vector<std::string> out;
  for (const auto& w : tokenize(text)) {
    // Single letters ("a", "i") are not in the store and carry no action: not worth a warning.
    if (w.size() == 1 && std::isalpha(static_cast<unsigned char>(w[0]))) continue;
    if (index(w) < 0 && std::find(out.begin(), out.end(), w) == out.end()) out.push_back(w);
  }
  return out;
}

}  // namespace sinc
