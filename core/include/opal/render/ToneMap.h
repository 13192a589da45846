#pragma once
// Step (e) of the paper's second pass: tone mapping of the total radiance, done first in the
// display pass so that "radiance" (and EXR output) stays scene-linear. Extended Reinhard on
// luminance (Reinhard et al. 2002, eq. 4): L_d = L (1 + L / L_white^2) / (1 + L), colour scaled
// by L_d / L, so hue is kept and radiance L_white maps to display white. shaders/include/
// colour.glsl holds the GPU twin.

#include <glm/vec3.hpp>

namespace opal {

inline constexpr float tone_map_white = 4.0f;

glm::vec3 toneMap(const glm::vec3& scene_linear, float white = tone_map_white);

}  // namespace opal
