#pragma once
// A file's bytes, whole, for the tests that make broken files from good ones and compare saves.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace opal::test {

inline std::string readBytes(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

inline void writeBytes(const std::filesystem::path& file, const std::string& bytes) {
    std::ofstream(file, std::ios::binary) << bytes;
}

}  // namespace opal::test
