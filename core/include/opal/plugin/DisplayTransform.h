#pragma once
// Plugin kind "display-transform": turns scene-linear radiance into display code values. It
// provides the same transform twice: as GLSL for the display pass, and on the CPU, which is the
// reference the shader is tested against.

#include "opal/plugin/PluginInterface.h"

#include <QtPlugin>

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace opal {

struct DisplayTransformShader {
    // GLSL that defines `vec3 opalDisplayTransform(vec3 sceneLinear)`; it may declare helper
    // functions and #include Opal's shared shader files, but no uniforms or textures.
    std::string glsl;
};

class DisplayTransform : public PluginInterface {
public:
    std::vector<std::string> displays() const { return doDisplays(); }
    std::vector<std::string> views(const std::string& display) const { return doViews(display); }
    Result<DisplayTransformShader> shader(const std::string& display, const std::string& view) const;
    glm::vec3 apply(const std::string& display, const std::string& view, const glm::vec3& scene_linear) const {
        return doApply(display, view, scene_linear);
    }

private:
    virtual std::vector<std::string> doDisplays() const = 0;
    virtual std::vector<std::string> doViews(const std::string& display) const = 0;
    virtual Result<DisplayTransformShader> doShader(const std::string& display, const std::string& view) const = 0;
    virtual glm::vec3 doApply(const std::string& display, const std::string& view, const glm::vec3& scene_linear) const = 0;
};

}  // namespace opal

#define OPAL_DISPLAY_TRANSFORM_IID "org.opal.DisplayTransform/1"
Q_DECLARE_INTERFACE(opal::DisplayTransform, OPAL_DISPLAY_TRANSFORM_IID)
