// Error type thrown by the core. Every message names the file/field/argument at fault.
#pragma once
#include <stdexcept>
#include <string>

namespace sinc {

// A message safe to show anywhere: bytes that are not valid UTF-8, and control characters
// other than newline and tab, become "\xNN" (a corrupt file's bytes quoted in a message would
// otherwise make Python's str() of the error fail, leaving it empty); longer than kMaxBytes,
// it is cut with a note of how much was left out.
std::string printable_message(const std::string& message);

class Error : public std::runtime_error {
 public:
  static constexpr size_t kMaxBytes = 2000;
  explicit Error(const std::string& what) : std::runtime_error(printable_message(what)) {}
};

// Throws sinc::Error(message) when cond is false.
inline void check(bool cond, const std::string& message) {
  if (!cond) throw Error(message);
}

}  // namespace sinc
