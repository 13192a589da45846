#pragma once

#include "opal/plugin/DisplayTransform.h"

#include <OpenColorIO/OpenColorIO.h>

#include <QObject>

namespace opal::display {

// Display and view transforms from an OpenColorIO config (OpalOcioConfig.h). The GLSL is the
// shader that OCIO's GPU processor generates for the display/view, so the screen shows what
// OCIO's CPU processor computes.
class OcioDisplayTransform final : public QObject, public DisplayTransform {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID OPAL_DISPLAY_TRANSFORM_IID FILE "plugin.json")
    Q_INTERFACES(opal::DisplayTransform)

private:
    Status doInitialise(const PluginContext& context) override;
    std::vector<std::string> doDisplays() const override;
    std::vector<std::string> doViews(const std::string& display) const override;
    Result<DisplayTransformShader> doShader(const std::string& display, const std::string& view) const override;
    glm::vec3 doApply(const std::string& display, const std::string& view, const glm::vec3& linear) const override;

    Result<OCIO_NAMESPACE::ConstProcessorRcPtr> processor(const std::string& display, const std::string& view) const;

    OCIO_NAMESPACE::ConstConfigRcPtr config_;
};

}  // namespace opal::display
