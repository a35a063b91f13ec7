// Error type thrown by the core. Every message names the file/field/argument at fault.
#pragma once
#include <stdexcept>
#include <string>

namespace sinc {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

// Throws sinc::Error(message) when cond is false.
inline void check(bool cond, const std::string& message) {
  if (!cond) throw Error(message);
}

}  // namespace sinc
