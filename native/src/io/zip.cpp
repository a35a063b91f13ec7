// Zip reader/writer for .npz (see zip.h). Little-endian fields read with bounds checks.
#include "zip.h"

#include <zlib.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "sinc/error.h"
#include "sinc/file_write.h"

namespace sinc {
namespace zip {
namespace {

constexpr uint32_t kLocalSig = 0x04034b50;
constexpr uint32_t kCentralSig = 0x02014b50;
constexpr uint32_t kEndSig = 0x06054b50;
constexpr uint32_t kZip64LocatorSig = 0x07064b50;
constexpr size_t kMaxMemberBytes = size_t(1) << 31;  // 2 GiB: refuse absurd declared sizes

uint16_t u16(const std::string& b, size_t at) {
  return static_cast<uint16_t>(static_cast<unsigned char>(b[at]) | (static_cast<unsigned char>(b[at + 1]) << 8));
}
uint32_t u32(const std::string& b, size_t at) { return u16(b, at) | (static_cast<uint32_t>(u16(b, at + 2)) << 16); }

void put16(std::string& b, uint16_t v) {
  b.push_back(static_cast<char>(v & 0xff));
  b.push_back(static_cast<char>(v >> 8));
}
void put32(std::string& b, uint32_t v) {
  put16(b, static_cast<uint16_t>(v & 0xffff));
  put16(b, static_cast<uint16_t>(v >> 16));
}

std::string inflate_raw(const std::string& in, size_t expected, const std::string& where) {
  std::string out(expected + 1, '\0');  // one spare byte detects data beyond the declared size
  z_stream zs{};
  if (inflateInit2(&zs, -MAX_WBITS) != Z_OK) throw Error(where + ": zlib inflateInit failed");
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  zs.avail_in = static_cast<uInt>(in.size());
  zs.next_out = reinterpret_cast<Bytef*>(&out[0]);
  zs.avail_out = static_cast<uInt>(out.size());
  int rc = inflate(&zs, Z_FINISH);
  const size_t produced = zs.total_out;
  inflateEnd(&zs);
  if (rc != Z_STREAM_END) {
    const char* why = rc == Z_DATA_ERROR ? "corrupt deflate data"
                      : produced > expected ? "more data than the declared size"
                      : "truncated deflate data";
    throw Error(where + ": " + why);
  }
  if (produced != expected) throw Error(where + ": inflated size differs from the declared size");
  out.resize(expected);
  return out;
}

}  // namespace

uint32_t crc32_of(const std::string& bytes) {
  uLong c = crc32(0L, Z_NULL, 0);
  // zlib's crc32 takes uInt lengths: feed in chunks.
  size_t at = 0;
  while (at < bytes.size()) {
    const size_t n = std::min<size_t>(bytes.size() - at, 1u << 30);
    c = crc32(c, reinterpret_cast<const Bytef*>(bytes.data() + at), static_cast<uInt>(n));
    at += n;
  }
  return static_cast<uint32_t>(c);
}

std::vector<Member> read_archive(const std::string& b, const std::string& path) {
  if (b.size() < 22) throw Error(path + ": not a zip archive (" + std::to_string(b.size()) + " bytes)");
  // End of central directory: last signature within the final 22 + 65535 bytes.
  size_t end = std::string::npos;
  const size_t lowest = b.size() > 22 + 65535 ? b.size() - 22 - 65535 : 0;
  for (size_t at = b.size() - 22 + 1; at-- > lowest;) {
    if (u32(b, at) == kEndSig) { end = at; break; }
  }
  if (end == std::string::npos) throw Error(path + ": not a zip archive or truncated (no end-of-central-directory record)");
  if (end >= 20 && u32(b, end - 20) == kZip64LocatorSig)
    throw Error(path + ": zip64 archives are not supported (re-save with numpy.savez on a smaller array)");
  const uint16_t entries = u16(b, end + 10);
  const uint32_t cd_size = u32(b, end + 12);
  const uint32_t cd_offset = u32(b, end + 16);
  if (entries == 0xffff || cd_offset == 0xffffffffu) throw Error(path + ": zip64 archives are not supported");
  if (u16(b, end + 4) != 0 || u16(b, end + 6) != 0) throw Error(path + ": multi-disk zip archives are not supported");
  if (static_cast<size_t>(cd_offset) + cd_size > end) throw Error(path + ": corrupt zip (central directory out of range)");

  std::vector<Member> members;
  size_t at = cd_offset;
  for (int e = 0; e < entries; ++e) {
    const std::string where_entry = path + ": zip entry " + std::to_string(e);
    if (at + 46 > end || u32(b, at) != kCentralSig) throw Error(where_entry + ": corrupt central directory");
    const uint16_t flags = u16(b, at + 8);
    const uint16_t method = u16(b, at + 10);
    const uint32_t crc = u32(b, at + 16);
    const uint32_t csize = u32(b, at + 20);
    const uint32_t usize = u32(b, at + 24);
    const uint16_t name_len = u16(b, at + 28);
    const uint16_t extra_len = u16(b, at + 30);
    const uint16_t comment_len = u16(b, at + 32);
    const uint32_t local = u32(b, at + 42);
    if (at + 46 + name_len > end) throw Error(where_entry + ": corrupt central directory (name out of range)");
    Member m;
    m.name = b.substr(at + 46, name_len);
    const std::string where = path + ": member '" + m.name + "'";
    at += 46 + size_t(name_len) + extra_len + comment_len;
    if (csize == 0xffffffffu || usize == 0xffffffffu || local == 0xffffffffu)
      throw Error(where + ": zip64 members are not supported");
    if (flags & 1u) throw Error(where + ": encrypted members are not supported");
    if (usize > kMaxMemberBytes) throw Error(where + ": declared size " + std::to_string(usize) + " is too large");
    if (static_cast<size_t>(local) + 30 > b.size() || u32(b, local) != kLocalSig)
      throw Error(where + ": corrupt local header");
    const size_t data = static_cast<size_t>(local) + 30 + u16(b, local + 26) + u16(b, local + 28);
    if (data + csize > b.size()) throw Error(where + ": truncated data (archive cut short?)");
    const std::string raw = b.substr(data, csize);
    if (method == 0) {
      if (csize != usize) throw Error(where + ": stored member with differing sizes");
      m.data = raw;
    } else if (method == 8) {
      m.data = inflate_raw(raw, usize, where);
    } else {
      throw Error(where + ": unsupported compression method " + std::to_string(method) + " (only stored/deflate)");
    }
    if (crc32_of(m.data) != crc) throw Error(where + ": CRC mismatch (corrupt data)");
    members.push_back(std::move(m));
  }
  return members;
}

std::vector<Member> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return read_archive(s.str(), path);
}

std::string write_archive(const std::vector<Member>& members) {
  check(members.size() < 0xffff, "zip: too many members");
  std::string out, central;
  const uint16_t dos_time = 0, dos_date = (0 << 9) | (1 << 5) | 1;  // 1980-01-01 00:00
  for (const Member& m : members) {
    check(m.data.size() < 0xffffffffu && out.size() < 0xffffffffu, "zip: member '" + m.name + "' too large (zip64 unsupported)");
    check(!m.name.empty() && m.name.size() < 0xffff, "zip: bad member name");
    const uint32_t crc = crc32_of(m.data);
    const uint32_t offset = static_cast<uint32_t>(out.size());
    const uint32_t size = static_cast<uint32_t>(m.data.size());
    put32(out, kLocalSig);
    put16(out, 20);  // version needed 2.0
    put16(out, 0);   // flags
    put16(out, 0);   // stored
    put16(out, dos_time);
    put16(out, dos_date);
    put32(out, crc);
    put32(out, size);
    put32(out, size);
    put16(out, static_cast<uint16_t>(m.name.size()));
    put16(out, 0);
    out += m.name;
    out += m.data;

    put32(central, kCentralSig);
    put16(central, 20);  // made by: MS-DOS, 2.0
    put16(central, 20);
    put16(central, 0);
    put16(central, 0);
    put16(central, dos_time);
    put16(central, dos_date);
    put32(central, crc);
    put32(central, size);
    put32(central, size);
    put16(central, static_cast<uint16_t>(m.name.size()));
    put16(central, 0);  // extra
    put16(central, 0);  // comment
    put16(central, 0);  // disk
    put16(central, 0);  // internal attributes
    put32(central, 0);  // external attributes
    put32(central, offset);
    central += m.name;
  }
  const uint32_t cd_offset = static_cast<uint32_t>(out.size());
  out += central;
  put32(out, kEndSig);
  put16(out, 0);
  put16(out, 0);
  put16(out, static_cast<uint16_t>(members.size()));
  put16(out, static_cast<uint16_t>(members.size()));
  put32(out, static_cast<uint32_t>(central.size()));
  put32(out, cd_offset);
  put16(out, 0);
  return out;
}

void write_file(const std::string& path, const std::vector<Member>& members) {
  write_file_atomically(path, write_archive(members));
}

}  // namespace zip
}  // namespace sinc
