#include "SrgbDisplayTransform.h"

#include <algorithm>
#include <cmath>

namespace opal::display {

Result<DisplayTransformShader> SrgbDisplayTransform::doShader(const std::string& display, const std::string& view) const {
    if (display != "sRGB" || view != "Standard")
        return makeError("the sRGB display transform has only display \"sRGB\" with view \"Standard\"");
    return DisplayTransformShader{
        "#include \"include/colour.glsl\"\n"
        "vec3 opalDisplayTransform(vec3 sceneLinear) { return opalSrgbEncode(sceneLinear); }\n"};
}

glm::vec3 SrgbDisplayTransform::doApply(const std::string&, const std::string&, const glm::vec3& linear) const {
    glm::vec3 encoded;
    for (int c = 0; c < 3; ++c) {
        const float v = std::clamp(linear[c], 0.f, 1.f);
        encoded[c] = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.f / 2.4f) - 0.055f;
    }
    return encoded;
}

}  // namespace opal::display
