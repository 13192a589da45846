// Environment lookups from the maps the environment prefilter made when the map was loaded
// (core/src/render/GpuScene.cpp): glossy levels of the radiance, and the irradiance.
#ifndef OPAL_ENVIRONMENT_GLSL
#define OPAL_ENVIRONMENT_GLSL

#include "include/environment_mapping.glsl"

layout(binding = 8) uniform sampler2D opalEnvironmentRadiance;    // level 0 the map, level k a Phong lobe
layout(binding = 9) uniform sampler2D opalEnvironmentIrradiance;  // E(n) / pi
uniform float opalEnvironmentRotation;  // radians about +Y

// The direction in the map's frame: turning the map by +angle about +Y turns the lookup by -angle.
vec3 opalToEnvironmentFrame(vec3 d) {
    float c = cos(opalEnvironmentRotation), s = sin(opalEnvironmentRotation);
    return vec3(c * d.x - s * d.z, d.y, s * d.x + c * d.z);
}

// Radiance arriving from a direction, through the glossy level `lod` (0 = mirror; level k is a
// Phong lobe of exponent 4^(7 - k), see GpuEnvironment).
vec3 opalEnvironment(vec3 direction, float lod) {
    // Texture row 0 holds the map's top row (+Y), so v is the texture's t as it stands.
    return textureLod(opalEnvironmentRadiance, opalDirectionToEquirect(opalToEnvironmentFrame(direction)), lod).rgb;
}

// Irradiance / pi for a surface with normal n: the radiance of a white Lambertian surface.
vec3 opalIrradiance(vec3 n) {
    return texture(opalEnvironmentIrradiance, opalDirectionToEquirect(opalToEnvironmentFrame(n))).rgb;
}

#endif
