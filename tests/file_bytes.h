// A whole file's bytes, for tests that compare outputs or read a program's stderr.
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace fastrt::testing {

// "" when the file cannot be read.
inline std::string slurp(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace fastrt::testing
