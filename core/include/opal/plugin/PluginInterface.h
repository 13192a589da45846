#pragma once
// What every plugin, whatever its kind, offers the host. The public functions are not virtual:
// they check state and catch exceptions once, here, for every plugin, and call the private do…()
// functions that a plugin overrides.

#include "opal/util/Result.h"

#include <filesystem>

namespace opal {

struct PluginContext {
    std::filesystem::path plugin_file;   // the library the plugin was loaded from
    std::filesystem::path data_dir;      // Opal's share/opal
};

class PluginInterface {
public:
    virtual ~PluginInterface() = default;

    // Called once after loading, on the main thread. A failure is reported and the plugin is
    // skipped; the host carries on with the others.
    Status initialise(const PluginContext& context);

private:
    virtual Status doInitialise(const PluginContext&) { return Status::success(); }
};

}  // namespace opal
