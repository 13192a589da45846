#include "opal/scene/Environment.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace opal {

glm::vec2 directionToEquirect(const glm::vec3& d) {
    const glm::vec3 n = glm::normalize(d);
    float u = std::atan2(n.x, -n.z) / glm::two_pi<float>();
    if (u < 0.f) u += 1.f;
    const float v = std::acos(std::clamp(n.y, -1.f, 1.f)) / glm::pi<float>();
    return {u, v};
}

glm::vec3 equirectToDirection(const glm::vec2& uv) {
    const float phi = glm::two_pi<float>() * uv.x;
    const float theta = glm::pi<float>() * uv.y;
    return {std::sin(phi) * std::sin(theta), std::cos(theta), -std::cos(phi) * std::sin(theta)};
}

glm::vec3 irradianceAt(const EnvironmentImage& image, const glm::vec3& normal) {
    const glm::vec3 n = glm::normalize(normal);
    glm::dvec3 sum(0.0);
    const double pixel = (glm::two_pi<double>() / image.width) * (glm::pi<double>() / image.height);
    for (int y = 0; y < image.height; ++y) {
        const float v = (y + 0.5f) / image.height;
        const double weight = pixel * std::sin(glm::pi<double>() * v);
        for (int x = 0; x < image.width; ++x) {
            const glm::vec3 w = equirectToDirection({(x + 0.5f) / image.width, v});
            const double cosine = glm::dot(n, w);
            if (cosine <= 0.0) continue;
            const float* p = &image.rgb[(static_cast<std::size_t>(y) * image.width + x) * 3];
            sum += glm::dvec3(p[0], p[1], p[2]) * (cosine * weight);
        }
    }
    return glm::vec3(sum / glm::pi<double>());
}

}  // namespace opal
