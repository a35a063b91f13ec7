// Private minimal zip archive reader/writer on zlib, enough for numpy .npz files:
// reads stored (0) and deflate (8) members through the central directory (so the zip64
// local-header extras numpy.savez writes are fine), writes stored members.
// Zip64 archives (sizes or offsets >= 4 GiB) and encrypted members are rejected clearly.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace sinc {
namespace zip {

struct Member {
  std::string name;
  std::string data;  // uncompressed bytes
};

// Every member of the archive, in central-directory order; `path` names the file in errors.
// CRCs are verified. Throws sinc::Error on a truncated or corrupt archive.
std::vector<Member> read_archive(const std::string& bytes, const std::string& path);
std::vector<Member> read_file(const std::string& path);

// Uncompressed archive bytes (method 0, fixed 1980-01-01 timestamps: deterministic output).
std::string write_archive(const std::vector<Member>& members);
// Writes to `path` via a temporary file renamed into place.
void write_file(const std::string& path, const std::vector<Member>& members);

uint32_t crc32_of(const std::string& bytes);

}  // namespace zip
}  // namespace sinc
