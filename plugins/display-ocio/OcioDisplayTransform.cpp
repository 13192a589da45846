#include "OcioDisplayTransform.h"

#include "OpalOcioConfig.h"

#include <cstdlib>

namespace OCIO = OCIO_NAMESPACE;

namespace opal::display {

Status OcioDisplayTransform::doInitialise(const PluginContext&) {
    try {
        config_ = loadConfig();
        config_->validate();
    } catch (const OCIO::Exception& error) {
        const char* path = std::getenv("OCIO");
        return makeError(std::string(path && *path ? path : "Opal's OpenColorIO config") + ": " + error.what());
    }
    return Status::success();
}

std::vector<std::string> OcioDisplayTransform::doDisplays() const {
    std::vector<std::string> displays;
    for (int i = 0; i < config_->getNumDisplays(); ++i) displays.emplace_back(config_->getDisplay(i));
    return displays;
}

std::vector<std::string> OcioDisplayTransform::doViews(const std::string& display) const {
    std::vector<std::string> views;
    for (int i = 0; i < config_->getNumViews(display.c_str()); ++i) views.emplace_back(config_->getView(display.c_str(), i));
    return views;
}

Result<OCIO::ConstProcessorRcPtr> OcioDisplayTransform::processor(const std::string& display, const std::string& view) const {
    try {
        auto transform = OCIO::DisplayViewTransform::Create();
        transform->setSrc(OCIO::ROLE_SCENE_LINEAR);
        transform->setDisplay(display.c_str());
        transform->setView(view.c_str());
        return config_->getProcessor(transform);
    } catch (const OCIO::Exception& error) {
        return makeError("OpenColorIO: display \"" + display + "\", view \"" + view + "\": " + error.what());
    }
}

Result<DisplayTransformShader> OcioDisplayTransform::doShader(const std::string& display, const std::string& view) const {
    auto chosen = processor(display, view);
    if (!chosen) return makeError(chosen.error());
    try {
        auto gpu = (*chosen)->getDefaultGPUProcessor();
        auto description = OCIO::GpuShaderDesc::CreateShaderDesc();
        description->setLanguage(OCIO::GPU_LANGUAGE_GLSL_4_0);
        description->setFunctionName("opalOcioDisplay");
        description->setResourcePrefix("opalOcio");
        gpu->extractGpuShaderInfo(description);
        if (description->getNumTextures() > 0 || description->getNum3DTextures() > 0 || description->getNumUniforms() > 0)
            return makeError("OpenColorIO: display \"" + display + "\", view \"" + view +
                             "\" needs lookup textures or uniforms, which Opal's display pass does not provide");
        std::string glsl = description->getShaderText();
        glsl += "\nvec3 opalDisplayTransform(vec3 sceneLinear) { return opalOcioDisplay(vec4(sceneLinear, 1.0)).rgb; }\n";
        return DisplayTransformShader{glsl};
    } catch (const OCIO::Exception& error) {
        return makeError(std::string("OpenColorIO: ") + error.what());
    }
}

glm::vec3 OcioDisplayTransform::doApply(const std::string& display, const std::string& view, const glm::vec3& linear) const {
    auto chosen = processor(display, view);
    if (!chosen) return glm::vec3(0.f);
    float rgb[3] = {linear.r, linear.g, linear.b};
    (*chosen)->getDefaultCPUProcessor()->applyRGB(rgb);
    return {rgb[0], rgb[1], rgb[2]};
}

}  // namespace opal::display
