#pragma once
// Real spherical harmonics of bands 0-2 (nine functions), the basis in which the surface
// transport (SurfaceTransport.h) keeps what each point of a tooth sends out per direction the
// light arrives from, and the environment its radiance. The light a point sends out is then the
// dot product of the two nine-vectors (Sloan, Kautz and Snyder 2002): light that has scattered
// through millimetres of enamel and dentine has lost all but the lowest bands of where it came
// from.

#include "opal/scene/Environment.h"

#include <glm/vec3.hpp>

#include <array>

namespace opal::optics {

inline constexpr int kHarmonics = 9;

// Y_00, Y_1-1, Y_10, Y_11, Y_2-2, Y_2-1, Y_20, Y_21, Y_22 of a unit direction (x, y, z).
std::array<double, kHarmonics> sphericalHarmonics(const glm::dvec3& d);

// The environment's radiance projected on the nine functions, int L(w) Y_k(w) dw over the
// sphere, per channel, with w in the scene's frame: the map turned by `rotation_degrees` about
// +Y as the shaders turn it (shaders/include/environment.glsl).
std::array<glm::dvec3, kHarmonics> projectEnvironment(const EnvironmentImage& image, double rotation_degrees);

}  // namespace opal::optics
