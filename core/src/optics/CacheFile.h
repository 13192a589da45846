#pragma once
// Writing a file of the per-machine caches (the transport tables, the walks through teeth):
// aside, then renamed over the name, so that a reader never sees half a file. A cache that
// cannot be written is no error: what it would hold is made again next time. Private to the optics.

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace opal::optics {

template <class Write>
void writeCacheFile(const std::filesystem::path& file, Write&& write) {
    std::error_code error;
    std::filesystem::create_directories(file.parent_path(), error);
    if (error) return;
    std::filesystem::path partial = file;
    partial += "." + std::to_string(std::random_device{}()) + ".partial";
    {
        std::ofstream out(partial, std::ios::binary);
        if (out) write(out);
        if (!out) {
            out.close();
            std::filesystem::remove(partial, error);
            return;
        }
    }
    std::filesystem::rename(partial, file, error);
    if (error) std::filesystem::remove(partial, error);
}

}  // namespace opal::optics
