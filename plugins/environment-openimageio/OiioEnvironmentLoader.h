#pragma once

#include "opal/plugin/EnvironmentLoader.h"

#include <QObject>

namespace opal::environment {

// Equirectangular OpenEXR and Radiance HDR maps, read as scene-linear RGB. Values below zero
// (lossy EXR compression leaves a few) are clamped, and NaN or infinite pixels are refused.
class OiioEnvironmentLoader final : public QObject, public EnvironmentLoader {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID OPAL_ENVIRONMENT_LOADER_IID FILE "plugin.json")
    Q_INTERFACES(opal::EnvironmentLoader)

private:
    std::vector<std::string> doExtensions() const override { return {"exr", "hdr"}; }
    Result<EnvironmentImage> doLoad(const std::filesystem::path& file) const override;
};

}  // namespace opal::environment
