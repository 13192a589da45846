#include "opal/optics/SphericalHarmonics.h"

#include <cmath>
#include <numbers>

namespace opal::optics {

std::array<double, kHarmonics> sphericalHarmonics(const glm::dvec3& d) {
    const double x = d.x, y = d.y, z = d.z;
    return {0.282094791773878,
            0.488602511902920 * y,
            0.488602511902920 * z,
            0.488602511902920 * x,
            1.092548430592079 * x * y,
            1.092548430592079 * y * z,
            0.315391565252520 * (3.0 * z * z - 1.0),
            1.092548430592079 * x * z,
            0.546274215296040 * (x * x - y * y)};
}

std::array<glm::dvec3, kHarmonics> projectEnvironment(const EnvironmentImage& image, double rotation_degrees) {
    std::array<glm::dvec3, kHarmonics> light{};
    if (image.width <= 0 || image.height <= 0) return light;
    // The shaders look a scene direction d up at (c dx - s dz, dy, s dx + c dz) in the map; a
    // pixel of the map in direction e is therefore the scene's direction (c ex + s ez, ey, -s ex + c ez).
    const double angle = rotation_degrees * std::numbers::pi / 180.0, c = std::cos(angle), s = std::sin(angle);
    const double pixel_width = 2.0 * std::numbers::pi / image.width, pixel_height = std::numbers::pi / image.height;
    for (int row = 0; row < image.height; ++row) {
        const double v = (row + 0.5) / image.height;
        const double solid_angle = pixel_width * pixel_height * std::sin(v * std::numbers::pi);
        for (int column = 0; column < image.width; ++column) {
            const glm::vec3 e = equirectToDirection(glm::vec2((column + 0.5) / image.width, v));
            const glm::dvec3 d(c * e.x + s * e.z, e.y, -s * e.x + c * e.z);
            const std::size_t at = 3 * (std::size_t(row) * std::size_t(image.width) + std::size_t(column));
            const glm::dvec3 radiance(image.rgb[at], image.rgb[at + 1], image.rgb[at + 2]);
            const std::array<double, kHarmonics> y = sphericalHarmonics(d);
            for (int k = 0; k < kHarmonics; ++k) light[std::size_t(k)] += radiance * (y[std::size_t(k)] * solid_angle);
        }
    }
    return light;
}

}  // namespace opal::optics
