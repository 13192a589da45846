#pragma once
// The kinds of plugin Opal hosts, and the interface version the host speaks for each.
//
// Version policy: a plugin declares "api": "MAJOR.MINOR" in its metadata. The host loads it when
// the major numbers are equal and the plugin's minor is not newer than the host's: a minor
// release only adds, a major release breaks. A plugin built for a newer API is refused with a
// message that says so.

#include <optional>
#include <string>
#include <string_view>

namespace opal {

enum class PluginKind { ScanImporter = 1, DentineBuilder, RenderPass, Environment, DisplayTransform };

struct ApiVersion {
    int major = 0;
    int minor = 0;
    static std::optional<ApiVersion> parse(std::string_view text);  // "1.0"
    std::string toString() const;
    bool operator==(const ApiVersion&) const = default;
};

// Whether a plugin built against `plugin` can be loaded by a host speaking `host`.
bool isCompatible(ApiVersion host, ApiVersion plugin);

std::string_view toString(PluginKind kind);  // "scan-importer", "dentine-builder", ...
std::optional<PluginKind> pluginKindFromString(std::string_view text);
ApiVersion hostApiVersion(PluginKind kind);

}  // namespace opal
