// The non-virtual halves of the plugin interfaces: the checks the host makes for every plugin,
// and the one place where a plugin's exception is turned into an error message.

#include "opal/io/FileChecks.h"
#include "opal/plugin/DentineBuilder.h"
#include "opal/plugin/DisplayTransform.h"
#include "opal/plugin/EnvironmentLoader.h"
#include "opal/plugin/PluginInterface.h"
#include "opal/plugin/ScanImporter.h"

#include <algorithm>
#include <exception>

namespace opal {

namespace {
template <typename Call>
auto guarded(const std::string& prefix, Call call) -> decltype(call()) {
    try {
        return call();
    } catch (const std::bad_alloc&) {
        return makeError(prefix + "out of memory");
    } catch (const std::exception& error) {
        return makeError(prefix + error.what());
    } catch (...) {
        return makeError(prefix + "unknown error");
    }
}

bool hasExtension(const std::vector<std::string>& extensions, const std::filesystem::path& file) {
    const std::string extension = lowerExtension(file);
    return std::find(extensions.begin(), extensions.end(), extension) != extensions.end();
}
}  // namespace

Status PluginInterface::initialise(const PluginContext& context) {
    return guarded("initialisation threw: ", [&] { return doInitialise(context); });
}

bool ScanImporter::canImport(const std::filesystem::path& file) const { return hasExtension(extensions(), file); }

Result<ImportedScan> ScanImporter::import(const std::filesystem::path& file, const ImportOptions& options) const {
    if (auto readable = checkReadableFile(file); !readable) return makeError(readable.error());
    const std::string prefix = displayName(file) + ": ";
    auto result = guarded(prefix, [&] { return doImport(file, options); });
    if (!result) {
        // Every message names the file, whatever the plugin wrote.
        if (result.error().rfind(prefix, 0) != 0) return makeError(prefix + result.error());
    }
    return result;
}

Result<ToothMesh> DentineBuilder::build(const Tooth& tooth, const EnamelThickness& thickness) const {
    if (!(thickness.t_min_mm >= 0.0) || !(thickness.t_max_mm >= thickness.t_min_mm))
        return makeError("dentine '" + method() + "': the enamel thickness needs 0 <= t_min <= t_max");
    return guarded("dentine '" + method() + "': ", [&] { return doBuild(tooth, thickness); });
}

bool EnvironmentLoader::canLoad(const std::filesystem::path& file) const { return hasExtension(extensions(), file); }

Result<EnvironmentImage> EnvironmentLoader::load(const std::filesystem::path& file) const {
    if (auto readable = checkReadableFile(file); !readable) return makeError(readable.error());
    const std::string prefix = displayName(file) + ": ";
    auto result = guarded(prefix, [&] { return doLoad(file); });
    if (!result && result.error().rfind(prefix, 0) != 0) return makeError(prefix + result.error());
    return result;
}

Result<DisplayTransformShader> DisplayTransform::shader(const std::string& display, const std::string& view) const {
    return guarded("display transform: ", [&] { return doShader(display, view); });
}

}  // namespace opal
