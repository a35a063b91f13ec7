// Command-line reading shared by the sinc-* tools: flags, their values and numbers, with
// errors that name the flag (the tools print them and exit 2).
#pragma once
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "sinc/error.h"

namespace sinc_tools {

// A finite number, or an Error naming the flag ("--seconds: not a number: 'abc'").
inline double parse_number(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || !end || *end || !std::isfinite(x))
    throw sinc::Error(flag + ": not a number: '" + text + "'");
  return x;
}

// "a,b,,c" -> {"a", "b", "c"} (empty items dropped), for list-valued flags.
inline std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// Walks the arguments one flag at a time: for (Args args(argc, argv); args.next();) ...
class Args {
 public:
  Args(int argc, char** argv, int first = 1) : list_(argv + first, argv + argc) {}
  explicit Args(std::vector<std::string> list) : list_(std::move(list)) {}

  bool next() { return ++pos_ < list_.size(); }
  const std::string& flag() const { return list_[pos_]; }
  // The argument after the current flag.
  const std::string& value() {
    if (pos_ + 1 >= list_.size()) throw sinc::Error(flag() + ": missing value");
    return list_[++pos_];
  }
  double number() {
    const std::string& f = flag();
    return parse_number(f, value());
  }

 private:
  std::vector<std::string> list_;
  size_t pos_ = static_cast<size_t>(-1);
};

}  // namespace sinc_tools
