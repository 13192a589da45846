// Gingiva and cast bases: a diffuse body under a dielectric surface (core/include/opal/optics/
// PlainSurface.h has the CPU twin and the reasoning).
#ifndef OPAL_PLAIN_SURFACE_GLSL
#define OPAL_PLAIN_SURFACE_GLSL

#include "include/optics.glsl"

vec3 opalPlainSurfaceRadiance(vec3 albedo, float eta, float gloss, float cosView, vec3 irradianceOverPi, vec3 mirrored) {
    float f = opalFresnel(cosView, 1.0, eta);
    return gloss * f * mirrored + (1.0 - f) * albedo * irradianceOverPi;
}

#endif
