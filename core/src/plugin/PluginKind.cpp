#include "opal/plugin/PluginKind.h"

#include <charconv>

namespace opal {

std::optional<ApiVersion> ApiVersion::parse(std::string_view text) {
    const auto dot = text.find('.');
    if (dot == std::string_view::npos) return std::nullopt;
    ApiVersion version;
    const auto major_text = text.substr(0, dot), minor_text = text.substr(dot + 1);
    const auto [major_end, major_error] =
        std::from_chars(major_text.data(), major_text.data() + major_text.size(), version.major);
    const auto [minor_end, minor_error] =
        std::from_chars(minor_text.data(), minor_text.data() + minor_text.size(), version.minor);
    if (major_error != std::errc() || minor_error != std::errc() ||
        major_end != major_text.data() + major_text.size() || minor_end != minor_text.data() + minor_text.size() ||
        version.major < 0 || version.minor < 0)
        return std::nullopt;
    return version;
}

std::string ApiVersion::toString() const { return std::to_string(major) + "." + std::to_string(minor); }

bool isCompatible(ApiVersion host, ApiVersion plugin) {
    return plugin.major == host.major && plugin.minor <= host.minor;
}

std::string_view toString(PluginKind kind) {
    switch (kind) {
        case PluginKind::ScanImporter: return "scan-importer";
        case PluginKind::DentineBuilder: return "dentine-builder";
        case PluginKind::RenderPass: return "render-pass";
        case PluginKind::Environment: return "environment";
        case PluginKind::DisplayTransform: return "display-transform";
    }
    return "unknown";
}

std::optional<PluginKind> pluginKindFromString(std::string_view text) {
    for (auto kind : {PluginKind::ScanImporter, PluginKind::DentineBuilder, PluginKind::RenderPass,
                      PluginKind::Environment, PluginKind::DisplayTransform})
        if (text == toString(kind)) return kind;
    return std::nullopt;
}

ApiVersion hostApiVersion(PluginKind) {
    // OPAL_PLUGIN_API_VERSION in the top CMakeLists.txt, which the SDK stamps into plugins' metadata.
    // Every kind is at the same version in this first release; each may move on its own later.
    return {OPAL_PLUGIN_API_MAJOR, OPAL_PLUGIN_API_MINOR};
}

}  // namespace opal
