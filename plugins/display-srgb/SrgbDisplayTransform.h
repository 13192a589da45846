#pragma once

#include "opal/plugin/DisplayTransform.h"

#include <QObject>

namespace opal::display {

// Display "sRGB", view "Standard": scene-linear Rec.709 clipped to [0,1] and encoded with the
// sRGB transfer function (IEC 61966-2-1). The shader includes shaders/include/colour.glsl.
class SrgbDisplayTransform final : public QObject, public DisplayTransform {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID OPAL_DISPLAY_TRANSFORM_IID FILE "plugin.json")
    Q_INTERFACES(opal::DisplayTransform)

private:
    std::vector<std::string> doDisplays() const override { return {"sRGB"}; }
    std::vector<std::string> doViews(const std::string&) const override { return {"Standard"}; }
    Result<DisplayTransformShader> doShader(const std::string& display, const std::string& view) const override;
    glm::vec3 doApply(const std::string& display, const std::string& view, const glm::vec3& linear) const override;
};

}  // namespace opal::display
