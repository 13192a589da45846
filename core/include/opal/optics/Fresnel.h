#pragma once
// Reflection and refraction at a smooth dielectric interface (section 2.1 of the paper), and the
// roughness adjustment of section 2.5. Directions are unit vectors; `eta_i` is the index on the
// side the light comes from, `eta_t` the one it goes into.

#include <glm/vec3.hpp>

#include <optional>

namespace opal::optics {

// Unpolarised Fresnel reflectance for light arriving with cosine `cos_i` (>= 0) to the normal.
// Total internal reflection gives 1.
double fresnelReflectance(double cos_i, double eta_i, double eta_t);

// 1 - R.
double fresnelTransmittance(double cos_i, double eta_i, double eta_t);

// Section 2.5: the reflectance raised to the roughness exponent (1.3 in the paper's renderings),
// and the transmittance that goes with it, 1 - R^exponent. An exponent above 1 makes the surface
// a little less reflective and lets more light through.
double roughReflectance(double cos_i, double eta_i, double eta_t, double exponent);
double roughTransmittance(double cos_i, double eta_i, double eta_t, double exponent);

// Snell's law: the refracted direction of `incident` (pointing towards the surface) through a
// surface with unit normal `normal` (on the incident side), or nothing at total internal reflection.
std::optional<glm::dvec3> refract(const glm::dvec3& incident, const glm::dvec3& normal, double eta_i, double eta_t);

// The cosine on the transmitted side for a cosine `cos_i` on the incident side (0 at TIR).
double refractedCosine(double cos_i, double eta_i, double eta_t);

}  // namespace opal::optics
