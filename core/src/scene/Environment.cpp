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

namespace {
// Real spherical harmonics up to band 2, in the order and normalisation of Ramamoorthi and
// Hanrahan, "An Efficient Representation for Irradiance Environment Maps" (2001).
std::array<float, 9> shBasis(const glm::vec3& n) {
    return {0.282095f,
            0.488603f * n.y, 0.488603f * n.z, 0.488603f * n.x,
            1.092548f * n.x * n.y, 1.092548f * n.y * n.z, 0.315392f * (3.f * n.z * n.z - 1.f),
            1.092548f * n.x * n.z, 0.546274f * (n.x * n.x - n.y * n.y)};
}
// Convolution with the clamped cosine, divided by pi so that evaluate() returns the radiance of
// a white Lambertian surface: A0 = pi, A1 = 2pi/3, A2 = pi/4.
constexpr std::array<float, 9> cosine_lobe_over_pi = {1.f, 2.f / 3.f, 2.f / 3.f, 2.f / 3.f,
                                                      0.25f, 0.25f, 0.25f, 0.25f, 0.25f};
}  // namespace

IrradianceSH projectIrradiance(const EnvironmentImage& image) {
    IrradianceSH sh;
    if (image.width <= 0 || image.height <= 0) return sh;
    std::array<glm::dvec3, 9> sums{};
    const double pixel_solid_angle_factor =
        (glm::two_pi<double>() / image.width) * (glm::pi<double>() / image.height);
    for (int y = 0; y < image.height; ++y) {
        const float v = (y + 0.5f) / image.height;
        const double weight = pixel_solid_angle_factor * std::sin(glm::pi<double>() * v);
        for (int x = 0; x < image.width; ++x) {
            const glm::vec3 direction = equirectToDirection({(x + 0.5f) / image.width, v});
            const float* p = &image.rgb[(static_cast<std::size_t>(y) * image.width + x) * 3];
            const glm::dvec3 radiance(p[0], p[1], p[2]);
            const auto basis = shBasis(direction);
            for (int k = 0; k < 9; ++k) sums[k] += radiance * (weight * basis[k]);
        }
    }
    for (int k = 0; k < 9; ++k) sh.coefficients[k] = glm::vec3(sums[k] * static_cast<double>(cosine_lobe_over_pi[k]));
    return sh;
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

glm::vec3 IrradianceSH::evaluate(const glm::vec3& normal) const {
    const auto basis = shBasis(glm::normalize(normal));
    glm::vec3 result(0.f);
    for (int k = 0; k < 9; ++k) result += coefficients[k] * basis[k];
    return glm::max(result, glm::vec3(0.f));
}

}  // namespace opal
