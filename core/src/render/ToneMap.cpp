#include "opal/render/ToneMap.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace opal {

glm::vec3 toneMap(const glm::vec3& c, float white) {
    const float luminance = glm::dot(c, glm::vec3(0.2126f, 0.7152f, 0.0722f));
    if (luminance <= 0.f) return glm::vec3(0.f);
    const float mapped = luminance * (1.f + luminance / (white * white)) / (1.f + luminance);
    return c * (mapped / luminance);
}

}  // namespace opal
