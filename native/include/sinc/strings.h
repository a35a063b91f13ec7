// Small string helpers shared by the core's parts (C++17 has no ends_with).
#pragma once
#include <string>

namespace sinc {

inline bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace sinc
