#pragma once
// Plugin kind "environment": loads an environment map file into a scene-linear equirectangular
// image. Threading: load() may run on a worker thread.

#include "opal/plugin/PluginInterface.h"
#include "opal/scene/Environment.h"

#include <QtPlugin>

#include <filesystem>
#include <string>
#include <vector>

namespace opal {

class EnvironmentLoader : public PluginInterface {
public:
    std::vector<std::string> extensions() const { return doExtensions(); }
    bool canLoad(const std::filesystem::path& file) const;
    // Messages start with the file's name.
    Result<EnvironmentImage> load(const std::filesystem::path& file) const;

private:
    virtual std::vector<std::string> doExtensions() const = 0;
    virtual Result<EnvironmentImage> doLoad(const std::filesystem::path& file) const = 0;
};

}  // namespace opal

#define OPAL_ENVIRONMENT_LOADER_IID "org.opal.EnvironmentLoader/1"
Q_DECLARE_INTERFACE(opal::EnvironmentLoader, OPAL_ENVIRONMENT_LOADER_IID)
