#include "sinc/error.h"

#include <cstdio>

namespace sinc {

namespace {
// Length of the valid UTF-8 sequence starting at s[i], or 0 (overlong forms, surrogates and
// code points past U+10FFFF count as invalid).
size_t utf8_length(const std::string& s, size_t i) {
  const auto b = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  size_t n;
  unsigned lo = 0x80, hi = 0xBF;
  if (c < 0x80) return 1;
  if (c >= 0xC2 && c <= 0xDF) n = 2;
  else if (c >= 0xE0 && c <= 0xEF) { n = 3; if (c == 0xE0) lo = 0xA0; if (c == 0xED) hi = 0x9F; }
  else if (c >= 0xF0 && c <= 0xF4) { n = 4; if (c == 0xF0) lo = 0x90; if (c == 0xF4) hi = 0x8F; }
  else return 0;
  if (i + n > s.size()) return 0;
  for (size_t k = 1; k < n; ++k) {
    const unsigned char x = b(i + k);
    if (x < (k == 1 ? lo : 0x80) || x > (k == 1 ? hi : 0xBF)) return 0;
  }
  return n;
}
}  // namespace

std::string printable_message(const std::string& message) {
  std::string out;
  out.reserve(message.size());
  size_t i = 0;
  for (; i < message.size() && out.size() < Error::kMaxBytes;) {
    const unsigned char c = static_cast<unsigned char>(message[i]);
    const size_t n = utf8_length(message, i);
    if (n == 0 || (c < 0x20 && c != '\n' && c != '\t') || c == 0x7F) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", c);
      out += buf;
      ++i;
    } else {
      out.append(message, i, n);
      i += n;
    }
  }
  if (out.empty()) out = "error (no message)";
  if (i < message.size()) out += " [... " + std::to_string(message.size() - i) + " more bytes]";
  return out;
}

}  // namespace sinc
