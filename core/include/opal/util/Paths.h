#pragma once
// Where Opal finds its files: always relative to the running executable, so that the build tree
// (build/bin, build/lib/opal/plugins, build/share/opal) and an installed tree (/usr/bin,
// /usr/lib/opal/plugins, /usr/share/opal, or the same under any prefix) both work.

#include <filesystem>
#include <vector>

namespace opal {

std::filesystem::path executableDirectory();
// The entries of a list like PATH ("a:b" on Linux, "a;b" on Windows); empty entries dropped.
std::vector<std::filesystem::path> splitPathList(const char* list);
// bin/../lib/opal/plugins, then each entry of $OPAL_PLUGIN_PATH (a list like PATH).
std::vector<std::filesystem::path> pluginSearchPath();
// $OPAL_DATA_DIR, or bin/../share/opal.
std::filesystem::path dataDirectory();
// Where what Opal computed once per machine is kept, by kind ("transport"): $OPAL_CACHE_DIR/kind,
// else $XDG_CACHE_HOME/opal/kind, else ~/.cache/opal/kind; empty where none of them is set.
std::filesystem::path cacheDirectory(const char* kind);

}  // namespace opal
