#include "opal/util/Paths.h"

#include <cstdlib>
#include <sstream>
#include <string>

#ifdef _WIN32
#include <windows.h>
#endif

namespace opal {

namespace {
// As in PATH: ':' on Linux, ';' on Windows (where ':' follows drive letters).
#ifdef _WIN32
constexpr char path_list_separator = ';';
#else
constexpr char path_list_separator = ':';
#endif
}  // namespace

std::vector<std::filesystem::path> splitPathList(const char* list) {
    std::vector<std::filesystem::path> paths;
    if (!list) return paths;
    std::stringstream entries(list);
    std::string entry;
    while (std::getline(entries, entry, path_list_separator))
        if (!entry.empty()) paths.emplace_back(entry);
    return paths;
}

std::filesystem::path executableDirectory() {
#ifdef _WIN32
    std::wstring path(32768, L'\0');
    const DWORD length = GetModuleFileNameW(nullptr, path.data(), static_cast<DWORD>(path.size()));
    if (length > 0 && length < path.size()) return std::filesystem::path(path.substr(0, length)).parent_path();
#else
    std::error_code error;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", error);
    if (!error) return exe.parent_path();
#endif
    return std::filesystem::current_path();
}

std::vector<std::filesystem::path> pluginSearchPath() {
    std::vector<std::filesystem::path> path{executableDirectory() / ".." / "lib" / "opal" / "plugins"};
    for (auto& entry : splitPathList(std::getenv("OPAL_PLUGIN_PATH"))) path.push_back(std::move(entry));
    // Absolute: Qt looks a relative plugin file up in its own library paths, not from here.
    std::error_code error;
    for (auto& entry : path) entry = std::filesystem::absolute(entry, error).lexically_normal();
    return path;
}

std::filesystem::path dataDirectory() {
    if (const char* dir = std::getenv("OPAL_DATA_DIR"); dir && *dir) return dir;
    return (executableDirectory() / ".." / "share" / "opal").lexically_normal();
}

std::filesystem::path cacheDirectory(const char* kind) {
    if (const char* dir = std::getenv("OPAL_CACHE_DIR"); dir && *dir) return std::filesystem::path(dir) / kind;
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "opal" / kind;
    if (const char* home = std::getenv("HOME"); home && *home) return std::filesystem::path(home) / ".cache" / "opal" / kind;
    return {};
}

}  // namespace opal
