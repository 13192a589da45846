#include "opal/util/Paths.h"

#include <cstdlib>
#include <sstream>
#include <string>

namespace opal {

std::filesystem::path executableDirectory() {
    std::error_code error;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", error);
    if (!error) return exe.parent_path();
    return std::filesystem::current_path();
}

std::vector<std::filesystem::path> pluginSearchPath() {
    std::vector<std::filesystem::path> path{executableDirectory() / ".." / "lib" / "opal" / "plugins"};
    if (const char* extra = std::getenv("OPAL_PLUGIN_PATH"); extra && *extra) {
        std::stringstream entries(extra);
        std::string entry;
        while (std::getline(entries, entry, ':'))
            if (!entry.empty()) path.emplace_back(entry);
    }
    for (auto& entry : path) entry = entry.lexically_normal();
    return path;
}

std::filesystem::path dataDirectory() {
    if (const char* dir = std::getenv("OPAL_DATA_DIR"); dir && *dir) return dir;
    return (executableDirectory() / ".." / "share" / "opal").lexically_normal();
}

}  // namespace opal
