// Writing a file whole or not at all: the bytes go to PATH.tmp, which a rename then moves onto
// PATH, so an interrupted or failed write never leaves a half file under the real name.
#pragma once
#include <functional>
#include <string>

namespace sinc {

// Throws sinc::Error naming the path when the file cannot be written (nothing is left behind).
void write_file_atomically(const std::string& path, const std::string& bytes);

// For writers that take a path themselves (e.g. torch::save): `write` writes PATH.tmp, which
// then replaces PATH. An exception from `write` removes PATH.tmp and propagates.
void replace_file_with(const std::string& path, const std::function<void(const std::string& tmp)>& write);

}  // namespace sinc
