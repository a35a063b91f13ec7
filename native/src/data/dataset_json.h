// Minimal JSON reader for the dataset label files (Bandai per-take JSON, KIT-ML sentences).
// Private to the dataset builder; not a general-purpose library.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sinc {

struct JsonValue {
  enum Kind { NUL, BOOL, NUMBER, STRING, ARRAY, OBJECT } kind = NUL;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<JsonValue> array;
  std::vector<std::pair<std::string, JsonValue>> object;  // file order

  // Member lookup; nullptr when absent or when this is not an object.
  const JsonValue* find(const std::string& key) const;
};

// Throws sinc::Error("<path>:<line>: ...") on malformed input.
JsonValue json_parse(const std::string& text, const std::string& path);
JsonValue json_parse_file(const std::string& path);

}  // namespace sinc
