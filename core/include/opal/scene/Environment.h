#pragma once
// The light around the teeth: an equirectangular, scene-linear radiance map. Its orientation
// follows the path tracers' convention (Mitsuba's envmap): +Y is up in the map, the image centre
// is the direction +Z, a quarter of the width from the left edge is +X, the left edge is -Z.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <memory>
#include <string>
#include <vector>

namespace opal {

struct EnvironmentImage {
    int width = 0;
    int height = 0;
    std::vector<float> rgb;  // width * height * 3, row 0 at the top (up, +Y)
};

// E(n) / pi by summing over every pixel: exact for the image, slow; the reference the GPU
// prefilter is tested against.
glm::vec3 irradianceAt(const EnvironmentImage& image, const glm::vec3& normal);

// Equirectangular mapping: u = atan2(x, -z) / 2pi in [0,1) (u = 0 is -Z, 0.25 is +X, 0.5 is +Z),
// v = acos(y) / pi in [0,1] runs from +Y (top row) to -Y. shaders/include/environment_mapping.glsl
// implements the same mapping; tests/gl/EnvironmentPrefilterTest.cpp checks the GPU lookups.
glm::vec2 directionToEquirect(const glm::vec3& direction);
glm::vec3 equirectToDirection(const glm::vec2& uv);

struct Environment {
    std::string source;  // file it came from
    std::shared_ptr<const EnvironmentImage> image;  // prefiltered on the GPU (render/GpuScene.h)
    double rotation_degrees = 0.0;  // about +Y
    double exposure_stops = 0.0;
};

}  // namespace opal
